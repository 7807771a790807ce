/* Test-only helpers: a specified PRNG, ground-truth signals, metrics, and a
 * thin wrapper that decomposes with the public libemd API.  Header-only. */
#ifndef VTC_TSUPPORT_H
#define VTC_TSUPPORT_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "emd/emd.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* splitmix64: deterministic, platform-independent */
typedef struct ts_rng {
    uint64_t s;
    int has;
    double spare;
} ts_rng;

static inline uint64_t
ts_next(ts_rng *r)
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static inline double
ts_unif(ts_rng *r) /* [0, 1) */
{
    return (double)(ts_next(r) >> 11) * (1.0 / 9007199254740992.0);
}

static inline double
ts_gauss(ts_rng *r) /* polar Box-Muller */
{
    if (r->has) {
        r->has = 0;
        return r->spare;
    }
    double u, v, s;
    do {
        u = 2.0 * ts_unif(r) - 1.0;
        v = 2.0 * ts_unif(r) - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    double f = sqrt(-2.0 * log(s) / s);
    r->spare = v * f;
    r->has = 1;
    return u * f;
}

static inline ts_rng
ts_seed(uint64_t s)
{
    ts_rng r = {s, 0, 0.0};
    return r;
}

/* A decomposition held on the heap (test convenience). */
typedef struct ts_dec {
    size_t n, nimf;
    double *imf; /* nimf x n */
    double *res;
    emd_imf_info info[128];
    int rc;
} ts_dec;

static inline void
ts_free(ts_dec *d)
{
    free(d->imf);
    free(d->res);
    d->imf = d->res = NULL;
}

/* Decompose x[n] with options o via emd_decompose_f64. */
static inline ts_dec
ts_decompose(const double *x, size_t n, const emd_opts *o)
{
    ts_dec d;
    memset(&d, 0, sizeof(d));
    d.n = n;
    size_t sz = emd_workspace_size_f64(n, o);
    size_t cap = emd_max_rows(n, o);
    if (cap > 128)
        cap = 128;
    void *ws = aligned_alloc(EMD_ALIGN, (sz + EMD_ALIGN - 1) / EMD_ALIGN * EMD_ALIGN);
    double *rows = malloc(cap * n * sizeof(double));
    emd_f64 *st = NULL;
    d.rc = emd_init_f64(&st, ws, sz, n, o);
    if (d.rc == EMD_OK) {
        size_t nr = cap;
        d.info[0].size = sizeof(emd_imf_info);
        d.rc = emd_decompose_f64(st, x, rows, n, &nr, d.info);
        if (d.rc == EMD_OK || d.rc == EMD_TRUNCATED) { /* rows written */
            d.nimf = nr - 1;
            d.imf = malloc((d.nimf ? d.nimf : 1) * n * sizeof(double));
            memcpy(d.imf, rows, d.nimf * n * sizeof(double));
            d.res = malloc(n * sizeof(double));
            memcpy(d.res, rows + d.nimf * n, n * sizeof(double));
        }
    }
    free(rows);
    free(ws);
    return d;
}

static inline emd_opts
ts_preset(int32_t p)
{
    emd_opts o;
    emd_opts_preset(&o, p);
    return o;
}

static inline double
ts_dot(const double *a, const double *b, size_t n)
{
    double s = 0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

static inline double
ts_corr(const double *a, const double *b, size_t n)
{
    double ma = 0, mb = 0;
    for (size_t i = 0; i < n; i++) {
        ma += a[i];
        mb += b[i];
    }
    ma /= (double)n;
    mb /= (double)n;
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < n; i++) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    if (saa == 0 || sbb == 0)
        return 0;
    return sab / sqrt(saa * sbb);
}

/* IMF best matching s by |correlation|; returns index, writes |rho| */
static inline size_t
ts_match(const ts_dec *d, const double *s, double *rho)
{
    size_t best = 0;
    double br = -1;
    for (size_t k = 0; k < d->nimf; k++) {
        double r = fabs(ts_corr(d->imf + k * d->n, s, d->n));
        if (r > br) {
            br = r;
            best = k;
        }
    }
    *rho = br;
    return best;
}

/* energy share of IMF k (residue counted as a component) */
static inline double
ts_share(const ts_dec *d, size_t k)
{
    double tot = ts_dot(d->res, d->res, d->n);
    for (size_t j = 0; j < d->nimf; j++)
        tot += ts_dot(d->imf + j * d->n, d->imf + j * d->n, d->n);
    return ts_dot(d->imf + k * d->n, d->imf + k * d->n, d->n) / tot;
}

/* number of components (IMFs and residue) with energy share >= thr */
static inline size_t
ts_nsig(const ts_dec *d, double thr)
{
    double tot = ts_dot(d->res, d->res, d->n);
    for (size_t j = 0; j < d->nimf; j++)
        tot += ts_dot(d->imf + j * d->n, d->imf + j * d->n, d->n);
    size_t c = ts_dot(d->res, d->res, d->n) / tot >= thr;
    for (size_t j = 0; j < d->nimf; j++)
        c += ts_dot(d->imf + j * d->n, d->imf + j * d->n, d->n) / tot >= thr;
    return c;
}

/* max |x - sum(imf) - res| / max |x| */
static inline double
ts_recon(const ts_dec *d, const double *x)
{
    double e = 0, m = 0;
    for (size_t i = 0; i < d->n; i++) {
        double s = d->res[i];
        for (size_t k = 0; k < d->nimf; k++)
            s += d->imf[k * d->n + i];
        if (fabs(s - x[i]) > e)
            e = fabs(s - x[i]);
        if (fabs(x[i]) > m)
            m = fabs(x[i]);
    }
    return m > 0 ? e / m : e;
}

static int
ts_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static inline double
ts_median(double *v, size_t n)
{
    qsort(v, n, sizeof(double), ts_cmp_double);
    return (n & 1) ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* mean period (samples) from the zero-crossing count */
static inline double
ts_mean_period(const double *c, size_t n)
{
    size_t z = 0;
    int last = 0;
    for (size_t i = 0; i < n; i++) {
        int s = (c[i] > 0) - (c[i] < 0);
        if (s != 0) {
            if (last != 0 && s != last)
                z++;
            last = s;
        }
    }
    return z > 0 ? 2.0 * (double)n / (double)z : INFINITY;
}

#endif
