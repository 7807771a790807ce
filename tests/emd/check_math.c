/* Suite emd_math: the elementary functions of the freestanding core
 * (lib/emd/emd_math_tmpl.h: emdi_sqrt, emdi_log, emdi_sincos, emdi_atan2),
 * instantiated here for float and double exactly as emd_f32.c / emd_f64.c do,
 * swept against libm over their domains.
 *
 * Reference: libm in double for the float functions; for the double ones libm
 * in long double when it carries more bits than double at run time (x86-64:
 * 64-bit significand), else libm in double (valgrind computes long double in
 * double precision) with one more ulp allowed for the reference's own error.
 * Error in ulp: |got - ref| / ulp(ref), ulp(v) the spacing of the target type
 * at |v| (the smallest subnormal below the normal range).
 *
 * Sweeps: bit-pattern walks (points spread evenly over every binade, odd
 * strides so the low mantissa bits vary), every float / double within a few
 * ulp of the special points (0, the smallest subnormals, the subnormal / normal
 * boundary, 1, every power of two, sqrt(2) where log changes its reduction,
 * multiples of pi/4 for sincos, y/x near +-1 and +-0 for atan2), and the special
 * values (0, negatives, +-inf, NaN) where the comment in emd_math_tmpl.h
 * defines them.  The bounds below are the ones that comment states (with the
 * largest errors measured by denser sweeps than these); each test prints its
 * measured maximum with EMD_TEST_VERBOSE=1.  About 1 s (1-2 min under valgrind). */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the two instantiations, as in emd_f32.c and emd_f64.c */
#define R            float
#define FN(x)        x##_f32
#define R_MIN        FLT_MIN
#define R_MAX        FLT_MAX
#define EMD_R_IS_F32 1
#include "emd_math_tmpl.h"
#undef R
#undef FN
#undef R_MIN
#undef R_MAX
#undef EMD_R_IS_F32

#define R            double
#define FN(x)        x##_f64
#define R_MIN        DBL_MIN
#define R_MAX        DBL_MAX
#define EMD_R_IS_F32 0
#include "emd_math_tmpl.h"
#undef R
#undef FN
#undef R_MIN
#undef R_MAX
#undef EMD_R_IS_F32

#include "../support/trun.h"

#define PI     3.14159265358979323846
#define PI_2   1.57079632679489661923
#define PI_4   0.78539816339744830962
#define F_TINY 0x1p-149f /* the smallest subnormals (C11 FLT_TRUE_MIN, DBL_TRUE_MIN) */
#define D_TINY 0x1p-1074

/* ------------------------------------------------------------ the bounds */
/* max error in ulp, as stated in lib/emd/emd_math_tmpl.h */
#define ULP_SQRT       1.0
#define ULP_LOG_F32    3.0
#define ULP_LOG_F64    5.0
#define ULP_SINCOS_F32 3.0 /* |x| <= pi/4 (no reduction) */
#define ULP_SINCOS_F64 4.0
#define ULP_ATAN2_F32  5.0
#define ULP_ATAN2_F64  6.0
/* sincos, absolute error in machine epsilons: SINCOS_EPS up to SINCOS_RANGE,
 * SINCOS_EPS_FAR up to SINCOS_FAR (f32: k pi/2 is not exact in float beyond
 * 2^17, the two-part pi/2 fails there; the library calls it on [0, pi]) */
#define SINCOS_RANGE_F32   8192.0
#define SINCOS_RANGE_F64   1e6
#define SINCOS_FAR_F32     131072.0
#define SINCOS_FAR_F64     1e6
#define SINCOS_EPS_F32     2.0
#define SINCOS_EPS_F64     2.0
#define SINCOS_EPS_FAR_F32 20.0
#define SINCOS_EPS_FAR_F64 2.0

static int
verbose(void)
{
    const char *v = getenv("EMD_TEST_VERBOSE");
    return v && *v && *v != '0';
}

