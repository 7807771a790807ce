/* libemd: options, sizes, status texts, version (real-type independent). */
#include "emd_internal.h"
#include "emd_static_check.h"

#include "emd/emd_version.h"

#if EMDI_SIMD
int
emdi_cpu_avx2(void)
{
    uint32_t a, b, c, d;
    __asm__ __volatile__("cpuid" : "=a"(a), "=b"(b), "=c"(c), "=d"(d) : "a"(0u), "c"(0u));
    if (a < 7u)
        return 0;
    __asm__ __volatile__("cpuid" : "=a"(a), "=b"(b), "=c"(c), "=d"(d) : "a"(1u), "c"(0u));
    if ((c & (1u << 27)) == 0 || (c & (1u << 28)) == 0) /* OSXSAVE, AVX */
        return 0;
    uint32_t lo, hi;
    __asm__ __volatile__("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0u));
    (void)hi;
    if ((lo & 6u) != 6u) /* the OS saves the XMM and the YMM registers */
        return 0;
    __asm__ __volatile__("cpuid" : "=a"(a), "=b"(b), "=c"(c), "=d"(d) : "a"(7u), "c"(0u));
    (void)d;
    if ((b & (1u << 5)) == 0) /* AVX2 */
        return 0;
#if EMDI_AVX512
    /* AVX-512 F (bit 16), DQ (17), BW (30), VL (31), and the OS saves the
     * opmask and the ZMM registers (XCR0 bits 5, 6, 7) */
    if ((b & 0xc0030000u) == 0xc0030000u && (lo & 0xe0u) == 0xe0u)
        return 2;
#endif
    return 1;
}
#endif

EMD_API void
emd_opts_init(emd_opts *o)
{
    if (o == NULL)
        return;
    memset(o, 0, sizeof(*o));
    o->size = (uint32_t)sizeof(*o);
    o->method = EMD_METHOD_EMD;
    o->mean = EMD_MEAN_ENV;
    o->ends = EMD_ENDS_MIRROR_TREND;
    o->mirror_n = 2;
    o->spline = EMD_SPLINE_NOT_A_KNOT;
    o->plateau = EMD_PLATEAU_CENTER;
    o->refine = 1;
    o->stop = EMD_STOP_RILLING;
    o->s_number = 4;
    o->fixed_sifts = 10;
    o->max_sifts = 1000;
    o->max_imfs = 0;
    o->min_seg_halfwaves = 3;
    o->merge = 0;
    o->flags = 0;
    o->rilling_t1 = 0.05;
    o->rilling_t2 = 0.5;
    o->rilling_alpha = 0.05;
    o->sd_tol = 0.2;
    o->rho = 2.5;
    o->gap_factor = 3.0;
    o->fixed_period = 0.0;
    o->rho_merge = 1.5;
    o->residue_tol = 1e-10;
    o->regroup = 1.8;
}

int
emdi_load_sized(void *dst, size_t dst_size, const void *src)
{
    uint32_t sz32;
    if (src == NULL)
        return EMD_EINVAL;
    memcpy(&sz32, src, sizeof sz32);
    size_t sz = sz32;
    if (sz < sizeof(uint32_t))
        return EMD_EINVAL;
    if (sz > dst_size)
        sz = dst_size;
    memcpy(dst, src, sz);
    sz32 = (uint32_t)dst_size;
    memcpy(dst, &sz32, sizeof sz32);
    return EMD_OK;
}

/* ------------------------------------------------------------------------ */
/* binary64 / binary32 on the bit patterns (emd_internal.h)                 */
/* ------------------------------------------------------------------------ */

#define EMDI_D_SIGN ((uint64_t)1 << 63)
#define EMDI_D_EXP  ((uint64_t)0x7FF << 52)
#define EMDI_D_MAN  (((uint64_t)1 << 52) - 1u)

static uint64_t
dbits(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

static double
dfrom(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

static int
dnan(uint64_t u)
{
    return (u & ~EMDI_D_SIGN) > EMDI_D_EXP;
}

/* a key that orders the non-NaN doubles as the reals: -0 and +0 equal */
static int64_t
dkey(uint64_t u)
{
    int64_t m = (int64_t)(u & ~EMDI_D_SIGN);
    return (u & EMDI_D_SIGN) ? -m : m;
}

/* a < b (le = 0) or a <= b (le = 1); one body for both (small code) */
static int
dord(double a, double b, int le)
{
    uint64_t u = dbits(a), v = dbits(b);
    if (dnan(u) || dnan(v))
        return 0;
    int64_t x = dkey(u), y = dkey(v);
    return x < y || (le && x == y);
}

int
emdi_dlt(double a, double b)
{
    return dord(a, b, 0);
}

int
emdi_dle(double a, double b)
{
    return dord(a, b, 1);
}

int
emdi_disfinite(double d)
{
    return (dbits(d) & EMDI_D_EXP) != EMDI_D_EXP;
}

float
emdi_d2f(double d)
{
    uint64_t u = dbits(d);
    uint32_t sign = (uint32_t)(u >> 32) & 0x80000000u, b;
    int ex = (int)((u >> 52) & 0x7FFu);
    uint64_t man = u & EMDI_D_MAN;
    if (ex == 0x7FF) {
        /* infinity, or a NaN: quiet, the top 22 payload bits kept */
        b = man == 0 ? 0x7F800000u : 0x7FC00000u | (uint32_t)(man >> 29);
    } else if (ex == 0) {
        b = 0; /* zero or a double subnormal: below half the least float */
    } else {
        int e = ex - 1023; /* d = m 2^(e - 52) */
        uint64_t m = man | ((uint64_t)1 << 52);
        int sh = e >= -126 ? 29 : -97 - e; /* bits dropped: 24-bit or subnormal result */
        if (e > 127) {
            b = 0x7F800000u;
        } else if (sh > 53) {
            b = 0; /* below half the least subnormal (2^-150) */
        } else {
            uint64_t rest = m & (((uint64_t)1 << sh) - 1u), half = (uint64_t)1 << (sh - 1);
            uint32_t q = (uint32_t)(m >> sh);
            if (rest > half || (rest == half && (q & 1u)))
                q++; /* a carry into the exponent (or to infinity) is right */
            /* normal: q holds the implicit bit, which adds 1 to e + 126 */
            b = e >= -126 ? ((uint32_t)(e + 126) << 23) + q : q;
        }
    }
    b |= sign;
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

/* (double)f for finite f: the biased exponent and the 52-bit fraction */
static uint64_t
f2d_bits(uint32_t b, int scale)
{
    uint64_t sign = (uint64_t)(b >> 31) << 63;
    int ex = (int)((b >> 23) & 0xFFu);
    uint32_t man = b & 0x7FFFFFu;
    if (ex == 0) {
        if (man == 0)
            return sign;
        ex = 1; /* subnormal: man 2^-149; normalise */
        while (!(man & 0x800000u)) {
            man <<= 1;
            ex--;
        }
        man &= 0x7FFFFFu;
    }
    return sign | ((uint64_t)(ex - 127 + 1023 + scale) << 52) | ((uint64_t)man << 29);
}

double
emdi_f2d(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    if ((b & 0x7F800000u) == 0x7F800000u) {
        uint64_t u = ((uint64_t)(b >> 31) << 63) | EMDI_D_EXP | ((uint64_t)(b & 0x7FFFFFu) << 29);
        if (b & 0x7FFFFFu)
            u |= (uint64_t)1 << 51; /* NaN: quiet */
        return dfrom(u);
    }
    return dfrom(f2d_bits(b, 0));
}

double
emdi_f2d_scaled(float f, int e)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    if ((b & 0x7FFFFFFFu) == 0)
        return dfrom((uint64_t)(b >> 31) << 63);
    return dfrom(f2d_bits(b, e));
}

/* EMD_OK, or EMD_ENOTBUILT for valid options that need what this build
 * left out (EMD_WITH_*, emd_internal.h) */
int
emdi_opts_built(const emd_opts *o)
{
    if ((!EMD_WITH_SEGMENTS && o->method == EMD_METHOD_IEMD) ||
        (!EMD_WITH_EFM && o->mean == EMD_MEAN_EFM) ||
        (!EMD_WITH_COUNT_STOPS && (o->stop == EMD_STOP_SD || o->stop == EMD_STOP_SNUMBER)) ||
        (!EMD_WITH_SIMPLE_ENDS && o->ends != EMD_ENDS_MIRROR && o->ends != EMD_ENDS_MIRROR_TREND) ||
        (!EMD_WITH_PYEMD &&
         (o->plateau != EMD_PLATEAU_CENTER || o->spline != EMD_SPLINE_NOT_A_KNOT ||
          (o->flags & EMD_F_SMALL_NATURAL))))
        return EMD_ENOTBUILT;
    return EMD_OK;
}

EMD_API int
emd_opts_preset(emd_opts *o, int32_t preset)
{
    if (o == NULL)
        return EMD_EINVAL;
    emd_opts_init(o);
    if (preset != EMD_PRESET_IEMD) {
        o->regroup = 0.0;
        o->ends = EMD_ENDS_MIRROR;
    }
    switch (preset) {
    case EMD_PRESET_IEMD:
        break;
    case EMD_PRESET_IEMD_EFM:
        o->method = EMD_METHOD_IEMD;
        o->mean = EMD_MEAN_EFM;
        o->merge = 1;
        break;
    case EMD_PRESET_IEMD_ENV:
        o->method = EMD_METHOD_IEMD;
        o->merge = 1;
        break;
    case EMD_PRESET_EMD:
        o->method = EMD_METHOD_EMD;
        o->mean = EMD_MEAN_ENV;
        o->merge = 0;
        break;
    case EMD_PRESET_PYEMD:
        o->method = EMD_METHOD_EMD;
        o->mean = EMD_MEAN_ENV;
        o->merge = 0;
        o->plateau = EMD_PLATEAU_ROUND;
        o->refine = 0;
        o->stop = EMD_STOP_FIXED;
        o->fixed_sifts = 10;
        o->flags = EMD_F_SMALL_NATURAL;
        break;
    case EMD_PRESET_EEMD:
        o->method = EMD_METHOD_EMD;
        o->mean = EMD_MEAN_ENV;
        o->merge = 0;
        o->stop = EMD_STOP_FIXED;
        o->fixed_sifts = 10;
        break;
    default:
        return EMD_EINVAL;
    }
    return emdi_opts_built(o);
}

/* 0 < v <= DBL_MAX; the option checks compare on the bit patterns
 * (emdi_dlt / emdi_dle): no soft-float double on the Cortex-M4F */
static int
finite_pos(double v)
{
    return emdi_dlt(0.0, v) && emdi_dle(v, DBL_MAX);
}

/* lo <= v <= hi (lo < v <= hi when open_lo); false for a NaN */
static int
in_range(double v, double lo, double hi, int open_lo)
{
    return (open_lo ? emdi_dlt(lo, v) : emdi_dle(lo, v)) && emdi_dle(v, hi);
}

EMD_API int
emd_opts_check(const emd_opts *o)
{
    if (o == NULL || o->size < sizeof(uint32_t))
        return EMD_EINVAL;
    emd_opts c;
    return emdi_opts_load(&c, o);
}

int
emdi_opts_load(emd_opts *dst, const emd_opts *src)
{
    emd_opts_init(dst);
    if (emdi_load_sized(dst, sizeof *dst, src) != EMD_OK)
        return EMD_EINVAL;
    const emd_opts *o = dst;
    if (o->method != EMD_METHOD_EMD && o->method != EMD_METHOD_IEMD)
        return EMD_EINVAL;
    if (o->mean != EMD_MEAN_ENV && o->mean != EMD_MEAN_EFM)
        return EMD_EINVAL;
    if (o->ends < EMD_ENDS_MIRROR || o->ends > EMD_ENDS_MIRROR_TREND)
        return EMD_EINVAL;
    if (o->mirror_n < 1 || o->mirror_n > EMDI_MAX_MIRROR)
        return EMD_EINVAL;
    if (o->spline != EMD_SPLINE_NOT_A_KNOT && o->spline != EMD_SPLINE_NATURAL)
        return EMD_EINVAL;
    if (o->plateau < EMD_PLATEAU_CENTER || o->plateau > EMD_PLATEAU_DROP)
        return EMD_EINVAL;
    if (o->refine != 0 && o->refine != 1)
        return EMD_EINVAL;
    if (o->stop < EMD_STOP_RILLING || o->stop > EMD_STOP_FIXED)
        return EMD_EINVAL;
    if (o->max_sifts < 1 || o->s_number < 1 || o->fixed_sifts < 1)
        return EMD_EINVAL;
    if (o->min_seg_halfwaves < 2 || o->merge > 1)
        return EMD_EINVAL;
    if ((o->flags & ~(uint32_t)(EMD_F_STRICT | EMD_F_SMALL_NATURAL | EMD_F_CLASSIC | EMD_F_LEAN)) !=
        0)
        return EMD_EINVAL;
    /* the lean workspace has the classic EMD's envelope mean only */
    if ((o->flags & EMD_F_LEAN) && (o->method != EMD_METHOD_EMD || o->mean != EMD_MEAN_ENV))
        return EMD_EINVAL;
    if (!finite_pos(o->rilling_t1) || !finite_pos(o->rilling_t2) ||
        !in_range(o->rilling_alpha, 0.0, 1.0, 0) || emdi_dlt(o->rilling_t2, o->rilling_t1))
        return EMD_EINVAL;
    if (!finite_pos(o->sd_tol) || !in_range(o->rho, 1.0, 1e6, 1) ||
        !in_range(o->gap_factor, 1.0, 1e6, 0) || !in_range(o->rho_merge, 1.0, 1e6, 0))
        return EMD_EINVAL;
    if (!in_range(o->fixed_period, 0.0, DBL_MAX, 0))
        return EMD_EINVAL;
    /* regroup: 0 (off) or a factor > 1; not with the lean workspace */
    if (!(emdi_dle(o->regroup, 0.0) && emdi_dle(0.0, o->regroup)) &&
        (!in_range(o->regroup, 1.0, 1e6, 1) || (o->flags & EMD_F_LEAN)))
        return EMD_EINVAL;
    if (!(emdi_dle(0.0, o->residue_tol) && emdi_dlt(o->residue_tol, 1.0)))
        return EMD_EINVAL;
    return emdi_opts_built(o);
}

size_t
emdi_align_up(size_t v)
{
    return (v + (size_t)(EMD_ALIGN - 1)) & ~(size_t)(EMD_ALIGN - 1);
}

/* Adds count*elem bytes at *pos (aligned); returns 0 on overflow. */
static int
take(size_t *pos, size_t count, size_t elem, uint64_t *off)
{
    if (count != 0 && elem > (SIZE_MAX - *pos) / count)
        return 0;
    size_t b = count * elem;
    if (b > SIZE_MAX - *pos - EMD_ALIGN)
        return 0;
    if (off != NULL)
        *off = (uint64_t)*pos;
    *pos = emdi_align_up(*pos + b);
    return 1;
}

typedef char emdi_round_fields
    [(offsetof(emd_opts, rho_merge) - offsetof(emd_opts, rilling_t1) == 7u * sizeof(double) &&
      offsetof(emdi_hdr, f_rho_merge) - offsetof(emdi_hdr, f_rilling_t1) == 7u * sizeof(float))
         ? 1
         : -1];

void
emdi_hdr_round(emdi_hdr *h)
{
    /* emdi_d2f = the cast, in integer operations; rilling_t1 .. rho_merge
     * are 8 contiguous fields, in the same order, in both (one loop) */
    h->f_residue_tol = emdi_d2f(h->o.residue_tol);
    for (size_t i = 0; i < 8; i++) {
        double d;
        memcpy(&d, (const unsigned char *)&h->o + offsetof(emd_opts, rilling_t1) + i * sizeof d,
               sizeof d);
        float f = emdi_d2f(d);
        memcpy((unsigned char *)h + offsetof(emdi_hdr, f_rilling_t1) + i * sizeof f, &f, sizeof f);
    }
    h->f_regroup = emdi_d2f(h->o.regroup);
}

/* The offsets of a layout (the emdi_hdr fields of the same names). */
typedef struct lay {
    uint64_t off_r, off_h, off_m, off_a, off_k[5], off_seg, cap_k, cap_seg;
} lay;
/* ... which are contiguous in emdi_hdr, in the same order: one copy
 * (emdi_layout) and one byte comparison (emdi_layout_check) */
#define EMDI_LAY_AT offsetof(emdi_hdr, off_r)
typedef char emdi_lay_is_hdr_range
    [(offsetof(emdi_hdr, cap_seg) + sizeof(uint64_t) - EMDI_LAY_AT == sizeof(lay)) ? 1 : -1];

static size_t
layout(size_t n, const emd_opts *o, size_t elem, lay *h)
{
    memset(h, 0, sizeof *h); /* 0: the arrays a layout has not */
    if (o == NULL || n < EMD_MIN_SAMPLES)
        return 0;
    if (elem == sizeof(float) && n > ((size_t)1 << 24))
        return 0; /* positions must stay exact in float */
    if (n > SIZE_MAX / 64)
        return 0;
    if (o->flags & EMD_F_LEAN) {
        /* lean_tmpl.h: four knot arrays of one envelope (at most n/2 extrema
         * of a kind + the virtual knots of both ends), then 6 K reals for the
         * other kind's extrema near the ends, K = mirror_n + 2 */
        size_t pad = (size_t)o->mirror_n + 2u, cap = n / 2u + 1u + 2u * pad;
        size_t pos = emdi_align_up(sizeof(emdi_hdr));
        if (!take(&pos, 4u * cap + 6u * pad, elem, &h->off_k[0]))
            return 0;
        h->cap_k = cap;
        return pos;
    }
    int need_ma = (o->stop == EMD_STOP_RILLING || o->method == EMD_METHOD_IEMD);
    int nk = (o->mean == EMD_MEAN_EFM) ? 5 : 4;
    size_t cap_k = n + 4u * (size_t)o->mirror_n + 16u;
    cap_k += cap_k & 1u;
    size_t pos = emdi_align_up(sizeof(emdi_hdr));
    int ok = take(&pos, n, elem, &h->off_r) && take(&pos, n, elem, &h->off_h);
    if (ok && need_ma)
        ok = take(&pos, n, elem, &h->off_m) && take(&pos, n, elem, &h->off_a);
    for (int i = 0; ok && i < nk; i++)
        ok = take(&pos, cap_k, elem, &h->off_k[i]);
    if (ok && o->method == EMD_METHOD_IEMD) {
        size_t cs = n / (2u * (size_t)o->min_seg_halfwaves) + 2u;
        ok = take(&pos, 2u * cs, sizeof(uint32_t), &h->off_seg);
        h->cap_seg = cs;
    }
    if (!ok)
        return 0;
    h->cap_k = cap_k;
    return pos;
}

size_t
emdi_layout(size_t n, const emd_opts *o, size_t elem, emdi_hdr *h)
{
    lay l;
    size_t bytes = layout(n, o, elem, &l);
    if (bytes != 0 && h != NULL)
        memcpy((unsigned char *)h + EMDI_LAY_AT, &l, sizeof l);
    return bytes;
}

size_t
emdi_layout_check(const emdi_hdr *h)
{
    lay l;
    size_t bytes = layout((size_t)h->n, &h->o, (size_t)h->elem, &l);
    const unsigned char *a = (const unsigned char *)&l, *b = (const unsigned char *)h + EMDI_LAY_AT;
    unsigned diff = 0;
    for (size_t i = 0; i < sizeof l; i++)
        diff |= (unsigned)(a[i] ^ b[i]);
    return bytes != 0 && bytes == (size_t)h->bytes && diff == 0 ? bytes : 0;
}

EMD_API size_t
emd_max_rows(size_t n, const emd_opts *o)
{
    emd_opts c;
    if (n < EMD_MIN_SAMPLES || emdi_opts_load(&c, o) != EMD_OK)
        return 0;
    if (c.max_imfs > 0)
        return (size_t)c.max_imfs + 1u;
    size_t l = 0;
    while (((size_t)2 << l) <= n)
        l++;
    return 2u * l + 8u;
}

EMD_API const char *
emd_strerror(int status)
{
    switch (status) {
#define EMD_STATUS(name, value, text) \
    case value:                       \
        return text;
#include "errors.def"
#undef EMD_STATUS
    default:
        return "unknown status";
    }
}

EMD_API uint32_t
emd_version_number(void)
{
    return (uint32_t)EMD_VERSION_NUMBER;
}

EMD_API const char *
emd_version_string(void)
{
    return EMD_VERSION_STRING;
}
