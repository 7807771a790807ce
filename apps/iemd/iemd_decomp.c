/*
 * iemd_decomp -- the decompositions of iemd (iemd.h): the whole record
 * (emd_init/begin/next/residual), blocks as a logger would (emd_block_*)
 * and the ensembles (apps/common/ens_host), each written once with the
 * precision (libemd's _f64 or _f32 API) as a parameter; then the check of
 * the components and the Hilbert analysis.
 */
#define _POSIX_C_SOURCE 200809L

#include "iemd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ens_host.h"
#include "hilbert_fft.h"
#include "util.h"

static APP_NORETURN void
die_lib(const struct column *col, const char *fn, int rc)
{
    if (rc == EMD_EMAXSIFT) {
        app_diag("%s: column '%s': IMF %zu reached the sift cap (--max-sifts) with --strict", G.src,
                 col->name, col->n_imf + 1);
        app_die(EX_FAIL);
    }
    app_diag("%s: column '%s': %s: %s (status %d)", G.src, col->name, fn, emd_strerror(rc), rc);
    app_die(rc == EMD_ENONFINITE || rc == EMD_ESHORT ? EX_DATAERR : EX_SOFTWARE);
}

/* Make room for one more component (an IMF or the residue) of col. */
static double *
new_component(struct column *col)
{
    double *p;
    if (col->n_imf + 1 >= col->cap) {
        size_t cap = col->cap != 0 ? 2 * col->cap : 16;
        col->comp = app_xrealloc(col->comp, cap, sizeof *col->comp);
        memset(col->comp + col->cap, 0, (cap - col->cap) * sizeof *col->comp);
        col->info = app_xrealloc(col->info, cap, sizeof *col->info);
        col->cap = cap;
    }
    p = malloc(G.n * sizeof *p);
    if (p == NULL)
        app_die_nomem();
    col->comp[col->n_imf] = p;
    return p;
}

/* A guard against a library that never says EMD_DONE. */
static size_t
imf_limit(const emd_opts *o)
{
    return 4 * emd_max_rows(G.n, o) + 64;
}

/* --block: the rows of emd_block_* (IMFs + residue) for the stream col->x,
 * fed in chunks of block - overlap samples as a logger's DMA would. */
size_t
iemd_block_rows(const struct config *cfg)
{
    size_t l = 0;
    if (cfg->have_max_imfs && cfg->max_imfs > 0 && cfg->max_imfs < UINT32_MAX)
        return (size_t)cfg->max_imfs + 1;
    while (((size_t)2 << l) <= (size_t)cfg->block)
        l++;
    return l < 2 ? 2 : l;
}

/* ---------------------------------------------------------------------- */
/* the precision: libemd's _f64 or _f32 API behind one table, so that each
 * driver below is written once.  Samples are kept in double; the native
 * buffers are converted on the way in and out (for the f64 API a copy, so
 * the values are the same bit for bit). */

struct prec {
    const char *label; /* "double", "single" (messages) */
    const char *sfx;   /* "f64", "f32": libemd's function names */
    size_t elem;       /* sizeof(double), sizeof(float) */
    size_t (*ws_size)(size_t n, const emd_opts *o);
    int (*init)(void **st, void *mem, size_t bytes, size_t n, const emd_opts *o);
    int (*begin)(void *st, const void *x);
    int (*next)(void *st, void *imf, emd_imf_info *info);
    int (*residual)(const void *st, void *res);
    int (*regroup)(void *st, void *rows, size_t ld, size_t *n_rows, emd_imf_info *info);
    size_t (*block_size)(size_t N, size_t M, size_t rows, const emd_opts *o);
    int (*block_init)(void **st, void *mem, size_t bytes, size_t N, size_t M, size_t rows,
                      const emd_opts *o);
    int (*block_push)(void *st, const void *x, size_t n, size_t *used, void *out, size_t ld,
                      size_t *nout);
    int (*block_flush)(void *st, void *out, size_t ld, size_t *nout);
    int (*ens)(const void *x, size_t n, const emd_opts *o, const emd_ens_opts *e, unsigned threads,
               void *rows, size_t ld, size_t *n_rows);
    void (*to_native)(const double *x, void *dst, size_t n);
    void (*from_native)(const void *src, double *dst, size_t n);
};

/* The adapters of one precision S (f64, f32) with sample type T: libemd's
 * typed entry points behind the void * signatures of struct prec. */
