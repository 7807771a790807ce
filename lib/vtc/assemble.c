/* libvtc: assembly of M, C, K of the track and the vehicle,
 * the CSR of K and C on their union pattern, and the restoring forces by
 * that CSR or by the stencils of the uniform track. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_assemble.h"
#include "vtci_csc.h"
#include "vtci_model.h"
#include "vtci_rail.h"
#include "vtci_simd.h"

static const double pi = 3.14159265358979323846264338327950288;

/* ---- assembly ---- */
typedef struct asm3 {
    vtci_trip K, C, M;
} asm3;

static int
add2(vtci_trip *t, int64_t a, int64_t b, double k)
{
    /* k (e_a - e_b)(e_a - e_b)^T, b may be -1 (ground) */
    int rc = vtci_trip_add(t, a, a, k);
    if (b >= 0) {
        rc |= vtci_trip_add(t, b, b, k);
        rc |= vtci_trip_add(t, a, b, -k);
        rc |= vtci_trip_add(t, b, a, -k);
    }
    return rc ? VTC_ENOMEM : VTC_OK;
}

/* spring between linear combinations: k (c.x)(c.x)^T */
static int
addvec(vtci_trip *t, const int64_t *ix, const double *c, int n, double k)
{
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++)
            if (vtci_trip_add(t, ix[a], ix[b], k * c[a] * c[b]))
                return VTC_ENOMEM;
    return VTC_OK;
}

