/*
 * vtsim -- simulate W. M. Zhai's vertical vehicle-track coupled model with
 * libvtc and stream the response as CSV, one row per output time.  The
 * contract is cli.md and vtsim(1); the CSV dialect is vtc-csv(5).
 *
 * Order of work: options; parameter files (-p), then -s, --speed, --dt,
 * --integrator, --rtol, --atol, --max-step; irregularity profiles; run
 * length; the model (Zhai: step chosen or checked; SUNDIALS: no step); the
 * simulation from static equilibrium; then the rows, written as they are
 * computed.  Nothing is written before the run can start, so a usage
 * or data error leaves the output untouched.
 */
#define _POSIX_C_SOURCE 200809L

#include <vtc/vtc.h>

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "cli.h"
#include "colname.h"
#include "csv.h"

#ifndef VTC_VERSION
#define VTC_VERSION "0.0.0"
#endif

static const char usage_line[] =
    "usage: vtsim [-hV] [-i spec]... [-o file] [-p file]... [-s key=value]... "
    "[--atol a] [--channels list] [--dt s] [--dx m | --fs hz] [--integrator name] "
    "[--length m] [--list-channels] [--list-params] [--max-step s] [--rtol r] [--speed kmh]";

static const char help_text[] =
    "\n"
    "Simulate the vertical vehicle-track coupled model of W. M. Zhai (10-DOF car\n"
    "on a discretely supported rail, Hertz contact) with libvtc, from static\n"
    "equilibrium, and write one CSV row per output time to standard output.\n"
    "Fully streaming.  Displacements are positive downward from the unloaded\n"
    "reference.  See vtsim(1), libvtc(3) and vtc-csv(5).\n"
    "\n"
    "Parameters (applied in this order; --list-params shows them all):\n"
    "  -p, --params FILE     'key = value' lines, '#' comments; repeatable\n"
    "  -s, --set KEY=VALUE   set one parameter (key or alias); repeatable\n"
    "      --speed KMH       vehicle speed in km/h (default 300)\n"
    "      --dt S            Zhai time step in s (default: automatic)\n"
    "      --integrator NAME zhai (default), cvode (BDF + KLU), arkode (explicit\n"
    "                        Runge-Kutta) or arkode-dirk (implicit DIRK + KLU)\n"
    "      --rtol R          SUNDIALS relative tolerance, 0 < R <= 0.1 (1e-6)\n"
    "      --atol A          SUNDIALS absolute tolerance of displacements in m\n"
    "                        (1e-9; velocities: atol_m_s, 1e-6 m/s)\n"
    "      --max-step S      SUNDIALS largest step in s (default: no limit)\n"
    "\n"
    "Excitation (several -i add up; default: the seed's harmonic\n"
    "harmonic:wavelength=10,depth=0.005,from=25,to=125):\n"
    "  -i, --irregularity SPEC\n"
    "      harmonic:wavelength=L,depth=A[,from=X0][,to=X1][,phase=RAD]\n"
    "      cosine:wavelength=L,depth=A,at=X   (depth > 0 dip, < 0 bump)\n"
    "      profile:FILE                       (CSV with x_m and z_m; - = stdin)\n"
    "\n"
    "Run and output:\n"
    "      --length M        distance wheelset 1 travels (default: the end of\n"
    "                        the irregularities + 5 m, or 130 m)\n"
    "      --dx M            one row per M metres travelled\n"
    "      --fs HZ           HZ rows per second (default 10000); with zhai the\n"
    "                        output interval must be a multiple of the step\n"
    "      --channels LIST   comma-separated columns, in this order (default all)\n"
    "      --list-channels   print the channels with unit and meaning and exit\n"
    "      --list-params     print the parameters and derived values and exit\n"
    "  -o, --output FILE     write to FILE instead of standard output\n"
    "\n"
    "  -h, --help            print this help and exit\n"
    "  -V, --version         print the versions of vtsim, libvtc and SUNDIALS and\n"
    "                        exit\n"
    "\n"
    "Exit status: 0 success, 1 the run failed (diverged, end of rail, SUNDIALS\n"
    "failure), 64 usage error, 65 bad data, 66 cannot open input, 70 internal\n"
    "error, 71 out of memory, 73 cannot create output, 74 I/O error.\n";

/* ---------------------------------------------------------------------- */
/* configuration */

enum {
    OPT_SPEED = 256,
    OPT_LENGTH,
    OPT_DT,
    OPT_INTEGRATOR,
    OPT_DX,
    OPT_FS,
    OPT_CHANNELS,
    OPT_LIST_PARAMS,
    OPT_LIST_CHANNELS,
    OPT_RTOL,
    OPT_ATOL,
    OPT_MAX_STEP
};

static const struct option long_opts[] = {
    {"params", required_argument, NULL, 'p'},
    {"set", required_argument, NULL, 's'},
    {"irregularity", required_argument, NULL, 'i'},
    {"output", required_argument, NULL, 'o'},
    {"help", no_argument, NULL, 'h'},
    {"version", no_argument, NULL, 'V'},
    {"speed", required_argument, NULL, OPT_SPEED},
    {"length", required_argument, NULL, OPT_LENGTH},
    {"dt", required_argument, NULL, OPT_DT},
    {"integrator", required_argument, NULL, OPT_INTEGRATOR},
    {"dx", required_argument, NULL, OPT_DX},
    {"fs", required_argument, NULL, OPT_FS},
    {"channels", required_argument, NULL, OPT_CHANNELS},
    {"list-params", no_argument, NULL, OPT_LIST_PARAMS},
    {"list-channels", no_argument, NULL, OPT_LIST_CHANNELS},
    {"rtol", required_argument, NULL, OPT_RTOL},
    {"atol", required_argument, NULL, OPT_ATOL},
    {"max-step", required_argument, NULL, OPT_MAX_STEP},
    {NULL, 0, NULL, 0}};

enum { IRR_HARMONIC, IRR_COSINE, IRR_PROFILE };

struct irreg {
    int kind;
    const char *spec; /* the -i argument, for messages */
    double wavelength, depth, from, to, phase, at;
    const char *path; /* profile */
    double *x, *z;
    size_t n;
};

struct config {
    const char **pfiles; /* -p, in order */
    size_t npfiles, cap_pfiles;
    const char **sets; /* -s, in order */
    size_t nsets, cap_sets;
    struct irreg *irr; /* -i, in order */
    size_t nirr, cap_irr;
    const char *speed_arg, *dt_arg, *length_arg, *dx_arg, *fs_arg;
    const char *integrator_arg, *rtol_arg, *atol_arg, *max_step_arg;
    double speed_kmh, dt, length, dx, fs;
    const char *channels; /* --channels */
    const char *output;   /* -o */
    int list_params, list_channels;
};

/* ---------------------------------------------------------------------- */
/* process state, released by cleanup() on every exit path */

static struct {
    struct config cfg;
    vtc_params p;
    int run_length_set; /* run_length_m given with -p or -s */
    vtc_model *m;
    vtc_sim *s;
    FILE *out;
    FILE *pf; /* parameter or profile file being read */
    char *line;
    size_t line_cap;
    vtc_csv csv;
    int have_csv;
    size_t *sel; /* selected probe indices */
    size_t nsel;
    double *row;
    char *chan_copy;
} G;

