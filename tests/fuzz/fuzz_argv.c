/* fuzz_argv -- see fuzz_argv.h. */
#define _GNU_SOURCE

#include "fuzz_argv.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "fuzz_common.h"
#include "outfile.h"
#include "util.h"

/* ---------------------------------------------------------------------- */
/* the state of one run */

static jmp_buf g_jb;
static volatile int g_in_run;
static int g_code;
static pthread_t g_thread;
static int g_budget; /* __atomic */
static clock_t g_cpu0;
static unsigned long g_run_id;

static size_t g_out_bytes;
static int g_out_closed;

static char g_scratch[4096];
static int g_home_fd = -1, g_scratch_fd = -1;

unsigned long
fuzz_argv_run_id(void)
{
    return g_run_id;
}

void
fuzz_argv_budget(void)
{
    __atomic_store_n(&g_budget, 1, __ATOMIC_RELAXED);
}

int
fuzz_argv_over_budget(void)
{
    if (__atomic_load_n(&g_budget, __ATOMIC_RELAXED))
        return 1;
    if ((double)(clock() - g_cpu0) / CLOCKS_PER_SEC > FUZZ_ARGV_CPU_S) {
        fuzz_argv_budget();
        return 1;
    }
    return 0;
}

/* ---------------------------------------------------------------------- */
/* link-time wrappers (-Wl,--wrap=...) */

void __real_exit(int code) __attribute__((noreturn));
void __wrap_exit(int code) __attribute__((noreturn));
void __real_app_out_open(app_out *o, const char *path, int mode);
void __wrap_app_out_open(app_out *o, const char *path, int mode);
FILE *__real_app_open_input(const char *path, int dash_is_stdin, const char **name);
FILE *__wrap_app_open_input(const char *path, int dash_is_stdin, const char **name);

/* exit() of the program: back into fuzz_argv_run with the status */
void
__wrap_exit(int code)
{
    if (g_in_run) {
        if (!pthread_equal(pthread_self(), g_thread)) {
            /* standard error is the run's: straight to descriptor 2 */
            dprintf(2, "FUZZ FINDING: exit(%d) from a thread other than main()'s\n", code);
            abort();
        }
        g_in_run = 0;
        g_code = code;
        longjmp(g_jb, 1);
    }
    __real_exit(code);
}

/* nothing is written outside the scratch directory */
void
__wrap_app_out_open(app_out *o, const char *path, int mode)
{
    if (g_in_run && path != NULL && strchr(path, '/') != NULL)
        path = "redirected.out";
    __real_app_out_open(o, path, mode);
}

/* and nothing is read outside it (no device, FIFO or /proc file) */
FILE *
__wrap_app_open_input(const char *path, int dash_is_stdin, const char **name)
{
    if (g_in_run && path != NULL && strchr(path, '/') != NULL)
        path = "no-such-file";
    return __real_app_open_input(path, dash_is_stdin, name);
}

/* ---------------------------------------------------------------------- */
/* standard output: counted and dropped, EFBIG past FUZZ_ARGV_OUT bytes */

static ssize_t
out_write(void *cookie, const char *buf, size_t n)
{
    (void)cookie;
    (void)buf;
    if (g_out_bytes + n > FUZZ_ARGV_OUT) {
        errno = EFBIG;
        return -1;
    }
    g_out_bytes += n;
    return (ssize_t)n;
}

static int
out_close(void *cookie)
{
    (void)cookie;
    g_out_closed = 1;
    return 0;
}

/* ---------------------------------------------------------------------- */
/* the scratch directory and its input files */

static void
put_file(const char *name, const char *text)
{
    FILE *f = fopen(name, "w");
    if (f == NULL || fputs(text, f) == EOF || fclose(f) != 0)
        fuzz_fail("cannot write %s/%s", g_scratch, name);
}

static char g_sig[4096], g_acc[8192];

