/* libemd Hilbert spectral analysis (NHT + direct quadrature) and IMF
 * metrics in the real type R: included by emd_f32.c / emd_f64.c. */
#ifndef FN
#error "hht_tmpl.h is included by emd_f32.c / emd_f64.c only"
#endif

EMD_API size_t
FN(emd_hht_workspace_size)(size_t n)
{
    (void)n;
    return 0;
}

EMD_API int
FN(emd_hht)(const emd_hht_opts *h, void *mem, size_t bytes, const R *c, size_t n, R *amp, R *freq,
            R *phase)
{
    (void)h;
    (void)mem;
    (void)bytes;
    (void)c;
    (void)n;
    (void)amp;
    (void)freq;
    (void)phase;
    return EMD_EINVAL;
}

EMD_API int
FN(emd_energy)(const R *rows, size_t n_rows, size_t n, size_t ld, double *pct)
{
    (void)rows;
    (void)n_rows;
    (void)n;
    (void)ld;
    (void)pct;
    return EMD_EINVAL;
}

EMD_API int
FN(emd_orthogonality)(const R *rows, size_t n_rows, size_t n, size_t ld, double *io)
{
    (void)rows;
    (void)n_rows;
    (void)n;
    (void)ld;
    (void)io;
    return EMD_EINVAL;
}

EMD_API int
FN(emd_end_effect)(const R *c, size_t n, double ratio[2])
{
    (void)c;
    (void)n;
    (void)ratio;
    return EMD_EINVAL;
}
