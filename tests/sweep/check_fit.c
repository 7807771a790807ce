/* Suite sweep_fit: vtsweep's power-law fit y = c V^b + d (apps/vtsweep/fit.c)
 * and the _km_h unit of the column-name vocabulary.
 *
 * - exact data: c, b, d recovered to 1e-7;
 * - synthetic data with seeded Gaussian noise (GSL mt19937, seed 20261216):
 *   one realisation within 3 standard errors; over 200 realisations the
 *   scatter of c, b, d agrees with the mean reported standard error within
 *   25 %, and the means of b and d are unbiased (within 3 scatter /
 *   sqrt(200)), that of c within 10 %;
 * - the seed's own five peaks (150..350 km/h): the curve through them
 *   within 0.5 %, and c, b, d against the seed's published 4-digit values;
 * - errors: fewer than 4 distinct abscissae, x <= 0, non-finite y.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "../support/trun.h"
#include "colname.h"
#include "fit.h"

#define C0    5.771e-5
#define B0    2.048
#define D0    0.07163
#define NV    21   /* V = 150, 160, ..., 350 km/h */
#define SIGMA 0.05 /* m/s^2 */

static int
verbose(void)
{
    const char *v = getenv("VTC_TEST_VERBOSE");
    return v != NULL && *v != '\0' && strcmp(v, "0") != 0;
}

static void
speeds(double *v)
{
    for (int i = 0; i < NV; i++)
        v[i] = 150.0 + 10.0 * i;
}

START_TEST(exact_data)
{
    double v[NV], y[NV];
    vts_fit f;
    char msg[200];
    speeds(v);
    for (int i = 0; i < NV; i++)
        y[i] = C0 * pow(v[i], B0) + D0;
    ck_assert_int_eq(vts_fit_power(v, y, NV, &f, msg, sizeof msg), VTS_FIT_OK);
    ck_assert_double_eq_tol(f.c / C0, 1.0, 1e-7);
    ck_assert_double_eq_tol(f.b, B0, 1e-7);
    ck_assert_double_eq_tol(f.d, D0, 1e-7);
    ck_assert(f.rms_resid < 1e-9);
    ck_assert_double_eq_tol(f.r2, 1.0, 1e-12);
    ck_assert_uint_eq(f.n, NV);
}
END_TEST

static void
noisy(gsl_rng *r, const double *v, double *y)
{
    for (int i = 0; i < NV; i++)
        y[i] = C0 * pow(v[i], B0) + D0 + gsl_ran_gaussian(r, SIGMA);
}

START_TEST(noise_one)
{
    double v[NV], y[NV];
    vts_fit f;
    char msg[200];
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 20261216);
    speeds(v);
    noisy(r, v, y);
    ck_assert_int_eq(vts_fit_power(v, y, NV, &f, msg, sizeof msg), VTS_FIT_OK);
    if (verbose())
        printf("one realisation: c %.5g +- %.2g, b %.5g +- %.2g, d %.5g +- %.2g, rms %.3g\n", f.c,
               f.c_se, f.b, f.b_se, f.d, f.d_se, f.rms_resid);
    ck_assert(fabs(f.c - C0) < 3.0 * f.c_se);
    ck_assert(fabs(f.b - B0) < 3.0 * f.b_se);
    ck_assert(fabs(f.d - D0) < 3.0 * f.d_se);
    /* the residuals are the noise: rms within 40 % of sigma sqrt((n-3)/n) */
    ck_assert(fabs(f.rms_resid / (SIGMA * sqrt((NV - 3.0) / NV)) - 1.0) < 0.4);
    gsl_rng_free(r);
}
END_TEST

START_TEST(noise_scatter)
{
    enum { R = 200 };
    double v[NV], y[NV], sb[3] = {0, 0, 0}, sb2[3] = {0, 0, 0}, se[3] = {0, 0, 0};
    const double truth[3] = {C0, B0, D0};
    const char *name[3] = {"c", "b", "d"};
    vts_fit f;
    char msg[200];
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 20261216);
    speeds(v);
    for (int k = 0; k < R; k++) {
        noisy(r, v, y);
        ck_assert_int_eq(vts_fit_power(v, y, NV, &f, msg, sizeof msg), VTS_FIT_OK);
        double p[3] = {f.c, f.b, f.d}, s[3] = {f.c_se, f.b_se, f.d_se};
        for (int j = 0; j < 3; j++) {
            sb[j] += p[j];
            sb2[j] += p[j] * p[j];
            se[j] += s[j];
        }
    }
    for (int j = 0; j < 3; j++) {
        double mean = sb[j] / R, sd = sqrt((sb2[j] - R * mean * mean) / (R - 1)), mse = se[j] / R;
        if (verbose())
            printf("%s: mean %.6g (true %.6g), scatter %.4g, mean reported se %.4g, ratio %.3f\n",
                   name[j], mean, truth[j], sd, mse, sd / mse);
        ck_assert_msg(fabs(sd / mse - 1.0) < 0.25, "%s: scatter %g, reported se %g", name[j], sd,
                      mse);
        /* b and d are unbiased; c = C xs^-b is not (the b-c correlation
         * skews it: +5 % at this noise), so only within 10 % */
        if (j == 0)
            ck_assert_msg(fabs(mean / truth[j] - 1.0) < 0.10, "c: mean %g, true %g", mean,
                          truth[j]);
        else
            ck_assert_msg(fabs(mean - truth[j]) < 3.0 * sd / sqrt(R), "%s: mean %g, true %g",
                          name[j], mean, truth[j]);
    }
    gsl_rng_free(r);
}
END_TEST