#define PREC_ADAPTERS(S, T)                                                                        \
    static int init_##S(void **st, void *mem, size_t bytes, size_t n, const emd_opts *o)           \
    {                                                                                              \
        emd_##S *s = NULL;                                                                         \
        int rc = emd_init_##S(&s, mem, bytes, n, o);                                               \
        *st = s;                                                                                   \
        return rc;                                                                                 \
    }                                                                                              \
    static int begin_##S(void *st, const void *x)                                                  \
    {                                                                                              \
        return emd_begin_##S(st, x);                                                               \
    }                                                                                              \
    static int next_##S(void *st, void *imf, emd_imf_info *info)                                   \
    {                                                                                              \
        return emd_next_##S(st, imf, info);                                                        \
    }                                                                                              \
    static int residual_##S(const void *st, void *res)                                             \
    {                                                                                              \
        return emd_residual_##S(st, res);                                                          \
    }                                                                                              \
    static int regroup_##S(void *st, void *rows, size_t ld, size_t *n_rows, emd_imf_info *info)    \
    {                                                                                              \
        return emd_regroup_##S(st, rows, ld, n_rows, info);                                        \
    }                                                                                              \
    static int block_init_##S(void **st, void *mem, size_t bytes, size_t N, size_t M, size_t rows, \
                              const emd_opts *o)                                                   \
    {                                                                                              \
        emd_block_##S *s = NULL;                                                                   \
        int rc = emd_block_init_##S(&s, mem, bytes, N, M, rows, o);                                \
        *st = s;                                                                                   \
        return rc;                                                                                 \
    }                                                                                              \
    static int block_push_##S(void *st, const void *x, size_t n, size_t *used, void *out,          \
                              size_t ld, size_t *nout)                                             \
    {                                                                                              \
        return emd_block_push_##S(st, x, n, used, out, ld, nout);                                  \
    }                                                                                              \
    static int block_flush_##S(void *st, void *out, size_t ld, size_t *nout)                       \
    {                                                                                              \
        return emd_block_flush_##S(st, out, ld, nout);                                             \
    }                                                                                              \
    static int ens_##S(const void *x, size_t n, const emd_opts *o, const emd_ens_opts *e,          \
                       unsigned threads, void *rows, size_t ld, size_t *n_rows)                    \
    {                                                                                              \
        return app_ens_decompose_##S(x, n, o, e, threads, rows, ld, n_rows);                       \
    }                                                                                              \
    static void to_##S(const double *x, void *dst, size_t n)                                       \
    {                                                                                              \
        T *d = dst;                                                                                \
        size_t i;                                                                                  \
        for (i = 0; i < n; i++)                                                                    \
            d[i] = (T)x[i];                                                                        \
    }                                                                                              \
    static void from_##S(const void *src, double *dst, size_t n)                                   \
    {                                                                                              \
        const T *v = src;                                                                          \
        size_t i;                                                                                  \
        for (i = 0; i < n; i++)                                                                    \
            dst[i] = (double)v[i];                                                                 \
    }

PREC_ADAPTERS(f64, double)
PREC_ADAPTERS(f32, float)

static const struct prec P64 = {"double",        "f64",
                                sizeof(double),  emd_workspace_size_f64,
                                init_f64,        begin_f64,
                                next_f64,        residual_f64,
                                regroup_f64,     emd_block_size_f64,
                                block_init_f64,  block_push_f64,
                                block_flush_f64, ens_f64,
                                to_f64,          from_f64};
static const struct prec P32 = {"single",        "f32",
                                sizeof(float),   emd_workspace_size_f32,
                                init_f32,        begin_f32,
                                next_f32,        residual_f32,
                                regroup_f32,     emd_block_size_f32,
                                block_init_f32,  block_push_f32,
                                block_flush_f32, ens_f32,
                                to_f32,          from_f32};

/* "emd_next_f64" etc. for messages */
static const char *
fn_name(char buf[48], const char *stem, const struct prec *p)
{
    snprintf(buf, 48, "%s%s", stem, p->sfx);
    return buf;
}

/* The buffers of one decomposition, freed on every path. */
struct bufs {
    void *mem, *x, *out;
};

static void
free_bufs(struct bufs *b)
{
    free(b->mem);
    free(b->x);
    free(b->out);
    b->mem = b->x = b->out = NULL;
}

/* ---------------------------------------------------------------------- */
/* the drivers */