static void cleanup(void)
{
    size_t i;
    if (G.out != NULL && G.out != stdout)
        fclose(G.out);
    G.out = NULL;
    if (G.have_csv)
        vtc_csv_free(&G.csv);
    G.have_csv = 0;
    if (G.pf != NULL && G.pf != stdin)
        fclose(G.pf);
    G.pf = NULL;
    free(G.line);
    G.line = NULL;
    vtc_sim_free(G.s);
    G.s = NULL;
    vtc_model_free(G.m);
    G.m = NULL;
    for (i = 0; i < G.cfg.nirr; i++) {
        free(G.cfg.irr[i].x);
        free(G.cfg.irr[i].z);
    }
    free(G.cfg.irr);
    G.cfg.irr = NULL;
    G.cfg.nirr = 0;
    free(G.cfg.pfiles);
    G.cfg.pfiles = NULL;
    free(G.cfg.sets);
    G.cfg.sets = NULL;
    free(G.sel);
    G.sel = NULL;
    free(G.row);
    G.row = NULL;
    free(G.chan_copy);
    G.chan_copy = NULL;
}


/* Room for element n of an array p of elements of size sz with capacity
 * *cap: returns p or its reallocation (on failure p stays valid and owned
 * by the caller, and the program exits). */
static void *grow(void *p, size_t *cap, size_t n, size_t sz)
{
    if (n == *cap) {
        size_t c = *cap != 0 ? 2 * *cap : 4;
        void *g;
        if (c > SIZE_MAX / sz)
            vtc_die_nomem();
        g = realloc(p, c * sz);
        if (g == NULL)
            vtc_die_nomem();
        *cap = c;
        return g;
    }
    return p;
}

/* Exit status for a libvtc failure that is not the user's fault. */
static int lib_exit(int rc)
{
    switch (rc) {
    case VTC_ENOMEM:
        return EX_OSERR;
    case VTC_ERANGE:
    case VTC_EINVAL:
    case VTC_ESTEP:
    case VTC_EKEY:
    case VTC_ENONFINITE:
    case VTC_EUNSUP: /* a method or combination not built in */
        return EX_USAGE;
    case VTC_EDIVERGED:
    case VTC_ETRACK:
    case VTC_ESOLVER:
        return EX_FAIL; /* the computation failed on valid input */
    default:
        return EX_SOFTWARE;
    }
}

/* ---------------------------------------------------------------------- */
/* output */

static const char *out_name(void)
{
    return G.cfg.output != NULL ? G.cfg.output : "<stdout>";
}

static VTC_NORETURN void write_failed(void)
{
    int err = errno;
    if (G.out == stdout && err == EPIPE)
        vtc_die(EX_OK); /* the reader closed the pipe: a quiet success */
    vtc_diag("%s: write error: %s", out_name(), strerror(err));
    vtc_die(EX_IOERR);
}

#define PUT(expr)                                                                            \
    do {                                                                                     \
        if ((expr) == EOF)                                                                   \
            write_failed();                                                                  \
    } while (0)

/* Flush and close the output; any failure is a write error. */
static void finish_output(void)
{
    FILE *f = G.out;
    if (f == NULL)
        return;
    if (fflush(f) == EOF || ferror(f))
        write_failed();
    G.out = NULL;
    if (fclose(f) == EOF) {
        G.out = f == stdout ? stdout : NULL;
        write_failed();
    }
}

static void create_output(void)
{
    struct stat sb;
    if (G.cfg.output == NULL) {
        G.out = stdout;
        return;
    }
    if (stat(G.cfg.output, &sb) == 0 && S_ISDIR(sb.st_mode)) {
        vtc_diag("%s: cannot create: %s", G.cfg.output, strerror(EISDIR));
        vtc_die(EX_CANTCREAT);
    }
    G.out = fopen(G.cfg.output, "w");
    if (G.out == NULL) {
        vtc_diag("%s: cannot create: %s", G.cfg.output, strerror(errno));
        vtc_die(EX_CANTCREAT);
    }
}

/* stdout for --help, --version and the listings */
static void finish_stdout(void)
{
    G.out = stdout;
    finish_output();
}

/* ---------------------------------------------------------------------- */
/* parameters */

struct enum_name {
    const char *key, *name;
    int value;
};

static const struct enum_name enum_names[] = {
    {"rail_model", "element", VTC_RAIL_ELEMENT}, {"rail_model", "modal", VTC_RAIL_MODAL},
    {"tread", "worn", VTC_TREAD_WORN},           {"tread", "conical", VTC_TREAD_CONICAL},
    {"ballast_end", "fixed", VTC_BALLAST_END_FIXED},
    {"ballast_end", "free", VTC_BALLAST_END_FREE},
    {"integrator", "zhai", VTC_METHOD_ZHAI},     {"integrator", "cvode", VTC_METHOD_CVODE_BDF},
    {"integrator", "arkode", VTC_METHOD_ARKODE_ERK},
    {"integrator", "arkode-dirk", VTC_METHOD_ARKODE_DIRK},
    {NULL, NULL, 0}};

static const char *enum_name_of(const char *key, double v)
{
    const struct enum_name *e;
    for (e = enum_names; e->key != NULL; e++)
        if (strcmp(e->key, key) == 0 && (double)e->value == v)
            return e->name;
    return NULL;
}

/* "element|modal" into buf, or "" when the key has no names. */
static void enum_list(const char *key, char *buf, size_t n)
{
    const struct enum_name *e;
    size_t len = 0;
    buf[0] = '\0';
    for (e = enum_names; e->key != NULL && len < n; e++) {
        int w;
        if (strcmp(e->key, key) != 0)
            continue;
        w = snprintf(buf + len, n - len, "%s%s", len ? "|" : "", e->name);
        if (w < 0)
            break;
        len += (size_t)w;
    }
}

/* Shortest %g text that reads back exactly, with at least 6 significant
 * digits of room so that 52000 is not written 5.2e+04. */
static char *fmt_num(char *buf, double v)
{
    int prec;
    for (prec = 6; prec < 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            return buf;
    }
    snprintf(buf, 32, "%.17g", v);
    return buf;
}

static int has_unit(const char *unit)
{
    return unit[0] != '\0' && strcmp(unit, "1") != 0 && strcmp(unit, "enum") != 0;
}

/* "(0, 10000] kg or 0 (auto)" */
static void fmt_range(const vtc_param_desc *d, char *buf, size_t n)
{
    char lo[32], hi[32], names[64];
    int len;
    fmt_num(lo, d->lo);
    fmt_num(hi, d->hi);
    len = snprintf(buf, n, "%c%s, %s]", d->lo_open ? '(' : '[', lo, hi);
    if (len < 0 || (size_t)len >= n)
        return;
    if (has_unit(d->unit))
        len += snprintf(buf + len, n - (size_t)len, " %s", d->unit);
    enum_list(d->key, names, sizeof names);
    if (names[0] != '\0' && (size_t)len < n)
        len += snprintf(buf + len, n - (size_t)len, " (%s)", names);
    if (d->zero_auto && (size_t)len < n)
        snprintf(buf + len, n - (size_t)len, " or 0 (auto)");
}