/* ------------------------------------------------------- the reference */
typedef long double ref_t;
static int ref_ld = -1; /* long double more precise than double at run time */

static void
ref_init(void)
{
    if (ref_ld >= 0)
        return;
    volatile long double one = 1.0L, tiny = 0x1p-60L; /* volatile: at run time */
    long double s = one + tiny;
    ref_ld = LDBL_MANT_DIG > 60 && s != one;
}

static ref_t
r_sqrt(ref_t x, int f32)
{
    return f32 || !ref_ld ? (ref_t)sqrt((double)x) : sqrtl(x);
}
static ref_t
r_log(ref_t x, int f32)
{
    return f32 || !ref_ld ? (ref_t)log((double)x) : logl(x);
}
static ref_t
r_sin(ref_t x, int f32)
{
    return f32 || !ref_ld ? (ref_t)sin((double)x) : sinl(x);
}
static ref_t
r_cos(ref_t x, int f32)
{
    return f32 || !ref_ld ? (ref_t)cos((double)x) : cosl(x);
}
static ref_t
r_atan2(ref_t y, ref_t x, int f32)
{
    return f32 || !ref_ld ? (ref_t)atan2((double)y, (double)x) : atan2l(y, x);
}

/* the reference's own error added to a bound (ulp of the target type) */
static double
ref_slack(int f32)
{
    return f32 || ref_ld ? 0.0 : 1.0;
}

/* spacing of the target type at |v| */
static ref_t
ulp_of(ref_t v, int f32)
{
    int mant = f32 ? FLT_MANT_DIG : DBL_MANT_DIG;
    int emin = f32 ? FLT_MIN_EXP : DBL_MIN_EXP; /* 2^(emin-1) = smallest normal */
    int e;
    v = fabsl(v);
    if (v == 0)
        v = f32 ? (ref_t)FLT_MIN : (ref_t)DBL_MIN;
    frexpl(v, &e); /* v = m 2^e, m in [0.5, 1) */
    if (e < emin)
        e = emin;
    return ldexpl(1.0L, e - mant);
}

static double
ulp_err(ref_t got, ref_t ref, int f32)
{
    if (isnan(ref) || isnan(got))
        return isnan(ref) && isnan(got) ? 0.0 : INFINITY;
    if (isinf(ref) || isinf(got))
        return got == ref ? 0.0 : INFINITY;
    return (double)(fabsl(got - ref) / ulp_of(ref, f32));
}

/* ------------------------------------------------------------ the sweeps */
/* A point list: both types share it (float points are float-rounded). */
typedef struct pts {
    double *v;
    size_t n, cap;
} pts;

static void
add(pts *p, double v)
{
    if (!isfinite(v))
        return;
    if (p->n == p->cap) {
        p->cap = p->cap ? 2 * p->cap : 4096;
        p->v = realloc(p->v, p->cap * sizeof *p->v);
        ck_assert_ptr_nonnull(p->v);
    }
    p->v[p->n++] = v;
}

static uint64_t
bits64(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}
static double
from64(uint64_t u)
{
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}
static uint32_t
bits32(float x)
{
    uint32_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}
static float
from32(uint32_t u)
{
    float x;
    memcpy(&x, &u, sizeof x);
    return x;
}

/* n points evenly spread over the bit patterns of [lo, hi] (0 <= lo < hi):
 * the same number in every binade, subnormals included when lo is one */
static void
walk(pts *p, double lo, double hi, size_t n, int f32)
{
    if (f32) {
        uint32_t a = bits32((float)lo), b = bits32((float)hi);
        uint32_t step = (uint32_t)((b - a) / n) | 1u;
        for (uint32_t u = a; u <= b && u >= a; u += step)
            add(p, (double)from32(u));
    } else {
        uint64_t a = bits64(lo), b = bits64(hi);
        uint64_t step = ((b - a) / n) | 1u;
        for (uint64_t u = a; u <= b && u >= a; u += step)
            add(p, from64(u));
    }
}

