/*
 * libemd: the few elementary functions the freestanding core needs (no libm:
 * the firmware build must not reference it), in the real type R of the
 * including template (emd_f32.c / emd_f64.c define R, FN, EMD_R_IS_F32).
 *
 *   emdi_sqrt   x >= 0, subnormals included (0 for x <= 0 or NaN, +inf kept)
 *   emdi_log    x > 0, subnormals included (-R_MAX for x <= 0 or NaN, +inf kept)
 *   emdi_sincos f64: |x| < 1e6; f32: |x| < 2^17 (beyond, k pi/2 is not exact
 *               in float and the result is wrong); the library calls it on [0, pi]
 *   emdi_atan2  any finite y, x; atan2(0, 0) = 0; signed zeros are not told
 *               apart (atan2(-0, x < 0) = +pi)
 *
 * Accuracy against libm (tests/emd/check_math.c sweeps every binade, the
 * subnormals and the special points, and asserts these bounds), largest error
 * measured (f32 exhaustively over one reduction period, f64 on 2e7 random
 * arguments there) / bound:
 *   sqrt    0.75 ulp / 1 ulp (f32 and f64)
 *   log     f32 2.9 / 3 ulp, f64 4.6 / 5 ulp
 *   sincos  |x| <= pi/4: f32 2.5 / 3 ulp, f64 3.7 / 4 ulp; beyond, near a zero
 *           of sin or cos only an absolute bound holds (two-part pi/2):
 *           f64 1.7 / 2 eps up to 1e6; f32 1.7 / 2 eps up to 8192, 18 / 20 eps
 *           up to 2^17
 *   atan2   f32 4.9 / 5 ulp, f64 5.9 / 6 ulp
 * IEEE binary32/binary64 is assumed (the bit patterns are read with memcpy).
 */
#ifndef FN
#error "emd_math_tmpl.h is included by emd_f32.c / emd_f64.c only"
#endif

#if EMD_R_IS_F32
typedef uint32_t FN(emdi_bits);
#define MB_MANT    23
#define MB_BIAS    127
#define MB_EXPMASK 0xffu
#else
typedef uint64_t FN(emdi_bits);
#define MB_MANT    52
#define MB_BIAS    1023
#define MB_EXPMASK 0x7ffu
#endif

/* x = m 2^e with m in [1, 2) for normal positive x */
static inline R
FN(emdi_frexp)(R x, int *e)
{
    FN(emdi_bits) u;
    int adj = 0;
    if (x < R_MIN) { /* subnormal: scale up by 2^64 first (normal for every subnormal) */
        x *= (R)18446744073709551616.0;
        adj = -64;
    }
    memcpy(&u, &x, sizeof u);
    int ex = (int)((u >> MB_MANT) & MB_EXPMASK) - MB_BIAS;
    u = (u & (((FN(emdi_bits))1 << MB_MANT) - 1)) | ((FN(emdi_bits))MB_BIAS << MB_MANT);
    memcpy(&x, &u, sizeof u);
    *e = ex + adj;
    return x;
}

/* 2^e for e in the normal range */
static inline R
FN(emdi_pow2)(int e)
{
    FN(emdi_bits) u = (FN(emdi_bits))(e + MB_BIAS) << MB_MANT;
    R x;
    memcpy(&x, &u, sizeof x);
    return x;
}

static inline R
FN(emdi_sqrt)(R x)
{
    if (!(x > (R)0))
        return (R)0;
    if (x > R_MAX)
        return x;
    int e;
    R m = FN(emdi_frexp)(x, &e);
    if (e & 1) {
        m *= (R)2;
        e -= 1;
    }
    /* sqrt(m), m in [1, 4): linear start (within 8 %), then Newton */
    R y = (R)0.6 + (R)0.35 * m;
    for (int i = 0; i < (EMD_R_IS_F32 ? 4 : 5); i++)
        y = (R)0.5 * (y + m / y);
    return y * FN(emdi_pow2)(e / 2);
}

static inline R
FN(emdi_log)(R x)
{
    if (!(x > (R)0))
        return -R_MAX;
    if (x > R_MAX)
        return x;
    int e;
    R m = FN(emdi_frexp)(x, &e);
    if (m > (R)1.41421356237309504880) {
        m *= (R)0.5;
        e += 1;
    }
    /* log m = 2 atanh(s), s = (m - 1)/(m + 1), |s| <= 0.1716 */
    R s = (m - (R)1) / (m + (R)1), s2 = s * s, t = s, sum = (R)0;
    for (int k = 1; k <= (EMD_R_IS_F32 ? 11 : 23); k += 2) {
        sum += t / (R)k;
        t *= s2;
    }
    return (R)2 * sum + (R)e * (R)0.69314718055994530942;
}

static inline void
FN(emdi_sincos)(R x, R *s, R *c)
{
    /* k = nearest integer to x / (pi/2); r = x - k pi/2 (two-part pi/2) */
    R q = x * (R)0.63661977236758134308;
    R kf = q >= (R)0 ? (R)(long)(q + (R)0.5) : -(R)(long)(-q + (R)0.5);
    long k = (long)kf;
#if EMD_R_IS_F32
    R r = (x - kf * 1.5703125f) - kf * 4.8382679e-4f;
#else
    R r = (x - kf * 1.57079632673412561417) - kf * 6.07710050650619224932e-11;
#endif
    R r2 = r * r, sn = r, cs = (R)1, ts = r, tc = (R)1;
    for (int i = 1; i <= (EMD_R_IS_F32 ? 5 : 9); i++) {
        ts *= -r2 / (R)((2 * i) * (2 * i + 1));
        tc *= -r2 / (R)((2 * i - 1) * (2 * i));
        sn += ts;
        cs += tc;
    }
    switch (k & 3) {
    case 0:
        *s = sn;
        *c = cs;
        break;
    case 1:
        *s = cs;
        *c = -sn;
        break;
    case 2:
        *s = -sn;
        *c = -cs;
        break;
    default:
        *s = -cs;
        *c = sn;
        break;
    }
}

/* atan(t) for 0 <= t <= 1 */
static inline R
FN(emdi_atan01)(R t)
{
    /* two halvings atan t = 2 atan(t / (1 + sqrt(1 + t^2))): |t| <= 0.199 */
    R u = t / ((R)1 + FN(emdi_sqrt)((R)1 + t * t));
    u = u / ((R)1 + FN(emdi_sqrt)((R)1 + u * u));
    R u2 = u * u, term = u, sum = (R)0;
    for (int k = 1; k <= (EMD_R_IS_F32 ? 9 : 21); k += 2) {
        sum += term / (R)k;
        term *= -u2;
    }
    return (R)4 * sum;
}

static inline R
FN(emdi_atan2)(R y, R x)
{
    static const R pi = (R)3.14159265358979323846, half_pi = (R)1.57079632679489661923;
    R ay = y < (R)0 ? -y : y, ax = x < (R)0 ? -x : x;
    if (ay == (R)0 && ax == (R)0)
        return (R)0;
    R a = ay <= ax ? FN(emdi_atan01)(ay / ax) : half_pi - FN(emdi_atan01)(ax / ay);
    if (x < (R)0)
        a = pi - a;
    return y < (R)0 ? -a : a;
}

#undef MB_MANT
#undef MB_BIAS
#undef MB_EXPMASK
