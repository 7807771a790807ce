/*
 * stitch_error: the stitching error of a block decomposition (iemd --block N
 * --overlap M) against the whole-signal decomposition of the same column.
 *
 *   stitch_error WHOLE.csv BLOCK.csv N M [SIGNAL.csv]
 *       both files are iemd outputs (axis first, then the components of one
 *       column: ..._imf1_..., ..., ..._res_...).  Prints CSV, one row per
 *       component of WHOLE and a row "all":
 *         component,energy_pct,err_pct,err_joins_pct,err_interior_pct,max_err_pct
 *       err_* = 100 RMS(block - whole) / RMS(whole component over all
 *       samples), over all samples, the joins (the overlaps [jH, jH + M),
 *       j >= 1, H = N - M, where the cross-fade acts) and the rest; max_err =
 *       100 max|block - whole| / max|whole component|.  Row "all": the same
 *       with the squared differences of all components summed, relative to
 *       the signal (the sum of the whole rows).  A component missing from
 *       BLOCK counts as zero there.  The largest |sum of the BLOCK rows -
 *       sum of the WHOLE rows| relative to max|sum| goes to stderr as
 *       "reconstruction R" (exit 1 if R > 1e-9: both sum to the signal).
 *   stitch_error --noise N SEED
 *       writes N samples of unit white Gaussian noise (libemd's generator,
 *       emd_noise_f64) as CSV "i,w" to stdout.
 * Exit 0, 1 (reconstruction), 2 usage or bad input.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "emd/emd.h"

enum { MAXC = 64 };

typedef struct table {
    size_t nc, n, cap;
    char *name[MAXC];
    double *v[MAXC];
} table;

static void
table_free(table *t)
{
    for (size_t c = 0; c < t->nc; c++) {
        free(t->name[c]);
        free(t->v[c]);
    }
    t->nc = 0;
}

static void
die(const char *msg, const char *what)
{
    fprintf(stderr, "stitch_error: %s%s%s\n", msg, what ? ": " : "", what ? what : "");
    exit(2);
}

static void
read_csv(const char *path, table *t)
{
    FILE *f = fopen(path, "r");
    static char line[1 << 16];
    if (f == NULL)
        die("cannot open", path);
    memset(t, 0, sizeof *t);
    if (fgets(line, sizeof line, f) == NULL)
        die("empty file", path);
    line[strcspn(line, "\r\n")] = '\0';
    for (char *p = line, *q; p != NULL; p = q) {
        q = strchr(p, ',');
        if (q)
            *q++ = '\0';
        if (t->nc == MAXC)
            die("too many columns", path);
        t->name[t->nc] = strdup(p);
        t->nc++;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (t->n == t->cap) {
            t->cap = t->cap ? 2 * t->cap : 4096;
            for (size_t c = 0; c < t->nc; c++) {
                t->v[c] = realloc(t->v[c], t->cap * sizeof(double));
                if (t->v[c] == NULL)
                    die("out of memory", NULL);
            }
        }
        char *p = line;
        for (size_t c = 0; c < t->nc; c++) {
            char *e;
            t->v[c][t->n] = strtod(p, &e);
            if (e == p)
                die("bad number in", path);
            p = e;
            if (c + 1 < t->nc) {
                if (*p != ',')
                    die("short row in", path);
                p++;
            }
        }
        t->n++;
    }
    fclose(f);
}

/* the component part of a column name: "imf3" or "res" (after the column's
 * own name, before the unit) */
static const char *
comp_key(const char *name, char *buf, size_t len)
{
    const char *p = strstr(name, "_imf");
    size_t k = 0;
    if (p == NULL)
        p = strstr(name, "_res");
    if (p == NULL)
        return NULL;
    p++;
    while (p[k] != '\0' && p[k] != '_' && k + 1 < len) {
        buf[k] = p[k];
        k++;
    }
    buf[k] = '\0';
    return buf;
}

static long
find(const table *t, const char *key)
{
    char b[32];
    for (size_t c = 1; c < t->nc; c++) {
        const char *k = comp_key(t->name[c], b, sizeof b);
        if (k && strcmp(k, key) == 0)
            return (long)c;
    }
    return -1;
}

static int
at_join(size_t i, size_t N, size_t M)
{
    size_t H = N - M;
    if (M == 0 || i < H)
        return 0;
    return (i % H) < M;
}