/* every value of the type within k ulp of c (c >= 0) */
static void
around(pts *p, double c, int k, int f32)
{
    if (f32) {
        uint32_t u = bits32((float)c);
        for (int i = -k; i <= k; i++)
            if ((int64_t)u + i >= 0)
                add(p, (double)from32((uint32_t)((int64_t)u + i)));
    } else {
        uint64_t u = bits64(c);
        for (int i = -k; i <= k; i++)
            if ((int64_t)u + i >= 0)
                add(p, from64((uint64_t)((int64_t)u + i)));
    }
}

/* positive arguments: the whole positive range, dense on [0.5, 4) (one
 * period of the reductions), the special points */
static pts
positive_points(int f32)
{
    pts p = {0};
    double tiny = f32 ? (double)F_TINY : D_TINY;
    double rmin = f32 ? (double)FLT_MIN : DBL_MIN, rmax = f32 ? (double)FLT_MAX : DBL_MAX;
    pts q = {0};
    walk(&q, tiny, rmax, 100000, f32);
    walk(&q, 0.5, 4.0, 100000, f32);
    walk(&q, tiny, rmin, 20000, f32); /* the subnormals */
    around(&q, tiny, 64, f32);
    around(&q, rmin, 64, f32);
    around(&q, rmax, 64, f32);
    around(&q, 1.41421356237309504880, 64, f32);
    int e0 = f32 ? FLT_MIN_EXP - 1 : DBL_MIN_EXP - 1, e1 = f32 ? FLT_MAX_EXP : DBL_MAX_EXP;
    for (int e = e0; e < e1; e++)
        around(&q, ldexp(1.0, e), 8, f32);
    for (size_t i = 0; i < q.n; i++)
        if (q.v[i] > 0)
            add(&p, q.v[i]);
    free(q.v);
    return p;
}

#define MAXERR(name, f32, err, x) \
    do {                          \
        if (!((err) <= worst)) {  \
            worst = (err);        \
            at = (x);             \
        }                         \
    } while (0)

static void
report(const char *what, int f32, double worst, double at, double bound)
{
    if (verbose())
        printf("%s %s: max %.3f at %.17g (bound %.1f, %zu-bit reference)\n", what,
               f32 ? "f32" : "f64", worst, at, bound,
               f32 || !ref_ld ? (size_t)DBL_MANT_DIG : (size_t)LDBL_MANT_DIG);
    ck_assert_msg(worst <= bound, "%s %s: %.3f at %.17g > %.1f", what, f32 ? "f32" : "f64", worst,
                  at, bound);
}

/* ------------------------------------------------------------------ sqrt */
static void
sweep_sqrt(int f32)
{
    ref_init();
    pts p = positive_points(f32);
    double worst = 0, at = 0;
    for (size_t i = 0; i < p.n; i++) {
        double x = p.v[i];
        ref_t got = f32 ? (ref_t)emdi_sqrt_f32((float)x) : (ref_t)emdi_sqrt_f64(x);
        double err = ulp_err(got, r_sqrt(x, f32), f32);
        MAXERR("sqrt", f32, err, x);
    }
    free(p.v);
    report("sqrt, ulp:", f32, worst, at, ULP_SQRT + ref_slack(f32));
    /* specials: 0 for x <= 0 and NaN, +inf kept */
    if (f32) {
        ck_assert(emdi_sqrt_f32(0.0f) == 0.0f && emdi_sqrt_f32(-0.0f) == 0.0f);
        ck_assert(emdi_sqrt_f32(-1.0f) == 0.0f && emdi_sqrt_f32(-INFINITY) == 0.0f);
        ck_assert(emdi_sqrt_f32(NAN) == 0.0f && emdi_sqrt_f32(-F_TINY) == 0.0f);
        ck_assert(emdi_sqrt_f32(INFINITY) == INFINITY);
        for (int e = -74; e < 64; e++) /* exact squares 2^(2e) */
            ck_assert(emdi_sqrt_f32(ldexpf(1.0f, 2 * e)) == ldexpf(1.0f, e));
    } else {
        ck_assert(emdi_sqrt_f64(0.0) == 0.0 && emdi_sqrt_f64(-0.0) == 0.0);
        ck_assert(emdi_sqrt_f64(-1.0) == 0.0 && emdi_sqrt_f64(-INFINITY) == 0.0);
        ck_assert(emdi_sqrt_f64(NAN) == 0.0 && emdi_sqrt_f64(-D_TINY) == 0.0);
        ck_assert(emdi_sqrt_f64(INFINITY) == INFINITY);
        for (int e = -537; e < 512; e++)
            ck_assert(emdi_sqrt_f64(ldexp(1.0, 2 * e)) == ldexp(1.0, e));
    }
}

