/* butter -- zero-phase 4th-order Butterworth low-pass (see butter.h). */
#include "butter.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

size_t
app_butter_pad(size_t n, double r)
{
    /* ten periods of the cut-off frequency, at most the record */
    double p = ceil(10.0 / r);
    size_t pad = p < (double)n ? (size_t)p : n;
    return pad > n - 1 ? n - 1 : pad;
}

size_t
app_butter_work(size_t n, double r)
{
    return n + 2 * app_butter_pad(n, r);
}

/* One biquad (RBJ low-pass form = bilinear transform of the analog section
 * with quality q, cut-off pre-warped), direct form II transposed, zero
 * initial state. */
static void
biquad(double *y, size_t m, double r, double q)
{
    double w0 = 2.0 * M_PI * r, c = cos(w0), al = sin(w0) / (2.0 * q);
    double a0 = 1.0 + al;
    double b0 = (1.0 - c) / 2.0 / a0, b1 = (1.0 - c) / a0, b2 = b0;
    double a1 = -2.0 * c / a0, a2 = (1.0 - al) / a0;
    double s1 = 0.0, s2 = 0.0;
    for (size_t i = 0; i < m; i++) {
        double in = y[i], out = b0 * in + s1;
        s1 = b1 * in - a1 * out + s2;
        s2 = b2 * in - a2 * out;
        y[i] = out;
    }
}

static void
reverse(double *y, size_t m)
{
    for (size_t i = 0, j = m - 1; i < j; i++, j--) {
        double t = y[i];
        y[i] = y[j];
        y[j] = t;
    }
}

int
app_butter_lowpass(double *x, size_t n, double r, double *work)
{
    /* the two sections of the 4th-order Butterworth: Q = 1 / (2 cos(theta_k)),
     * theta_k = pi/8, 3 pi/8 */
    const double q1 = 1.0 / (2.0 * cos(M_PI / 8.0)), q2 = 1.0 / (2.0 * cos(3.0 * M_PI / 8.0));
    if (!x || !work || n < 2 || !(r > 0.0 && r < 0.5))
        return -1;
    size_t pad = app_butter_pad(n, r), m = n + 2 * pad;
    for (size_t i = 0; i < pad; i++) {
        work[pad - 1 - i] = 2.0 * x[0] - x[i + 1];
        work[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
    }
    memcpy(work + pad, x, n * sizeof *x);
    for (int pass = 0; pass < 2; pass++) {
        /* start each pass from the padded value's steady state: subtract it,
         * filter, add it back (a low-pass has unit gain at DC) */
        double y0 = work[0];
        for (size_t i = 0; i < m; i++)
            work[i] -= y0;
        biquad(work, m, r, q1);
        biquad(work, m, r, q2);
        for (size_t i = 0; i < m; i++)
            work[i] += y0;
        reverse(work, m);
    }
    memcpy(x, work + pad, n * sizeof *x);
    return 0;
}

double
app_butter_gain(double q, double r)
{
    double u = tan(M_PI * q) / tan(M_PI * r), u2 = u * u, u4 = u2 * u2;
    return 1.0 / (1.0 + u4 * u4);
}