/* opts.regroup: the generalized IMFs of the rows (libemd emd_regroup) */
static int
regroup_whole(struct column *col, void *st, const struct prec *p, char *fn)
{
    size_t n = G.n, rows = col->n_imf + 1, k;
    unsigned char *buf = malloc(rows * n * p->elem);
    if (buf == NULL)
        app_die_nomem();
    for (k = 0; k < rows; k++)
        p->to_native(col->comp[k], buf + k * n * p->elem, n);
    fn_name(fn, "emd_regroup_", p);
    int rc = p->regroup(st, buf, n, &rows, col->info);
    if (rc == EMD_OK) {
        for (k = 0; k < rows; k++)
            p->from_native(buf + k * n * p->elem, col->comp[k], n);
        for (k = rows; k < col->n_imf + 1; k++) {
            free(col->comp[k]);
            col->comp[k] = NULL;
        }
        col->n_imf = rows - 1;
    }
    free(buf);
    return rc;
}

/* The whole record: emd_init, emd_begin, emd_next until EMD_DONE (or
 * EMD_TRUNCATED: -n reached, the residue holds the rest), emd_residual. */
static void
decompose_whole(struct column *col, const emd_opts *o, const struct prec *p)
{
    size_t n = G.n;
    size_t bytes = p->ws_size(n, o);
    struct bufs b = {NULL, NULL, NULL};
    void *st = NULL;
    char fn[48];
    int rc;

    if (bytes == 0) {
        app_diag("%s: column '%s': libemd cannot decompose %zu samples in %s precision "
                 "(emd_workspace_size_%s returned 0)",
                 G.src, col->name, n, p->label, p->sfx);
        app_die(EX_FAIL);
    }
    b.mem = app_alloc_aligned(bytes, (size_t)EMD_ALIGN);
    b.x = malloc(n * p->elem);
    b.out = malloc(n * p->elem);
    if (b.mem == NULL || b.x == NULL || b.out == NULL) {
        free_bufs(&b);
        app_die_nomem();
    }
    p->to_native(col->x, b.x, n);
    fn_name(fn, "emd_init_", p);
    rc = p->init(&st, b.mem, bytes, n, o);
    if (rc == EMD_OK) {
        fn_name(fn, "emd_begin_", p);
        rc = p->begin(st, b.x);
    }
    while (rc == EMD_OK) {
        double *imf = new_component(col);
        emd_imf_info *info = &col->info[col->n_imf];
        memset(info, 0, sizeof *info);
        info->size = (uint32_t)sizeof *info;
        fn_name(fn, "emd_next_", p);
        rc = p->next(st, b.out, info);
        if (rc != EMD_OK)
            break;
        p->from_native(b.out, imf, n);
        col->n_imf++;
        if (col->n_imf > imf_limit(o)) {
            free_bufs(&b);
            app_diag("%s: column '%s': %s returned more than %zu IMFs", G.src, col->name, fn,
                     imf_limit(o));
            app_die(EX_SOFTWARE);
        }
    }
    if (rc == EMD_DONE || rc == EMD_TRUNCATED) {
        /* the last buffer from new_component() holds the residue */
        fn_name(fn, "emd_residual_", p);
        rc = p->residual(st, b.out);
        if (rc == EMD_OK)
            p->from_native(b.out, col->comp[col->n_imf], n);
    }
    if (rc == EMD_OK && o->regroup > 1.0)
        rc = regroup_whole(col, st, p, fn);
    free_bufs(&b);
    if (rc != EMD_OK)
        die_lib(col, fn, rc);
}

/* --block: the rows of emd_block_* (IMFs + residue) for the stream col->x,
 * fed in chunks of block - overlap samples as a logger's DMA would. */