START_TEST(sqrt_f32)
{
    sweep_sqrt(1);
}
END_TEST

START_TEST(sqrt_f64)
{
    sweep_sqrt(0);
}
END_TEST

/* ------------------------------------------------------------------- log */
static void
sweep_log(int f32)
{
    ref_init();
    pts p = positive_points(f32);
    around(&p, 1.0, 4096, f32); /* log x ~ x - 1: relative accuracy near 1 */
    walk(&p, 0.9, 1.1, 100000, f32);
    double worst = 0, at = 0;
    for (size_t i = 0; i < p.n; i++) {
        double x = p.v[i];
        ref_t got = f32 ? (ref_t)emdi_log_f32((float)x) : (ref_t)emdi_log_f64(x);
        double err = ulp_err(got, r_log(x, f32), f32);
        MAXERR("log", f32, err, x);
    }
    free(p.v);
    report("log, ulp:", f32, worst, at, (f32 ? ULP_LOG_F32 : ULP_LOG_F64) + ref_slack(f32));
    /* specials: -R_MAX for x <= 0 and NaN ("very negative"), +inf kept, log 1 = 0 */
    if (f32) {
        ck_assert(emdi_log_f32(1.0f) == 0.0f);
        ck_assert(emdi_log_f32(0.0f) == -FLT_MAX && emdi_log_f32(-0.0f) == -FLT_MAX);
        ck_assert(emdi_log_f32(-2.0f) == -FLT_MAX && emdi_log_f32(NAN) == -FLT_MAX);
        ck_assert(emdi_log_f32(-INFINITY) == -FLT_MAX);
        ck_assert(emdi_log_f32(INFINITY) == INFINITY);
    } else {
        ck_assert(emdi_log_f64(1.0) == 0.0);
        ck_assert(emdi_log_f64(0.0) == -DBL_MAX && emdi_log_f64(-0.0) == -DBL_MAX);
        ck_assert(emdi_log_f64(-2.0) == -DBL_MAX && emdi_log_f64(NAN) == -DBL_MAX);
        ck_assert(emdi_log_f64(-INFINITY) == -DBL_MAX);
        ck_assert(emdi_log_f64(INFINITY) == INFINITY);
    }
}

START_TEST(log_f32)
{
    sweep_log(1);
}
END_TEST

START_TEST(log_f64)
{
    sweep_log(0);
}
END_TEST

/* ---------------------------------------------------------------- sincos */
/* ulp on |x| <= pi/4 (no reduction); beyond, the absolute error in machine
 * epsilons (near a zero of sin or cos the reduction with a two-part pi/2
 * leaves an absolute, not a relative, error: no ulp bound holds there) */
