/*
 * butter -- zero-phase Butterworth low-pass filter for the programs (iemd
 * --lowpass): 4th order (two biquads from the bilinear transform with the
 * cut-off pre-warped), run forward and backward, so the magnitude response
 * is 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^8) and the phase is zero.
 * The ends are extended by odd reflection (2 x[0] - x[k]) over `pad`
 * samples to damp the start-up transients.  Not installed.
 */
#ifndef APP_BUTTER_H
#define APP_BUTTER_H

#include <stddef.h>

/** Samples of odd-reflection padding used for n samples at fc/fs = r. */
size_t app_butter_pad(size_t n, double r);

/** Doubles of work space needed for n samples at fc/fs = r. */
size_t app_butter_work(size_t n, double r);

/** Filter x[0..n-1] in place; r = fc / fs with 0 < r < 0.5, n >= 2; work
 *  holds app_butter_work(n, r) doubles.  0, or -1 for bad arguments. */
int app_butter_lowpass(double *x, size_t n, double r, double *work);

/** The magnitude response of app_butter_lowpass() at f/fs = q (for tests). */
double app_butter_gain(double q, double r);

#endif /* APP_BUTTER_H */
