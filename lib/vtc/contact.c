/* libvtc: the Hertz wheel-rail contact: the contact constant
 * of the tread and the contact part of the Jacobian, one wheel at a time,
 * into a plain CSC matrix. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "vtci_contact.h"
#include "vtci_csc.h"
#include "vtci_simd.h"

#if VTCI_SIMD
#include <immintrin.h>
#endif

double
vtc_hertz_constant(double R, int32_t tread)
{
    if (!(R > 0.0) || !isfinite(R))
        return 0.0;
    return tread == VTC_TREAD_CONICAL ? 3.86e-8 * pow(R, -0.115) : 4.57e-8 * pow(R, -0.149);
}

int
vtci_contact_block_add(vtc_csc *J, const int64_t *idx, const double *w, size_t c, int64_t zw,
                       double k, const double *scale)
{
    /* the order of the operations is the SUNDIALS Jacobian's (bit for bit) */
    double *v = J->val;
    double sw = scale ? scale[zw] : 1.0;
    for (size_t a = 0; a < c; a++) {
        double fa = w[a] * (scale ? scale[idx[a]] : 1.0);
        int64_t q = vtci_csc_find(J, idx[a], zw);
        if (q < 0)
            return VTC_ESPACE;
        v[q] += k * fa;
        for (size_t b = 0; b < c; b++) {
            q = vtci_csc_find(J, idx[a], idx[b]);
            if (q < 0)
                return VTC_ESPACE;
            v[q] -= k * fa * w[b];
        }
        q = vtci_csc_find(J, zw, idx[a]);
        if (q < 0)
            return VTC_ESPACE;
        v[q] += 2.0 * k * w[a] * sw;
    }
    int64_t q = vtci_csc_find(J, zw, zw);
    if (q < 0)
        return VTC_ESPACE;
    v[q] -= 2.0 * k * sw;
    return VTC_OK;
}

#if VTCI_SIMD
/* vtci_hertz_series_n for four wheels, one wheel per lane of a 256-bit
 * vector: the same IEEE operations (divisions and square roots are
 * correctly rounded in both), each lane iterating while it is active, as
 * the wheel's own loop does; a lane that is done or never started keeps
 * its value (a blend), so that further iterations change nothing and the
 * bits are those of vtci_hertz_series.  The masks are kept as doubles
 * whose bits are all ones or all zeros. */
VTCI_AVX2 void
vtci_hertz4_start_avx2(vtci_hertz4 *h, const double *d, double G, const double *g)
{
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    __m256d vd = _mm256_loadu_pd(d), vg = _mm256_loadu_pd(g);
    __m256d pos = _mm256_cmp_pd(vd, zero, _CMP_GT_OQ); /* d > 0 */
    __m256d gz = _mm256_cmp_pd(vg, zero, _CMP_EQ_OQ);  /* g == 0 */
    __m256d act = _mm256_andnot_pd(gz, pos);           /* the Newton lanes */
    /* the other lanes iterate on del = d = 1, g = 0 (finite, discarded) */
    __m256d dd = _mm256_blendv_pd(one, vd, act);
    _mm256_storeu_pd(h->d0, vd);
    _mm256_storeu_pd(h->pos, pos);
    _mm256_storeu_pd(h->on, act);
    _mm256_storeu_pd(h->act, act);
    _mm256_storeu_pd(h->del, dd);
    _mm256_storeu_pd(h->d, dd);
    _mm256_storeu_pd(h->g, _mm256_blendv_pd(zero, vg, act));
    _mm256_storeu_pd(h->td, _mm256_mul_pd(_mm256_set1_pd(1e-15), dd));
    h->G = G;
    h->gs = G * sqrt(G);
    h->it = 0;
}

VTCI_AVX2 void
vtci_hertz4_step_avx2(void *ctx)
{
    vtci_hertz4 *h = ctx;
    if (h->it >= 60)
        return;
    h->it++;
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    __m256d del = _mm256_loadu_pd(h->del), dd = _mm256_loadu_pd(h->d);
    __m256d gg = _mm256_loadu_pd(h->g), act = _mm256_loadu_pd(h->act);
    __m256d t = _mm256_div_pd(del, _mm256_set1_pd(h->G));
    __m256d f = _mm256_sub_pd(
        _mm256_add_pd(del, _mm256_mul_pd(gg, _mm256_mul_pd(t, _mm256_sqrt_pd(t)))), dd);
    __m256d sl = _mm256_div_pd(_mm256_mul_pd(_mm256_set1_pd(1.5), _mm256_sqrt_pd(del)),
                               _mm256_set1_pd(h->gs));
    __m256d step = _mm256_div_pd(f, _mm256_add_pd(one, _mm256_mul_pd(gg, sl)));
    __m256d nd = _mm256_sub_pd(del, step);
    __m256d ok = _mm256_cmp_pd(nd, zero, _CMP_GT_OQ);
    /* the lane's new value, 0 where it left the positive axis */
    _mm256_storeu_pd(h->del, _mm256_blendv_pd(del, _mm256_and_pd(nd, ok), act));
    __m256d conv = _mm256_cmp_pd(step, _mm256_loadu_pd(h->td), _CMP_LE_OQ);
    _mm256_storeu_pd(h->act, _mm256_andnot_pd(conv, _mm256_and_pd(act, ok)));
}

VTCI_AVX2 void
vtci_hertz4_finish_avx2(vtci_hertz4 *h, double *P)
{
    while (h->it < 60 && _mm256_movemask_pd(_mm256_loadu_pd(h->act)))
        vtci_hertz4_step_avx2(h);
    /* P = (del / G)^(3/2) where del > 0, else 0; the other lanes as the
     * scalar code: 0 for d <= 0, the plain Hertz force for g = 0 */
    const __m256d zero = _mm256_setzero_pd();
    __m256d x =
        _mm256_blendv_pd(_mm256_loadu_pd(h->d0), _mm256_loadu_pd(h->del), _mm256_loadu_pd(h->on));
    __m256d t = _mm256_div_pd(x, _mm256_set1_pd(h->G));
    __m256d f = _mm256_mul_pd(t, _mm256_sqrt_pd(t));
    __m256d xp = _mm256_cmp_pd(x, zero, _CMP_GT_OQ);
    _mm256_storeu_pd(P, _mm256_and_pd(_mm256_and_pd(f, xp), _mm256_loadu_pd(h->pos)));
}

VTCI_AVX2 void
vtci_hertz_series4_avx2(const double *d, double G, const double *g, double *P)
{
    vtci_hertz4 h;
    vtci_hertz4_start_avx2(&h, d, G, g);
    vtci_hertz4_finish_avx2(&h, P);
}
#endif
