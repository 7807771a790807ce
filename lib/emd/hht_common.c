/* libemd Hilbert spectral analysis: options.  Freestanding. */
#include "emd_internal.h"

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

EMD_API int
emd_hht_opts_check(const emd_hht_opts *h)
{
    (void)h;
    return EMD_EINVAL; /* not implemented yet */
}
