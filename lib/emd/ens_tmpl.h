/* libemd ensembles (EEMD, CEEMDAN) in the real type R: included by
 * emd_f32.c / emd_f64.c after emd_tmpl.h and emd_math_tmpl.h. */
#ifndef FN
#error "ens_tmpl.h is included by emd_f32.c / emd_f64.c only"
#endif

EMD_API size_t
FN(emd_ens_workspace_size)(size_t n, const emd_opts *o, const emd_ens_opts *e)
{
    (void)n;
    (void)o;
    (void)e;
    return 0;
}

EMD_API int
FN(emd_ens_init)(EST **st, void *mem, size_t bytes, size_t n, const emd_opts *o, const emd_ens_opts *e)
{
    (void)st;
    (void)mem;
    (void)bytes;
    (void)n;
    (void)o;
    (void)e;
    return EMD_EINVAL;
}

EMD_API int
FN(emd_ens_decompose)(EST *st, const R *x, R *rows, size_t ld, size_t *n_rows)
{
    (void)st;
    (void)x;
    (void)rows;
    (void)ld;
    (void)n_rows;
    return EMD_EINVAL;
}

EMD_API int
FN(emd_eemd_member)(EST *st, const R *x, uint32_t member, R *rows, size_t ld)
{
    (void)st;
    (void)x;
    (void)member;
    (void)rows;
    (void)ld;
    return EMD_EINVAL;
}

EMD_API int
FN(emd_ceemdan_member)(EST *st, const R *r, uint32_t stage, uint32_t member, R *d)
{
    (void)st;
    (void)r;
    (void)stage;
    (void)member;
    (void)d;
    return EMD_EINVAL;
}

EMD_API int
FN(emd_ceemdan_more)(const EST *st, const R *x, const R *r)
{
    (void)st;
    (void)x;
    (void)r;
    return EMD_EINVAL;
}

EMD_API void
FN(emd_noise)(uint64_t seed, uint32_t member, R *w, size_t n)
{
    (void)seed;
    (void)member;
    for (size_t i = 0; i < n; i++)
        w[i] = (R)0;
}