static void
sweep_sincos(int f32)
{
    ref_init();
    double range = f32 ? SINCOS_RANGE_F32 : SINCOS_RANGE_F64;
    double eps = f32 ? (double)FLT_EPSILON : DBL_EPSILON;
    double far = f32 ? SINCOS_FAR_F32 : SINCOS_FAR_F64;
    double abs_near = f32 ? SINCOS_EPS_F32 : SINCOS_EPS_F64;
    double abs_far = f32 ? SINCOS_EPS_FAR_F32 : SINCOS_EPS_FAR_F64;
    pts p = {0};
    double tiny = f32 ? (double)F_TINY : D_TINY;
    walk(&p, tiny, far, 100000, f32); /* every binade up to the stated range */
    walk(&p, 0.0, 8.0, 100000, f32);  /* dense over a period and a bit */
    walk(&p, 8.0, range, 50000, f32);
    walk(&p, range, far, 50000, f32);
    around(&p, 0.0, 64, f32);
    for (int k = 1; k <= 4096; k++) /* the reduction's boundaries and the zeros */
        around(&p, k * 0.78539816339744830962, 4, f32);
    for (int k = 1; k <= 64; k++) /* far multiples of pi/2 */
        around(&p, floor(far / PI_2 / 64 * k) * PI_2, 4, f32);
    /* w[0]: ulp, |x| <= pi/4; w[1]: eps, |x| <= range; w[2]: eps, |x| < far */
    double w[3] = {0, 0, 0}, at[3] = {0, 0, 0};
    for (size_t i = 0; i < p.n; i++)
        for (int sg = -1; sg <= 1; sg += 2) {
            double x = sg * p.v[i];
            if (!(fabs(x) < far))
                continue;
            ref_t s, c;
            if (f32) {
                float fs, fc;
                emdi_sincos_f32((float)x, &fs, &fc);
                s = fs;
                c = fc;
            } else {
                double ds, dc;
                emdi_sincos_f64(x, &ds, &dc);
                s = ds;
                c = dc;
            }
            ref_t rs = r_sin(x, f32), rc = r_cos(x, f32);
            double e[3];
            double es = ulp_err(s, rs, f32), ec = ulp_err(c, rc, f32);
            e[0] = fabs(x) <= PI_4 ? fmax(es, ec) : 0.0;
            e[2] = (double)fmaxl(fabsl(s - rs), fabsl(c - rc)) / eps;
            e[1] = fabs(x) <= range ? e[2] : 0.0;
            for (int j = 0; j < 3; j++)
                if (!(e[j] <= w[j])) {
                    w[j] = e[j];
                    at[j] = x;
                }
        }
    free(p.v);
    char what[64];
    report("sincos |x| <= pi/4, ulp:", f32, w[0], at[0],
           (f32 ? ULP_SINCOS_F32 : ULP_SINCOS_F64) + ref_slack(f32));
    snprintf(what, sizeof what, "sincos |x| <= %g, eps absolute:", range);
    report(what, f32, w[1], at[1], abs_near + ref_slack(f32));
    snprintf(what, sizeof what, "sincos |x| < %g, eps absolute:", far);
    report(what, f32, w[2], at[2], abs_far + ref_slack(f32));
    /* exact values */
    float fs, fc;
    double ds, dc;
    emdi_sincos_f32(0.0f, &fs, &fc);
    ck_assert(fs == 0.0f && fc == 1.0f);
    emdi_sincos_f64(0.0, &ds, &dc);
    ck_assert(ds == 0.0 && dc == 1.0);
}

START_TEST(sincos_f32)
{
    sweep_sincos(1);
}
END_TEST

START_TEST(sincos_f64)
{
    sweep_sincos(0);
}
END_TEST