static int
assemble(vtc_model *m)
{
    const vtc_params *p = &m->p;
    asm3 A;
    memset(&A, 0, sizeof A);
    int rc = VTC_OK;
    size_t n = m->n;
    double drop = 0.0;

    /* rail */
    if (m->rail == VTC_RAIL_ELEMENT) {
        double ke[4][4], me[4][4], ml[4];
        vtci_rail_element(p, m->h, ke, me, ml);
        for (size_t k = 0; k < m->nj && !rc; k++) {
            int64_t g[4] = {vtci_rail_w(m, k), vtci_rail_theta(m, k), vtci_rail_w(m, k + 1),
                            vtci_rail_theta(m, k + 1)};
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++) {
                    if (g[a] < 0 || g[b] < 0)
                        continue;
                    rc |= vtci_trip_add(&A.K, g[a], g[b], ke[a][b]);
                    if (!p->rail_lumped_mass)
                        rc |= vtci_trip_add(&A.M, g[a], g[b], me[a][b]);
                }
            if (p->rail_lumped_mass)
                for (int a = 0; a < 4; a++) {
                    if (g[a] >= 0)
                        rc |= vtci_trip_add(&A.M, g[a], g[a], ml[a]);
                }
        }
        /* pads at the sleeper nodes i e, i = 1..nb-1 */
        for (size_t i = 0; i < m->ns && !rc; i++) {
            int64_t r = vtci_rail_w(m, (i + 1) * (size_t)m->e), s = (int64_t)(m->is + i);
            rc |= add2(&A.K, r, s, p->pad_stiffness_N_m);
            rc |= add2(&A.C, r, s, p->pad_damping_N_s_m);
        }
    } else {
        double mr = p->rail_mass_kg_m, L = m->L, c = sqrt(2.0 / (mr * L));
        for (int32_t k = 0; k < m->nm && !rc; k++) {
            double kp = (k + 1) * pi / L;
            rc |= vtci_trip_add(&A.M, k, k, 1.0);
            rc |= vtci_trip_add(&A.K, k, k, p->rail_EI_N_m2 / mr * kp * kp * kp * kp);
        }
        int64_t *ix = malloc(((size_t)m->nm + 1) * sizeof *ix);
        double *phi = malloc(((size_t)m->nm + 1) * sizeof *phi);
        /* Phi_s^T Phi_s (docs/vtc-model.md §8.4): with modes <= supports it is
         * diagonal (the sines at the bays' midpoints are orthogonal, a DST-II
         * basis), so only the diagonal is summed (ns nm operations, not ns nm^2:
         * 3 517 supports and modes took 29 s); more modes than supports
         * alias, and the whole matrix is summed */
        int diag = m->nm <= (int32_t)m->ns;
        size_t ndk = diag ? (size_t)m->nm : (size_t)m->nm * (size_t)m->nm;
        double *dk = calloc(ndk, sizeof *dk);
        if (!ix || !phi || !dk)
            rc = VTC_ENOMEM;
        for (size_t i = 0; i < m->ns && !rc; i++) {
            double xi = ((double)i + 0.5) * p->sleeper_spacing_m;
            vtci_rail_shape(m, xi, ix, phi, NULL);
            int64_t s = (int64_t)(m->is + i);
            size_t nm = (size_t)m->nm;
            if (diag)
                for (size_t a = 0; a < nm; a++)
                    dk[a] += phi[a] * phi[a];
            else
                for (size_t a = 0; a < nm; a++)
                    for (size_t b = 0; b < nm; b++)
                        dk[a * nm + b] += phi[a] * phi[b];
            for (size_t a = 0; a < nm && !rc; a++) {
                rc |= vtci_trip_add(&A.K, (int64_t)a, s, -p->pad_stiffness_N_m * phi[a]);
                rc |= vtci_trip_add(&A.K, s, (int64_t)a, -p->pad_stiffness_N_m * phi[a]);
                rc |= vtci_trip_add(&A.C, (int64_t)a, s, -p->pad_damping_N_s_m * phi[a]);
                rc |= vtci_trip_add(&A.C, s, (int64_t)a, -p->pad_damping_N_s_m * phi[a]);
            }
            rc |= vtci_trip_add(&A.K, s, s, p->pad_stiffness_N_m);
            rc |= vtci_trip_add(&A.C, s, s, p->pad_damping_N_s_m);
        }
        /* the dense sum's rounding residue in the zero entries is dropped (up to
         * 1 500 supports it stays below 1.5e-13 of the scale) */
        double scale = c * c * (double)m->ns;
        for (size_t a = 0; a < (size_t)m->nm && !rc; a++)
            for (size_t b = diag ? a : 0; b < (diag ? a + 1 : (size_t)m->nm) && !rc; b++) {
                double v = dk[diag ? a : a * (size_t)m->nm + b];
                if (fabs(v) <= 1e-12 * scale)
                    continue;
                rc |= vtci_trip_add(&A.K, (int64_t)a, (int64_t)b, p->pad_stiffness_N_m * v);
                rc |= vtci_trip_add(&A.C, (int64_t)a, (int64_t)b, p->pad_damping_N_s_m * v);
            }
        free(ix);
        free(phi);
        free(dk);
        (void)drop;
    }

    /* sleepers and ballast */
    for (size_t i = 0; i < m->ns && !rc; i++) {
        int64_t s = (int64_t)(m->is + i), b = (int64_t)(m->ib + i);
        rc |= vtci_trip_add(&A.M, s, s, p->sleeper_mass_kg);
        rc |= vtci_trip_add(&A.M, b, b, m->Mb);
        rc |= add2(&A.K, s, b, m->Kb);
        rc |= add2(&A.C, s, b, p->ballast_damping_N_s_m);
        rc |= add2(&A.K, b, -1, m->Kf);
        rc |= add2(&A.C, b, -1, p->subgrade_damping_N_s_m);
        if (i + 1 < m->ns) {
            rc |= add2(&A.K, b, b + 1, p->ballast_shear_stiffness_N_m);
            rc |= add2(&A.C, b, b + 1, p->ballast_shear_damping_N_s_m);
        }
        if (p->ballast_end == VTC_BALLAST_END_FIXED && (i == 0 || i + 1 == m->ns)) {
            int ends = (m->ns == 1) ? 2 : 1;
            rc |= vtci_trip_add(&A.K, b, b, ends * p->ballast_shear_stiffness_N_m);
            rc |= vtci_trip_add(&A.C, b, b, ends * p->ballast_shear_damping_N_s_m);
        }
    }

    /* vehicle: zc, bc, zt1, bt1, zt2, bt2, zw1..zw4; a point at offset a on a
     * body (z, beta) moves z - a beta */
    {
        int64_t v0 = (int64_t)m->iv;
        int64_t zc = v0, bc = v0 + 1, zt[2] = {v0 + 2, v0 + 4}, bt[2] = {v0 + 3, v0 + 5};
        double lc = p->half_bogie_spacing_m, lt = p->half_wheelbase_m;
        double Mt = p->bogie_mass_kg, Jt = p->bogie_pitch_inertia_kg_m2;
        rc |= vtci_trip_add(&A.M, zc, zc, p->car_mass_kg);
        rc |= vtci_trip_add(&A.M, bc, bc, p->car_pitch_inertia_kg_m2);
        for (int i = 0; i < 2; i++) {
            rc |= vtci_trip_add(&A.M, zt[i], zt[i], Mt);
            rc |= vtci_trip_add(&A.M, bt[i], bt[i], Jt);
            int64_t ix[3] = {zc, bc, zt[i]};
            double cv[3] = {1.0, i == 0 ? -lc : lc, -1.0};
            rc |= addvec(&A.K, ix, cv, 3, 2.0 * p->secondary_stiffness_N_m);
            rc |= addvec(&A.C, ix, cv, 3, 2.0 * p->secondary_damping_N_s_m);
            for (int w = 0; w < 2; w++) {
                int64_t zw = v0 + 6 + 2 * i + w;
                int64_t jx[3] = {zt[i], bt[i], zw};
                double cw[3] = {1.0, w == 0 ? -lt : lt, -1.0};
                rc |= addvec(&A.K, jx, cw, 3, 2.0 * p->primary_stiffness_N_m);
                rc |= addvec(&A.C, jx, cw, 3, 2.0 * p->primary_damping_N_s_m);
            }
        }
        for (int w = 0; w < 4; w++)
            rc |= vtci_trip_add(&A.M, v0 + 6 + w, v0 + 6 + w, p->wheelset_mass_kg);
        /* pitch of the longitudinal elements (docs/vtc-model.md §2.1): springs
         * and dampers on the pitch angles alone, only when set */
        for (int i = 0; i < 2; i++) {
            if (p->bogie_pitch_stiffness_N_m_rad > 0.0)
                rc |= vtci_trip_add(&A.K, bt[i], bt[i], p->bogie_pitch_stiffness_N_m_rad);
            if (p->bogie_pitch_damping_N_m_s_rad > 0.0)
                rc |= vtci_trip_add(&A.C, bt[i], bt[i], p->bogie_pitch_damping_N_m_s_rad);
        }
        if (p->car_pitch_stiffness_N_m_rad > 0.0)
            rc |= vtci_trip_add(&A.K, bc, bc, p->car_pitch_stiffness_N_m_rad);
        if (p->car_pitch_damping_N_m_s_rad > 0.0)
            rc |= vtci_trip_add(&A.C, bc, bc, p->car_pitch_damping_N_m_s_rad);
    }
    if (!rc)
        rc = vtci_csc_from_trip(&A.K, (int64_t)n, (int64_t)n, 0.0, &m->K);
    if (!rc)
        rc = vtci_csc_from_trip(&A.C, (int64_t)n, (int64_t)n, 0.0, &m->C);
    if (!rc)
        rc = vtci_csc_from_trip(&A.M, (int64_t)n, (int64_t)n, 0.0, &m->Mcsc);
    vtci_trip_free(&A.K);
    vtci_trip_free(&A.C);
    vtci_trip_free(&A.M);
    if (rc)
        return rc ? VTC_ENOMEM : VTC_OK;

    /* mass: diagonal part and the banded rail block */
    m->M = calloc(n, sizeof *m->M);
    if (!m->M)
        return VTC_ENOMEM;
    size_t nr = m->nr;
    int banded = m->rail == VTC_RAIL_ELEMENT && !p->rail_lumped_mass;
    if (banded) {
        m->mband.n = nr;
        m->mband.b = 3;
        m->mband.l = calloc(nr * 4, sizeof(double));
        if (!m->mband.l)
            return VTC_ENOMEM;
    }
    for (int64_t c = 0; c < m->Mcsc.ncols; c++)
        for (int64_t q = m->Mcsc.colptr[c]; q < m->Mcsc.colptr[c + 1]; q++) {
            int64_t r = m->Mcsc.rowind[q];
            double v = m->Mcsc.val[q];
            if (banded && (size_t)r < nr && (size_t)c < nr) {
                if (r >= c && r - c <= 3)
                    m->mband.l[(size_t)r * 4 + (size_t)(3 - (r - c))] = v;
            } else if (r == c) {
                m->M[r] = v;
            }
        }
    if (banded && vtci_band_factor(&m->mband))
        return VTC_ESOLVER;

    m->fg = calloc(n, sizeof *m->fg);
    if (!m->fg)
        return VTC_ENOMEM;
    double g = p->gravity_m_s2;
    m->fg[m->iv] = p->car_mass_kg * g;
    m->fg[m->iv + 2] = p->bogie_mass_kg * g;
    m->fg[m->iv + 4] = p->bogie_mass_kg * g;
    for (int w = 0; w < 4; w++)
        m->fg[m->iv + 6 + (size_t)w] = p->wheelset_mass_kg * g;
    return VTC_OK;
}

