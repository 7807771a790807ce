/* libvtc: the per-step loops' fast paths against their references, bit
 * for bit (unit; also under valgrind).
 *   - vtci_model_kc_fast (the support loop split so that it vectorises)
 *     against the single loop it replaced, kept here as ref_kc_fast;
 *   - whole runs of Zhai's method with the AVX2 copies of the loops
 *     (vtci_simd.h, m->simd = 1) and the baseline ones (0) against the
 *     state and probes of the tree before the fast paths, bit for bit (a
 *     hash; where the processor has no AVX2 only the baseline copy runs,
 *     and the test says so);
 *   - the four wheels' Hertz forces together (vtci_hertz_series_n, and its
 *     AVX2 lanes vtci_hertz_series4_avx2, also in pieces with any number
 *     of steps) against one wheel at a time (vtci_hertz_series);
 *   - the four wheels' load points together (vtci_rail_load_points: the
 *     shapes and the Timoshenko compliance, AVX2 and baseline) against
 *     vtci_rail_shape and vtci_rail_local one at a time;
 *   - the divergence check (vtci_sim_check, which may leave out the
 *     track's terms of its sum) against the whole sum's finiteness, around
 *     its overflow.
 * The models: the default (Euler, lumped mass, 2 per bay), the consistent
 * mass, the Timoshenko rail with 3 per bay, support defects and a flat, a
 * fixed ballast end, 4 per bay, a short section, Zhai's psi != phi. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vtc/vtc.h"
#include "vtci_assemble.h"
#include "vtci_contact.h"
#include "vtci_model.h"
#include "vtci_dynamics.h"
#include "vtci_rail.h"
#include "vtci_sim.h"
#include "vtci_simd.h"

/* The stencil part of vtci_model_kc_fast before the split, verbatim: the
 * interior rail rows, then one loop over the supports with its branch,
 * then the CSR rows. */
static void
ref_kc_fast(const vtc_model *m, const double *x, const double *v, double *r)
{
    const vtc_params *p = &m->p;
    double h = m->h, c = p->rail_EI_N_m2 / (h * h * h);
    double k24 = 24.0 * c, k12 = 12.0 * c, k6h = 6.0 * h * c, k8h2 = 8.0 * h * h * c,
           k2h2 = 2.0 * h * h * c;
    if (p->rail_beam == VTC_BEAM_TIMOSHENKO) {
        double ph = m->phi, ct = c / (1.0 + ph);
        k24 = 24.0 * ct;
        k12 = 12.0 * ct;
        k6h = 6.0 * h * ct;
        k8h2 = (8.0 + 2.0 * ph) * h * h * ct;
        k2h2 = (2.0 - ph) * h * h * ct;
    }
    size_t J = m->nj;
    for (size_t j = 2; j + 2 <= J; j++) {
        const double *w = x + 2 * j - 1;
        r[2 * j - 1] = -(k24 * w[0] - k12 * (w[-2] + w[2]) + k6h * (w[3] - w[-1]));
        r[2 * j] = -(k6h * (w[-2] - w[2]) + k8h2 * w[1] + k2h2 * (w[-1] + w[3]));
    }
    double Kp = p->pad_stiffness_N_m, Cp = p->pad_damping_N_s_m;
    double Kb = m->Kb, Cb = p->ballast_damping_N_s_m, Kf = m->Kf, Cf = p->subgrade_damping_N_s_m;
    double Kw = p->ballast_shear_stiffness_N_m, Cw = p->ballast_shear_damping_N_s_m;
    size_t ns = m->ns, e = (size_t)m->e;
    const double *zs = x + m->is, *vs = v + m->is, *zb = x + m->ib, *vb = v + m->ib;
    double *rs = r + m->is, *rb = r + m->ib;
    double endz = p->ballast_end == VTC_BALLAST_END_FIXED ? 2.0 : 1.0;
    for (size_t i = 0; i < ns; i++) {
        size_t wi = 2 * (i + 1) * e - 1;
        double fp = Kp * (x[wi] - zs[i]) + Cp * (v[wi] - vs[i]);
        double fb = Kb * (zs[i] - zb[i]) + Cb * (vs[i] - vb[i]);
        r[wi] -= fp;
        rs[i] = fp - fb;
        double zn, vn, dg;
        if (i > 0 && i + 1 < ns) {
            zn = zb[i - 1] + zb[i + 1];
            vn = vb[i - 1] + vb[i + 1];
            dg = 2.0;
        } else {
            zn = (i > 0 ? zb[i - 1] : 0.0) + (i + 1 < ns ? zb[i + 1] : 0.0);
            vn = (i > 0 ? vb[i - 1] : 0.0) + (i + 1 < ns ? vb[i + 1] : 0.0);
            dg = ns == 1 ? 2.0 * (endz - 1.0) : endz;
        }
        rb[i] = fb - Kf * zb[i] - Cf * vb[i] - Kw * (dg * zb[i] - zn) - Cw * (dg * vb[i] - vn);
    }
    const size_t *ptr = m->kc_ptr, *rows = m->gen_rows;
    const int32_t *col = m->kc_col;
    const double *kk = m->kc_k, *cc = m->kc_c, *fg = m->fg;
    for (size_t t = 0; t < m->ngen; t++) {
        size_t i = rows[t];
        double sum = 0.0;
        for (size_t q = ptr[i]; q < ptr[i + 1]; q++)
            sum += kk[q] * x[col[q]] + cc[q] * v[col[q]];
        r[i] = fg[i] - sum;
    }
}

