/*
 * app_spec_irreg -- the excitation of a case (vtspec.h): the -i specs
 * (harmonic, cosine, profile), the profile CSV files, the seed's default
 * irregularity, and the irregularities added to a libvtc model.
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "util.h"

static APP_NORETURN void bad_spec(const struct app_spec_irreg *r, const char *fmt, ...)
    APP_PRINTF(2, 3);
static void
bad_spec(const struct app_spec_irreg *r, const char *fmt, ...)
{
    char msg[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    app_die_usage("-i '%s': %s", r->spec, msg);
}

void
spec_parse_irreg(struct app_spec_irreg *r, const char *spec)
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
        r->kind = APP_SPEC_IRR_PROFILE;
        r->path = colon + 1;
        if (*r->path == '\0')
            bad_spec(r, "profile needs a file name (profile:FILE)");
        return;
    }
    if (klen == 4 && strncmp(spec, "flat", 4) == 0) {
        spec_parse_flat(r, colon + 1);
        return;
    }
    if (klen == 4 && strncmp(spec, "void", 4) == 0) {
        spec_parse_support(r, APP_SPEC_IRR_VOID, colon + 1);
        return;
    }
    if (klen == 8 && strncmp(spec, "fastener", 8) == 0) {
        spec_parse_support(r, APP_SPEC_IRR_FASTENER, colon + 1);
        return;
    }
    if (klen == 8 && strncmp(spec, "harmonic", 8) == 0) {
        r->kind = APP_SPEC_IRR_HARMONIC;
        names = hfields;
    } else if (klen == 6 && strncmp(spec, "cosine", 6) == 0) {
        r->kind = APP_SPEC_IRR_COSINE;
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
                     r->kind == APP_SPEC_IRR_HARMONIC ? "wavelength, depth, from, to, phase"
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
    if (r->kind == APP_SPEC_IRR_COSINE) {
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

static APP_NORETURN void
die_profile(app_spec *sp, const char *path, int rc)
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

static void
load_profile(app_spec *sp, struct app_spec_irreg *r)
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
    app_close_input(&sp->pf);
}

static void
load_profiles(app_spec *sp)
{
    size_t i, nstdin = 0;
    for (i = 0; i < sp->nirr; i++)
        if (sp->irr[i].kind == APP_SPEC_IRR_PROFILE && strcmp(sp->irr[i].path, "-") == 0)
            nstdin++;
    if (nstdin > 1)
        app_die_usage("-i: only one profile can come from the standard input");
    for (i = 0; i < sp->nirr; i++)
        if (sp->irr[i].kind == APP_SPEC_IRR_PROFILE)
            load_profile(sp, &sp->irr[i]);
}

/* The seed's case when no -i is given. */
static void
default_irreg(app_spec *sp)
{
    struct app_spec_irreg *r;
    sp->irr = app_grow(sp->irr, &sp->cap_irr, sp->nirr, sizeof *sp->irr);
    r = &sp->irr[sp->nirr++];
    memset(r, 0, sizeof *r);
    r->kind = APP_SPEC_IRR_HARMONIC;
    r->spec = "harmonic:wavelength=10,depth=0.005,from=25,to=125";
    r->wavelength = 10.0;
    r->depth = 0.005;
    r->from = 25.0;
    r->to = 125.0;
}

/* Largest finite end of the irregularities, or -HUGE_VAL. */
double
spec_irreg_end(const app_spec *sp)
{
    double end = -HUGE_VAL;
    size_t i;
    for (i = 0; i < sp->nirr; i++) {
        const struct app_spec_irreg *r = &sp->irr[i];
        double e = r->kind == APP_SPEC_IRR_HARMONIC ? r->to
                   : r->kind == APP_SPEC_IRR_COSINE ? r->at + r->wavelength
                   : r->kind == APP_SPEC_IRR_FLAT   ? -HUGE_VAL /* on the wheel */
                   : r->kind == APP_SPEC_IRR_VOID || r->kind == APP_SPEC_IRR_FASTENER
                       ? r->at
                       : r->x[r->n - 1];
        if (isfinite(e) && e > end)
            end = e;
    }
    return end;
}

/* Add the irregularities to m; 0 or an exit status with msg. */
int
spec_add_irregularities(const app_spec *sp, vtc_model *m, char *buf, size_t n)
{
    size_t i;
    for (i = 0; i < sp->nirr; i++) {
        const struct app_spec_irreg *r = &sp->irr[i];
        int rc;
        switch (r->kind) {
        case APP_SPEC_IRR_HARMONIC:
            rc = vtc_model_add_harmonic(m, r->wavelength, r->depth, r->from, r->to, r->phase);
            break;
        case APP_SPEC_IRR_COSINE:
            rc = vtc_model_add_cosine(m, r->wavelength, r->depth, r->at);
            break;
        case APP_SPEC_IRR_FLAT:
            rc = vtc_model_add_flat(m, r->wheelset, r->length, r->depth, r->shape, r->phase);
            break;
        case APP_SPEC_IRR_VOID:
            rc = vtc_model_add_void(m, r->at, r->sleepers, r->gap);
            break;
        case APP_SPEC_IRR_FASTENER:
            rc = vtc_model_add_fastener(m, r->at, r->scale);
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
            return app_spec_lib_exit(rc);
        }
    }
    return 0;
}

void
app_spec_irregularities(app_spec *sp)
{
    if (sp->nirr == 0)
        default_irreg(sp);
    load_profiles(sp);
}
