/* Test-only helpers for libvtc: run a seed case, the seed's metrics
 * (docs/vtc-model.md §11), a zero-phase Butterworth low-pass, golden CSV lookup and a
 * parameter-file reader.  Header-only. */
#ifndef VTC_VSUPPORT_H
#define VTC_VSUPPORT_H

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vtc/vtc.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Seed paper, section 4: peak |a_w1| (m/s^2) at 150..350 km/h */
static const double vs_speeds[5] = {150, 200, 250, 300, 350};
static const double vs_seed[2][5] = {{1.7146, 3.0499, 4.7692, 6.8719, 9.4209},
                                     {3.0892, 5.4995, 8.6082, 12.4192, 17.0286}};

/* 4th-order Butterworth low-pass (bilinear transform, two biquads), run
 * forwards and backwards (zero phase) over an odd extension of the ends. */
static inline void
vs_biquads(double fc, double fs, double b[2][3], double a[2][3])
{
    double K = 2.0 * fs, Wc = 2.0 * fs * tan(M_PI * fc / fs);
    for (int s = 0; s < 2; s++) {
        double complex p = Wc * cexp(I * M_PI * (2.0 * s + 5.0) / 8.0);
        double complex zp = (K + p) / (K - p);
        a[s][0] = 1.0;
        a[s][1] = -2.0 * creal(zp);
        a[s][2] = creal(zp * conj(zp));
        double g = (a[s][0] + a[s][1] + a[s][2]) / 4.0;
        b[s][0] = g;
        b[s][1] = 2.0 * g;
        b[s][2] = g;
    }
}

static inline void
vs_filt(double *y, size_t n, double b[2][3], double a[2][3])
{
    for (int s = 0; s < 2; s++) {
        double z1 = 0.0, z2 = 0.0;
        for (size_t i = 0; i < n; i++) {
            double x = y[i], o = b[s][0] * x + z1;
            z1 = b[s][1] * x - a[s][1] * o + z2;
            z2 = b[s][2] * x - a[s][2] * o;
            y[i] = o;
        }
    }
}

static inline void
vs_reverse(double *y, size_t n)
{
    for (size_t i = 0; i < n / 2; i++) {
        double t = y[i];
        y[i] = y[n - 1 - i];
        y[n - 1 - i] = t;
    }
}