enum { NCASE = 8 };

/* case k: the parameters and the excitation; 0 on success */
static int
make_case(int k, vtc_model **out)
{
    vtc_params p;
    vtc_params_init(&p);
    p.speed_m_s = 350.0 / 3.6;
    p.run_length_m = 30.0;
    /* the rail of today's default set explicitly, so that the hashes below
     * stay those of these models when the defaults change */
    p.rail_model = VTC_RAIL_ELEMENT;
    p.rail_beam = VTC_BEAM_EULER;
    p.rail_elements_per_bay = 2;
    p.rail_lumped_mass = 1;
    if (k == 1)
        p.rail_lumped_mass = 0;
    if (k == 2 || k == 3) {
        p.rail_beam = VTC_BEAM_TIMOSHENKO;
        p.rail_elements_per_bay = 3;
    }
    if (k == 4)
        p.ballast_end = VTC_BALLAST_END_FIXED;
    if (k == 5)
        p.rail_elements_per_bay = 4;
    if (k == 6)
        p.rail_margin_m = 5.0; /* the shortest margins */
    if (k == 7) {
        p.zhai_psi = 0.5; /* the predictor's general form (psi != phi) */
        p.zhai_phi = 0.6;
    }
    vtc_model *m;
    if (vtc_model_create(&m, &p)) {
        fprintf(stderr, "check_kern: case %d: %s\n", k, vtc_model_errmsg(m));
        return 1;
    }
    if (vtc_model_add_harmonic(m, 10.0, 0.005, 2.0, HUGE_VAL, 0.0))
        return 1;
    if (k == 3 || k == 4) {
        if (vtc_model_add_void(m, 12.0, 2, -1.0) || vtc_model_add_fastener(m, 15.0, 0.3) ||
            vtc_model_add_void(m, 20.0, 1, 1e-4) ||
            vtc_model_add_flat(m, 2, 0.05, 0.0, VTC_FLAT_FRESH, 1.0)) {
            fprintf(stderr, "check_kern: case %d: %s\n", k, vtc_model_errmsg(m));
            return 1;
        }
    }
    *out = m;
    return 0;
}