VTCI_KERNEL void
minv_body(const vtc_model *m, double *restrict r)
{
    size_t i0 = 0;
    if (m->mband.l) {
        vtci_band_solve(&m->mband, r);
        i0 = m->nr;
    }
    const double *restrict mi = m->minv;
    for (size_t i = i0; i < m->n; i++)
        r[i] *= mi[i];
}

#if VTCI_SIMD
VTCI_AVX2 static void
minv_avx2(const vtc_model *m, double *r)
{
    minv_body(m, r);
}
#endif

void
vtci_model_minv(const vtc_model *m, double *r)
{
#if VTCI_SIMD
    if (m->simd) {
        minv_avx2(m, r);
        return;
    }
#endif
    minv_body(m, r);
}

void
vtci_model_kc(const vtc_model *m, const double *x, const double *v, double *r)
{
    const size_t *ptr = m->kc_ptr;
    const int32_t *col = m->kc_col;
    const double *kk = m->kc_k, *cc = m->kc_c;
    for (size_t i = 0; i < m->n; i++) {
        double s = 0.0;
        for (size_t q = ptr[i]; q < ptr[i + 1]; q++)
            s += kk[q] * x[col[q]] + cc[q] * v[col[q]];
        r[i] -= s;
    }
}

/* r_i = f_g,i - sum of K_iq x_q + C_iq v_q over the rows gen_rows[t0..t1),
 * each of len entries (a constant where inlined: the loop unrolled) */
