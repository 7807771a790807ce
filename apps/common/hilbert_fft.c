/* hilbert_fft: FFT analytic signal (GSL) and the marginal spectrum; see hilbert_fft.h. */
#include "hilbert_fft.h"

#include <emd/emd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846264338327950288;
static const double two_pi = 6.28318530717958647692528676655900577;

/* ---------------------------------------------------------------------- */
/* DFT of any length: GSL's mixed-radix FFT when the prime factors of n are
 * small, otherwise Bluestein's chirp-z transform over a power-of-two FFT
 * (GSL's mixed-radix code is O(n p) for a prime factor p: O(n^2) for a
 * prime n). */

enum { SMALL_PRIME = 32 };

struct dft {
    size_t n;
    gsl_fft_complex_wavetable *wt; /* mixed radix */
    gsl_fft_complex_workspace *ws;
    size_t l;      /* Bluestein: the power-of-two length >= 2 n - 1 */
    double *chirp; /* exp(-i pi j^2 / n), j < n, interleaved */
    double *bf;    /* FFT of the conjugate chirp, wrapped, length l */
    double *a;     /* scratch, length l */
};

static size_t
largest_prime_factor(size_t n)
{
    size_t p = 1, f;
    while (n % 2 == 0) {
        p = 2;
        n /= 2;
    }
    for (f = 3; f <= n / f; f += 2) {
        while (n % f == 0) {
            p = f;
            n /= f;
        }
    }
    return n > 1 ? n : p;
}

static void
dft_free(struct dft *d)
{
    gsl_fft_complex_workspace_free(d->ws);
    gsl_fft_complex_wavetable_free(d->wt);
    free(d->chirp);
    free(d->bf);
    free(d->a);
}

/* 0, APP_HOST_ENOMEM or APP_HOST_EFFT; *d is always safe to dft_free(). */
static int
dft_init(struct dft *d, size_t n)
{
    size_t j, l = 1;
    memset(d, 0, sizeof *d);
    d->n = n;
    if (largest_prime_factor(n) <= SMALL_PRIME) {
        d->wt = gsl_fft_complex_wavetable_alloc(n);
        d->ws = gsl_fft_complex_workspace_alloc(n);
        return d->wt != NULL && d->ws != NULL ? 0 : APP_HOST_ENOMEM;
    }
    while (l < 2 * n - 1) {
        if (l > ((size_t)-1) / 4 / sizeof(double))
            return APP_HOST_ENOMEM;
        l *= 2;
    }
    d->l = l;
    d->chirp = malloc(2 * n * sizeof(double));
    d->bf = calloc(2 * l, sizeof(double));
    d->a = malloc(2 * l * sizeof(double));
    if (d->chirp == NULL || d->bf == NULL || d->a == NULL)
        return APP_HOST_ENOMEM;
    for (j = 0; j < n; j++) {
        /* j^2 mod 2n keeps the angle exact for large j */
        uint64_t q = ((uint64_t)j * (uint64_t)j) % (2u * (uint64_t)n);
        double ang = pi * (double)q / (double)n;
        d->chirp[2 * j] = cos(ang);
        d->chirp[2 * j + 1] = -sin(ang);
    }
    d->bf[0] = 1.0;
    for (j = 1; j < n; j++) {
        d->bf[2 * j] = d->bf[2 * (l - j)] = d->chirp[2 * j];
        d->bf[2 * j + 1] = d->bf[2 * (l - j) + 1] = -d->chirp[2 * j + 1];
    }
    return gsl_fft_complex_radix2_forward(d->bf, 1, l) == GSL_SUCCESS ? 0 : APP_HOST_EFFT;
}

/* In place: the forward DFT (inverse = 0) or the inverse DFT with the 1/n
 * normalisation (inverse = 1) of z[n] (interleaved complex). */
