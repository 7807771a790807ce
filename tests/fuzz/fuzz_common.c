/* fuzz_common -- see fuzz_common.h. */
#define _GNU_SOURCE

#include "fuzz_common.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef __GLIBC__
#include <stdio_ext.h>
#endif

#include "cli.h"

jmp_buf *fuzz_die_jmp;

static char g_tmp[4096];
static int g_quiet;
static char g_errbuf[1 << 16];
static char *g_str;

/* app_die() runs this before exit(): back into the target */
static void
die_hook(void)
{
    if (fuzz_die_jmp != NULL) {
        jmp_buf *jb = fuzz_die_jmp;
        fuzz_die_jmp = NULL;
        longjmp(*jb, 1);
    }
}

static void
remove_tmp(void)
{
    if (g_tmp[0] != '\0')
        unlink(g_tmp);
}

void
fuzz_setup(const char *prog)
{
    static int done;
    if (done)
        return;
    done = 1;
    app_cli_init(prog, "Usage: (fuzz target)");
    app_cli_atexit(die_hook);
#ifdef __GLIBC__
    if (getenv("VTC_FUZZ_VERBOSE") == NULL) {
        /* fully buffered, purged after each input: the sanitizers write
         * to fd 2 directly and are not affected */
        setvbuf(stderr, g_errbuf, _IOFBF, sizeof g_errbuf);
        g_quiet = 1;
    }
#endif
}

void
fuzz_quiet_end(void)
{
#ifdef __GLIBC__
    if (g_quiet)
        __fpurge(stderr);
#endif
}

const char *
fuzz_tmpfile(const uint8_t *data, size_t size)
{
    FILE *f;
    if (g_tmp[0] == '\0') {
        const char *dir = getenv("TMPDIR");
        int fd;
        snprintf(g_tmp, sizeof g_tmp, "%s/vtc-fuzz-XXXXXX", dir != NULL && *dir ? dir : "/tmp");
        fd = mkstemp(g_tmp);
        if (fd < 0)
            fuzz_fail("cannot create a temporary file %s", g_tmp);
        close(fd);
        atexit(remove_tmp);
    }
    f = fopen(g_tmp, "wb");
    if (f == NULL || (size > 0 && fwrite(data, 1, size, f) != size) || fclose(f) != 0)
        fuzz_fail("cannot write the temporary file %s", g_tmp);
    return g_tmp;
}

void
fuzz_fail(const char *fmt, ...)
{
    va_list ap;
    fuzz_quiet_end();
    fputs("FUZZ FINDING: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    fflush(stderr);
    abort();
}

char *
fuzz_cstr(const uint8_t *data, size_t size)
{
    /* a fresh exact-size block each time: ASan sees a read past the NUL */
    free(g_str);
    g_str = malloc(size + 1);
    if (g_str == NULL)
        fuzz_fail("out of memory");
    if (size > 0)
        memcpy(g_str, data, size);
    g_str[size] = '\0';
    return g_str;
}