VTCI_KERNEL void
csr_rows(const vtc_model *m, const double *restrict x, const double *restrict v, double *restrict r,
         size_t t0, size_t t1, size_t len)
{
    const size_t *rows = m->gen_rows, *first = m->gen_q0;
    const int32_t *col = m->kc_col;
    const double *kk = m->kc_k, *cc = m->kc_c, *fg = m->fg;
    for (size_t t = t0; t < t1; t++) {
        size_t i = rows[t], q0 = first[t];
        double sum = 0.0;
        for (size_t q = q0; q < q0 + len; q++)
            sum += kk[q] * x[col[q]] + cc[q] * v[col[q]];
        r[i] = fg[i] - sum;
    }
}

/* The element rail's interior nodes 2..J-2 (w_j at 2j-1, theta_j at 2j),
 * the pads, sleepers and ballast blocks evaluated from their equations
 * (docs/vtc-model.md §3) instead of the matrix; check_vtc compares both.
 * Each support's loop is split so that the interior ones run without a
 * branch (vectorised): the pad and ballast forces first into rs and rb,
 * then the rail's, the sleepers' and the ballast's rows from them -- the
 * same operations on the same values as one loop (check_kern). */
VTCI_KERNEL void
kc_fast_body(const vtc_model *m, const double *restrict x, const double *restrict v,
             double *restrict r, void (*hook)(void *), void *ctx)
{
    if (!m->structured) {
        memcpy(r, m->fg, m->n * sizeof *r);
        vtci_model_kc(m, x, v, r);
        return;
    }
    const vtc_params *p = &m->p;
    double h = m->h, c = p->rail_EI_N_m2 / (h * h * h);
    double k24 = 24.0 * c, k12 = 12.0 * c, k6h = 6.0 * h * c, k8h2 = 8.0 * h * h * c,
           k2h2 = 2.0 * h * h * c;
    if (p->rail_beam == VTC_BEAM_TIMOSHENKO) {
        /* the Timoshenko stiffness: EI / ((1 + phi) h^3) times 12, 6h,
         * (4 + phi) h^2 and (2 - phi) h^2 (docs/vtc-model.md §3.4) */
        double ph = m->phi, ct = c / (1.0 + ph);
        k24 = 24.0 * ct;
        k12 = 12.0 * ct;
        k6h = 6.0 * h * ct;
        k8h2 = (8.0 + 2.0 * ph) * h * h * ct;
        k2h2 = (2.0 - ph) * h * h * ct;
    }
    size_t J = m->nj;
    /* in three pieces when there is a hook (each piece's rows are
     * independent of the others') */
    size_t pieces = hook ? 3 : 1, j0 = 2;
    for (size_t piece = 1; piece <= pieces; piece++) {
        size_t j1 = J < 3 ? j0 : 2 + (J - 3) * piece / pieces; /* the last: J - 1 */
        if (hook)
            hook(ctx);
        for (size_t j = j0; j < j1; j++) {
            const double *w = x + 2 * j - 1; /* w[0] = w_j, w[1] = theta_j, w[-2] = w_{j-1} ... */
            r[2 * j - 1] = -(k24 * w[0] - k12 * (w[-2] + w[2]) + k6h * (w[3] - w[-1]));
            r[2 * j] = -(k6h * (w[-2] - w[2]) + k8h2 * w[1] + k2h2 * (w[-1] + w[3]));
        }
        j0 = j1;
    }
    if (hook)
        hook(ctx);
    double Kp = p->pad_stiffness_N_m, Cp = p->pad_damping_N_s_m;
    double Kb = m->Kb, Cb = p->ballast_damping_N_s_m, Kf = m->Kf, Cf = p->subgrade_damping_N_s_m;
    double Kw = p->ballast_shear_stiffness_N_m, Cw = p->ballast_shear_damping_N_s_m;
    size_t ns = m->ns, e2 = 2 * (size_t)m->e;
    const double *zs = x + m->is, *vs = v + m->is, *zb = x + m->ib, *vb = v + m->ib;
    double *rs = r + m->is, *rb = r + m->ib;
    /* pad force f_p into rs, ballast force f_b into rb; the pad's w at
     * 2 (i + 1) e - 1 */
    const double *xw = x + e2 - 1, *vw = v + e2 - 1;
    for (size_t i = 0; i < ns; i++) {
        rs[i] = Kp * (xw[i * e2] - zs[i]) + Cp * (vw[i * e2] - vs[i]);
        rb[i] = Kb * (zs[i] - zb[i]) + Cb * (vs[i] - vb[i]);
    }
    double *rw = r + e2 - 1;
    for (size_t i = 0; i < ns; i++)
        rw[i * e2] -= rs[i];
    /* the ballast blocks' rows: the shear springs to both neighbours inside */
    for (size_t i = 1; i + 1 < ns; i++) {
        double fb = rb[i];
        rs[i] -= fb;
        rb[i] = fb - Kf * zb[i] - Cf * vb[i] - Kw * (2.0 * zb[i] - (zb[i - 1] + zb[i + 1])) -
                Cw * (2.0 * vb[i] - (vb[i - 1] + vb[i + 1]));
    }
    /* the end blocks: one neighbour, the other the fixed end or none */
    double endz = p->ballast_end == VTC_BALLAST_END_FIXED ? 2.0 : 1.0;
    size_t ends[2] = {0, ns - 1};
    for (size_t q = 0; ns > 0 && q < (ns > 1 ? 2u : 1u); q++) {
        size_t i = ends[q];
        double fb = rb[i];
        rs[i] -= fb;
        double zn = (i > 0 ? zb[i - 1] : 0.0) + (i + 1 < ns ? zb[i + 1] : 0.0);
        double vn = (i > 0 ? vb[i - 1] : 0.0) + (i + 1 < ns ? vb[i + 1] : 0.0);
        double dg = ns == 1 ? 2.0 * (endz - 1.0) : endz; /* one block: both neighbours missing */
        rb[i] = fb - Kf * zb[i] - Cf * vb[i] - Kw * (dg * zb[i] - zn) - Cw * (dg * vb[i] - vn);
    }
    if (hook)
        hook(ctx);
    /* the rest through the CSR, starting from gravity; the rows come
     * grouped by length (build_kc), each group with a loop of fixed length */
    for (size_t gi = 0; gi < m->ngrp; gi++) {
        const size_t *gr = m->gen_grp + 3 * gi;
        size_t t = gr[0], t1 = gr[1], len = gr[2];
        switch (len) {
        case 3:
            csr_rows(m, x, v, r, t, t1, 3);
            break;
        case 4:
            csr_rows(m, x, v, r, t, t1, 4);
            break;
        case 5:
            csr_rows(m, x, v, r, t, t1, 5);
            break;
        case 6:
            csr_rows(m, x, v, r, t, t1, 6);
            break;
        default:
            csr_rows(m, x, v, r, t, t1, len);
        }
    }
}

