/* libemd ensembles: options (EEMD, CEEMDAN).  Freestanding. */
#include "emd_internal.h"

/* members <= 2^31: the noise counter (member << 32 | pair) * 2 + b of
 * emd_noise_*() is injective only for member < 2^31 (ens_tmpl.h) */
#define EMDI_ENS_MAX_MEMBERS 0x80000000u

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

/* The caller's options over the defaults, honouring e->size (append-only:
 * fields beyond it keep their defaults), then validated.  Also used by the
 * real-type templates (declared there). */
int emdi_ens_opts_load(emd_ens_opts *dst, const emd_ens_opts *src);

int
emdi_ens_opts_load(emd_ens_opts *dst, const emd_ens_opts *src)
{
    emd_ens_opts_init(dst);
    if (emdi_load_sized(dst, sizeof *dst, src) != EMD_OK)
        return EMD_EINVAL;
    if (dst->method != EMD_ENS_EEMD && dst->method != EMD_ENS_CEEMDAN)
        return EMD_EINVAL;
    if (dst->members < 1 || dst->members > EMDI_ENS_MAX_MEMBERS)
        return EMD_EINVAL;
    if (dst->rows == 1)
        return EMD_EINVAL;
    /* 0 <= noise <= DBL_MAX on the bit patterns (NaN fails too): no
     * soft-float double on the Cortex-M4F */
    if (!(emdi_dle(0.0, dst->noise) && emdi_dle(dst->noise, DBL_MAX)))
        return EMD_EINVAL;
    return EMD_OK;
}

EMD_API int
emd_ens_opts_check(const emd_ens_opts *e)
{
    emd_ens_opts c;
    return emdi_ens_opts_load(&c, e) == EMD_OK ? EMD_OK : EMD_EINVAL;
}

EMD_API size_t
emd_ens_rows(size_t n, const emd_ens_opts *e)
{
    emd_ens_opts c;
    if (n < EMD_MIN_SAMPLES || emdi_ens_opts_load(&c, e) != EMD_OK)
        return 0;
    if (c.rows != 0)
        return (size_t)c.rows;
    size_t l = 0; /* floor(log2 n) >= 2 */
    while ((n >> (l + 1)) != 0)
        l++;
    return l;
}