static inline void
vs_filtfilt(double *x, size_t n, double fc, double fs)
{
    size_t pad = n - 1 < 2000 ? n - 1 : 2000, m = n + 2 * pad;
    double *y = malloc(m * sizeof *y);
    for (size_t i = 0; i < pad; i++) {
        y[pad - 1 - i] = 2.0 * x[0] - x[i + 1];
        y[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
    }
    memcpy(y + pad, x, n * sizeof *x);
    double b[2][3], a[2][3];
    vs_biquads(fc, fs, b, a);
    vs_filt(y, m, b, a);
    vs_reverse(y, m);
    vs_filt(y, m, b, a);
    vs_reverse(y, m);
    memcpy(x, y + pad, n * sizeof *x);
    free(y);
}

typedef struct vs_result {
    int rc;
    double raw_ss, raw_all, lp_ss, Pmin, Pmax;
    double dt;
    size_t n; /* samples kept (every step) */
    double *t, *x, *aw, *P, *zw, *zr, *z0;
} vs_result;

static inline void
vs_result_free(vs_result *r)
{
    free(r->t);
    free(r->x);
    free(r->aw);
    free(r->P);
    free(r->zw);
    free(r->zr);
    free(r->z0);
    memset(r, 0, sizeof *r);
}

static inline int
vs_probe(const vtc_sim *s, const char *name)
{
    for (size_t i = 0; i < vtc_sim_probe_count(s); i++)
        if (strcmp(vtc_sim_probe_name(s, i), name) == 0)
            return (int)i;
    return -1;
}

/* The seed set-up: wheelset 1 starts at x = 0, the irregularity (one or two
 * harmonics in phase) runs from 25 m to 125 m, the run ends at 127 m.
 * which: 1 single (10 m / 5 mm), 2 bi-harmonic (+ 5 m / 1 mm). */
static inline vs_result
vs_run_seed(const vtc_params *p0, double V_kmh, int which)
{
    vs_result r;
    memset(&r, 0, sizeof r);
    vtc_params p = *p0;
    p.speed_m_s = V_kmh / 3.6;
    vtc_model *m = NULL;
    vtc_sim *s = NULL;
    r.rc = vtc_model_create(&m, &p);
    if (r.rc)
        return r;
    vtc_model_add_harmonic(m, 10.0, 0.005, 25.0, 125.0, 0.0);
    if (which == 2)
        vtc_model_add_harmonic(m, 5.0, 0.001, 25.0, 125.0, 0.0);
    r.rc = vtc_sim_create(&s, m);
    if (r.rc) {
        vtc_model_free(m);
        return r;
    }
    double dt = vtc_sim_dt(s);
    size_t nsteps = (size_t)llround(127.0 / p.speed_m_s / dt);
    r.dt = dt;
    r.n = nsteps + 1;
    r.t = malloc(r.n * sizeof(double));
    r.x = malloc(r.n * sizeof(double));
    r.aw = malloc(r.n * sizeof(double));
    r.P = malloc(r.n * sizeof(double));
    r.zw = malloc(r.n * sizeof(double));
    r.zr = malloc(r.n * sizeof(double));
    r.z0 = malloc(r.n * sizeof(double));
    int it = vs_probe(s, "t_s"), ix = vs_probe(s, "x_m"), ia = vs_probe(s, "a_w1_m_s2"),
        iP = vs_probe(s, "F_wr1_N"), iz = vs_probe(s, "z_w1_m"), ir = vs_probe(s, "z_r1_m"),
        i0 = vs_probe(s, "z0_w1_m");
    double row[64];
    for (size_t k = 0; k <= nsteps; k++) {
        if (k) {
            r.rc = vtc_sim_advance(s, (double)k * dt);
            if (r.rc)
                break;
        }
        vtc_sim_probes(s, row, 64);
        r.t[k] = row[it];
        r.x[k] = row[ix];
        r.aw[k] = row[ia];
        r.P[k] = row[iP];
        r.zw[k] = row[iz];
        r.zr[k] = row[ir];
        r.z0[k] = row[i0];
    }
    vtc_sim_free(s);
    vtc_model_free(m);
    if (r.rc)
        return r;
    double lam = 10.0, x0 = 25.0, x1 = 125.0;
    r.Pmin = HUGE_VAL;
    for (size_t k = 0; k < r.n; k++) {
        double a = fabs(r.aw[k]);
        if (r.x[k] >= x0 && r.x[k] <= x1) {
            r.raw_all = fmax(r.raw_all, a);
            r.Pmin = fmin(r.Pmin, r.P[k]);
            r.Pmax = fmax(r.Pmax, r.P[k]);
        }
        if (r.x[k] >= x0 + lam && r.x[k] <= x1 - lam)
            r.raw_ss = fmax(r.raw_ss, a);
    }
    double *lp = malloc(r.n * sizeof *lp);
    memcpy(lp, r.aw, r.n * sizeof *lp);
    vs_filtfilt(lp, r.n, 0.4 * p.speed_m_s / p.sleeper_spacing_m, 1.0 / dt);
    for (size_t k = 0; k < r.n; k++)
        if (r.x[k] >= x0 + lam && r.x[k] <= x1 - lam)
            r.lp_ss = fmax(r.lp_ss, fabs(lp[k]));
    free(lp);
    return r;
}

/* Strict readers: a line that does not parse fails the read (-1); nothing
 * is skipped.  fgets into buf of size n: 1 = a whole line (or the last,
 * unterminated one), 0 = end of file, -1 = longer than the buffer. */
static inline int
vs_line(char *buf, int n, FILE *f)
{
    if (!fgets(buf, n, f))
        return 0;
    size_t l = strlen(buf);
    if (l > 0 && buf[l - 1] == '\n')
        return 1;
    return feof(f) ? 1 : -1;
}

/* the end of a line: nothing but an optional CR LF / LF */
static inline int
vs_eol(const char *s)
{
    return s[0] == '\0' || strcmp(s, "\n") == 0 || strcmp(s, "\r\n") == 0;
}

/* one number at *s (no leading blank, finite), *s moved past it; 0 or -1 */
static inline int
vs_number(const char **s, double *v)
{
    char *end;
    if (!(**s == '-' || **s == '+' || **s == '.' || (**s >= '0' && **s <= '9')))
        return -1;
    *v = strtod(*s, &end);
    if (end == *s || !isfinite(*v))
        return -1;
    *s = end;
    return 0;
}

/* a text field up to the next comma (non-empty, fits in out[n]), *s moved
 * past the comma; 0 or -1 */
static inline int
vs_field(const char **s, char *out, size_t n)
{
    const char *c = strchr(*s, ',');
    if (!c || c == *s || (size_t)(c - *s) >= n)
        return -1;
    memcpy(out, *s, (size_t)(c - *s));
    out[c - *s] = '\0';
    *s = c + 1;
    return 0;
}

/* exactly n comma-separated numbers and the end of the line; 0 or -1 */
static inline int
vs_csv_numbers(const char *s, double *v, int n)
{
    for (int i = 0; i < n; i++) {
        if (vs_number(&s, &v[i]))
            return -1;
        if (i + 1 < n && *s++ != ',')
            return -1;
    }
    return vs_eol(s) ? 0 : -1;
}

/* Read "key = value" lines (# comments, blank lines) into p: every other
 * line must be exactly that, with a key vtc_params_set() knows.  0 or -1. */
static inline int
vs_read_params(const char *path, vtc_params *p)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[512];
    int rc = 0, got;
    while (rc == 0 && (got = vs_line(line, sizeof line, f)) != 0) {
        if (got < 0) {
            rc = -1;
            break;
        }
        char *h = strchr(line, '#');
        if (h)
            *h = '\0';
        const char *c = line;
        while (*c == ' ' || *c == '\t')
            c++;
        if (vs_eol(c))
            continue; /* blank or comment only */
        char key[128];
        size_t k = 0;
        while (k + 1 < sizeof key && (*c == '_' || (*c >= 'A' && *c <= 'Z') ||
                                      (*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9')))
            key[k++] = *c++;
        key[k] = '\0';
        while (*c == ' ' || *c == '\t')
            c++;
        double v;
        if (k == 0 || *c++ != '=') {
            rc = -1;
            break;
        }
        while (*c == ' ' || *c == '\t')
            c++;
        if (vs_number(&c, &v)) {
            rc = -1;
            break;
        }
        while (*c == ' ' || *c == '\t')
            c++;
        if (!vs_eol(c) || vtc_params_set(p, key, v))
            rc = -1;
    }
    fclose(f);
    return rc;
}

/* Find the row of data/golden/vtc/prototype_peaks.csv for (config, case,
 * speed); fills the five numbers.  0, or -1 when not found, when the header
 * is not the expected one or when any line is malformed. */
static inline int
vs_golden_peaks(const char *path, const char *config, const char *cs, double V, double out[5])
{
    static const char header[] =
        "config,case,speed_kmh,raw_ss_m_s2,raw_all_m_s2,lp_ss_m_s2,F_wr1_min_N,F_wr1_max_N";
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[512];
    int found = -1, got = vs_line(line, sizeof line, f);
    if (got <= 0 || strncmp(line, header, sizeof header - 1) != 0 ||
        !vs_eol(line + sizeof header - 1)) {
        fclose(f);
        return -1;
    }
    while ((got = vs_line(line, sizeof line, f)) != 0) {
        char c1[32], c2[32];
        double v[6];
        const char *s = line;
        if (got < 0 || vs_field(&s, c1, sizeof c1) || vs_field(&s, c2, sizeof c2) ||
            vs_csv_numbers(s, v, 6)) {
            found = -1; /* malformed: the whole read fails */
            break;
        }
        if (found != 0 && strcmp(c1, config) == 0 && strcmp(c2, cs) == 0 && v[0] == V) {
            memcpy(out, v + 1, 5 * sizeof *out);
            found = 0;
        }
    }
    fclose(f);
    return found;
}

#endif
