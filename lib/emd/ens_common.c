/* libemd ensembles: options (EEMD, CEEMDAN).  Freestanding. */
#include "emd_internal.h"

EMD_API void
emd_ens_opts_init(emd_ens_opts *e)
{
    if (e == NULL)
        return;
    memset(e, 0, sizeof *e);
    e->size = (uint32_t)sizeof *e;
    e->method = EMD_ENS_EEMD;
    e->members = 100;
    e->rows = 0;
    e->seed = 0;
    e->noise = 0.2;
}

EMD_API int
emd_ens_opts_check(const emd_ens_opts *e)
{
    (void)e;
    return EMD_EINVAL; /* not implemented yet */
}

EMD_API size_t
emd_ens_rows(size_t n, const emd_ens_opts *e)
{
    (void)n;
    (void)e;
    return 0;
}