static void
make_texts(void)
{
    size_t i, n = 0;
    n += (size_t)snprintf(g_sig, sizeof g_sig, "t_s,a_m_s2,b\n");
    for (i = 0; i < 64 && n < sizeof g_sig - 64; i++) {
        double t = 0.01 * (double)i;
        n += (size_t)snprintf(g_sig + n, sizeof g_sig - n, "%.6g,%.6g,%.6g\n", t,
                              sin(2.0 * M_PI * 5.0 * t) + 0.3 * sin(2.0 * M_PI * 21.0 * t),
                              (double)(i % 7) - 3.0);
    }
    /* vtgeom: a 4 m harmonic of 1 mm at 50 m/s, a = v^2 z'' (20 m) */
    n = (size_t)snprintf(g_acc, sizeof g_acc, "x_m,a_w1_m_s2,v_m_s,z_m\n");
    for (i = 0; i <= 80 && n < sizeof g_acc - 80; i++) {
        double x = 0.25 * (double)i, k = 2.0 * M_PI / 4.0;
        n += (size_t)snprintf(g_acc + n, sizeof g_acc - n, "%.6g,%.6g,50,%.6g\n", x,
                              -2500.0 * 0.001 * k * k * sin(k * x), 0.001 * sin(k * x));
    }
}

static void
fill_scratch(void)
{
    put_file("p.csv", "x_m,z_m\n0,0\n1,0.0001\n2,0\n3,-0.0001\n4,0\n");
    put_file("s.csv", "f_1_m,S_m2_1_m\n0.01,1e-6\n0.1,1e-8\n1,1e-10\n");
    put_file("v.csv", "x_m,v_m_s\n0,20\n10,25\n");
    put_file("fit.csv", "V_km_h,a_max_m_s2\n150,1.7\n200,3.0\n250,4.8\n300,7.1\n350,9.9\n");
    put_file("seed.params", "# a parameter file\nspeed_m_s = 20\n");
    put_file("in.csv", g_sig);
    put_file("acc.csv", g_acc);
}

/* remove every entry of the scratch directory (the cwd) */
static void
empty_scratch(void)
{
    DIR *d = opendir(".");
    struct dirent *e;
    if (d == NULL)
        fuzz_fail("cannot read %s", g_scratch);
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        if (unlink(e->d_name) != 0 && rmdir(e->d_name) != 0)
            fuzz_fail("cannot remove %s/%s", g_scratch, e->d_name);
    }
    closedir(d);
}

static void
remove_scratch(void)
{
    if (g_scratch_fd >= 0 && fchdir(g_scratch_fd) == 0) {
        empty_scratch();
        if (fchdir(g_home_fd) == 0)
            rmdir(g_scratch);
    }
}