static int
dft_run(struct dft *d, double *z, int inverse)
{
    size_t n = d->n, l = d->l, j;
    double *a = d->a;
    if (d->wt != NULL) {
        int rc = inverse ? gsl_fft_complex_inverse(z, 1, n, d->wt, d->ws)
                         : gsl_fft_complex_forward(z, 1, n, d->wt, d->ws);
        return rc == GSL_SUCCESS ? 0 : APP_HOST_EFFT;
    }
    /* the inverse DFT is conj(DFT(conj z)) / n */
    for (j = 0; j < n; j++) {
        double zr = z[2 * j], zi = inverse ? -z[2 * j + 1] : z[2 * j + 1];
        double cr = d->chirp[2 * j], ci = d->chirp[2 * j + 1];
        a[2 * j] = zr * cr - zi * ci;
        a[2 * j + 1] = zr * ci + zi * cr;
    }
    memset(a + 2 * n, 0, 2 * (l - n) * sizeof *a);
    if (gsl_fft_complex_radix2_forward(a, 1, l) != GSL_SUCCESS)
        return APP_HOST_EFFT;
    for (j = 0; j < l; j++) {
        double ar = a[2 * j], ai = a[2 * j + 1], br = d->bf[2 * j], bi = d->bf[2 * j + 1];
        a[2 * j] = ar * br - ai * bi;
        a[2 * j + 1] = ar * bi + ai * br;
    }
    if (gsl_fft_complex_radix2_inverse(a, 1, l) != GSL_SUCCESS)
        return APP_HOST_EFFT;
    for (j = 0; j < n; j++) {
        double ar = a[2 * j], ai = a[2 * j + 1];
        double cr = d->chirp[2 * j], ci = d->chirp[2 * j + 1];
        double xr = ar * cr - ai * ci, xi = ar * ci + ai * cr;
        if (inverse) {
            z[2 * j] = xr / (double)n;
            z[2 * j + 1] = -xi / (double)n;
        } else {
            z[2 * j] = xr;
            z[2 * j + 1] = xi;
        }
    }
    return 0;
}

int
app_hilbert_fft_f64(const double *c, size_t n, double dx, double *amp, double *freq, double *phase)
{
    struct dft d;
    gsl_error_handler_t *old;
    double *z, prev = 0.0, acc = 0.0;
    size_t i;
    int rc;

    if (c == NULL || n < 2 || !(dx > 0.0) || !isfinite(dx))
        return EMD_EINVAL;
    for (i = 0; i < n; i++)
        if (!isfinite(c[i]))
            return EMD_ENONFINITE;
    if (n > ((size_t)-1) / (2 * sizeof *z))
        return APP_HOST_ENOMEM;
    z = malloc(2 * n * sizeof *z);
    if (z == NULL)
        return APP_HOST_ENOMEM;
    for (i = 0; i < n; i++) {
        z[2 * i] = c[i];
        z[2 * i + 1] = 0.0;
    }

    old = gsl_set_error_handler_off();
    rc = dft_init(&d, n);
    if (rc == 0)
        rc = dft_run(&d, z, 0);
    if (rc != 0)
        goto out;
    /* one-sided spectrum: DC (and Nyquist for even n) once, positive
     * frequencies twice, negative ones zero */
    for (i = 1; i < n; i++) {
        double g = (2 * i < n) ? 2.0 : (2 * i == n) ? 1.0 : 0.0;
        z[2 * i] *= g;
        z[2 * i + 1] *= g;
    }
    if ((rc = dft_run(&d, z, 1)) != 0)
        goto out;

    for (i = 0; i < n; i++) {
        double re = z[2 * i], im = z[2 * i + 1];
        double p = atan2(im, re);
        if (amp != NULL)
            amp[i] = hypot(re, im);
        if (i > 0) {
            double dp = p - prev;
            /* bring the step into (-pi, pi] */
            dp -= two_pi * ceil((dp - pi) / two_pi);
            acc += dp;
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
    dft_free(&d);
    gsl_set_error_handler(old);
    free(z);
    return rc;
}

double
app_marginal_nyquist(double dx)
{
    return 0.5 / dx;
}

double
app_marginal_bin_centre(size_t b, size_t bins, double dx)
{
    return ((double)b + 0.5) * app_marginal_nyquist(dx) / (double)bins;
}

int
app_marginal_f64(const double *amp, const double *freq, size_t n_imf, size_t n, size_t ld,
                 double dx, size_t bins, double *h, double *dropped)
{
    double fn, lost = 0.0;
    size_t k, i, b;

    if (amp == NULL || freq == NULL || h == NULL || bins == 0 || ld < n || !(dx > 0.0) ||
        !isfinite(dx))
        return EMD_EINVAL;
    fn = app_marginal_nyquist(dx);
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
