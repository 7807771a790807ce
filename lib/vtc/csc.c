/* libvtc: triplets, compressed sparse columns, banded Cholesky. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_csc.h"

int
vtci_trip_add(vtci_trip *t, int64_t i, int64_t j, double v)
{
    if (v == 0.0)
        return VTC_OK;
    if (t->n == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 256;
        int64_t *ni = realloc(t->i, cap * sizeof *ni);
        if (!ni)
            return VTC_ENOMEM;
        t->i = ni;
        int64_t *nj = realloc(t->j, cap * sizeof *nj);
        if (!nj)
            return VTC_ENOMEM;
        t->j = nj;
        double *nv = realloc(t->v, cap * sizeof *nv);
        if (!nv)
            return VTC_ENOMEM;
        t->v = nv;
        t->cap = cap;
    }
    t->i[t->n] = i;
    t->j[t->n] = j;
    t->v[t->n] = v;
    t->n++;
    return VTC_OK;
}

void
vtci_trip_free(vtci_trip *t)
{
    free(t->i);
    free(t->j);
    free(t->v);
    memset(t, 0, sizeof *t);
}

void
vtci_csc_free(vtc_csc *a)
{
    free(a->colptr);
    free(a->rowind);
    free(a->val);
    memset(a, 0, sizeof *a);
}

int
vtci_csc_from_trip(const vtci_trip *t, int64_t nrows, int64_t ncols, double drop, vtc_csc *out)
{
    size_t nc = (size_t)ncols, nt = t->n;
    int64_t *cnt = calloc(nc + 1, sizeof *cnt);
    int64_t *ri = malloc((nt ? nt : 1) * sizeof *ri);
    double *vv = malloc((nt ? nt : 1) * sizeof *vv);
    int64_t *mark = malloc(((size_t)nrows ? (size_t)nrows : 1) * sizeof *mark);
    if (!cnt || !ri || !vv || !mark) {
        free(cnt);
        free(ri);
        free(vv);
        free(mark);
        return VTC_ENOMEM;
    }
    /* bucket by column */
    for (size_t k = 0; k < nt; k++)
        cnt[t->j[k] + 1]++;
    for (size_t c = 0; c < nc; c++)
        cnt[c + 1] += cnt[c];
    int64_t *pos = malloc((nc ? nc : 1) * sizeof *pos);
    if (!pos) {
        free(cnt);
        free(ri);
        free(vv);
        free(mark);
        return VTC_ENOMEM;
    }
    memcpy(pos, cnt, nc * sizeof *pos);
    for (size_t k = 0; k < nt; k++) {
        int64_t q = pos[t->j[k]]++;
        ri[q] = t->i[k];
        vv[q] = t->v[k];
    }
    free(pos);
    /* per column: sort rows (insertion sort: columns are short or already
     * nearly sorted), sum duplicates, drop small entries */
    int64_t *colptr = calloc(nc + 1, sizeof *colptr);
    if (!colptr) {
        free(cnt);
        free(ri);
        free(vv);
        free(mark);
        return VTC_ENOMEM;
    }
    int64_t w = 0;
    for (size_t c = 0; c < nc; c++) {
        int64_t a = cnt[c], b = cnt[c + 1];
        for (int64_t q = a + 1; q < b; q++) {
            int64_t r = ri[q];
            double v = vv[q];
            int64_t s = q - 1;
            while (s >= a && ri[s] > r) {
                ri[s + 1] = ri[s];
                vv[s + 1] = vv[s];
                s--;
            }
            ri[s + 1] = r;
            vv[s + 1] = v;
        }
        int64_t start = w;
        for (int64_t q = a; q < b;) {
            int64_t r = ri[q];
            double v = 0.0;
            while (q < b && ri[q] == r)
                v += vv[q++];
            ri[w] = r;
            vv[w] = v;
            w++;
        }
        (void)start;
        colptr[c + 1] = w;
    }
    /* drop */
    if (drop > 0.0) {
        int64_t w2 = 0;
        for (size_t c = 0; c < nc; c++) {
            int64_t a = colptr[c], b = colptr[c + 1];
            colptr[c] = w2;
            for (int64_t q = a; q < b; q++) {
                if (fabs(vv[q]) > drop) {
                    ri[w2] = ri[q];
                    vv[w2] = vv[q];
                    w2++;
                }
            }
        }
        colptr[nc] = w2;
        w = w2;
    }
    free(cnt);
    free(mark);
    out->nrows = nrows;
    out->ncols = ncols;
    out->nnz = w;
    out->colptr = colptr;
    out->rowind = ri;
    out->val = vv;
    return VTC_OK;
}

void
vtci_csc_gaxpy(const vtc_csc *a, double alpha, const double *x, double *y)
{
    const int64_t *cp = a->colptr, *ri = a->rowind;
    const double *v = a->val;
    for (int64_t c = 0; c < a->ncols; c++) {
        double xc = alpha * x[c];
        if (xc == 0.0)
            continue;
        for (int64_t q = cp[c]; q < cp[c + 1]; q++)
            y[ri[q]] += v[q] * xc;
    }
}

/* Band Cholesky A = L L^T, L stored row-major: row i holds L[i][i-b..i]. */
int
vtci_band_factor(vtci_band *a)
{
    size_t n = a->n, b = a->b, w = b + 1;
    double *l = a->l;
    for (size_t i = 0; i < n; i++) {
        size_t j0 = i > b ? i - b : 0;
        for (size_t j = j0; j <= i; j++) {
            double s = l[i * w + (b - (i - j))];
            size_t k0 = (j > b ? j - b : 0);
            if (k0 < j0)
                k0 = j0;
            for (size_t k = k0; k < j; k++)
                s -= l[i * w + (b - (i - k))] * l[j * w + (b - (j - k))];
            if (j == i) {
                if (!(s > 0.0))
                    return VTC_ESOLVER;
                l[i * w + b] = sqrt(s);
            } else {
                l[i * w + (b - (i - j))] = s / l[j * w + b];
            }
        }
    }
    return VTC_OK;
}

void
vtci_band_solve(const vtci_band *a, double *x)
{
    size_t n = a->n, b = a->b, w = b + 1;
    const double *l = a->l;
    for (size_t i = 0; i < n; i++) {
        double s = x[i];
        size_t j0 = i > b ? i - b : 0;
        for (size_t j = j0; j < i; j++)
            s -= l[i * w + (b - (i - j))] * x[j];
        x[i] = s / l[i * w + b];
    }
    for (size_t i = n; i-- > 0;) {
        double s = x[i];
        size_t j1 = i + b < n - 1 ? i + b : n - 1;
        for (size_t j = i + 1; j <= j1; j++)
            s -= l[j * w + (b - (j - i))] * x[j];
        x[i] = s / l[i * w + b];
    }
}

int64_t
vtci_csc_find(const vtc_csc *a, int64_t r, int64_t c)
{
    if (c < 0 || c >= a->ncols)
        return -1;
    int64_t lo = a->colptr[c], hi = a->colptr[c + 1] - 1;
    while (lo <= hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (a->rowind[mid] == r)
            return mid;
        if (a->rowind[mid] < r)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}