static int in_range(const vtc_param_desc *d, double v)
{
    if (d->zero_auto && v == 0.0)
        return 1;
    if (d->is_integer && v != floor(v))
        return 0;
    if (v < d->lo || v > d->hi || (d->lo_open && v <= d->lo))
        return 0;
    return 1;
}

/* Where a setting comes from: a file line (errors exit 65) or the command
 * line (usage errors, 64; opt names the option, "" for -s). */
struct origin {
    const char *file;
    unsigned long line;
    const char *opt;
};

static VTC_NORETURN void setting_error(const struct origin *o, const char *fmt, ...)
    VTC_PRINTF(2, 3);
static void setting_error(const struct origin *o, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (o->file != NULL) {
        vtc_diag_at(o->file, o->line, "%s", msg);
        vtc_die(EX_DATAERR);
    }
    vtc_die_usage("%s%s", o->opt, msg);
}

/* Strict integer syntax: optional sign and decimal digits. */
static int int_syntax(const char *s)
{
    if (*s == '+' || *s == '-')
        s++;
    if (*s == '\0' || strlen(s) > 12)
        return 0;
    return strspn(s, "0123456789") == strlen(s);
}

/* Set key (a key or an alias) from the text value. */
static void apply_setting(const char *key, const char *text, const struct origin *o)
{
    vtc_param_desc d;
    size_t idx, run_idx;
    double v;
    char range[160];
    const struct enum_name *e;
    int rc, named = 0;

    if (vtc_param_index(key, &idx) != VTC_OK || vtc_param_describe(idx, &d) != VTC_OK)
        setting_error(o, "unknown parameter '%s' (see vtsim --list-params)", key);
    for (e = enum_names; e->key != NULL; e++) {
        if (strcmp(e->key, d.key) == 0 && strcmp(e->name, text) == 0) {
            v = (double)e->value;
            named = 1;
            break;
        }
    }
    fmt_range(&d, range, sizeof range);
    if (!named) {
        char names[64];
        enum_list(d.key, names, sizeof names);
        if (names[0] != '\0' && !int_syntax(text))
            setting_error(o, "%s = %s: not %s or a number in [%g, %g]", d.key, text, names, d.lo,
                          d.hi);
        if (d.is_integer) {
            if (!int_syntax(text) || vtc_parse_real(text, &v) != 0)
                setting_error(o, "%s = %s: not an integer; range %s", d.key, text, range);
        } else if (vtc_parse_real(text, &v) != 0) {
            setting_error(o, "%s = %s: not a number", d.key, text);
        }
    }
    if (!in_range(&d, v))
        setting_error(o, "%s = %s: out of range %s", d.key, text, range);
    rc = vtc_params_set(&G.p, d.key, v);
    if (rc == VTC_ERANGE)
        setting_error(o, "%s = %s: out of range %s", d.key, text, range);
    if (rc != VTC_OK)
        setting_error(o, "%s = %s: %s", d.key, text, vtc_strerror(rc));
    if (vtc_param_index("run_length_m", &run_idx) == VTC_OK && run_idx == idx)
        G.run_length_set = 1;
}