/* ---- the split support loop against the single one ---- */
START_TEST(kc_fast_matches_single_loop)
{
    for (int k = 0; k < NCASE; k++) {
        vtc_model *m;
        ck_assert_int_eq(make_case(k, &m), 0);
        ck_assert(m->structured);
        size_t n = m->n;
        double *x = malloc(n * sizeof *x), *v = malloc(n * sizeof *v);
        double *r1 = malloc(n * sizeof *r1), *r2 = malloc(n * sizeof *r2);
        ck_assert(x && v && r1 && r2);
        srand(17u + (unsigned)k);
        for (int rep = 0; rep < 6; rep++) {
            for (size_t i = 0; i < n; i++) {
                /* signed values over 12 decades, some exact zeros */
                double u = (double)rand() / RAND_MAX, w = (double)rand() / RAND_MAX;
                x[i] = (u < 0.05) ? 0.0 : (w - 0.5) * pow(10.0, -12.0 * u);
                v[i] = (w < 0.05) ? -0.0 : (u - 0.5) * pow(10.0, -10.0 * w);
            }
            for (int simd = 0; simd <= VTCI_SIMD; simd++) {
                if (simd && !vtci_simd_avx2())
                    continue;
                m->simd = simd;
                memset(r1, 0x5a, n * sizeof *r1);
                memset(r2, 0x5a, n * sizeof *r2);
                ref_kc_fast(m, x, v, r1);
                vtci_model_kc_fast(m, x, v, r2);
                ck_assert_msg(memcmp(r1, r2, n * sizeof *r1) == 0,
                              "case %d, simd %d: the split loop's bits differ", k, simd);
            }
        }
        free(x);
        free(v);
        free(r1);
        free(r2);
        vtc_model_free(m);
    }
}
END_TEST

/* ---- AVX2 and baseline copies: whole runs, against the tree before ---- */
/* FNV-1a of the state (x, v, a) and the 31 probes after 1500 steps of each
 * case, written by the same runs linked against libvtc as it was before
 * the fast paths (commit cc111e9; x86-64, gcc 12, glibc 2.36: the
 * harmonic's cos and the static solve are the platform's, as in the CLI
 * goldens) */
static const uint64_t before[NCASE] = {
    0x8054c6a89fc024a4ull, 0xaaba8b6e54f16f10ull, 0xef226fab2f60f2faull, 0xef8f50ea3bd10db9ull,
    0x7ed64b2c4ffc9c59ull, 0x1b45b67daad39bbcull, 0xe19c76d8de06c4b6ull, 0xad23613432c62572ull};

static uint64_t
fnv(const void *p, size_t n, uint64_t h)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++) {
        h ^= c[i];
        h *= 1099511628211ull;
    }
    return h;
}

START_TEST(simd_runs_bit_identical)
{
    int avx2 = vtci_simd_avx2();
    if (!avx2)
        printf("check_kern: no AVX2 on this processor (or VTCI_NO_SIMD): the baseline copy "
               "only\n");
    for (int k = 0; k < NCASE; k++) {
        for (int simd = 0; simd <= avx2; simd++) {
            vtc_model *m;
            vtc_sim *s;
            ck_assert_int_eq(make_case(k, &m), 0);
            m->simd = simd;
            ck_assert_int_eq(vtc_sim_create(&s, m), VTC_OK);
            size_t n = m->n;
            double *st = malloc(3 * n * sizeof(double)), row[64];
            ck_assert(st);
            double dt = vtc_sim_dt(s);
            /* 0.075 s: 12 section shifts, the defects and the flat */
            ck_assert_int_eq(vtc_sim_advance(s, 1500 * dt), VTC_OK);
            ck_assert_int_eq(vtc_sim_state(s, st, st + n, st + 2 * n, n), VTC_OK);
            ck_assert_int_eq(vtc_sim_probes(s, row, 64), VTC_OK);
            ck_assert(fabs(row[19]) > 1e4); /* the contact force of wheel 1 */
            uint64_t h = fnv(row, 31 * sizeof(double),
                             fnv(st, 3 * n * sizeof(double), 14695981039346656037ull));
            ck_assert_msg(h == before[k],
                          "case %d, simd %d: state hash 0x%016llx, before the fast paths 0x%016llx",
                          k, simd, (unsigned long long)h, (unsigned long long)before[k]);
            free(st);
            vtc_sim_free(s);
            vtc_model_free(m);
        }
    }
}
END_TEST