#if VTCI_SIMD
VTCI_AVX2 static void
kc_fast_avx2(const vtc_model *m, const double *x, const double *v, double *r)
{
    kc_fast_body(m, x, v, r, NULL, NULL);
}

VTCI_AVX2 static void
kc_fast_hook_avx2(const vtc_model *m, const double *x, const double *v, double *r,
                  void (*hook)(void *), void *ctx)
{
    kc_fast_body(m, x, v, r, hook, ctx);
}
#endif

void
vtci_model_kc_fast(const vtc_model *m, const double *x, const double *v, double *r)
{
#if VTCI_SIMD
    if (m->simd) {
        kc_fast_avx2(m, x, v, r);
        return;
    }
#endif
    kc_fast_body(m, x, v, r, NULL, NULL);
}

void
vtci_model_kc_fast_hook(const vtc_model *m, const double *x, const double *v, double *r,
                        void (*hook)(void *), void *ctx)
{
#if VTCI_SIMD
    if (m->simd) {
        kc_fast_hook_avx2(m, x, v, r, hook, ctx);
        return;
    }
#endif
    kc_fast_body(m, x, v, r, hook, ctx);
}

/* CSR of K and C on the union of their patterns (both are symmetric, so
 * the columns of the CSC are the rows). */
static int
build_kc(vtc_model *m)
{
    size_t n = m->n;
    const vtc_csc *K = &m->K, *C = &m->C;
    m->kc_ptr = malloc((n + 1) * sizeof *m->kc_ptr);
    size_t cap = (size_t)(K->nnz + C->nnz) + 1;
    m->kc_col = malloc(cap * sizeof *m->kc_col);
    m->kc_k = malloc(cap * sizeof *m->kc_k);
    m->kc_c = malloc(cap * sizeof *m->kc_c);
    m->minv_block = malloc((n + 8) * sizeof *m->minv);
    m->minv = m->minv_block ? (double *)(((uintptr_t)m->minv_block + 63) & ~(uintptr_t)63) : NULL;
    if (!m->kc_ptr || !m->kc_col || !m->kc_k || !m->kc_c || !m->minv)
        return VTC_ENOMEM;
    size_t w = 0;
    for (size_t i = 0; i < n; i++) {
        m->kc_ptr[i] = w;
        int64_t a = K->colptr[i], ae = K->colptr[i + 1], b = C->colptr[i], be = C->colptr[i + 1];
        while (a < ae || b < be) {
            int64_t ra = a < ae ? K->rowind[a] : INT64_MAX, rb = b < be ? C->rowind[b] : INT64_MAX;
            int64_t r = ra < rb ? ra : rb;
            m->kc_col[w] = (int32_t)r;
            m->kc_k[w] = (ra == r) ? K->val[a++] : 0.0;
            m->kc_c[w] = (rb == r) ? C->val[b++] : 0.0;
            w++;
        }
    }
    m->kc_ptr[n] = w;
    for (size_t i = 0; i < n; i++)
        m->minv[i] = m->M[i] != 0.0 ? 1.0 / m->M[i] : 0.0;
    /* rows left to the CSR: the rail's end nodes 0, 1, J-1, J (element
     * rail) and the vehicle; all rows for the modal rail */
    m->gen_rows = malloc(n * sizeof *m->gen_rows);
    if (!m->gen_rows)
        return VTC_ENOMEM;
    m->structured = m->rail == VTC_RAIL_ELEMENT && m->nj >= 4;
    m->simd = vtci_simd_avx2();
    m->ngen = 0;
    for (size_t i = 0; i < n; i++) {
        int take = 1;
        if (m->structured && i < m->iv) {
            if (i < m->nr) {
                size_t node = i == 0 ? 0 : (i == 2 * m->nj - 1 ? m->nj : (i + 1) / 2);
                take = node < 2 || node + 2 > m->nj;
            } else {
                take = 0;
            }
        }
        if (take)
            m->gen_rows[m->ngen++] = i;
    }
    /* grouped by row length (stable): each group one loop of fixed length
     * in vtci_model_kc_fast; the rows are independent, so the order does
     * not change their values */
    for (size_t t = 1; t < m->ngen; t++) {
        size_t i = m->gen_rows[t], len = m->kc_ptr[i + 1] - m->kc_ptr[i], u = t;
        while (u > 0 && m->kc_ptr[m->gen_rows[u - 1] + 1] - m->kc_ptr[m->gen_rows[u - 1]] > len) {
            m->gen_rows[u] = m->gen_rows[u - 1];
            u--;
        }
        m->gen_rows[u] = i;
    }
    /* each row's first entry, and the runs of one length */
    m->gen_q0 = malloc((m->ngen ? m->ngen : 1) * sizeof *m->gen_q0);
    m->gen_grp = malloc(3 * (m->ngen ? m->ngen : 1) * sizeof *m->gen_grp);
    if (!m->gen_q0 || !m->gen_grp)
        return VTC_ENOMEM;
    m->ngrp = 0;
    for (size_t t = 0; t < m->ngen;) {
        const size_t *ptr = m->kc_ptr, *rows = m->gen_rows;
        size_t len = ptr[rows[t] + 1] - ptr[rows[t]], t1 = t + 1;
        while (t1 < m->ngen && ptr[rows[t1] + 1] - ptr[rows[t1]] == len)
            t1++;
        size_t *gr = m->gen_grp + 3 * m->ngrp++;
        gr[0] = t;
        gr[1] = t1;
        gr[2] = len;
        t = t1;
    }
    for (size_t t = 0; t < m->ngen; t++)
        m->gen_q0[t] = m->kc_ptr[m->gen_rows[t]];
    return VTC_OK;
}

int
vtci_assemble(vtc_model *m)
{
    int rc = assemble(m);
    return rc ? rc : build_kc(m);
}
