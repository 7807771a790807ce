/* libemd: options, sizes, status texts, version (real-type independent). */
#include "emd_internal.h"

#include "emd/emd_version.h"

EMD_API void
emd_opts_init(emd_opts *o)
{
    if (o == NULL)
        return;
    memset(o, 0, sizeof(*o));
    o->size = (uint32_t)sizeof(*o);
    o->method = EMD_METHOD_IEMD;
    o->mean = EMD_MEAN_EFM;
    o->ends = EMD_ENDS_MIRROR;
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
    o->merge = 1;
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

EMD_API int
emd_opts_preset(emd_opts *o, int32_t preset)
{
    if (o == NULL)
        return EMD_EINVAL;
    emd_opts_init(o);
    switch (preset) {
    case EMD_PRESET_IEMD_EFM:
        return EMD_OK;
    case EMD_PRESET_IEMD_ENV:
        o->mean = EMD_MEAN_ENV;
        return EMD_OK;
    case EMD_PRESET_EMD:
        o->method = EMD_METHOD_EMD;
        o->mean = EMD_MEAN_ENV;
        o->merge = 0;
        return EMD_OK;
    case EMD_PRESET_PYEMD:
        o->method = EMD_METHOD_EMD;
        o->mean = EMD_MEAN_ENV;
        o->merge = 0;
        o->plateau = EMD_PLATEAU_ROUND;
        o->refine = 0;
        o->stop = EMD_STOP_FIXED;
        o->fixed_sifts = 10;
        o->flags = EMD_F_SMALL_NATURAL;
        return EMD_OK;
    case EMD_PRESET_EEMD:
        o->method = EMD_METHOD_EMD;
        o->mean = EMD_MEAN_ENV;
        o->merge = 0;
        o->stop = EMD_STOP_FIXED;
        o->fixed_sifts = 10;
        return EMD_OK;
    default:
        return EMD_EINVAL;
    }
}

static int
finite_pos(double v)
{
    return v > 0.0 && v <= DBL_MAX;
}

EMD_API int
emd_opts_check(const emd_opts *o)
{
    if (o == NULL || o->size < sizeof(uint32_t))
        return EMD_EINVAL;
    emd_opts c;
    if (emdi_opts_load(&c, o) != EMD_OK)
        return EMD_EINVAL;
    return EMD_OK;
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
    if (o->ends < EMD_ENDS_MIRROR || o->ends > EMD_ENDS_NONE)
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
    if ((o->flags & ~(uint32_t)(EMD_F_STRICT | EMD_F_SMALL_NATURAL | EMD_F_CLASSIC)) != 0)
        return EMD_EINVAL;
    if (!finite_pos(o->rilling_t1) || !finite_pos(o->rilling_t2) ||
        !(o->rilling_alpha >= 0.0 && o->rilling_alpha <= 1.0) || o->rilling_t2 < o->rilling_t1)
        return EMD_EINVAL;
    if (!finite_pos(o->sd_tol) || !(o->rho > 1.0 && o->rho <= 1e6) ||
        !(o->gap_factor >= 1.0 && o->gap_factor <= 1e6) ||
        !(o->rho_merge >= 1.0 && o->rho_merge <= 1e6))
        return EMD_EINVAL;
    if (!(o->fixed_period >= 0.0 && o->fixed_period <= DBL_MAX))
        return EMD_EINVAL;
    if (!(o->residue_tol >= 0.0 && o->residue_tol < 1.0))
        return EMD_EINVAL;
    return EMD_OK;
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

void
emdi_hdr_round(emdi_hdr *h)
{
    h->f_residue_tol = (float)h->o.residue_tol;
    h->f_rilling_t1 = (float)h->o.rilling_t1;
    h->f_rilling_t2 = (float)h->o.rilling_t2;
    h->f_rilling_alpha = (float)h->o.rilling_alpha;
    h->f_sd_tol = (float)h->o.sd_tol;
    h->f_rho = (float)h->o.rho;
    h->f_gap_factor = (float)h->o.gap_factor;
    h->f_fixed_period = (float)h->o.fixed_period;
    h->f_rho_merge = (float)h->o.rho_merge;
}

/* The offsets of a layout (the emdi_hdr fields of the same names). */
typedef struct lay {
    uint64_t off_r, off_h, off_m, off_a, off_k[5], off_seg, cap_k, cap_seg;
} lay;

static size_t
layout(size_t n, const emd_opts *o, size_t elem, lay *h)
{
    if (o == NULL || n < EMD_MIN_SAMPLES)
        return 0;
    if (elem == sizeof(float) && n > ((size_t)1 << 24))
        return 0; /* positions must stay exact in float */
    if (n > SIZE_MAX / 64)
        return 0;
    int need_ma = (o->stop == EMD_STOP_RILLING || o->method == EMD_METHOD_IEMD);
    int nk = (o->mean == EMD_MEAN_EFM) ? 5 : 4;
    size_t cap_k = n + 4u * (size_t)o->mirror_n + 16u;
    cap_k += cap_k & 1u;
    size_t pos = emdi_align_up(sizeof(emdi_hdr));
    int ok = take(&pos, n, elem, &h->off_r) && take(&pos, n, elem, &h->off_h);
    h->off_m = h->off_a = 0;
    if (ok && need_ma)
        ok = take(&pos, n, elem, &h->off_m) && take(&pos, n, elem, &h->off_a);
    for (int i = 0; i < 5; i++)
        h->off_k[i] = 0;
    for (int i = 0; ok && i < nk; i++)
        ok = take(&pos, cap_k, elem, &h->off_k[i]);
    h->off_seg = 0;
    h->cap_seg = 0;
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
    if (bytes != 0 && h != NULL) {
        h->off_r = l.off_r;
        h->off_h = l.off_h;
        h->off_m = l.off_m;
        h->off_a = l.off_a;
        for (int i = 0; i < 5; i++)
            h->off_k[i] = l.off_k[i];
        h->off_seg = l.off_seg;
        h->cap_k = l.cap_k;
        h->cap_seg = l.cap_seg;
    }
    return bytes;
}

size_t
emdi_layout_check(const emdi_hdr *h)
{
    lay l;
    size_t bytes = layout((size_t)h->n, &h->o, (size_t)h->elem, &l);
    int same = bytes != 0 && bytes == (size_t)h->bytes && l.off_r == h->off_r &&
               l.off_h == h->off_h && l.off_m == h->off_m && l.off_a == h->off_a &&
               l.off_seg == h->off_seg && l.cap_k == h->cap_k && l.cap_seg == h->cap_seg;
    for (int i = 0; same && i < 5; i++)
        same = l.off_k[i] == h->off_k[i];
    return same ? bytes : 0;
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
