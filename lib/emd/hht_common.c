/* libemd Hilbert spectral analysis: options.  Freestanding. */
#include "emd_internal.h"

/* Shared with hht_tmpl.h (declared there too; not exported: hidden
 * visibility).  Copies the caller's options over the defaults, honouring
 * src->size (append-only struct), and validates them. */

EMD_API void
emd_hht_opts_init(emd_hht_opts *h)
{
    if (h == NULL)
        return;
    memset(h, 0, sizeof *h);
    h->size = (uint32_t)sizeof *h;
    h->method = EMD_HHT_NHT_DQ;
    h->max_norm = 10;
    h->dx = 1.0;
}

/* upper bound of max_norm: every pass is O(n); the normalisation converges
 * in 1-4 passes on IMFs (docs/libemd.md) */
#define EMDI_HHT_MAX_NORM 1000u

int
emdi_hht_opts_load(emd_hht_opts *dst, const emd_hht_opts *src)
{
    emd_hht_opts_init(dst);
    if (emdi_load_sized(dst, sizeof *dst, src) != EMD_OK)
        return EMD_EINVAL;
    if (dst->method != EMD_HHT_NHT_DQ)
        return EMD_EINVAL;
    if (dst->max_norm < 1u || dst->max_norm > EMDI_HHT_MAX_NORM)
        return EMD_EINVAL;
    if (dst->reserved != 0u) /* kept for a later option */
        return EMD_EINVAL;
    if (!(emdi_dlt(0.0, dst->dx) && emdi_dle(dst->dx, DBL_MAX))) /* bit patterns */
        return EMD_EINVAL;
    return EMD_OK;
}

float
emdi_hht_dx_f32(const emd_hht_opts *o)
{
    return emdi_d2f(o->dx); /* = (float)o->dx, integer operations */
}

EMD_API int
emd_hht_opts_check(const emd_hht_opts *h)
{
    emd_hht_opts c;
    return emdi_hht_opts_load(&c, h);
}