static void
decompose_block(struct column *col, const emd_opts *o, const struct prec *p)
{
    const struct config *cfg = &G.cfg;
    size_t N = cfg->block, M = cfg->overlap, rows = iemd_block_rows(cfg), n = G.n;
    /* a stream shorter than one block is one partial block, which flush
     * decomposes whole whatever the block's length: the buffers are sized
     * for the stream, not for a --block of up to 2^32 - 1 samples (the rows
     * stay those of the block asked for) */
    if (N > n) {
        N = n + 1 < EMD_MIN_SAMPLES ? EMD_MIN_SAMPLES : n + 1;
        if (M > N / 2)
            M = N / 2;
    }
    size_t bytes = p->block_size(N, M, rows, o);
    size_t pos = 0, done = 0, k, i;
    struct bufs b = {NULL, NULL, NULL};
    void *st = NULL;
    char fn[48];
    int rc;

    if (bytes == 0) {
        app_diag("%s: column '%s': libemd cannot process blocks of %zu samples with overlap "
                 "%zu and %zu rows (emd_block_size returned 0)",
                 G.src, col->name, N, M, rows);
        app_die(EX_FAIL);
    }
    b.mem = app_alloc_aligned(bytes, (size_t)EMD_ALIGN);
    b.out = malloc(rows * N * p->elem);
    b.x = malloc(n * p->elem);
    if (b.mem == NULL || b.out == NULL || b.x == NULL) {
        free_bufs(&b);
        app_die_nomem();
    }
    for (k = 0; k < rows; k++) {
        double *c = new_component(col);
        memset(c, 0, n * sizeof *c);
        memset(&col->info[col->n_imf], 0, sizeof col->info[0]);
        col->info[col->n_imf].size = (uint32_t)sizeof col->info[0];
        if (k + 1 < rows)
            col->n_imf++;
    }
    p->to_native(col->x, b.x, n);
    rc = p->block_init(&st, b.mem, bytes, N, M, rows, o);
    if (rc != EMD_OK) {
        free_bufs(&b);
        die_lib(col, fn_name(fn, "emd_block_init_", p), rc);
    }
    fn_name(fn, "emd_block_push_", p);
    for (;;) {
        size_t want = N - M, used = 0, nout = 0;
        int last = pos >= n;
        if (want > n - pos)
            want = n - pos;
        if (last) {
            fn_name(fn, "emd_block_flush_", p);
            rc = p->block_flush(st, b.out, N, &nout);
        } else {
            rc = p->block_push(st, (const char *)b.x + pos * p->elem, want, &used, b.out, N, &nout);
        }
        if (rc < 0 || done + nout > n) {
            free_bufs(&b);
            if (rc >= 0)
                rc = EMD_ESTATE;
            die_lib(col, fn, rc);
        }
        pos += used;
        for (k = 0; k < rows; k++)
            p->from_native((const char *)b.out + k * N * p->elem, col->comp[k] + done, nout);
        done += nout;
        if (last)
            break;
    }
    free_bufs(&b);
    if (done != n) {
        app_diag("%s: column '%s': block processing wrote %zu of %zu samples", G.src, col->name,
                 done, n);
        app_die(EX_SOFTWARE);
    }
    /* IMF rows that no block reached (zero everywhere) are dropped from the end */
    while (col->n_imf > 0) {
        const double *c = col->comp[col->n_imf - 1];
        for (i = 0; i < n && c[i] == 0.0; i++)
            ;
        if (i < n)
            break;
        free(col->comp[col->n_imf - 1]);
        col->comp[col->n_imf - 1] = col->comp[col->n_imf];
        col->comp[col->n_imf] = NULL;
        col->n_imf--;
    }
}

static APP_NORETURN void
die_ens(const struct column *col, const char *fn, int rc)
{
    if (rc == APP_HOST_ENOMEM)
        app_die_nomem();
    if (rc == EMD_EMAXSIFT) {
        app_diag("%s: column '%s': an IMF of an ensemble member reached the sift cap "
                 "(--max-sifts) with --strict",
                 G.src, col->name);
        app_die(EX_FAIL);
    }
    app_diag("%s: column '%s': %s: %s (status %d)", G.src, col->name, fn, app_host_strerror(rc),
             rc);
    app_die(rc == EMD_ENONFINITE || rc == EMD_ESHORT ? EX_DATAERR : EX_SOFTWARE);
}

/* EEMD or CEEMDAN of one column with the host's threads: M - 1 IMF rows
 * (trailing ones may be 0) and the residue. */
static void
decompose_ens(struct column *col, const emd_opts *o, const emd_ens_opts *e, const struct prec *p)
{
    size_t n = G.n, m = emd_ens_rows(n, e), got = m, k;
    struct bufs b = {NULL, NULL, NULL};
    uint32_t sifts = 0;
    char fn[48];
    int rc;

    if (m < 2) {
        app_diag("%s: column '%s': libemd cannot decompose %zu samples with this ensemble "
                 "(emd_ens_rows returned %zu)",
                 G.src, col->name, n, m);
        app_die(EX_FAIL);
    }
    if (m > SIZE_MAX / sizeof(double) / n)
        app_die_nomem();
    b.x = malloc(n * p->elem);
    b.out = malloc(m * n * p->elem);
    if (b.x == NULL || b.out == NULL) {
        free_bufs(&b);
        app_die_nomem();
    }
    p->to_native(col->x, b.x, n);
    rc = p->ens(b.x, n, o, e, G.cfg.threads, b.out, n, &got);
    if (rc != EMD_OK) {
        free_bufs(&b);
        die_ens(col, fn_name(fn, "app_ens_decompose_", p), rc);
    }
    /* the members' IMFs got exactly fixed_sifts sifts under a fixed rule; the
     * other rules differ between members and are not reported */
    if (o->stop == EMD_STOP_FIXED)
        sifts = o->fixed_sifts < o->max_sifts ? o->fixed_sifts : o->max_sifts;
    for (k = 0; k < m; k++) {
        double *c = new_component(col);
        p->from_native((const char *)b.out + k * n * p->elem, c, n);
        if (k + 1 < m) {
            emd_imf_info *inf = &col->info[col->n_imf];
            memset(inf, 0, sizeof *inf);
            inf->size = (uint32_t)sizeof *inf;
            inf->sifts = sifts;
            inf->n_segments = 1;
            col->n_imf++;
        }
    }
    free_bufs(&b);
}