/* ---- the wheels' Newton iterations interleaved ---- */
START_TEST(hertz_series_n_matches_one_by_one)
{
    double G = 4.57e-8 * pow(0.43, -0.149);
    srand(5u);
    long newton = 0;
    for (int rep = 0; rep < 5000; rep++) {
        double d[4], g[4], P[4];
        for (int j = 0; j < 4; j++) {
            double u = (double)rand() / RAND_MAX, w = (double)rand() / RAND_MAX;
            /* gaps from -0.1 to 2 mm, some 0; compliances 0 or 1e-12 .. 1e-8 m/N */
            d[j] = (u < 0.05) ? 0.0 : -1e-4 + 2.1e-3 * u;
            g[j] = (w < 0.25) ? 0.0 : pow(10.0, -12.0 + 4.0 * w);
            newton += d[j] > 0.0 && g[j] > 0.0;
        }
        size_t n = 1 + (size_t)(rep % 4);
        vtci_hertz_series_n(n, d, G, g, P);
        for (size_t j = 0; j < n; j++) {
            double k, ref = vtci_hertz_series(d[j], G, g[j], &k);
            ck_assert_msg(memcmp(&ref, &P[j], sizeof ref) == 0,
                          "d = %.17g, g = %.17g: %.17g, one by one %.17g", d[j], g[j], P[j], ref);
        }
#if VTCI_SIMD
        if (vtci_simd_avx2()) {
            /* the four lanes of AVX2 vectors */
            double P4[4], P5[4];
            vtci_hertz_series4_avx2(d, G, g, P4);
            /* in pieces: 0 to 70 steps before the finish */
            vtci_hertz4 hz;
            vtci_hertz4_start_avx2(&hz, d, G, g);
            for (int it = 0; it < rep % 71; it++)
                vtci_hertz4_step_avx2(&hz);
            vtci_hertz4_finish_avx2(&hz, P5);
            for (size_t j = 0; j < 4; j++) {
                double k, ref = vtci_hertz_series(d[j], G, g[j], &k);
                ck_assert_msg(memcmp(&ref, &P4[j], sizeof ref) == 0 &&
                                  memcmp(&ref, &P5[j], sizeof ref) == 0,
                              "AVX2: d = %.17g, g = %.17g: %.17g (%.17g after %d steps), one by "
                              "one %.17g",
                              d[j], g[j], P4[j], P5[j], rep % 71, ref);
            }
        }
#endif
    }
    ck_assert(newton > 10000); /* most of them through the Newton iterations */
}
END_TEST

/* ---- the four wheels' load points together ---- */
START_TEST(load_points_match_one_by_one)
{
    /* the Timoshenko rail (case 2) and the Euler rail (case 0) */
    for (int k = 0; k <= 2; k += 2) {
        vtc_model *m;
        ck_assert_int_eq(make_case(k, &m), 0);
        double L = (double)m->nj * m->h;
        srand(29u + (unsigned)k);
        for (int simd = 0; simd <= VTCI_SIMD; simd++) {
            if (simd && !vtci_simd_avx2())
                continue;
            m->simd = simd;
            for (int rep = 0; rep < 2000; rep++) {
                double xi[4], w[4][4], g[4];
                int64_t ix[4][4];
                size_t c[4];
                for (int j = 0; j < 4; j++) {
                    double u = (double)rand() / RAND_MAX;
                    /* anywhere on the section and a little beyond, some on
                     * the nodes and next to them */
                    xi[j] = -0.1 + (L + 0.2) * u;
                    if (rep % 7 == 1)
                        xi[j] = m->h * (double)(rand() % (int)m->nj);
                    if (rep % 7 == 2)
                        xi[j] = m->h * ((double)(rand() % (int)m->nj) + 1e-10);
                }
                vtci_rail_load_points(m, xi, ix, w, c, g);
                for (int j = 0; j < 4; j++) {
                    int64_t ir[4];
                    double wr[4];
                    size_t cr = vtci_rail_shape(m, xi[j], ir, wr, NULL);
                    double gr = vtci_rail_local(m, xi[j]);
                    ck_assert_uint_eq(c[j], cr);
                    ck_assert_msg(memcmp(ix[j], ir, cr * sizeof *ir) == 0 &&
                                      memcmp(w[j], wr, cr * sizeof *wr) == 0 &&
                                      memcmp(&g[j], &gr, sizeof gr) == 0,
                                  "case %d, simd %d, xi = %.17g: the shape or compliance differs",
                                  k, simd, xi[j]);
                }
            }
        }
        vtc_model_free(m);
    }
}
END_TEST

