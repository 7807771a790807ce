/* libvtc internals (csc.c): triplets, compressed sparse columns, banded
 * Cholesky.  Not installed. */
#ifndef VTC_VTCI_CSC_H
#define VTC_VTCI_CSC_H

#include <stddef.h>
#include <stdint.h>

#include "vtc/vtc.h"

typedef struct vtci_trip {
    size_t n, cap;
    int64_t *i, *j;
    double *v;
} vtci_trip;

int vtci_trip_add(vtci_trip *t, int64_t i, int64_t j, double v);
void vtci_trip_free(vtci_trip *t);
/* Sum duplicates, drop |v| <= drop; CSC with sorted rows.  0 or VTC_ENOMEM. */
int vtci_csc_from_trip(const vtci_trip *t, int64_t nrows, int64_t ncols, double drop, vtc_csc *out);
void vtci_csc_free(vtc_csc *a);
/* y += alpha A x */
void vtci_csc_gaxpy(const vtc_csc *a, double alpha, const double *x, double *y);
/* Position of entry (r, c) in a->rowind / a->val (rows sorted), -1 when
 * it is not in the pattern. */
int64_t vtci_csc_find(const vtc_csc *a, int64_t r, int64_t c);

/* Banded SPD matrix (half bandwidth b), Cholesky in place: row-major
 * lower band, L[i*(b+1) + (b - (i-j))] for i-b <= j <= i. */
typedef struct vtci_band {
    size_t n, b;
    double *l;
} vtci_band;
int vtci_band_factor(vtci_band *a); /* 0 or VTC_ESOLVER */
void vtci_band_solve(const vtci_band *a, double *x);

#endif
