/* hilbert_fft: FFT analytic signal (GSL) and the marginal spectrum; see hilbert_fft.h. */
#include "hilbert_fft.h"

#include <emd/emd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_complex.h>
#include <math.h>
#include <stdlib.h>

static const double pi = 3.14159265358979323846264338327950288;
static const double two_pi = 6.28318530717958647692528676655900577;

int vtc_hilbert_fft_f64(const double *c, size_t n, double dx, double *amp, double *freq,
                        double *phase)
{
    gsl_fft_complex_wavetable *wt = NULL;
    gsl_fft_complex_workspace *ws = NULL;
    gsl_error_handler_t *old;
    double *z, prev = 0.0, acc = 0.0;
    size_t i;
    int rc = 0;

    if (c == NULL || n < 2 || !(dx > 0.0) || !isfinite(dx))
        return EMD_EINVAL;
    for (i = 0; i < n; i++)
        if (!isfinite(c[i]))
            return EMD_ENONFINITE;
    if (n > ((size_t)-1) / (2 * sizeof *z))
        return VTC_HOST_ENOMEM;
    z = malloc(2 * n * sizeof *z);
    if (z == NULL)
        return VTC_HOST_ENOMEM;
    for (i = 0; i < n; i++) {
        z[2 * i] = c[i];
        z[2 * i + 1] = 0.0;
    }

    old = gsl_set_error_handler_off();
    wt = gsl_fft_complex_wavetable_alloc(n);
    ws = gsl_fft_complex_workspace_alloc(n);
    if (wt == NULL || ws == NULL) {
        rc = VTC_HOST_ENOMEM;
        goto out;
    }
    if (gsl_fft_complex_forward(z, 1, n, wt, ws) != GSL_SUCCESS) {
        rc = VTC_HOST_EFFT;
        goto out;
    }
    /* one-sided spectrum: DC (and Nyquist for even n) once, positive
     * frequencies twice, negative ones zero */
    for (i = 1; i < n; i++) {
        double g = (2 * i < n) ? 2.0 : (2 * i == n) ? 1.0 : 0.0;
        z[2 * i] *= g;
        z[2 * i + 1] *= g;
    }
    if (gsl_fft_complex_inverse(z, 1, n, wt, ws) != GSL_SUCCESS) {
        rc = VTC_HOST_EFFT;
        goto out;
    }

    for (i = 0; i < n; i++) {
        double re = z[2 * i], im = z[2 * i + 1];
        double p = atan2(im, re);
        if (amp != NULL)
            amp[i] = hypot(re, im);
        if (i > 0) {
            double d = p - prev;
            /* bring the step into (-pi, pi] */
            d -= two_pi * ceil((d - pi) / two_pi);
            acc += d;
        } else {
            acc = p;
        }
        prev = p;
        z[2 * i] = acc; /* the unwrapped phase, kept for the frequency */
    }
    if (phase != NULL)
        for (i = 0; i < n; i++)
            phase[i] = z[2 * i];
    if (freq != NULL) {
        freq[0] = (z[2] - z[0]) / (two_pi * dx);
        for (i = 1; i + 1 < n; i++)
            freq[i] = (z[2 * (i + 1)] - z[2 * (i - 1)]) / (2.0 * two_pi * dx);
        freq[n - 1] = (z[2 * (n - 1)] - z[2 * (n - 2)]) / (two_pi * dx);
    }
out:
    gsl_fft_complex_workspace_free(ws);
    gsl_fft_complex_wavetable_free(wt);
    gsl_set_error_handler(old);
    free(z);
    return rc;
}

double vtc_marginal_nyquist(double dx)
{
    return 0.5 / dx;
}

double vtc_marginal_bin_centre(size_t b, size_t bins, double dx)
{
    return ((double)b + 0.5) * vtc_marginal_nyquist(dx) / (double)bins;
}

int vtc_marginal_f64(const double *amp, const double *freq, size_t n_imf, size_t n, size_t ld,
                     double dx, size_t bins, double *h, double *dropped)
{
    double fn, lost = 0.0;
    size_t k, i, b;

    if (amp == NULL || freq == NULL || h == NULL || bins == 0 || ld < n || !(dx > 0.0) ||
        !isfinite(dx))
        return EMD_EINVAL;
    fn = vtc_marginal_nyquist(dx);
    for (b = 0; b < bins; b++)
        h[b] = 0.0;
    for (k = 0; k < n_imf; k++) {
        const double *a = amp + k * ld, *f = freq + k * ld;
        for (i = 0; i < n; i++) {
            double w = a[i] * dx, pos;
            if (!(f[i] >= 0.0 && f[i] <= fn)) {
                lost += w;
                continue;
            }
            pos = f[i] / fn * (double)bins;
            b = pos >= (double)bins ? bins - 1 : (size_t)pos;
            h[b] += w;
        }
    }
    if (dropped != NULL)
        *dropped = lost;
    return EMD_OK;
}
