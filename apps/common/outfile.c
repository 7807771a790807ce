/* outfile -- see outfile.h.  Moved here from iemd, shared with vtplot. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include "outfile.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

static struct {
    FILE *fp;
    const char *path; /* as given, for messages; NULL = standard output */
    char *target;     /* -o through a symbolic link: the file it names */
} O;

static char g_tmp[4096];
static volatile sig_atomic_t g_tmp_live;

static void on_signal(int sig)
{
    if (g_tmp_live)
        unlink(g_tmp);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_handlers(void)
{
    static const int sigs[] = {SIGHUP, SIGINT, SIGTERM};
    size_t i;
    for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction sa, old;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
            sigaction(sigs[i], &sa, NULL);
    }
}

static APP_NORETURN void die_create(const char *path, int err)
{
    app_diag("%s: cannot create: %s", path, strerror(err));
    app_die(EX_CANTCREAT);
}

/* Follow symbolic links from path to the file they name (malloc'd), or
 * NULL with errno set. */
static char *resolve_links(const char *path)
{
    char *cur = malloc(strlen(path) + 1);
    int depth;
    if (cur == NULL)
        return NULL;
    strcpy(cur, path);
    for (depth = 0; depth < 40; depth++) {
        struct stat lsb;
        char target[4096];
        ssize_t len;
        char *next, *slash;
        size_t dirlen;
        if (lstat(cur, &lsb) != 0 || !S_ISLNK(lsb.st_mode))
            return cur;
        len = readlink(cur, target, sizeof target - 1);
        if (len < 0) {
            free(cur);
            return NULL;
        }
        target[len] = '\0';
        slash = strrchr(cur, '/');
        dirlen = (target[0] != '/' && slash != NULL) ? (size_t)(slash - cur) + 1 : 0;
        next = malloc(dirlen + (size_t)len + 1);
        if (next == NULL) {
            free(cur);
            return NULL;
        }
        memcpy(next, cur, dirlen);
        memcpy(next + dirlen, target, (size_t)len + 1);
        free(cur);
        cur = next;
    }
    free(cur);
    errno = ELOOP;
    return NULL;
}

FILE *app_out(void)
{
    return O.fp;
}

void app_out_open(const char *path)
{
    const char *slash;
    struct stat sb;
    size_t dirlen;
    mode_t mask;
    int fd;

    O.path = path;
    if (path == NULL) {
        O.fp = stdout;
        return;
    }
    if (stat(path, &sb) == 0) {
        struct stat lsb;
        if (S_ISDIR(sb.st_mode))
            die_create(path, EISDIR);
        if (!S_ISREG(sb.st_mode)) {
            /* a device or a FIFO: write to it directly */
            O.fp = fopen(path, "w");
            if (O.fp == NULL)
                die_create(path, errno);
            return;
        }
        if (lstat(path, &lsb) == 0 && S_ISLNK(lsb.st_mode)) {
            /* replace the file the link names, not the link */
            O.target = resolve_links(path);
            if (O.target == NULL)
                die_create(path, errno);
            path = O.target;
        }
    }
    slash = strrchr(path, '/');
    dirlen = slash != NULL ? (size_t)(slash - path) + 1 : 0;
    if (strlen(path) + 16 >= sizeof g_tmp)
        die_create(path, ENAMETOOLONG);
    memcpy(g_tmp, path, dirlen);
    snprintf(g_tmp + dirlen, sizeof g_tmp - dirlen, ".%s.XXXXXX", path + dirlen);
    install_handlers();
    fd = mkstemp(g_tmp);
    if (fd < 0)
        die_create(path, errno);
    g_tmp_live = 1;
    mask = umask(0);
    umask(mask);
    if (fchmod(fd, (mode_t)0666 & ~mask) != 0) {
        int err = errno;
        close(fd);
        die_create(path, err);
    }
    O.fp = fdopen(fd, "w");
    if (O.fp == NULL) {
        close(fd);
        app_die_nomem();
    }
}

APP_NORETURN void app_out_write_failed(void)
{
    int err = errno;
    if (O.fp == stdout && err == EPIPE)
        app_die(EX_OK); /* the reader closed the pipe: a quiet success */
    app_diag("%s: write error: %s", O.path != NULL ? O.path : "<stdout>", strerror(err));
    if (O.fp != NULL && O.fp != stdout) {
        fclose(O.fp);
        O.fp = NULL;
    }
    app_die(EX_IOERR);
}

void app_out_finish(void)
{
    if (O.fp == stdout) {
        if (fflush(stdout) == EOF || ferror(stdout))
            app_out_write_failed();
        O.fp = NULL;
        if (fclose(stdout) == EOF) {
            O.fp = stdout;
            app_out_write_failed();
        }
        return;
    }
    if (fflush(O.fp) == EOF || ferror(O.fp))
        app_out_write_failed();
    if (fclose(O.fp) == EOF) {
        O.fp = NULL;
        app_out_write_failed();
    }
    O.fp = NULL;
    if (g_tmp_live) {
        if (rename(g_tmp, O.target != NULL ? O.target : O.path) != 0)
            die_create(O.path, errno);
        g_tmp_live = 0;
    }
}

void app_out_cleanup(void)
{
    if (O.fp != NULL && O.fp != stdout)
        fclose(O.fp);
    O.fp = NULL;
    if (g_tmp_live) {
        g_tmp_live = 0;
        unlink(g_tmp);
    }
    free(O.target);
    O.target = NULL;
}