/* ----------------------------------------------------------------- atan2 */
static void
sweep_atan2(int f32)
{
    ref_init();
    /* y = r sin(t), x = r cos(t) over the circle, r over the whole range;
     * y / x near 0, +-1 and huge: the branches of atan2 and atan01 */
    pts t = {0}, r = {0};
    double tiny = f32 ? (double)F_TINY : D_TINY;
    double rmax = f32 ? (double)FLT_MAX : DBL_MAX;
    walk(&t, tiny, 1.0, 8000, f32); /* the ratio min/max of |y|, |x| */
    walk(&t, 0.9, 1.0, 4000, f32);
    around(&t, 1.0, 64, f32);
    around(&t, 0.0, 16, f32);
    walk(&r, tiny, rmax, 16, f32);
    add(&r, 1.0);
    double worst = 0, at_y = 0, at_x = 0;
    for (size_t j = 0; j < r.n; j++)
        for (size_t i = 0; i < t.n; i++) {
            double big = r.v[j], small = t.v[i] * r.v[j];
            if (f32)
                small = (double)(float)small;
            for (int q = 0; q < 8; q++) { /* both orders, four quadrants */
                double y = q & 1 ? small : big, x = q & 1 ? big : small;
                y = q & 2 ? -y : y;
                x = q & 4 ? -x : x;
                if (y == 0 && x == 0)
                    continue;
                if (y == 0) /* atan2(+-0, x < 0) is +pi here (signed zeros are not told apart) */
                    y = 0;
                ref_t got =
                    f32 ? (ref_t)emdi_atan2_f32((float)y, (float)x) : (ref_t)emdi_atan2_f64(y, x);
                double err = ulp_err(got, r_atan2(y, x, f32), f32);
                if (!(err <= worst)) {
                    worst = err;
                    at_y = y;
                    at_x = x;
                }
            }
        }
    free(t.v);
    free(r.v);
    if (verbose())
        printf("atan2 %s: at y = %.17g, x = %.17g\n", f32 ? "f32" : "f64", at_y, at_x);
    report("atan2, ulp:", f32, worst, at_y, (f32 ? ULP_ATAN2_F32 : ULP_ATAN2_F64) + ref_slack(f32));
    /* the defined cases: atan2(0, 0) = 0; +-0 with x < 0 gives +pi; axes */
    if (f32) {
        ck_assert(emdi_atan2_f32(0.0f, 0.0f) == 0.0f && emdi_atan2_f32(-0.0f, -0.0f) == 0.0f);
        ck_assert(emdi_atan2_f32(0.0f, 1.0f) == 0.0f);
        ck_assert(emdi_atan2_f32(0.0f, -1.0f) == (float)PI);
        ck_assert(emdi_atan2_f32(-0.0f, -1.0f) == (float)PI);
        ck_assert(emdi_atan2_f32(1.0f, 0.0f) == (float)PI_2);
        ck_assert(emdi_atan2_f32(-1.0f, 0.0f) == -(float)PI_2);
    } else {
        ck_assert(emdi_atan2_f64(0.0, 0.0) == 0.0 && emdi_atan2_f64(-0.0, -0.0) == 0.0);
        ck_assert(emdi_atan2_f64(0.0, 1.0) == 0.0);
        ck_assert(emdi_atan2_f64(0.0, -1.0) == PI);
        ck_assert(emdi_atan2_f64(-0.0, -1.0) == PI);
        ck_assert(emdi_atan2_f64(1.0, 0.0) == PI_2);
        ck_assert(emdi_atan2_f64(-1.0, 0.0) == -PI_2);
    }
}

START_TEST(atan2_f32)
{
    sweep_atan2(1);
}
END_TEST

START_TEST(atan2_f64)
{
    sweep_atan2(0);
}
END_TEST

static Suite *
math_suite(void)
{
    Suite *s = suite_create("emd_math");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, sqrt_f32);
    tcase_add_test(tc, sqrt_f64);
    tcase_add_test(tc, log_f32);
    tcase_add_test(tc, log_f64);
    tcase_add_test(tc, sincos_f32);
    tcase_add_test(tc, sincos_f64);
    tcase_add_test(tc, atan2_f32);
    tcase_add_test(tc, atan2_f64);
    suite_add_tcase(s, tc);
    return s;
}

int
main(void)
{
    return ts_run_suite(math_suite());
}