int
main(int argc, char **argv)
{
    if (argc == 4 && strcmp(argv[1], "--noise") == 0) {
        size_t n = strtoul(argv[2], NULL, 10);
        unsigned long long seed = strtoull(argv[3], NULL, 10);
        double *w = malloc(n * sizeof *w);
        if (n < 1 || w == NULL)
            die("bad --noise length", argv[2]);
        emd_noise_f64((uint64_t)seed, 0, w, n);
        printf("i,w\n");
        for (size_t i = 0; i < n; i++)
            printf("%zu,%.17g\n", i, w[i]);
        free(w);
        return 0;
    }
    if (argc != 5)
        die("usage: stitch_error WHOLE.csv BLOCK.csv N M | --noise N SEED", NULL);
    table W, B;
    read_csv(argv[1], &W);
    read_csv(argv[2], &B);
    size_t N = strtoul(argv[3], NULL, 10), M = strtoul(argv[4], NULL, 10), n = W.n;
    if (B.n != n || N < 4 || 2 * M > N)
        die("row counts differ or bad N, M", NULL);
    double *xs = calloc(n, sizeof *xs);
    double Etot = 0, tot[3] = {0, 0, 0}, xx[3] = {0, 0, 0}, maxd = 0, maxx = 0;
    size_t cnt[3] = {0, 0, 0};
    for (size_t c = 1; c < W.nc; c++)
        for (size_t i = 0; i < n; i++)
            xs[i] += W.v[c][i];
    for (size_t c = 1; c < W.nc; c++)
        for (size_t i = 0; i < n; i++)
            Etot += W.v[c][i] * W.v[c][i];
    for (size_t i = 0; i < n; i++) {
        int r = 1 + !at_join(i, N, M);
        xx[0] += xs[i] * xs[i];
        xx[r] += xs[i] * xs[i];
        cnt[r]++;
        if (fabs(xs[i]) > maxx)
            maxx = fabs(xs[i]);
    }
    cnt[0] = n;
    printf("component,energy_pct,err_pct,err_joins_pct,err_interior_pct,max_err_pct\n");
    double *dsum = calloc(n, sizeof *dsum);
    for (size_t c = 1; c < W.nc; c++) {
        char b[32];
        const char *key = comp_key(W.name[c], b, sizeof b);
        if (key == NULL)
            die("not an iemd component column", W.name[c]);
        long bc = find(&B, key);
        double e[3] = {0, 0, 0}, ww = 0, mw = 0, md = 0;
        for (size_t i = 0; i < n; i++) {
            double wv = W.v[c][i], bv = bc >= 0 ? B.v[bc][i] : 0.0, d = bv - wv;
            int r = 1 + !at_join(i, N, M);
            e[0] += d * d;
            e[r] += d * d;
            ww += wv * wv;
            dsum[i] += d * d;
            if (fabs(wv) > mw)
                mw = fabs(wv);
            if (fabs(d) > md)
                md = fabs(d);
        }
        for (int r = 0; r < 3; r++)
            tot[r] += e[r];
        double rw = sqrt(ww / (double)n);
        printf("%s,%.4f", key, 100.0 * ww / Etot);
        for (int r = 0; r < 3; r++)
            printf(",%.4g", cnt[r] ? 100.0 * sqrt(e[r] / (double)cnt[r]) / rw : 0.0);
        printf(",%.4g\n", mw > 0 ? 100.0 * md / mw : 0.0);
    }
    for (size_t i = 0; i < n; i++)
        if (sqrt(dsum[i]) > maxd)
            maxd = sqrt(dsum[i]);
    printf("all,100");
    for (int r = 0; r < 3; r++)
        printf(",%.4g", xx[r] > 0 ? 100.0 * sqrt(tot[r] / xx[r]) : 0.0);
    printf(",%.4g\n", maxx > 0 ? 100.0 * maxd / maxx : 0.0);
    double md = 0;
    for (size_t i = 0; i < n; i++) {
        double sb = 0;
        for (size_t c = 1; c < B.nc; c++)
            sb += B.v[c][i];
        if (fabs(sb - xs[i]) > md)
            md = fabs(sb - xs[i]);
    }
    double rr = maxx > 0 ? md / maxx : md;
    fprintf(stderr, "reconstruction %.3g\n", rr);
    int rc = rr > 1e-9;
    free(xs);
    free(dsum);
    table_free(&W);
    table_free(&B);
    return rc;
}