static char *trim(char *s)
{
    char *end;
    while (*s == ' ' || *s == '\t')
        s++;
    end = s + strlen(s);
    while (end > s && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r' || end[-1] == '\n'))
        *--end = '\0';
    return s;
}

static void read_param_file(const char *path)
{
    struct origin o;
    struct stat sb;
    ssize_t len;
    o.file = path;
    o.line = 0;
    o.opt = "";
    G.pf = fopen(path, "r");
    if (G.pf == NULL) {
        vtc_diag("%s: cannot open: %s", path, strerror(errno));
        vtc_die(EX_NOINPUT);
    }
    if (fstat(fileno(G.pf), &sb) == 0 && S_ISDIR(sb.st_mode)) {
        vtc_diag("%s: cannot open: %s", path, strerror(EISDIR));
        vtc_die(EX_NOINPUT);
    }
    for (;;) {
        char *s, *eq, *hash, *key, *val;
        errno = 0;
        len = getline(&G.line, &G.line_cap, G.pf);
        if (len < 0) {
            if (ferror(G.pf)) {
                vtc_diag_at(path, o.line + 1, "read error: %s",
                            strerror(errno != 0 ? errno : EIO));
                vtc_die(EX_IOERR);
            }
            if (errno == ENOMEM)
                vtc_die_nomem();
            break;
        }
        o.line++;
        if (memchr(G.line, '\0', (size_t)len) != NULL)
            setting_error(&o, "NUL byte in line");
        s = G.line;
        hash = strchr(s, '#');
        if (hash != NULL)
            *hash = '\0';
        s = trim(s);
        if (*s == '\0')
            continue;
        eq = strchr(s, '=');
        if (eq == NULL)
            setting_error(&o, "expected 'key = value', found \"%.60s\"", s);
        *eq = '\0';
        key = trim(s);
        val = trim(eq + 1);
        if (*key == '\0')
            setting_error(&o, "missing key before '='");
        if (*val == '\0')
            setting_error(&o, "%s: missing value after '='", key);
        apply_setting(key, val, &o);
    }
    fclose(G.pf);
    G.pf = NULL;
}

/* Name of an integrator (enum vtc_method) for messages. */
static const char *method_name(int32_t method)
{
    const char *nm = enum_name_of("integrator", (double)method);
    return nm != NULL ? nm : "?";
}

static int sundials_method(void)
{
    return G.p.integrator != VTC_METHOD_ZHAI;
}

/* The integrator must be built in; --dt belongs to Zhai's method. */
static void check_integrator(void)
{
    if (!vtc_method_available(G.p.integrator))
        vtc_die_usage("integrator '%s' is not available in this build (libvtc %s, SUNDIALS %s)",
                      method_name(G.p.integrator), vtc_version_string(),
                      vtc_sundials_version_string());
    if (sundials_method() && G.cfg.dt_arg != NULL)
        vtc_die_usage("--dt: the step is Zhai's; integrator '%s' chooses its own steps "
                      "(see --rtol, --atol, --max-step)",
                      method_name(G.p.integrator));
}

static void apply_parameters(void)
{
    struct origin o;
    size_t i;
    char buf[48];
    o.file = NULL;
    o.line = 0;
    for (i = 0; i < G.cfg.npfiles; i++)
        read_param_file(G.cfg.pfiles[i]);
    o.opt = "";
    for (i = 0; i < G.cfg.nsets; i++) {
        const char *arg = G.cfg.sets[i];
        const char *eq = strchr(arg, '=');
        char key[128];
        size_t klen;
        if (eq == NULL || eq == arg)
            vtc_die_usage("-s: expected KEY=VALUE, found '%s'", arg);
        klen = (size_t)(eq - arg);
        if (klen >= sizeof key)
            vtc_die_usage("unknown parameter '%.*s' (see vtsim --list-params)", (int)klen, arg);
        memcpy(key, arg, klen);
        key[klen] = '\0';
        if (eq[1] == '\0')
            vtc_die_usage("-s: %s: missing value after '='", key);
        apply_setting(key, eq + 1, &o);
    }
    if (G.cfg.speed_arg != NULL) {
        char opt[96];
        snprintf(opt, sizeof opt, "--speed %s: ", G.cfg.speed_arg);
        o.opt = opt;
        fmt_num(buf, G.cfg.speed_kmh / 3.6);
        apply_setting("speed_m_s", buf, &o);
    }
    if (G.cfg.dt_arg != NULL) {
        o.opt = "--dt: ";
        apply_setting("dt_s", G.cfg.dt_arg, &o);
    }
    if (G.cfg.integrator_arg != NULL) {
        o.opt = "--integrator: ";
        apply_setting("integrator", G.cfg.integrator_arg, &o);
    }
    if (G.cfg.rtol_arg != NULL) {
        o.opt = "--rtol: ";
        apply_setting("rtol", G.cfg.rtol_arg, &o);
    }
    if (G.cfg.atol_arg != NULL) {
        o.opt = "--atol: ";
        apply_setting("atol_m", G.cfg.atol_arg, &o);
    }
    if (G.cfg.max_step_arg != NULL) {
        o.opt = "--max-step: ";
        apply_setting("max_step_s", G.cfg.max_step_arg, &o);
    }
    check_integrator();
}

/* After every setting: the library's own check (also the consistency of
 * the values).  The bad key is reported like a bad setting. */
static void check_parameters(void)
{
    size_t bad = 0;
    char why[256];
    int rc = vtc_params_explain(&G.p, &bad, why, sizeof why);
    vtc_param_desc d;
    double v;
    char val[32], range[160];
    if (rc == VTC_OK)
        return;
    if (vtc_param_describe(bad, &d) != VTC_OK || vtc_params_get(&G.p, d.key, &v) != VTC_OK) {
        vtc_diag("the parameters are rejected by libvtc: %s", vtc_strerror(rc));
        vtc_die(lib_exit(rc));
    }
    fmt_num(val, v);
    fmt_range(&d, range, sizeof range);
    if (!in_range(&d, v))
        vtc_die_usage("%s = %s: out of range %s", d.key, val, range);
    vtc_die_usage("%s", why[0] ? why : "inconsistent parameters (see libvtc(3))");
}

/* ---------------------------------------------------------------------- */
/* irregularities */

static VTC_NORETURN void bad_spec(const struct irreg *r, const char *fmt, ...) VTC_PRINTF(2, 3);
static void bad_spec(const struct irreg *r, const char *fmt, ...)
{
    char msg[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    vtc_die_usage("-i '%s': %s", r->spec, msg);
}

static void parse_irreg(struct irreg *r, const char *spec)
{
    static const char *const hfields[] = {"wavelength", "depth", "from", "to", "phase", NULL};
    static const char *const cfields[] = {"wavelength", "depth", "at", NULL};
    const char *const *names;
    const char *colon = strchr(spec, ':');
    const char *p;
    unsigned seen = 0;
    double val[5] = {0, 0, 0, 0, 0};
    size_t klen;

    memset(r, 0, sizeof *r);
    r->spec = spec;
    if (colon == NULL)
        bad_spec(r, "expected KIND:FIELDS, KIND one of harmonic, cosine, profile");
    klen = (size_t)(colon - spec);
    if (klen == 7 && strncmp(spec, "profile", 7) == 0) {
        r->kind = IRR_PROFILE;
        r->path = colon + 1;
        if (*r->path == '\0')
            bad_spec(r, "profile needs a file name (profile:FILE)");
        return;
    }
    if (klen == 8 && strncmp(spec, "harmonic", 8) == 0) {
        r->kind = IRR_HARMONIC;
        names = hfields;
    } else if (klen == 6 && strncmp(spec, "cosine", 6) == 0) {
        r->kind = IRR_COSINE;
        names = cfields;
    } else {
        bad_spec(r, "unknown kind '%.*s' (harmonic, cosine, profile)", (int)klen, spec);
    }
    p = colon + 1;
    if (*p == '\0')
        bad_spec(r, "no fields after '%.*s:'", (int)klen, spec);
    for (;;) {
        const char *comma = strchr(p, ',');
        size_t flen = comma != NULL ? (size_t)(comma - p) : strlen(p);
        const char *eq = memchr(p, '=', flen);
        char num[64];
        size_t nlen, vlen;
        int k;
        if (flen == 0)
            bad_spec(r, "empty field");
        if (eq == NULL)
            bad_spec(r, "expected NAME=VALUE, found '%.*s'", (int)flen, p);
        nlen = (size_t)(eq - p);
        for (k = 0; names[k] != NULL; k++)
            if (strlen(names[k]) == nlen && strncmp(names[k], p, nlen) == 0)
                break;
        if (names[k] == NULL)
            bad_spec(r, "unknown field '%.*s' (%s)", (int)nlen, p,
                     r->kind == IRR_HARMONIC ? "wavelength, depth, from, to, phase"
                                             : "wavelength, depth, at");
        if (seen & (1u << k))
            bad_spec(r, "field '%s' given twice", names[k]);
        seen |= 1u << k;
        vlen = flen - nlen - 1;
        if (vlen >= sizeof num || vlen == 0 ||
            (memcpy(num, eq + 1, vlen), num[vlen] = '\0', vtc_parse_real(num, &val[k]) != 0))
            bad_spec(r, "%s: not a number: '%.*s'", names[k], (int)vlen, eq + 1);
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    if (!(seen & 1u))
        bad_spec(r, "missing wavelength=L");
    if (!(seen & 2u))
        bad_spec(r, "missing depth=A");
    r->wavelength = val[0];
    r->depth = val[1];
    if (!(r->wavelength > 0.0))
        bad_spec(r, "wavelength must be > 0");
    if (r->kind == IRR_COSINE) {
        if (!(seen & 4u))
            bad_spec(r, "missing at=X");
        r->at = val[2];
        return;
    }
    r->from = (seen & 4u) ? val[2] : -HUGE_VAL;
    r->to = (seen & 8u) ? val[3] : HUGE_VAL;
    r->phase = (seen & 16u) ? val[4] : 0.0;
    if (!(r->from < r->to))
        bad_spec(r, "from must be below to");
}

static VTC_NORETURN void die_profile(const char *path, int rc)
{
    switch (rc) {
    case VTC_CSV_ENOMEM:
        vtc_die_nomem();
    case VTC_CSV_EIO:
        vtc_diag_at(path, G.csv.line + 1, "read error: %s", strerror(G.csv.sys_errno));
        vtc_die(EX_IOERR);
    default:
        vtc_diag_at(path, G.csv.err_line, "%s", G.csv.msg);
        vtc_die(EX_DATAERR);
    }
}

static void load_profile(struct irreg *r)
{
    const int use_stdin = strcmp(r->path, "-") == 0;
    const char *name = use_stdin ? "<stdin>" : r->path;
    size_t ix, iz, cap = 0;
    struct stat sb;
    int rc;

    if (use_stdin) {
        G.pf = stdin;
    } else {
        G.pf = fopen(r->path, "r");
        if (G.pf == NULL) {
            vtc_diag("%s: cannot open: %s", r->path, strerror(errno));
            vtc_die(EX_NOINPUT);
        }
        if (fstat(fileno(G.pf), &sb) == 0 && S_ISDIR(sb.st_mode)) {
            vtc_diag("%s: cannot open: %s", r->path, strerror(EISDIR));
            vtc_die(EX_NOINPUT);
        }
    }
    vtc_csv_init(&G.csv, G.pf, name);
    G.have_csv = 1;
    if ((rc = vtc_csv_read_header(&G.csv)) != VTC_CSV_OK)
        die_profile(name, rc);
    if ((rc = vtc_csv_find_column(&G.csv, "x_m", &ix)) != VTC_CSV_OK ||
        (rc = vtc_csv_find_column(&G.csv, "z_m", &iz)) != VTC_CSV_OK)
        die_profile(name, rc);
    for (;;) {
        double x, z;
        rc = vtc_csv_read_row(&G.csv);
        if (rc == VTC_CSV_EOF)
            break;
        if (rc != VTC_CSV_OK)
            die_profile(name, rc);
        if ((rc = vtc_csv_number(&G.csv, ix, &x)) != VTC_CSV_OK ||
            (rc = vtc_csv_number(&G.csv, iz, &z)) != VTC_CSV_OK)
            die_profile(name, rc);
        if (r->n > 0 && !(x > r->x[r->n - 1])) {
            char a[32], b[32];
            vtc_csv_fail(&G.csv, 0, "x_m not increasing (%s after %s)", vtc_fmt_real(a, x),
                         vtc_fmt_real(b, r->x[r->n - 1]));
            die_profile(name, VTC_CSV_EDATA);
        }
        if (r->n == cap) {
            size_t c2 = cap;
            r->x = grow(r->x, &c2, r->n, sizeof *r->x);
            r->z = grow(r->z, &cap, r->n, sizeof *r->z);
        }
        r->x[r->n] = x;
        r->z[r->n] = z;
        r->n++;
    }
    if (r->n < 2) {
        vtc_csv_fail(&G.csv, G.csv.line + 1, "%zu data row%s, at least 2 needed", r->n,
                     r->n == 1 ? "" : "s");
        die_profile(name, VTC_CSV_EDATA);
    }
    vtc_csv_free(&G.csv);
    G.have_csv = 0;
    if (G.pf != stdin)
        fclose(G.pf);
    G.pf = NULL;
}

static void load_profiles(void)
{
    size_t i, nstdin = 0;
    for (i = 0; i < G.cfg.nirr; i++)
        if (G.cfg.irr[i].kind == IRR_PROFILE && strcmp(G.cfg.irr[i].path, "-") == 0)
            nstdin++;
    if (nstdin > 1)
        vtc_die_usage("-i: only one profile can come from the standard input");
    for (i = 0; i < G.cfg.nirr; i++)
        if (G.cfg.irr[i].kind == IRR_PROFILE)
            load_profile(&G.cfg.irr[i]);
}

/* The seed's case when no -i is given. */
static void default_irreg(void)
{
    struct irreg *r;
    G.cfg.irr = grow(G.cfg.irr, &G.cfg.cap_irr, G.cfg.nirr, sizeof *G.cfg.irr);
    r = &G.cfg.irr[G.cfg.nirr++];
    memset(r, 0, sizeof *r);
    r->kind = IRR_HARMONIC;
    r->spec = "harmonic:wavelength=10,depth=0.005,from=25,to=125";
    r->wavelength = 10.0;
    r->depth = 0.005;
    r->from = 25.0;
    r->to = 125.0;
}

/* Largest finite end of the irregularities, or -HUGE_VAL. */
static double irreg_end(void)
{
    double end = -HUGE_VAL;
    size_t i;
    for (i = 0; i < G.cfg.nirr; i++) {
        const struct irreg *r = &G.cfg.irr[i];
        double e = r->kind == IRR_HARMONIC ? r->to
                   : r->kind == IRR_COSINE ? r->at + r->wavelength
                                           : r->x[r->n - 1];
        if (isfinite(e) && e > end)
            end = e;
    }
    return end;
}

static void add_irregularities(void)
{
    size_t i;
    for (i = 0; i < G.cfg.nirr; i++) {
        const struct irreg *r = &G.cfg.irr[i];
        int rc;
        switch (r->kind) {
        case IRR_HARMONIC:
            rc = vtc_model_add_harmonic(G.m, r->wavelength, r->depth, r->from, r->to, r->phase);
            break;
        case IRR_COSINE:
            rc = vtc_model_add_cosine(G.m, r->wavelength, r->depth, r->at);
            break;
        default:
            rc = vtc_model_add_profile(G.m, r->x, r->z, r->n);
            break;
        }
        if (rc != VTC_OK) {
            const char *msg = vtc_model_errmsg(G.m);
            if (msg == NULL || *msg == '\0')
                msg = vtc_strerror(rc);
            if (lib_exit(rc) == EX_USAGE)
                vtc_die_usage("-i '%s': %s", r->spec, msg);
            vtc_diag("-i '%s': %s", r->spec, msg);
            vtc_die(lib_exit(rc));
        }
    }
}

/* ---------------------------------------------------------------------- */
/* option parsing */

static double positive_arg(const char *opt, const char *arg, const char *what)
{
    double v;
    if (vtc_parse_real(arg, &v) != 0 || !(v > 0.0))
        vtc_die_usage("%s: bad %s '%s' (want a number > 0)", opt, what, arg);
    return v;
}

static void print_version(void)
{
    printf("vtsim %s (libvtc %s, SUNDIALS %s)\n", VTC_VERSION, vtc_version_string(),
           vtc_sundials_version_string());
    finish_stdout();
}

static void parse_args(int argc, char **argv, struct config *cfg)
{
    int ch;

    opterr = 0;
    while ((ch = getopt_long(argc, argv, ":hi:o:p:s:V", long_opts, NULL)) != -1) {
        switch (ch) {
        case 'p':
            if (*optarg == '\0')
                vtc_die_usage("-p: empty file name");
            cfg->pfiles = grow(cfg->pfiles, &cfg->cap_pfiles, cfg->npfiles, sizeof *cfg->pfiles);
            cfg->pfiles[cfg->npfiles++] = optarg;
            break;
        case 's':
            cfg->sets = grow(cfg->sets, &cfg->cap_sets, cfg->nsets, sizeof *cfg->sets);
            cfg->sets[cfg->nsets++] = optarg;
            break;
        case 'i':
            cfg->irr = grow(cfg->irr, &cfg->cap_irr, cfg->nirr, sizeof *cfg->irr);
            parse_irreg(&cfg->irr[cfg->nirr], optarg);
            cfg->nirr++;
            break;
        case 'o':
            if (*optarg == '\0')
                vtc_die_usage("-o: empty file name");
            cfg->output = optarg;
            break;
        case 'h':
            fputs(usage_line, stdout);
            fputs("\n", stdout);
            fputs(help_text, stdout);
            finish_stdout();
            vtc_die(EX_OK);
        case 'V':
            print_version();
            vtc_die(EX_OK);
        case OPT_SPEED:
            cfg->speed_kmh = positive_arg("--speed", optarg, "speed");
            cfg->speed_arg = optarg;
            break;
        case OPT_LENGTH:
            cfg->length = positive_arg("--length", optarg, "length");
            cfg->length_arg = optarg;
            break;
        case OPT_DT:
            cfg->dt = positive_arg("--dt", optarg, "step");
            cfg->dt_arg = optarg;
            break;
        case OPT_DX:
            cfg->dx = positive_arg("--dx", optarg, "distance");
            cfg->dx_arg = optarg;
            break;
        case OPT_FS:
            cfg->fs = positive_arg("--fs", optarg, "rate");
            cfg->fs_arg = optarg;
            break;
        case OPT_INTEGRATOR:
            if (strcmp(optarg, "zhai") != 0 && strcmp(optarg, "cvode") != 0 &&
                strcmp(optarg, "arkode") != 0 && strcmp(optarg, "arkode-dirk") != 0)
                vtc_die_usage("--integrator: unknown integrator '%s' "
                              "(zhai, cvode, arkode, arkode-dirk)",
                              optarg);
            cfg->integrator_arg = optarg;
            break;
        case OPT_RTOL:
            cfg->rtol_arg = optarg;
            break;
        case OPT_ATOL:
            cfg->atol_arg = optarg;
            break;
        case OPT_MAX_STEP:
            cfg->max_step_arg = optarg;
            break;
        case OPT_CHANNELS:
            cfg->channels = optarg;
            break;
        case OPT_LIST_PARAMS:
            cfg->list_params = 1;
            break;
        case OPT_LIST_CHANNELS:
            cfg->list_channels = 1;
            break;
        case ':':
            if (strncmp(argv[optind - 1], "--", 2) == 0)
                vtc_die_usage("option '%s' needs an argument", argv[optind - 1]);
            vtc_die_usage("option '-%c' needs an argument", optopt);
        default:
            if (optopt != 0 && strncmp(argv[optind - 1], "--", 2) == 0 &&
                strchr(argv[optind - 1], '=') != NULL)
                vtc_die_usage("option '%.*s' takes no argument",
                          (int)(strchr(argv[optind - 1], '=') - argv[optind - 1]),
                          argv[optind - 1]);
            if (optopt != 0 && optopt < 256)
                vtc_die_usage("unknown option '-%c'", optopt);
            vtc_die_usage("unknown option '%s'", argv[optind - 1]);
        }
    }
    if (optind < argc)
        vtc_die_usage("unexpected operand '%s' (vtsim reads no input; see -i profile:FILE)",
                  argv[optind]);
    if (cfg->dx_arg != NULL && cfg->fs_arg != NULL)
        vtc_die_usage("--dx and --fs exclude each other");
}

/* ---------------------------------------------------------------------- */
/* model and simulation */

/* ceil(r), ignoring a relative excess of 1e-9 (rounding of r). */
static double ceil_tol(double r)
{
    double n = ceil(r - 1e-9 * fabs(r));
    return n < 1.0 ? 1.0 : n;
}

static VTC_NORETURN void die_model(int rc, const char *what)
{
    const char *msg = G.m != NULL ? vtc_model_errmsg(G.m) : NULL;
    if (msg == NULL || *msg == '\0')
        msg = vtc_strerror(rc);
    if (lib_exit(rc) == EX_USAGE)
        vtc_die_usage("%s", msg);
    if (lib_exit(rc) == EX_SOFTWARE)
        vtc_diag("%s: %s (status %d)", what, msg, rc);
    else
        vtc_diag("%s", msg);
    vtc_die(lib_exit(rc));
}

static double g_delta;  /* output interval (s) */
static double g_length; /* run length (m) */

static void run_setup(void)
{
    double end, speed;
    vtc_derived d;
    int rc;

    /* run length */
    if (G.cfg.length_arg != NULL) {
        g_length = G.cfg.length;
    } else if (G.run_length_set) {
        g_length = G.p.run_length_m;
    } else {
        end = irreg_end();
        if (isfinite(end)) {
            g_length = end + 5.0 - G.p.x_start_m;
            if (!(g_length > 0.0))
                vtc_die_usage("the irregularities end before wheelset 1 starts "
                          "(x_start_m = %g m): give --length",
                          G.p.x_start_m);
        } else {
            g_length = 130.0;
        }
    }
    if ((rc = vtc_params_set(&G.p, "run_length_m", g_length)) != VTC_OK) {
        char range[160];
        vtc_param_desc pd;
        size_t idx;
        if (vtc_param_index("run_length_m", &idx) == VTC_OK &&
            vtc_param_describe(idx, &pd) == VTC_OK) {
            fmt_range(&pd, range, sizeof range);
            vtc_die_usage("run length %g m: run_length_m out of range %s", g_length, range);
        }
        vtc_die_usage("run length %g m: %s", g_length, vtc_strerror(rc));
    }
    check_parameters();

    /* output interval */
    speed = G.p.speed_m_s;
    if (G.cfg.fs_arg != NULL)
        g_delta = 1.0 / G.cfg.fs;
    else if (G.cfg.dx_arg != NULL)
        g_delta = G.cfg.dx / speed;
    else
        g_delta = 1e-4;
    if (!(g_delta > 0.0) || !isfinite(g_delta))
        vtc_die_usage("bad output interval");

    /* model; the SUNDIALS integrators choose their own steps, so a dt_s of
     * a parameter file is not used (and not checked) with them */
    {
        vtc_params pm = G.p;
        if (sundials_method())
            pm.dt_s = 0.0;
        rc = vtc_model_create(&G.m, &pm);
    }
    if (rc != VTC_OK)
        die_model(rc, "vtc_model_create");
    add_irregularities();
    if (sundials_method())
        return; /* any output interval: the output is interpolated */

    /* Zhai's step: divides the output interval */
    memset(&d, 0, sizeof d);
    d.size = (uint32_t)sizeof d;
    if ((rc = vtc_model_derived(G.m, &d)) != VTC_OK)
        die_model(rc, "vtc_model_derived");
    if (G.p.dt_s == 0.0) {
        double n = ceil_tol(g_delta / d.dt_s);
        rc = vtc_model_set_dt(G.m, g_delta / n);
        if (rc != VTC_OK)
            die_model(rc, "vtc_model_set_dt");
    } else {
        double r = g_delta / G.p.dt_s, n = floor(r + 0.5);
        char a[32], b[32];
        rc = vtc_model_set_dt(G.m, G.p.dt_s); /* VTC_ESTEP names the limit */
        if (rc != VTC_OK)
            die_model(rc, "vtc_model_set_dt");
        if (n < 1.0 || fabs(r - n) > 1e-9 * r)
            vtc_die_usage("the step dt_s = %s s does not divide the output interval %s s "
                      "(choose --dt as the interval / N, or --fs, --dx)",
                      vtc_fmt_real(a, G.p.dt_s), vtc_fmt_real(b, g_delta));
        rc = vtc_model_set_dt(G.m, g_delta / n);
        if (rc != VTC_OK)
            die_model(rc, "vtc_model_set_dt");
    }
}

/* ---------------------------------------------------------------------- */
/* listings */

static void list_params(void)
{
    size_t n = vtc_param_count(), i, j;
    static const char *const preferred[] = {"vehicle", "contact", "track", "ballast",
                                            "discretisation", "run", NULL};
    const char *groups[24];
    size_t ngroups = 0;
    vtc_derived d;
    char a[32], b[32];

    printf("# vtsim parameters: set with -p FILE ('key = value') or -s KEY=VALUE, by key or alias\n");
    printf("# %-29s %-6s %-10s %-17s %-17s %-26s %s\n", "key", "alias", "unit", "value", "default",
           "range", "meaning");
    for (j = 0; preferred[j] != NULL; j++)
        groups[ngroups++] = preferred[j];
    for (i = 0; i < n; i++) {
        vtc_param_desc pd;
        if (vtc_param_describe(i, &pd) != VTC_OK)
            continue;
        for (j = 0; j < ngroups; j++)
            if (strcmp(groups[j], pd.group) == 0)
                break;
        if (j == ngroups && ngroups < sizeof groups / sizeof groups[0])
            groups[ngroups++] = pd.group;
    }
    for (j = 0; j < ngroups; j++) {
        int shown = 0;
        if (strcmp(groups[j], "reserved") == 0)
            continue;
        for (i = 0; i < n; i++) {
            vtc_param_desc pd;
            double v;
            char range[160], val[48], def[48];
            const char *nm;
            if (vtc_param_describe(i, &pd) != VTC_OK || strcmp(pd.group, groups[j]) != 0)
                continue;
            if (!shown++)
                printf("\n[%s]\n", groups[j]);
            if (vtc_params_get(&G.p, pd.key, &v) != VTC_OK)
                v = pd.def;
            nm = enum_name_of(pd.key, v);
            if (nm != NULL)
                snprintf(val, sizeof val, "%s", nm);
            else
                fmt_num(val, v);
            nm = enum_name_of(pd.key, pd.def);
            if (nm != NULL)
                snprintf(def, sizeof def, "%s", nm);
            else
                fmt_num(def, pd.def);
            {
                /* the range without the unit (it has its own column) */
                vtc_param_desc r = pd;
                r.unit = "1";
                fmt_range(&r, range, sizeof range);
            }
            printf("  %-29s %-6s %-10s %-17s %-17s %-26s %s\n", pd.key,
                   pd.symbol[0] != '\0' ? pd.symbol : "-", pd.unit, val, def, range, pd.help);
        }
    }

    memset(&d, 0, sizeof d);
    d.size = (uint32_t)sizeof d;
    if (vtc_model_derived(G.m, &d) != VTC_OK)
        die_model(VTC_EINVAL, "vtc_model_derived");
    printf("\n[derived] for the current settings\n");
    printf("  G  = %.5g m/N^(2/3)  Hertz constant used\n", d.hertz_G_m_N23);
    printf("  P0 = %.5g N  static wheel load g (Mc/8 + Mt/4 + Mw/2)\n", d.static_wheel_load_N);
    printf("  delta0 = %.5g m  static Hertz compression G P0^(2/3)\n", d.static_compression_m);
    printf("  kH = %.5g N/m  linearised contact stiffness 1.5 P0^(1/3) / G\n",
           d.contact_stiffness_N_m);
    printf("  Mb = %.5g kg  ballast mass used (pyramid formula %.5g kg)\n", d.ballast_mass_kg,
           d.ballast_mass_formula_kg);
    printf("  Kb = %.5g N/m  ballast stiffness used (formula %.5g N/m)\n",
           d.ballast_stiffness_N_m, d.ballast_stiffness_formula_N_m);
    printf("  Kf = %.5g N/m  subgrade stiffness used (formula %.5g N/m)\n",
           d.subgrade_stiffness_N_m, d.subgrade_stiffness_formula_N_m);
    printf("  h0 = %.5g m  depth below which neighbouring ballast cones overlap\n",
           d.cone_overlap_depth_m);
    printf("  p0 = %.5g m  static primary deflection (Mc/4 + Mt/2) g / (2 Kpz)\n",
           d.primary_static_deflection_m);
    printf("  s0 = %.5g m  static secondary deflection (Mc/2) g / (2 Ksz)\n",
           d.secondary_static_deflection_m);
    printf("  L  = %.5g m  %s\n", d.rail_length_m,
           G.p.rail_model == VTC_RAIL_MODAL ? "modal rail length" : "travelling rail section");
    if (d.n_modes > 0)
        printf("  modes = %ld  modal rail modes\n", (long)d.n_modes);
    else
        printf("  h  = %.5g m  rail element length\n", d.element_length_m);
    printf("  supports = %ld  sleepers in the rail\n", (long)d.n_supports);
    printf("  dof = %ld  unknowns (rail %ld, sleepers and ballast %ld, vehicle 10)\n",
           (long)d.n_dof, (long)d.n_rail_dof, 2L * (long)d.n_supports);
    printf("  omega_max = %.5g rad/s  highest frequency with linearised contact\n",
           d.omega_max_rad_s);
    printf("  zeta = %.5g  damping ratio estimated for that mode\n", d.zeta_max);
    printf("  dt_limit = %.5g s  Zhai steps above this are refused\n", d.dt_limit_s);
    if (sundials_method()) {
        char c[32], e[32], f[32];
        printf("  integrator = %s  adaptive steps: rtol %s, atol %s m and %s m/s, largest step %s "
               "(output interval %s s; dt_s not used)\n",
               method_name(G.p.integrator), fmt_num(a, G.p.rtol), fmt_num(b, G.p.atol_m),
               fmt_num(c, G.p.atol_m_s),
               G.p.max_step_s > 0.0 ? strcat(fmt_num(e, G.p.max_step_s), " s") : "none",
               vtc_fmt_real(f, g_delta));
    } else {
        printf("  dt = %s s  step used (output interval %s s)\n", vtc_fmt_real(a, d.dt_s),
               vtc_fmt_real(b, g_delta));
    }
    printf("  run = %s m  distance wheelset 1 travels\n", fmt_num(a, g_length));
}

/* Channel descriptions: '#' in a pattern matches one digit, which the
 * meaning repeats. */
static const struct {
    const char *pattern, *meaning;
} channel_help[] = {
    {"t_s", "time from the start of the run"},
    {"x_m", "track position of wheelset 1 (the coordinate of -i from, to and at)"},
    {"z_c_m", "car body bounce displacement (positive down)"},
    {"beta_c_rad", "car body pitch (positive nose-up)"},
    {"a_c_m_s2", "car body vertical acceleration"},
    {"z_t#_m", "bogie # bounce displacement (bogie 1 leads)"},
    {"beta_t#_rad", "bogie # pitch"},
    {"a_t#_m_s2", "bogie # vertical acceleration"},
    {"z_w#_m", "wheelset # displacement (wheelset 1 leads)"},
    {"a_w#_m_s2", "wheelset # vertical acceleration"},
    {"F_wr#_N", "wheel-rail contact force of one wheel of wheelset # (0: loss of contact)"},
    {"z_r#_m", "rail displacement under wheel #"},
    {"z0_w#_m", "irregularity under wheel # (positive: a dip)"},
    {NULL, NULL}};

static int match_channel(const char *pat, const char *name, char *digit)
{
    *digit = '?';
    for (; *pat != '\0'; pat++, name++) {
        if (*pat == '#') {
            if (*name < '0' || *name > '9')
                return 0;
            *digit = *name;
        } else if (*pat != *name) {
            return 0;
        }
    }
    return *name == '\0';
}

static const char *unit_text(const char *name)
{
    static const struct {
        const char *suffix, *text;
    } units[] = {{"s", "s"},         {"m", "m"},         {"m_s", "m/s"}, {"m_s2", "m/s^2"},
                 {"rad", "rad"},     {"rad_s", "rad/s"}, {"N", "N"},     {"N_m", "N/m"},
                 {"Pa", "Pa"},       {"Hz", "Hz"},       {"1_m", "1/m"}, {"kg", "kg"},
                 {"1", "1"},         {NULL, NULL}};
    const char *u;
    size_t i;
    vtc_colname_split(name, &u);
    for (i = 0; units[i].suffix != NULL; i++)
        if (strcmp(units[i].suffix, u) == 0)
            return units[i].text;
    return "-";
}

static void list_channels(void)
{
    size_t n = vtc_sim_probe_count(G.s), i, k;
    for (i = 0; i < n; i++) {
        const char *name = vtc_sim_probe_name(G.s, i);
        char meaning[160], digit = '?';
        meaning[0] = '\0';
        for (k = 0; channel_help[k].pattern != NULL; k++) {
            if (match_channel(channel_help[k].pattern, name, &digit)) {
                const char *m = channel_help[k].meaning;
                size_t len = 0;
                for (; *m != '\0' && len + 1 < sizeof meaning; m++)
                    meaning[len++] = *m == '#' ? digit : *m;
                meaning[len] = '\0';
                break;
            }
        }
        printf("%-12s %-6s %s\n", name, unit_text(name), meaning);
    }
}

/* ---------------------------------------------------------------------- */
/* the run */

static void select_channels(void)
{
    size_t n = vtc_sim_probe_count(G.s), i, j;
    char *p, *tok;

    if (G.cfg.channels == NULL) {
        G.sel = malloc((n != 0 ? n : 1) * sizeof *G.sel);
        if (G.sel == NULL)
            vtc_die_nomem();
        for (i = 0; i < n; i++)
            G.sel[i] = i;
        G.nsel = n;
        return;
    }
    G.chan_copy = malloc(strlen(G.cfg.channels) + 1);
    G.sel = malloc((strlen(G.cfg.channels) / 2 + 1) * sizeof *G.sel);
    if (G.chan_copy == NULL || G.sel == NULL)
        vtc_die_nomem();
    strcpy(G.chan_copy, G.cfg.channels);
    p = G.chan_copy;
    for (;;) {
        char *comma = strchr(p, ',');
        if (comma != NULL)
            *comma = '\0';
        tok = p;
        if (*tok == '\0')
            vtc_die_usage("--channels: empty channel name in '%s'", G.cfg.channels);
        for (i = 0; i < n; i++)
            if (strcmp(vtc_sim_probe_name(G.s, i), tok) == 0)
                break;
        if (i == n)
            vtc_die_usage("--channels: unknown channel '%s' (see --list-channels)", tok);
        for (j = 0; j < G.nsel; j++)
            if (G.sel[j] == i)
                vtc_die_usage("--channels: channel '%s' is selected twice", tok);
        G.sel[G.nsel++] = i;
        if (comma == NULL)
            break;
        p = comma + 1;
    }
}

static VTC_NORETURN void run_failed(int rc)
{
    const char *msg = vtc_sim_errmsg(G.s);
    if (msg == NULL || *msg == '\0')
        msg = vtc_strerror(rc);
    /* the rows written so far are complete: hand them over */
    if (G.out != NULL && (fflush(G.out) == EOF || ferror(G.out))) {
        if (!(G.out == stdout && errno == EPIPE))
            vtc_diag("%s: write error: %s", out_name(), strerror(errno));
    }
    if (lib_exit(rc) == EX_SOFTWARE)
        vtc_diag("vtc_sim_advance: %s (status %d)", msg, rc);
    else
        vtc_diag("%s", msg);
    vtc_die(lib_exit(rc) == EX_USAGE ? EX_SOFTWARE : lib_exit(rc));
}

static void run(void)
{
    size_t np = vtc_sim_probe_count(G.s), j;
    double k, kmax = ceil_tol(g_length / (G.p.speed_m_s * g_delta));
    int rc;

    G.row = malloc((np != 0 ? np : 1) * sizeof *G.row);
    if (G.row == NULL)
        vtc_die_nomem();
    create_output();
    for (j = 0; j < G.nsel; j++)
        PUT(vtc_csv_put_text(G.out, vtc_sim_probe_name(G.s, G.sel[j]), j == 0));
    PUT(vtc_csv_end_row(G.out));
    for (k = 0.0; k <= kmax; k += 1.0) {
        rc = vtc_sim_advance(G.s, k * g_delta);
        if (rc < 0)
            run_failed(rc);
        rc = vtc_sim_probes(G.s, G.row, np);
        if (rc < 0)
            run_failed(rc);
        for (j = 0; j < G.nsel; j++) {
            if (!isfinite(G.row[G.sel[j]])) {
                if (fflush(G.out) == EOF)
                    write_failed();
                vtc_diag("t = %.6g s: channel '%s' is not finite", k * g_delta,
                         vtc_sim_probe_name(G.s, G.sel[j]));
                vtc_die(EX_FAIL);
            }
        }
        for (j = 0; j < G.nsel; j++)
            PUT(vtc_csv_put_number(G.out, G.row[G.sel[j]], 17, j == 0));
        PUT(vtc_csv_end_row(G.out));
    }
    finish_output();
}

/* ---------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    int rc;

    vtc_cli_init("vtsim", usage_line);
    vtc_cli_atexit(cleanup);
    vtc_params_init(&G.p);
    parse_args(argc, argv, &G.cfg);
    apply_parameters();
    if (G.cfg.nirr == 0)
        default_irreg();
    load_profiles();
    run_setup();

    if (G.cfg.list_params) {
        list_params();
        if (!G.cfg.list_channels) {
            finish_stdout();
            cleanup();
            return EX_OK;
        }
    }
    rc = vtc_sim_create(&G.s, G.m);
    if (rc != VTC_OK) {
        G.s = NULL;
        die_model(rc, "vtc_sim_create");
    }
    if (G.cfg.list_channels) {
        if (G.cfg.list_params)
            printf("\n");
        list_channels();
        finish_stdout();
        cleanup();
        return EX_OK;
    }
    select_channels();
    run();
    cleanup();
    return EX_OK;
}