void
iemd_decompose(struct column *col, const emd_opts *o, const emd_ens_opts *e)
{
    const struct prec *p = G.cfg.use_float ? &P32 : &P64;
    if (G.cfg.ens != ENS_NONE)
        decompose_ens(col, o, e, p);
    else if (G.cfg.have_block)
        decompose_block(col, o, p);
    else
        decompose_whole(col, o, p);
}

void
iemd_check_finite(const struct column *col)
{
    size_t k, i;
    for (k = 0; k <= col->n_imf; k++) {
        const double *c = col->comp[k];
        for (i = 0; i < G.n; i++) {
            if (!isfinite(c[i])) {
                if (k < col->n_imf)
                    app_diag("%s: column '%s': IMF %zu is not finite at %s = %.17g "
                             "(try another --ends rule)",
                             G.src, col->name, k + 1, G.csv.names[G.axis_idx], G.axis[i]);
                else
                    app_diag("%s: column '%s': the residue is not finite at %s = %.17g "
                             "(try another --ends rule)",
                             G.src, col->name, G.csv.names[G.axis_idx], G.axis[i]);
                app_die(EX_DATAERR);
            }
        }
    }
}

static int
all_zero(const double *c, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (c[i] != 0.0)
            return 0;
    return 1;
}

void
iemd_hilbert(struct column *col)
{
    size_t n = G.n, kn = col->n_imf, k, i;
    void *mem = NULL;
    size_t bytes = 0;
    emd_hht_opts h;
    const char *fn;

    if (kn == 0)
        return;
    if (kn > SIZE_MAX / sizeof(double) / n)
        app_die_nomem();
    col->amp = malloc(kn * n * sizeof *col->amp);
    col->freq = malloc(kn * n * sizeof *col->freq);
    if (col->amp == NULL || col->freq == NULL)
        app_die_nomem();
    emd_hht_opts_init(&h);
    h.dx = G.dx;
    if (G.cfg.hht_method == HHT_NHT) {
        fn = "emd_hht_f64";
        bytes = emd_hht_workspace_size_f64(n);
        mem = app_alloc_aligned(bytes, (size_t)EMD_ALIGN);
        if (mem == NULL)
            app_die_nomem();
    } else {
        fn = "app_hilbert_fft_f64";
    }
    for (k = 0; k < kn; k++) {
        double *a = col->amp + k * n, *f = col->freq + k * n;
        int rc;
        if (all_zero(col->comp[k], n)) {
            /* an ensemble's IMF row that no member reached */
            memset(a, 0, n * sizeof *a);
            memset(f, 0, n * sizeof *f);
            continue;
        }
        if (mem != NULL)
            rc = emd_hht_f64(&h, mem, bytes, col->comp[k], n, a, f, NULL);
        else
            rc = app_hilbert_fft_f64(col->comp[k], n, G.dx, a, f, NULL);
        if (rc != EMD_OK) {
            free(mem);
            if (rc == APP_HOST_ENOMEM)
                app_die_nomem();
            app_diag("%s: column '%s': IMF %zu: %s: %s (status %d)", G.src, col->name, k + 1, fn,
                     app_host_strerror(rc), rc);
            app_die(EX_SOFTWARE);
        }
        for (i = 0; i < n; i++) {
            if (!isfinite(a[i]) || !isfinite(f[i])) {
                free(mem);
                app_diag("%s: column '%s': the instantaneous %s of IMF %zu is not finite at "
                         "%s = %.17g",
                         G.src, col->name, isfinite(a[i]) ? "frequency" : "amplitude", k + 1,
                         G.csv.names[G.axis_idx], G.axis[i]);
                app_die(EX_DATAERR);
            }
        }
    }
    free(mem);
}