static void
setup(void)
{
    const char *dir = getenv("TMPDIR");
    if (g_scratch_fd >= 0)
        return;
    snprintf(g_scratch, sizeof g_scratch, "%s/vtc-fuzz-argv-XXXXXX",
             dir != NULL && *dir ? dir : "/tmp");
    if (mkdtemp(g_scratch) == NULL)
        fuzz_fail("cannot create a scratch directory %s", g_scratch);
    g_home_fd = open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    g_scratch_fd = open(g_scratch, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (g_home_fd < 0 || g_scratch_fd < 0)
        fuzz_fail("cannot open %s", g_scratch);
    atexit(remove_scratch);
    make_texts();
}

/* ---------------------------------------------------------------------- */
/* the checks */

static int
code_documented(const struct fuzz_argv_prog *p, int code)
{
    const int *c;
    for (c = p->codes; *c >= 0; c++)
        if (*c == code)
            return 1;
    return 0;
}

static int
starts(const char *s, size_t n, const char *prefix)
{
    size_t k = strlen(prefix);
    return n >= k && memcmp(s, prefix, k) == 0;
}

/* a "prog: warning: ..." line, unless it is "prog: ARG..." for an argument
 * ARG that itself begins with "warning:" (a file named so: the error line) */
static int
is_warning(const char *s, size_t n, const char *warn, const char *prefix, int argc, char **argv)
{
    if (!starts(s, n, warn))
        return 0;
    for (int j = 1; j < argc; j++) {
        size_t lp = strlen(prefix), la = strlen(argv[j]);
        if (strncmp(argv[j], "warning:", 8) == 0 && n >= lp + la &&
            memcmp(s + lp, argv[j], la) == 0)
            return 0;
    }
    return 1;
}

/* standard error (err[n]) after a run of argv[argc] that ended with code */
static void
check_stderr(const struct fuzz_argv_prog *p, int code, const char *err, size_t n, int argc,
             char **argv)
{
    char prefix[64], warn[80], usage[80], try_line[96];
    const char *line[FUZZ_ARGV_MAX + 8];
    size_t len[FUZZ_ARGV_MAX + 8], nl = 0, i, k, errs;
    const char *s = err;
    snprintf(prefix, sizeof prefix, "%s: ", p->name);
    snprintf(warn, sizeof warn, "%s: warning: ", p->name);
    snprintf(usage, sizeof usage, "usage: %s ", p->name);
    snprintf(try_line, sizeof try_line, "Try '%s --help'.", p->name);
    if (n > 0 && err[n - 1] != '\n')
        fuzz_fail("%s: exit %d: standard error does not end with a line end", p->name, code);
    while (s < err + n) {
        const char *e = memchr(s, '\n', (size_t)(err + n - s));
        if (nl == sizeof line / sizeof line[0])
            fuzz_fail("%s: exit %d: more than %zu lines on standard error", p->name, code, nl);
        line[nl] = s;
        len[nl] = (size_t)(e - s);
        nl++;
        s = e + 1;
    }
    k = nl;
    if (code == 64) {
        /* the message, the usage lines ("usage: prog ...", then lines
         * beginning with blanks), "Try 'prog --help'." */
        if (nl < 3 || len[nl - 1] != strlen(try_line) ||
            memcmp(line[nl - 1], try_line, len[nl - 1]) != 0)
            fuzz_fail("%s: exit 64 without \"%s\" last", p->name, try_line);
        for (k = nl - 2; k > 0 && starts(line[k], len[k], " "); k--)
            ;
        if (k == 0 || !starts(line[k], len[k], usage))
            fuzz_fail("%s: exit 64 without the usage lines after the message", p->name);
    }
    errs = 0;
    for (i = 0; i < k; i++) {
        if (!starts(line[i], len[i], prefix) || len[i] == strlen(prefix))
            fuzz_fail("%s: exit %d: a line on standard error is not '%s...': \"%.*s\"", p->name,
                      code, prefix, (int)(len[i] > 200 ? 200 : len[i]), line[i]);
        if (!is_warning(line[i], len[i], warn, prefix, argc, argv))
            errs++;
    }
    if (code == 0 && errs > 0)
        fuzz_fail("%s: exit 0 with an error on standard error: \"%.*s\"", p->name,
                  (int)(len[0] > 200 ? 200 : len[0]), line[0]);
    if (code != 0 && (errs != 1 || is_warning(line[k - 1], len[k - 1], warn, prefix, argc, argv)))
        fuzz_fail("%s: exit %d with %zu error lines on standard error (one wanted, last)", p->name,
                  code, errs);
}

/* the descriptors 0..255 that are open */
static void
open_fds(unsigned char *set)
{
    int fd;
    for (fd = 0; fd < 256; fd++)
        set[fd] = fcntl(fd, F_GETFD) != -1;
}

/* ---------------------------------------------------------------------- */

/* main() of the program, its exit() a return */
static int
run_main(const struct fuzz_argv_prog *p, int argc, char **argv)
{
    optind = 0; /* glibc: a full restart of getopt */
    opterr = 1;
    optarg = NULL;
    optopt = 0;
    g_budget = 0;
    g_run_id++;
    g_thread = pthread_self();
    g_cpu0 = clock();
    if (setjmp(g_jb) == 0) {
        int code;
        g_in_run = 1;
        code = p->main(argc, argv);
        g_in_run = 0;
        return code;
    }
    return g_code;
}

int
fuzz_argv_run(const struct fuzz_argv_prog *p, const uint8_t *data, size_t size)
{
    static const cookie_io_functions_t out_io = {NULL, out_write, NULL, out_close};
    char *argv[FUZZ_ARGV_MAX + 2];
    unsigned char fds0[256], fds1[256];
    const uint8_t *nul = memchr(data, 0, size);
    size_t nargs = nul != NULL ? (size_t)(nul - data) : size;
    size_t nin = nul != NULL ? size - nargs - 1 : 0, i;
    char *in_buf = NULL, *err_buf = NULL;
    size_t err_len = 0;
    FILE *saved_in = stdin, *saved_out = stdout, *saved_err = stderr, *in, *out, *err;
    int argc = 0, code, fd;
    int over;

    setup();
    /* the arguments: one per line, each in a block of its own size */
    argv[argc] = strdup(p->name);
    if (argv[argc++] == NULL)
        fuzz_fail("out of memory");
    for (i = 0; i < nargs && argc <= FUZZ_ARGV_MAX;) {
        const uint8_t *e = memchr(data + i, '\n', nargs - i);
        size_t l = e != NULL ? (size_t)(e - (data + i)) : nargs - i;
        argv[argc] = malloc(l + 1);
        if (argv[argc] == NULL)
            fuzz_fail("out of memory");
        memcpy(argv[argc], data + i, l);
        argv[argc++][l] = '\0';
        i += l + 1;
    }
    argv[argc] = NULL;
    if (nin > FUZZ_ARGV_STDIN)
        nin = FUZZ_ARGV_STDIN;

    if (fchdir(g_scratch_fd) != 0)
        fuzz_fail("cannot enter %s", g_scratch);
    fill_scratch();
    open_fds(fds0);

    /* the standard streams of the run */
    if (nin > 0) {
        in_buf = malloc(nin);
        if (in_buf == NULL)
            fuzz_fail("out of memory");
        memcpy(in_buf, nul + 1, nin);
        in = fmemopen(in_buf, nin, "r");
    } else {
        in = fopen("/dev/null", "r");
    }
    out = fopencookie(NULL, "w", out_io);
    err = open_memstream(&err_buf, &err_len);
    if (in == NULL || out == NULL || err == NULL)
        fuzz_fail("cannot open the standard streams of the run");
    g_out_bytes = 0;
    g_out_closed = 0;
    stdin = in;
    stdout = out;
    stderr = err;

    code = run_main(p, argc, argv);
    over = fuzz_argv_over_budget();

    /* back to the fuzzer's streams */
    if (!g_out_closed)
        fclose(out);
    fclose(in);
    fclose(err);
    stdin = saved_in;
    stdout = saved_out;
    stderr = saved_err;
    p->reset();

    open_fds(fds1);
    for (fd = 0; fd < 256; fd++)
        if (fds1[fd] && !fds0[fd])
            fuzz_fail("%s: descriptor %d left open (exit %d)", p->name, fd, code);
    empty_scratch();
    if (fchdir(g_home_fd) != 0)
        fuzz_fail("cannot go back from %s", g_scratch);

    if (getenv("VTC_FUZZ_VERBOSE") != NULL) {
        fprintf(stderr, "[%s: exit %d%s, %zu bytes out]\n", p->name, code, over ? " (budget)" : "",
                g_out_bytes);
        fwrite(err_buf, 1, err_len, stderr);
    }
    if (!over) {
        if (!code_documented(p, code))
            fuzz_fail("%s: exit %d is not a documented status", p->name, code);
        if (code == 70)
            fuzz_fail("%s: exit 70 (internal error)", p->name);
        if (code != 0 && err_len == 0)
            fuzz_fail("%s: exit %d with nothing on standard error", p->name, code);
        check_stderr(p, code, err_buf, err_len, argc, argv);
    }
    free(err_buf);
    free(in_buf);
    for (i = 0; i < (size_t)argc; i++)
        free(argv[i]);
    return 0;
}