/* The seed's peaks and its published fits */
START_TEST(seed_peaks)
{
    static const double v[5] = {150, 200, 250, 300, 350};
    static const double y[2][5] = {{1.7146, 3.0499, 4.7692, 6.8719, 9.4209},
                                   {3.0892, 5.4995, 8.6082, 12.4192, 17.0286}};
    static const double pub[2][3] = {{5.771e-5, 2.048, 0.07163}, {1.025e-4, 2.051, 0.1248}};
    for (int k = 0; k < 2; k++) {
        vts_fit f;
        char msg[200];
        double worst = 0.0;
        ck_assert_int_eq(vts_fit_power(v, y[k], 5, &f, msg, sizeof msg), VTS_FIT_OK);
        for (int i = 0; i < 5; i++) {
            double e = fabs(vts_fit_eval(&f, v[i]) / y[k][i] - 1.0);
            worst = e > worst ? e : worst;
        }
        if (verbose())
            printf("%s: c %.6g (seed %.4g), b %.6g (%.4g), d %.6g (%.4g); worst point %.3f %%\n",
                   k == 0 ? "single" : "bi", f.c, pub[k][0], f.b, pub[k][1], f.d, pub[k][2],
                   100.0 * worst);
        ck_assert(worst < 0.005);
        /* the published values have 4 significant digits */
        ck_assert_double_eq_tol(f.c / pub[k][0], 1.0, 1e-3);
        ck_assert_double_eq_tol(f.b, pub[k][1], 1e-3);
        ck_assert_double_eq_tol(f.d, pub[k][2], 1e-4);
    }
}
END_TEST

START_TEST(errors)
{
    double v[5] = {150, 200, 250, 250, 150}, y[5] = {1, 2, 3, 3, 1};
    vts_fit f;
    char msg[200];
    ck_assert_int_eq(vts_fit_power(v, y, 5, &f, msg, sizeof msg), VTS_FIT_EFEW);
    ck_assert(strstr(msg, "3 distinct") != NULL);
    ck_assert_int_eq(vts_fit_power(v, y, 0, &f, msg, sizeof msg), VTS_FIT_EFEW);
    v[3] = 300.0;
    v[4] = 0.0;
    ck_assert_int_eq(vts_fit_power(v, y, 5, &f, msg, sizeof msg), VTS_FIT_EDOMAIN);
    v[4] = 350.0;
    y[2] = NAN;
    ck_assert_int_eq(vts_fit_power(v, y, 5, &f, msg, sizeof msg), VTS_FIT_EDOMAIN);
    y[2] = 3.0;
    ck_assert_int_eq(vts_fit_power(v, y, 5, &f, msg, sizeof msg), VTS_FIT_OK);
}
END_TEST

/* _km_h joins the vocabulary; the longest-suffix rule still reads the old
 * names as before */
START_TEST(unit_km_h)
{
    static const struct {
        const char *name, *unit;
        size_t base;
    } cases[] = {{"V_km_h", "km_h", 1},
                 {"a_w1_m_s2", "m_s2", 4},
                 {"x_m", "m", 1},
                 {"v_m_s", "m_s", 1},
                 {"F_wr1_N", "N", 5},
                 {"k_N_m", "N_m", 1},
                 {"zc_freq_1_m", "1_m", 7},
                 {"energy_pct_1", "1", 10},
                 {"t_s", "s", 1},
                 {"z0_w1_m", "m", 5},
                 {"km_h", "", 4},
                 {"speed_h", "", 7},
                 {"a_w1_max_m_s2", "m_s2", 8},
                 {"b_1", "1", 1}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const char *u;
        size_t b = app_colname_split(cases[i].name, &u);
        ck_assert_msg(strcmp(u, cases[i].unit) == 0 && b == cases[i].base, "%s: '%s' %zu",
                      cases[i].name, u, b);
    }
}
END_TEST

static Suite *
suite(void)
{
    Suite *s = suite_create("sweep_fit");
    TCase *a = tcase_create("core");
    TCase *e = tcase_create("errors");
    tcase_set_timeout(a, 120);
    tcase_add_test(a, exact_data);
    tcase_add_test(a, noise_one);
    tcase_add_test(a, noise_scatter);
    tcase_add_test(a, seed_peaks);
    tcase_add_test(a, unit_km_h);
    tcase_add_test(e, errors);
    suite_add_tcase(s, a);
    suite_add_tcase(s, e);
    return s;
}

int
main(void)
{
    return ts_run_suite(suite());
}
