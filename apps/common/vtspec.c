/*
 * vtspec -- the case description shared by vtsim and vtsweep (vtspec.h):
 * options, parameter files, irregularities and the model set-up, moved
 * here from vtsim.c.
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "cli.h"
#include "csv.h"
#include "util.h"

/* Exit status for a libvtc failure that is not the user's fault. */
int vtspec_lib_exit(int rc)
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

const char *vtspec_enum_name(const char *key, double v)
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

static int has_unit(const char *unit)
{
    return unit[0] != '\0' && strcmp(unit, "1") != 0 && strcmp(unit, "enum") != 0;
}

/* "(0, 10000] kg or 0 (auto)" */
void vtspec_fmt_range(const vtc_param_desc *d, char *buf, size_t n)
{
    char lo[32], hi[32], names[64];
    int len;
    app_fmt_g(lo, d->lo, 6);
    app_fmt_g(hi, d->hi, 6);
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

static APP_NORETURN void setting_error(const struct origin *o, const char *fmt, ...)
    APP_PRINTF(2, 3);
static void setting_error(const struct origin *o, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (o->file != NULL) {
        app_diag_at(o->file, o->line, "%s", msg);
        app_die(EX_DATAERR);
    }
    app_die_usage("%s%s", o->opt, msg);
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
static void apply_setting(vtspec_run *r, const char *key, const char *text,
                          const struct origin *o)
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
    vtspec_fmt_range(&d, range, sizeof range);
    if (!named) {
        char names[64];
        enum_list(d.key, names, sizeof names);
        if (names[0] != '\0' && !int_syntax(text))
            setting_error(o, "%s = %s: not %s or a number in [%g, %g]", d.key, text, names, d.lo,
                          d.hi);
        if (d.is_integer) {
            if (!int_syntax(text) || app_parse_real(text, &v) != 0)
                setting_error(o, "%s = %s: not an integer; range %s", d.key, text, range);
        } else if (app_parse_real(text, &v) != 0) {
            setting_error(o, "%s = %s: not a number", d.key, text);
        }
    }
    if (!in_range(&d, v))
        setting_error(o, "%s = %s: out of range %s", d.key, text, range);
    rc = vtc_params_set(&r->p, d.key, v);
    if (rc == VTC_ERANGE)
        setting_error(o, "%s = %s: out of range %s", d.key, text, range);
    if (rc != VTC_OK)
        setting_error(o, "%s = %s: %s", d.key, text, vtc_strerror(rc));
    if (vtc_param_index("run_length_m", &run_idx) == VTC_OK && run_idx == idx)
        r->run_length_set = 1;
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

static void read_param_file(vtspec *sp, vtspec_run *r, const char *path)
{
    struct origin o;
    ssize_t len;
    o.file = path;
    o.line = 0;
    o.opt = "";
    sp->pf = app_open_input(path, 0, NULL);
    for (;;) {
        char *s, *eq, *hash, *key, *val;
        errno = 0;
        len = getline(&sp->line, &sp->line_cap, sp->pf);
        if (len < 0) {
            if (ferror(sp->pf)) {
                app_diag_at(path, o.line + 1, "read error: %s",
                            strerror(errno != 0 ? errno : EIO));
                app_die(EX_IOERR);
            }
            if (errno == ENOMEM)
                app_die_nomem();
            break;
        }
        o.line++;
        if (memchr(sp->line, '\0', (size_t)len) != NULL)
            setting_error(&o, "NUL byte in line");
        s = sp->line;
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
        apply_setting(r, key, val, &o);
    }
    fclose(sp->pf);
    sp->pf = NULL;
}

/* Name of an integrator (enum vtc_method) for messages. */
const char *vtspec_method_name(int32_t method)
{
    const char *nm = vtspec_enum_name("integrator", (double)method);
    return nm != NULL ? nm : "?";
}

int vtspec_sundials(const vtspec_run *r)
{
    return r->p.integrator != VTC_METHOD_ZHAI;
}

/* The integrator must be built in; --dt belongs to Zhai's method. */
static void check_integrator(const vtspec *sp, const vtspec_run *r)
{
    if (!vtc_method_available(r->p.integrator))
        app_die_usage("integrator '%s' is not available in this build (libvtc %s, SUNDIALS %s)",
                      vtspec_method_name(r->p.integrator), vtc_version_string(),
                      vtc_sundials_version_string());
    if (vtspec_sundials(r) && sp->dt_arg != NULL)
        app_die_usage("--dt: the step is Zhai's; integrator '%s' chooses its own steps "
                      "(see --rtol, --atol, --max-step)",
                      vtspec_method_name(r->p.integrator));
}

void vtspec_apply(vtspec *sp, vtspec_run *r)
{
    struct origin o;
    size_t i;
    vtc_params_init(&r->p);
    r->run_length_set = 0;
    r->length_m = 0.0;
    o.file = NULL;
    o.line = 0;
    for (i = 0; i < sp->npfiles; i++)
        read_param_file(sp, r, sp->pfiles[i]);
    o.opt = "";
    for (i = 0; i < sp->nsets; i++) {
        const char *arg = sp->sets[i];
        const char *eq = strchr(arg, '=');
        char key[128];
        size_t klen;
        if (eq == NULL || eq == arg)
            app_die_usage("-s: expected KEY=VALUE, found '%s'", arg);
        klen = (size_t)(eq - arg);
        if (klen >= sizeof key)
            app_die_usage("unknown parameter '%.*s' (see vtsim --list-params)", (int)klen, arg);
        memcpy(key, arg, klen);
        key[klen] = '\0';
        if (eq[1] == '\0')
            app_die_usage("-s: %s: missing value after '='", key);
        apply_setting(r, key, eq + 1, &o);
    }
    if (sp->speed_arg != NULL)
        vtspec_set_speed(r, sp->speed_kmh, sp->speed_arg);
    if (sp->dt_arg != NULL) {
        o.opt = "--dt: ";
        apply_setting(r, "dt_s", sp->dt_arg, &o);
    }
    if (sp->integrator_arg != NULL) {
        o.opt = "--integrator: ";
        apply_setting(r, "integrator", sp->integrator_arg, &o);
    }
    if (sp->rtol_arg != NULL) {
        o.opt = "--rtol: ";
        apply_setting(r, "rtol", sp->rtol_arg, &o);
    }
    if (sp->atol_arg != NULL) {
        o.opt = "--atol: ";
        apply_setting(r, "atol_m", sp->atol_arg, &o);
    }
    if (sp->max_step_arg != NULL) {
        o.opt = "--max-step: ";
        apply_setting(r, "max_step_s", sp->max_step_arg, &o);
    }
    check_integrator(sp, r);
}

/* After every setting: the library's own check (also the consistency of
 * the values).  The bad key is reported like a bad setting. */
static void check_parameters(const vtspec_run *r)
{
    size_t bad = 0;
    char why[256];
    int rc = vtc_params_explain(&r->p, &bad, why, sizeof why);
    vtc_param_desc d;
    double v;
    char val[32], range[160];
    if (rc == VTC_OK)
        return;
    if (vtc_param_describe(bad, &d) != VTC_OK || vtc_params_get(&r->p, d.key, &v) != VTC_OK) {
        app_diag("the parameters are rejected by libvtc: %s", vtc_strerror(rc));
        app_die(vtspec_lib_exit(rc));
    }
    app_fmt_g(val, v, 6);
    vtspec_fmt_range(&d, range, sizeof range);
    if (!in_range(&d, v))
        app_die_usage("%s = %s: out of range %s", d.key, val, range);
    app_die_usage("%s", why[0] ? why : "inconsistent parameters (see libvtc(3))");
}

/* ---------------------------------------------------------------------- */
/* irregularities */

static APP_NORETURN void bad_spec(const struct vtspec_irreg *r, const char *fmt, ...) APP_PRINTF(2, 3);
static void bad_spec(const struct vtspec_irreg *r, const char *fmt, ...)
{
    char msg[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    app_die_usage("-i '%s': %s", r->spec, msg);
}

static void parse_irreg(struct vtspec_irreg *r, const char *spec)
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
        r->kind = VTSPEC_IRR_PROFILE;
        r->path = colon + 1;
        if (*r->path == '\0')
            bad_spec(r, "profile needs a file name (profile:FILE)");
        return;
    }
    if (klen == 8 && strncmp(spec, "harmonic", 8) == 0) {
        r->kind = VTSPEC_IRR_HARMONIC;
        names = hfields;
    } else if (klen == 6 && strncmp(spec, "cosine", 6) == 0) {
        r->kind = VTSPEC_IRR_COSINE;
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
                     r->kind == VTSPEC_IRR_HARMONIC ? "wavelength, depth, from, to, phase"
                                             : "wavelength, depth, at");
        if (seen & (1u << k))
            bad_spec(r, "field '%s' given twice", names[k]);
        seen |= 1u << k;
        vlen = flen - nlen - 1;
        if (vlen >= sizeof num || vlen == 0 ||
            (memcpy(num, eq + 1, vlen), num[vlen] = '\0', app_parse_real(num, &val[k]) != 0))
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
    if (r->kind == VTSPEC_IRR_COSINE) {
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

static APP_NORETURN void die_profile(vtspec *sp, const char *path, int rc)
{
    switch (rc) {
    case APP_CSV_ENOMEM:
        app_die_nomem();
    case APP_CSV_EIO:
        app_diag_at(path, sp->csv.line + 1, "read error: %s", strerror(sp->csv.sys_errno));
        app_die(EX_IOERR);
    default:
        app_diag_at(path, sp->csv.err_line, "%s", sp->csv.msg);
        app_die(EX_DATAERR);
    }
}

static void load_profile(vtspec *sp, struct vtspec_irreg *r)
{
    const char *name;
    size_t ix, iz, cap = 0;
    int rc;

    sp->pf = app_open_input(r->path, 1, &name);
    app_csv_init(&sp->csv, sp->pf, name);
    sp->have_csv = 1;
    if ((rc = app_csv_read_header(&sp->csv)) != APP_CSV_OK)
        die_profile(sp, name, rc);
    if ((rc = app_csv_find_column(&sp->csv, "x_m", &ix)) != APP_CSV_OK ||
        (rc = app_csv_find_column(&sp->csv, "z_m", &iz)) != APP_CSV_OK)
        die_profile(sp, name, rc);
    for (;;) {
        double x, z;
        rc = app_csv_read_row(&sp->csv);
        if (rc == APP_CSV_EOF)
            break;
        if (rc != APP_CSV_OK)
            die_profile(sp, name, rc);
        if ((rc = app_csv_number(&sp->csv, ix, &x)) != APP_CSV_OK ||
            (rc = app_csv_number(&sp->csv, iz, &z)) != APP_CSV_OK)
            die_profile(sp, name, rc);
        if (r->n > 0 && !(x > r->x[r->n - 1])) {
            char a[32], b[32];
            app_csv_fail(&sp->csv, 0, "x_m not increasing (%s after %s)", app_fmt_real(a, x),
                         app_fmt_real(b, r->x[r->n - 1]));
            die_profile(sp, name, APP_CSV_EDATA);
        }
        if (r->n == cap) {
            size_t c2 = cap;
            r->x = app_grow(r->x, &c2, r->n, sizeof *r->x);
            r->z = app_grow(r->z, &cap, r->n, sizeof *r->z);
        }
        r->x[r->n] = x;
        r->z[r->n] = z;
        r->n++;
    }
    if (r->n < 2) {
        app_csv_fail(&sp->csv, sp->csv.line + 1, "%zu data row%s, at least 2 needed", r->n,
                     r->n == 1 ? "" : "s");
        die_profile(sp, name, APP_CSV_EDATA);
    }
    app_csv_free(&sp->csv);
    sp->have_csv = 0;
    if (sp->pf != stdin)
        fclose(sp->pf);
    sp->pf = NULL;
}

static void load_profiles(vtspec *sp)
{
    size_t i, nstdin = 0;
    for (i = 0; i < sp->nirr; i++)
        if (sp->irr[i].kind == VTSPEC_IRR_PROFILE && strcmp(sp->irr[i].path, "-") == 0)
            nstdin++;
    if (nstdin > 1)
        app_die_usage("-i: only one profile can come from the standard input");
    for (i = 0; i < sp->nirr; i++)
        if (sp->irr[i].kind == VTSPEC_IRR_PROFILE)
            load_profile(sp, &sp->irr[i]);
}

/* The seed's case when no -i is given. */
static void default_irreg(vtspec *sp)
{
    struct vtspec_irreg *r;
    sp->irr = app_grow(sp->irr, &sp->cap_irr, sp->nirr, sizeof *sp->irr);
    r = &sp->irr[sp->nirr++];
    memset(r, 0, sizeof *r);
    r->kind = VTSPEC_IRR_HARMONIC;
    r->spec = "harmonic:wavelength=10,depth=0.005,from=25,to=125";
    r->wavelength = 10.0;
    r->depth = 0.005;
    r->from = 25.0;
    r->to = 125.0;
}

/* Largest finite end of the irregularities, or -HUGE_VAL. */
static double irreg_end(const vtspec *sp)
{
    double end = -HUGE_VAL;
    size_t i;
    for (i = 0; i < sp->nirr; i++) {
        const struct vtspec_irreg *r = &sp->irr[i];
        double e = r->kind == VTSPEC_IRR_HARMONIC ? r->to
                   : r->kind == VTSPEC_IRR_COSINE ? r->at + r->wavelength
                                           : r->x[r->n - 1];
        if (isfinite(e) && e > end)
            end = e;
    }
    return end;
}

/* Add the irregularities to m; 0 or an exit status with msg. */
static int add_irregularities(const vtspec *sp, vtc_model *m, char *buf, size_t n)
{
    size_t i;
    for (i = 0; i < sp->nirr; i++) {
        const struct vtspec_irreg *r = &sp->irr[i];
        int rc;
        switch (r->kind) {
        case VTSPEC_IRR_HARMONIC:
            rc = vtc_model_add_harmonic(m, r->wavelength, r->depth, r->from, r->to, r->phase);
            break;
        case VTSPEC_IRR_COSINE:
            rc = vtc_model_add_cosine(m, r->wavelength, r->depth, r->at);
            break;
        default:
            rc = vtc_model_add_profile(m, r->x, r->z, r->n);
            break;
        }
        if (rc != VTC_OK) {
            const char *msg = vtc_model_errmsg(m);
            if (msg == NULL || *msg == '\0')
                msg = vtc_strerror(rc);
            snprintf(buf, n, "-i '%s': %s", r->spec, msg);
            return vtspec_lib_exit(rc);
        }
    }
    return 0;
}

/* ---------------------------------------------------------------------- */
/* options */

double vtspec_positive_arg(const char *opt, const char *arg, const char *what)
{
    double v;
    if (app_parse_real(arg, &v) != 0 || !(v > 0.0))
        app_die_usage("%s: bad %s '%s' (want a number > 0)", opt, what, arg);
    return v;
}

void vtspec_init(vtspec *sp)
{
    memset(sp, 0, sizeof *sp);
}

void vtspec_free(vtspec *sp)
{
    size_t i;
    if (sp->have_csv)
        app_csv_free(&sp->csv);
    sp->have_csv = 0;
    if (sp->pf != NULL && sp->pf != stdin)
        fclose(sp->pf);
    sp->pf = NULL;
    free(sp->line);
    sp->line = NULL;
    for (i = 0; i < sp->nirr; i++) {
        free(sp->irr[i].x);
        free(sp->irr[i].z);
    }
    free(sp->irr);
    sp->irr = NULL;
    sp->nirr = 0;
    free(sp->pfiles);
    sp->pfiles = NULL;
    free(sp->sets);
    sp->sets = NULL;
}

int vtspec_option(vtspec *sp, int ch, const char *arg)
{
    switch (ch) {
    case 'p':
        if (*arg == '\0')
            app_die_usage("-p: empty file name");
        sp->pfiles = app_grow(sp->pfiles, &sp->cap_pfiles, sp->npfiles, sizeof *sp->pfiles);
        sp->pfiles[sp->npfiles++] = arg;
        return 1;
    case 's':
        sp->sets = app_grow(sp->sets, &sp->cap_sets, sp->nsets, sizeof *sp->sets);
        sp->sets[sp->nsets++] = arg;
        return 1;
    case 'i':
        sp->irr = app_grow(sp->irr, &sp->cap_irr, sp->nirr, sizeof *sp->irr);
        parse_irreg(&sp->irr[sp->nirr], arg);
        sp->nirr++;
        return 1;
    case VTSPEC_OPT_SPEED:
        sp->speed_kmh = vtspec_positive_arg("--speed", arg, "speed");
        sp->speed_arg = arg;
        return 1;
    case VTSPEC_OPT_LENGTH:
        sp->length = vtspec_positive_arg("--length", arg, "length");
        sp->length_arg = arg;
        return 1;
    case VTSPEC_OPT_DT:
        sp->dt = vtspec_positive_arg("--dt", arg, "step");
        sp->dt_arg = arg;
        return 1;
    case VTSPEC_OPT_INTEGRATOR:
        if (strcmp(arg, "zhai") != 0 && strcmp(arg, "cvode") != 0 &&
            strcmp(arg, "arkode") != 0 && strcmp(arg, "arkode-dirk") != 0)
            app_die_usage("--integrator: unknown integrator '%s' "
                          "(zhai, cvode, arkode, arkode-dirk)",
                          arg);
        sp->integrator_arg = arg;
        return 1;
    case VTSPEC_OPT_RTOL:
        sp->rtol_arg = arg;
        return 1;
    case VTSPEC_OPT_ATOL:
        sp->atol_arg = arg;
        return 1;
    case VTSPEC_OPT_MAX_STEP:
        sp->max_step_arg = arg;
        return 1;
    default:
        return 0;
    }
}

void vtspec_set(vtspec_run *r, const char *key, const char *text, const char *opt)
{
    struct origin o;
    o.file = NULL;
    o.line = 0;
    o.opt = opt;
    apply_setting(r, key, text, &o);
}

void vtspec_set_speed(vtspec_run *r, double kmh, const char *arg)
{
    struct origin o;
    char opt[96], buf[48];
    o.file = NULL;
    o.line = 0;
    snprintf(opt, sizeof opt, "--speed %s: ", arg);
    o.opt = opt;
    app_fmt_g(buf, kmh / 3.6, 6);
    apply_setting(r, "speed_m_s", buf, &o);
}

void vtspec_irregularities(vtspec *sp)
{
    if (sp->nirr == 0)
        default_irreg(sp);
    load_profiles(sp);
}

/* ---------------------------------------------------------------------- */
/* model */

double vtspec_ceil_tol(double r)
{
    double n = ceil(r - 1e-9 * fabs(r));
    return n < 1.0 ? 1.0 : n;
}

int vtspec_model_error(const vtc_model *m, int rc, const char *what, char *buf, size_t n)
{
    const char *msg = m != NULL ? vtc_model_errmsg(m) : NULL;
    int code = vtspec_lib_exit(rc);
    if (msg == NULL || *msg == '\0')
        msg = vtc_strerror(rc);
    if (code == EX_SOFTWARE)
        snprintf(buf, n, "%s: %s (status %d)", what, msg, rc);
    else
        snprintf(buf, n, "%s", msg);
    return code;
}

void vtspec_die(int code, const char *msg)
{
    if (code == EX_USAGE)
        app_die_usage("%s", msg);
    app_diag("%s", msg);
    app_die(code);
}

void vtspec_length(const vtspec *sp, vtspec_run *r)
{
    double end, length;
    int rc;

    if (sp->length_arg != NULL) {
        length = sp->length;
    } else if (r->run_length_set) {
        length = r->p.run_length_m;
    } else {
        end = irreg_end(sp);
        if (isfinite(end)) {
            length = end + 5.0 - r->p.x_start_m;
            if (!(length > 0.0))
                app_die_usage("the irregularities end before wheelset 1 starts "
                              "(x_start_m = %g m): give --length",
                              r->p.x_start_m);
        } else {
            length = 130.0;
        }
    }
    if ((rc = vtc_params_set(&r->p, "run_length_m", length)) != VTC_OK) {
        char range[160];
        vtc_param_desc pd;
        size_t idx;
        if (vtc_param_index("run_length_m", &idx) == VTC_OK &&
            vtc_param_describe(idx, &pd) == VTC_OK) {
            vtspec_fmt_range(&pd, range, sizeof range);
            app_die_usage("run length %g m: run_length_m out of range %s", length, range);
        }
        app_die_usage("run length %g m: %s", length, vtc_strerror(rc));
    }
    r->length_m = length;
    check_parameters(r);
}

int vtspec_model(const vtspec *sp, const vtspec_run *r, double delta, vtc_model **out,
                 char *msg, size_t msglen)
{
    vtc_model *m = NULL;
    vtc_derived d;
    int rc, code;

    *out = NULL;
    /* the SUNDIALS integrators choose their own steps, so a dt_s of a
     * parameter file is not used (and not checked) with them */
    {
        vtc_params pm = r->p;
        if (vtspec_sundials(r))
            pm.dt_s = 0.0;
        rc = vtc_model_create(&m, &pm);
    }
    if (rc != VTC_OK) {
        code = vtspec_model_error(m, rc, "vtc_model_create", msg, msglen);
        vtc_model_free(m);
        return code;
    }
    code = add_irregularities(sp, m, msg, msglen);
    if (code != 0)
        goto fail;
    if (vtspec_sundials(r)) {
        *out = m; /* any output interval: the output is interpolated */
        return 0;
    }

    /* Zhai's step: divides the output interval */
    memset(&d, 0, sizeof d);
    d.size = (uint32_t)sizeof d;
    if ((rc = vtc_model_derived(m, &d)) != VTC_OK) {
        code = vtspec_model_error(m, rc, "vtc_model_derived", msg, msglen);
        goto fail;
    }
    if (r->p.dt_s == 0.0) {
        double n = vtspec_ceil_tol(delta / d.dt_s);
        rc = vtc_model_set_dt(m, delta / n);
        if (rc != VTC_OK) {
            code = vtspec_model_error(m, rc, "vtc_model_set_dt", msg, msglen);
            goto fail;
        }
    } else {
        double q = delta / r->p.dt_s, n = floor(q + 0.5);
        char a[32], b[32];
        rc = vtc_model_set_dt(m, r->p.dt_s); /* VTC_ESTEP names the limit */
        if (rc != VTC_OK) {
            code = vtspec_model_error(m, rc, "vtc_model_set_dt", msg, msglen);
            goto fail;
        }
        if (n < 1.0 || fabs(q - n) > 1e-9 * q) {
            snprintf(msg, msglen,
                     "the step dt_s = %s s does not divide the output interval %s s "
                     "(choose --dt as the interval / N, or --fs, --dx)",
                     app_fmt_real(a, r->p.dt_s), app_fmt_real(b, delta));
            code = EX_USAGE;
            goto fail;
        }
        rc = vtc_model_set_dt(m, delta / n);
        if (rc != VTC_OK) {
            code = vtspec_model_error(m, rc, "vtc_model_set_dt", msg, msglen);
            goto fail;
        }
    }
    *out = m;
    return 0;
fail:
    vtc_model_free(m);
    return code;
}
