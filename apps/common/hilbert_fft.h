/*
 * hilbert_fft -- instantaneous amplitude, phase and frequency of an IMF by the
 * FFT analytic signal (GSL mixed-radix complex FFT, any n), and the Hilbert
 * marginal spectrum.  Host code for the programs (not libemd, which has the
 * allocation-free NHT + direct quadrature, emd_hht_f64(), for firmware).
 *
 * Analytic signal: Z = FFT(c); Z[0] (DC) and, for even n, Z[n/2] (Nyquist)
 * are kept once, Z[k] for 0 < k < n/2 doubled, the negative frequencies set
 * to 0; z = IFFT(Z) = c + i H(c) (the real part is c to rounding).
 *   amplitude  a = |z|
 *   phase      phi = atan2(Im z, Re z), unwrapped (steps brought into (-pi, pi])
 *   frequency  f = (d phi / dx) / (2 pi), central differences
 *              (phi[i+1] - phi[i-1]) / (2 dx) inside, one-sided differences at
 *              the two end samples; in cycles per axis unit (1/m for a
 *              distance axis, Hz for a time axis).
 *
 * End behaviour: the FFT treats the record as one period of a periodic
 * signal.  Unless the record holds a whole number of cycles, the jump from the
 * last sample back to the first acts like a step: the amplitude and the
 * frequency are distorted near both ends and the distortion decays over one
 * to two periods of the component (measured in tests/host/check_host.c and
 * quoted in iemd(1)).  A whole number of cycles gives no end effect.
 *
 * Cost: O(n log n) for any n.  GSL's mixed-radix FFT when no prime factor of
 * n exceeds 32 (2 n doubles and GSL's wavetable of heap memory), otherwise
 * Bluestein's chirp-z transform over GSL's radix-2 FFT of length L, the power
 * of two >= 2 n - 1 (2 n + 4 L more doubles): GSL's mixed-radix code alone
 * is O(n p) for a prime factor p, O(n^2) for a prime n.
 *
 * GSL's error handler (abort by default) is switched off during a call and
 * restored after it; a call is therefore not safe against another thread
 * changing GSL's handler at the same time.
 */
#ifndef APP_HILBERT_FFT_H
#define APP_HILBERT_FFT_H

#include <stddef.h>

#include "ens_host.h" /* APP_HOST_ENOMEM */

/** Amplitude, frequency and unwrapped phase of c[n] (n >= 2), sample spacing
 *  dx > 0 (finite).  Any output may be NULL.  0 = OK, EMD_EINVAL (c NULL,
 *  n < 2, bad dx), EMD_ENONFINITE (c holds NaN or infinity), APP_HOST_ENOMEM,
 *  APP_HOST_EFFT (GSL failed). */
int app_hilbert_fft_f64(const double *c, size_t n, double dx, double *amp, double *freq,
                        double *phase);

/** The Nyquist frequency 1 / (2 dx). */
double app_marginal_nyquist(double dx);

/** Centre of bin b of B bins spanning [0, 1 / (2 dx)]: (b + 0.5) fN / B. */
double app_marginal_bin_centre(size_t b, size_t bins, double dx);

/** Hilbert marginal spectrum h(f) = integral of a(t) delta(f - f(t)) dt of
 *  n_imf components: amp and freq are n_imf rows of n samples, leading
 *  dimension ld >= n.  Bin b of h[bins] (zeroed first) collects a_k[i] dx of
 *  every sample whose frequency lies in [b fN / B, (b + 1) fN / B), the last
 *  bin also f = fN exactly; samples with f < 0 or f > fN (possible near the
 *  ends) are left out and their a dx added to *dropped (if not NULL).  The
 *  bins therefore sum to the integral of the amplitude over the record,
 *  n dx per unit amplitude, less *dropped.  0 = OK, EMD_EINVAL. */
int app_marginal_f64(const double *amp, const double *freq, size_t n_imf, size_t n, size_t ld,
                     double dx, size_t bins, double *h, double *dropped);

#endif /* APP_HILBERT_FFT_H */