/* ---- the divergence check's shortcut for the track's terms ---- */
START_TEST(check_finite_as_the_full_sum)
{
    vtc_model *m;
    vtc_sim *s;
    ck_assert_int_eq(make_case(2, &m), 0);
    ck_assert_int_eq(vtc_sim_create(&s, m), VTC_OK);
    size_t n = m->n;
    double *x0 = malloc(n * sizeof *x0), *a0 = malloc(n * sizeof *a0);
    ck_assert(x0 && a0);
    memcpy(x0, s->x, n * sizeof *x0);
    memcpy(a0, s->a, n * sizeof *a0);
    /* values for one track unknown, one vehicle unknown (below runaway_m
     * unless huge) and a contact force, around the overflow of the sum */
    const double big[] = {0.0,   1e-3,  1e150,   1e153,    1.3e154,   1.34e154, 1.35e154,
                          1e160, 1e300, 1.7e308, INFINITY, -INFINITY, NAN};
    size_t nb = sizeof big / sizeof big[0];
    for (size_t q = 0; q < nb * nb * nb; q++) {
        double vt = big[q % nb], vv = big[(q / nb) % nb], vp = big[q / (nb * nb)];
        memcpy(s->x, x0, n * sizeof *x0);
        memcpy(s->a, a0, n * sizeof *a0);
        s->x[7] = vt;
        s->a[m->iv - 1] = vt;
        s->x[m->iv + 1] = vv > 1e100 ? vv : 0.0;
        s->P[2] = vp;
        s->zr[1] = -vp;
        for (int full = 0; full <= 1; full++) {
            s->step = full ? 64 : 65;
            /* the sum as it was: every term in its order */
            double sum = 0.0;
            for (size_t i = full ? 0 : m->iv; i < n; i++)
                sum += s->x[i] * s->x[i] + s->a[i] * s->a[i] * 1e-12;
            for (int j = 0; j < 4; j++)
                sum += s->zr[j] + s->P[j];
            int rc = vtci_sim_check(s);
            int nf = rc == VTC_EDIVERGED && strstr(s->msg, "not finite") != NULL;
            ck_assert_msg(nf == !isfinite(sum), "track %g, vehicle %g, P %g, full %d: %s", vt, vv,
                          vp, full, rc ? s->msg : "ok");
        }
    }
    memcpy(s->x, x0, n * sizeof *x0);
    memcpy(s->a, a0, n * sizeof *a0);
    free(x0);
    free(a0);
    vtc_sim_free(s);
    vtc_model_free(m);
}
END_TEST

static Suite *
suite(void)
{
    Suite *s = suite_create("vtc_kern");
    TCase *tc = tcase_create("kern");
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, kc_fast_matches_single_loop);
    tcase_add_test(tc, simd_runs_bit_identical);
    tcase_add_test(tc, hertz_series_n_matches_one_by_one);
    tcase_add_test(tc, load_points_match_one_by_one);
    tcase_add_test(tc, check_finite_as_the_full_sum);
    suite_add_tcase(s, tc);
    return s;
}

int
main(void)
{
    SRunner *sr = srunner_create(suite());
    srunner_run_all(sr, CK_NORMAL);
    int nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf ? EXIT_FAILURE : EXIT_SUCCESS;
}
