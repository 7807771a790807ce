/* libvtc: the model -- derived parameters, rail layouts (element and
 * modal), assembly of M, C, K (model.md 2-5), static equilibrium (6),
 * stability limit of Zhai's method (7, 8.3). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <klu.h>

#include "vtc_internal.h"

static const double pi = 3.14159265358979323846264338327950288;

void vtci_model_msg(const vtc_model *cm, const char *fmt, ...)
{
    /* The message buffer is diagnostic state: writable even when the model
     * is otherwise read-only (documented in libvtc(3)). */
    vtc_model *m = (vtc_model *)(uintptr_t)cm;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m->msg, sizeof m->msg, fmt, ap);
    va_end(ap);
}

double vtc_hertz_constant(double R, int32_t tread)
{
    if (!(R > 0.0) || !isfinite(R))
        return 0.0;
    return tread == VTC_TREAD_CONICAL ? 3.86e-8 * pow(R, -0.115) : 4.57e-8 * pow(R, -0.149);
}

int vtc_ballast_pyramid(const vtc_params *pin, double *mass, double *Kb, double *Kf)
{
    vtc_params p;
    if (vtci_params_copy(pin, &p))
        return VTC_EINVAL;
    double t = tan(p.ballast_angle_deg * pi / 180.0);
    double hb = p.ballast_thickness_m, le = p.sleeper_support_length_m, lb = p.sleeper_width_m;
    double ls = p.sleeper_spacing_m, rho = p.ballast_density_kg_m3;
    if (!(t > 0.0) || !(hb > 0.0) || !(le > 0.0) || !(lb > 0.0) || !(ls > 0.0))
        return VTC_ERANGE;
    double h0 = (ls - lb) / (2.0 * t);
    double V = hb * (le * lb + (le + lb) * hb * t + 4.0 / 3.0 * hb * hb * t * t);
    double kb, kf, mb;
    if (le == lb)
        kb = p.ballast_modulus_Pa * le * lb / hb; /* limit of the log formula: prism */
    else
        kb = 2.0 * (le - lb) * p.ballast_modulus_Pa * t /
             log(le * (lb + 2.0 * hb * t) / (lb * (le + 2.0 * hb * t)));
    kf = p.subgrade_K30_Pa_m * (le + 2.0 * hb * t) * (lb + 2.0 * hb * t);
    mb = rho * V;
    if (p.ballast_overlap && hb > h0) {
        /* prism variant (model.md 5.2 [U]): the cones are truncated at the
         * sleeper pitch below h0 */
        double V0 = h0 * (le * lb + (le + lb) * h0 * t + 4.0 / 3.0 * h0 * h0 * t * t);
        mb = rho * (V0 + ls * (le * (hb - h0) + t * (hb * hb - h0 * h0)));
        double k1 = 2.0 * (le - lb) * p.ballast_modulus_Pa * t /
                    log(le * (lb + 2.0 * h0 * t) / (lb * (le + 2.0 * h0 * t)));
        double k2 = p.ballast_modulus_Pa * ls * 2.0 * t /
                    log((le + 2.0 * hb * t) / (le + 2.0 * h0 * t));
        if (le == lb)
            k1 = p.ballast_modulus_Pa * le * lb / h0;
        kb = 1.0 / (1.0 / k1 + 1.0 / k2);
        kf = p.subgrade_K30_Pa_m * ls * (le + 2.0 * hb * t);
    }
    if (mass)
        *mass = mb;
    if (Kb)
        *Kb = kb;
    if (Kf)
        *Kf = kf;
    return VTC_OK;
}

/* ---- index maps of the element rail: theta_0, w_1, theta_1, ..., theta_J ---- */
static int64_t el_w(const vtc_model *m, size_t j)
{
    return (j == 0 || j >= m->nj) ? -1 : (int64_t)(2 * j - 1);
}

static int64_t el_th(const vtc_model *m, size_t j)
{
    return j == 0 ? 0 : (j >= m->nj ? (int64_t)(2 * m->nj - 1) : (int64_t)(2 * j));
}

/* Generalised load vector of a unit point load at xi (relative to the rail
 * start): (index, weight); the rail displacement there is sum w x[idx].
 * Modal: weights of all modes (work unused); element: <= 4 entries. */
size_t vtci_rail_shape(const vtc_model *m, double xi, int64_t *idx, double *w, double *work)
{
    (void)work;
    if (m->rail == VTC_RAIL_MODAL) {
        double c = sqrt(2.0 / (m->p.rail_mass_kg_m * m->L));
        double th = pi * xi / m->L;
        double s1 = sin(th), cc = 2.0 * cos(th), sm = 0.0, sk = s1;
        for (int32_t k = 0; k < m->nm; k++) {
            idx[k] = k;
            w[k] = c * sk;
            double sn = cc * sk - sm;
            sm = sk;
            sk = sn;
        }
        return (size_t)m->nm;
    }
    double u = xi / m->h;
    if (u < 0.0)
        u = 0.0;
    size_t k = (size_t)u;
    if (k >= m->nj)
        k = m->nj - 1;
    double s = u - (double)k, h = m->h;
    double s2 = s * s, s3 = s2 * s;
    double N[4] = {1.0 - 3.0 * s2 + 2.0 * s3, h * (s - 2.0 * s2 + s3), 3.0 * s2 - 2.0 * s3,
                   h * (s3 - s2)};
    int64_t g[4] = {el_w(m, k), el_th(m, k), el_w(m, k + 1), el_th(m, k + 1)};
    size_t c = 0;
    for (int q = 0; q < 4; q++) {
        if (g[q] < 0)
            continue;
        idx[c] = g[q];
        w[c] = N[q];
        c++;
    }
    return c;
}

/* ---- assembly ---- */
typedef struct asm3 {
    vtci_trip K, C, M;
} asm3;

static int add2(vtci_trip *t, int64_t a, int64_t b, double k)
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
static int addvec(vtci_trip *t, const int64_t *ix, const double *c, int n, double k)
{
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++)
            if (vtci_trip_add(t, ix[a], ix[b], k * c[a] * c[b]))
                return VTC_ENOMEM;
    return VTC_OK;
}

static int assemble(vtc_model *m)
{
    const vtc_params *p = &m->p;
    asm3 A;
    memset(&A, 0, sizeof A);
    int rc = VTC_OK;
    size_t n = m->n;
    double drop = 0.0;

    /* rail */
    if (m->rail == VTC_RAIL_ELEMENT) {
        double EI = p->rail_EI_N_m2, mr = p->rail_mass_kg_m, h = m->h;
        double ke[4][4] = {{12, 6 * h, -12, 6 * h},
                           {6 * h, 4 * h * h, -6 * h, 2 * h * h},
                           {-12, -6 * h, 12, -6 * h},
                           {6 * h, 2 * h * h, -6 * h, 4 * h * h}};
        double me[4][4] = {{156, 22 * h, 54, -13 * h},
                           {22 * h, 4 * h * h, 13 * h, -3 * h * h},
                           {54, 13 * h, 156, -22 * h},
                           {-13 * h, -3 * h * h, -22 * h, 4 * h * h}};
        double kf = EI / (h * h * h), mf = mr * h / 420.0;
        for (size_t k = 0; k < m->nj && !rc; k++) {
            int64_t g[4] = {el_w(m, k), el_th(m, k), el_w(m, k + 1), el_th(m, k + 1)};
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++) {
                    if (g[a] < 0 || g[b] < 0)
                        continue;
                    rc |= vtci_trip_add(&A.K, g[a], g[b], kf * ke[a][b]);
                    if (!p->rail_lumped_mass)
                        rc |= vtci_trip_add(&A.M, g[a], g[b], mf * me[a][b]);
                }
            if (p->rail_lumped_mass)
                for (int a = 0; a < 4; a++) {
                    /* half the element's mass on each node's w; rotary inertia
                     * m h^3 / 4 per element end (m h^3 / 2 per interior node) */
                    if (g[a] >= 0)
                        rc |= vtci_trip_add(&A.M, g[a], g[a], (a % 2 == 0) ? 0.5 * mr * h : 0.25 * mr * h * h * h);
                }
        }
        /* pads at the sleeper nodes i e, i = 1..nb-1 */
        for (size_t i = 0; i < m->ns && !rc; i++) {
            int64_t r = el_w(m, (i + 1) * (size_t)m->e), s = (int64_t)(m->is + i);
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
        double *dk = calloc((size_t)m->nm * (size_t)m->nm, sizeof *dk);
        if (!ix || !phi || !dk)
            rc = VTC_ENOMEM;
        for (size_t i = 0; i < m->ns && !rc; i++) {
            double xi = ((double)i + 0.5) * p->sleeper_spacing_m;
            vtci_rail_shape(m, xi, ix, phi, NULL);
            int64_t s = (int64_t)(m->is + i);
            size_t nm = (size_t)m->nm;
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
        /* Phi_s^T Phi_s: diagonal when modes <= supports (model.md 8.4); the
         * rounding residue of the zero entries is dropped */
        double scale = c * c * (double)m->ns;
        for (size_t a = 0; a < (size_t)m->nm && !rc; a++)
            for (size_t b = 0; b < (size_t)m->nm && !rc; b++) {
                double v = dk[a * (size_t)m->nm + b];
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

void vtci_model_minv(const vtc_model *m, double *r)
{
    size_t i0 = 0;
    if (m->mband.l) {
        vtci_band_solve(&m->mband, r);
        i0 = m->nr;
    }
    const double *mi = m->minv;
    for (size_t i = i0; i < m->n; i++)
        r[i] *= mi[i];
}

void vtci_model_kc(const vtc_model *m, const double *x, const double *v, double *r)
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

/* The element rail's interior nodes 2..J-2 (w_j at 2j-1, theta_j at 2j),
 * the pads, sleepers and ballast blocks evaluated from their equations
 * (model.md 3) instead of the matrix; check_vtc compares both. */
void vtci_model_kc_fast(const vtc_model *m, const double *x, const double *v, double *r)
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
    size_t J = m->nj;
    for (size_t j = 2; j + 2 <= J; j++) {
        const double *w = x + 2 * j - 1; /* w[0] = w_j, w[1] = theta_j, w[-2] = w_{j-1} ... */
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
            dg = ns == 1 ? 2.0 * (endz - 1.0) : endz; /* one block: both neighbours missing */
        }
        rb[i] = fb - Kf * zb[i] - Cf * vb[i] - Kw * (dg * zb[i] - zn) - Cw * (dg * vb[i] - vn);
    }
    /* the rest through the CSR, starting from gravity */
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

/* CSR of K and C on the union of their patterns (both are symmetric, so
 * the columns of the CSC are the rows). */
static int build_kc(vtc_model *m)
{
    size_t n = m->n;
    const vtc_csc *K = &m->K, *C = &m->C;
    m->kc_ptr = malloc((n + 1) * sizeof *m->kc_ptr);
    size_t cap = (size_t)(K->nnz + C->nnz) + 1;
    m->kc_col = malloc(cap * sizeof *m->kc_col);
    m->kc_k = malloc(cap * sizeof *m->kc_k);
    m->kc_c = malloc(cap * sizeof *m->kc_c);
    m->minv = malloc(n * sizeof *m->minv);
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
    return VTC_OK;
}

/* ---- names ---- */
static int make_names(vtc_model *m)
{
    m->dof_names = calloc(m->n, sizeof *m->dof_names);
    if (!m->dof_names)
        return VTC_ENOMEM;
    static const char *const veh[VTCI_NV] = {"z_c_m",  "beta_c_rad", "z_t1_m", "beta_t1_rad",
                                       "z_t2_m", "beta_t2_rad", "z_w1_m", "z_w2_m",
                                       "z_w3_m", "z_w4_m"};
    char buf[48];
    for (size_t i = 0; i < m->n; i++) {
        if (i < m->nr) {
            if (m->rail == VTC_RAIL_MODAL) {
                snprintf(buf, sizeof buf, "q_rail%zu", i + 1);
            } else {
                /* index -> node: 0 -> theta_0; 2j-1 -> w_j; 2j -> theta_j; 2J-1 -> theta_J */
                size_t j;
                int is_w;
                if (i == 0) {
                    j = 0;
                    is_w = 0;
                } else if (i == 2 * m->nj - 1) {
                    j = m->nj;
                    is_w = 0;
                } else {
                    j = (i + 1) / 2;
                    is_w = (i % 2) == 1;
                }
                snprintf(buf, sizeof buf, is_w ? "w_rail%zu_m" : "theta_rail%zu_rad", j);
            }
        } else if (i < m->ib) {
            snprintf(buf, sizeof buf, "z_s%zu_m", i - m->is + 1);
        } else if (i < m->iv) {
            snprintf(buf, sizeof buf, "z_b%zu_m", i - m->ib + 1);
        } else {
            snprintf(buf, sizeof buf, "%s", veh[i - m->iv]);
        }
        size_t len = strlen(buf) + 1;
        m->dof_names[i] = malloc(len);
        if (!m->dof_names[i])
            return VTC_ENOMEM;
        memcpy(m->dof_names[i], buf, len);
    }
    return VTC_OK;
}

/* ---- linearised contact and the stability limit ---- */
static void kc_apply(const vtc_model *m, const double *x, double *y, int64_t *ix, double *w)
{
    for (int j = 0; j < 4; j++) {
        double xi = m->p.x_start_m + m->woff[j] - m->origin0;
        size_t c = vtci_rail_shape(m, xi, ix, w, NULL);
        size_t zw = m->iv + 6 + (size_t)j;
        double d = x[zw];
        for (size_t q = 0; q < c; q++)
            d -= w[q] * x[ix[q]];
        d *= m->kH;
        for (size_t q = 0; q < c; q++)
            y[ix[q]] -= d * w[q];
        y[zw] += 2.0 * d;
    }
}

static double dot(const double *a, const double *b, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

static int stability(vtc_model *m)
{
    size_t n = m->n, cap = m->nr > 4 ? m->nr : 4;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *mx = malloc(n * sizeof *mx);
    int64_t *ix = malloc(cap * sizeof *ix);
    double *w = malloc(cap * sizeof *w);
    if (!x || !y || !mx || !ix || !w) {
        free(x);
        free(y);
        free(mx);
        free(ix);
        free(w);
        return VTC_ENOMEM;
    }
    /* deterministic start vector with every component */
    uint32_t h = 2463534242u;
    for (size_t i = 0; i < n; i++) {
        h ^= h << 13;
        h ^= h >> 17;
        h ^= h << 5;
        x[i] = (double)(h >> 8) / 16777216.0 - 0.5;
    }
    double lam = 0.0;
    for (int it = 0; it < 400; it++) {
        memset(y, 0, n * sizeof *y);
        vtci_csc_gaxpy(&m->K, 1.0, x, y);
        kc_apply(m, x, y, ix, w);
        memset(mx, 0, n * sizeof *mx);
        vtci_csc_gaxpy(&m->Mcsc, 1.0, x, mx);
        double l = dot(x, y, n) / dot(x, mx, n);
        if (l > lam)
            lam = l;
        vtci_model_minv(m, y);
        double nn = sqrt(dot(y, y, n));
        if (!(nn > 0.0) || !isfinite(nn))
            break;
        for (size_t i = 0; i < n; i++)
            x[i] = y[i] / nn;
    }
    memset(y, 0, n * sizeof *y);
    vtci_csc_gaxpy(&m->C, 1.0, x, y);
    memset(mx, 0, n * sizeof *mx);
    vtci_csc_gaxpy(&m->Mcsc, 1.0, x, mx);
    double om = sqrt(lam);
    m->omega_max = om;
    m->zeta_max = om > 0.0 ? dot(x, y, n) / (2.0 * om * dot(x, mx, n)) : 0.0;
    if (m->zeta_max < 0.0)
        m->zeta_max = 0.0;
    free(x);
    free(y);
    free(mx);
    free(ix);
    free(w);
    if (!(om > 0.0) || !isfinite(om))
        return VTC_ESOLVER;
    double oc = vtci_zhai_omega_crit(m->zeta_max, m->p.zhai_psi, m->p.zhai_phi);
    /* Refuse above 0.8 of the linear limit Omega_crit(zeta)/omega_max: the
     * Hertz spring stiffens with load (kH ~ P^(1/3)), so the linear limit is
     * not safe.  Seed track, modal rail, NM = 300 over 180 m: linear limit
     * 1.56e-4 s, 1.5e-4 s diverged (model.md 8.3), 1e-4 s is accepted. */
    m->dt_limit = 0.8 * oc / om;
    return VTC_OK;
}

static double nice_floor(double x)
{
    double e = pow(10.0, floor(log10(x)));
    static const double steps[] = {5.0, 2.5, 2.0, 1.0};
    for (int i = 0; i < 4; i++)
        if (steps[i] * e <= x * (1.0 + 1e-12))
            return steps[i] * e;
    return e / 2.0;
}

static double auto_dt(const vtc_model *m)
{
    return nice_floor(fmin(m->dt_limit, 1e-4));
}

/* ---- creation ---- */
static double grid_floor(double x, double x0, double ls)
{
    return x0 + floor((x - x0) / ls + 1e-9) * ls;
}

int vtc_model_create(vtc_model **out, const vtc_params *pin)
{
    if (!out)
        return VTC_EINVAL;
    *out = NULL;
    vtc_params p;
    if (vtci_params_copy(pin, &p))
        return VTC_EINVAL;
    int rc = vtc_params_check(&p, NULL);
    if (rc)
        return rc;
    vtc_model *m = calloc(1, sizeof *m);
    if (!m)
        return VTC_ENOMEM;
    m->p = p;
    m->rail = p.rail_model;
    double ls = p.sleeper_spacing_m, lc = p.half_bogie_spacing_m, lt = p.half_wheelbase_m;
    double vehicle = 2.0 * (lc + lt);
    m->woff[0] = 0.0;
    m->woff[1] = -2.0 * lt;
    m->woff[2] = -2.0 * lc;
    m->woff[3] = -2.0 * (lc + lt);
    double xw4 = p.x_start_m + m->woff[3];

    double mbf, kbf, kff;
    rc = vtc_ballast_pyramid(&p, &mbf, &kbf, &kff);
    if (rc) {
        free(m);
        return rc;
    }
    m->Mb_f = mbf;
    m->Kb_f = kbf;
    m->Kf_f = kff;
    m->h0 = (ls - p.sleeper_width_m) / (2.0 * tan(p.ballast_angle_deg * pi / 180.0));
    m->Mb = p.ballast_mass_kg > 0.0 ? p.ballast_mass_kg : mbf;
    m->Kb = p.ballast_stiffness_N_m > 0.0 ? p.ballast_stiffness_N_m : kbf;
    m->Kf = p.subgrade_stiffness_N_m > 0.0 ? p.subgrade_stiffness_N_m : kff;
    m->G = p.hertz_G_m_N23 > 0.0 ? p.hertz_G_m_N23 : vtc_hertz_constant(p.wheel_radius_m, p.tread);
    m->P0 = p.gravity_m_s2 * (p.car_mass_kg / 8.0 + p.bogie_mass_kg / 4.0 + p.wheelset_mass_kg / 2.0);
    m->delta0 = m->G * pow(m->P0, 2.0 / 3.0);
    m->kH = 1.5 * cbrt(m->P0) / m->G;

    if (m->rail == VTC_RAIL_ELEMENT) {
        size_t nb;
        if (p.rail_length_m > 0.0)
            nb = (size_t)llround(p.rail_length_m / ls);
        else
            nb = (size_t)ceil((vehicle + 2.0 * p.rail_margin_m) / ls - 1e-9) + 1;
        m->nb = nb;
        m->L = (double)nb * ls;
        m->margin = 0.5 * (m->L - ls - vehicle);
        m->e = p.rail_elements_per_bay;
        m->nj = nb * (size_t)m->e;
        m->h = ls / m->e;
        m->ns = nb - 1;
        m->nr = 2 * m->nj;
        m->origin0 = grid_floor(xw4 - m->margin, p.sleeper_x_m, ls);
    } else {
        size_t ns;
        if (p.rail_length_m > 0.0)
            ns = (size_t)llround(p.rail_length_m / ls);
        else
            ns = (size_t)ceil((p.run_length_m + vehicle + 2.0 * p.rail_margin_m) / ls - 1e-9);
        m->ns = m->nb = ns;
        m->L = (double)ns * ls;
        m->nm = p.rail_modes > 0 ? p.rail_modes : (int32_t)ns;
        m->nr = (size_t)m->nm;
        m->margin = p.rail_margin_m;
        m->origin0 = grid_floor(xw4 - p.rail_margin_m + 0.5 * ls, p.sleeper_x_m, ls) - 0.5 * ls;
    }
    m->is = m->nr;
    m->ib = m->nr + m->ns;
    m->iv = m->nr + 2 * m->ns;
    m->n = m->iv + VTCI_NV;

    rc = assemble(m);
    if (!rc)
        rc = build_kc(m);
    if (!rc)
        rc = make_names(m);
    if (!rc)
        rc = stability(m);
    if (rc) {
        vtc_model_free(m);
        return rc;
    }
    m->dt = p.dt_s;
    *out = m;
    return VTC_OK;
}

void vtc_model_free(vtc_model *m)
{
    if (!m)
        return;
    vtci_csc_free(&m->K);
    vtci_csc_free(&m->C);
    vtci_csc_free(&m->Mcsc);
    free(m->M);
    free(m->minv);
    free(m->kc_ptr);
    free(m->kc_col);
    free(m->kc_k);
    free(m->kc_c);
    free(m->gen_rows);
    free(m->mband.l);
    free(m->fg);
    for (size_t i = 0; i < m->nirr; i++) {
        free(m->irr[i].x);
        free(m->irr[i].z);
        free(m->irr[i].z2);
    }
    free(m->irr);
    if (m->dof_names)
        for (size_t i = 0; i < m->n; i++)
            free(m->dof_names[i]);
    free(m->dof_names);
    free(m);
}

const char *vtc_model_errmsg(const vtc_model *m)
{
    return m ? m->msg : "no model";
}

int vtc_model_params(const vtc_model *m, vtc_params *out)
{
    if (!m || !out || out->size < sizeof(uint32_t) || out->size > sizeof(vtc_params))
        return VTC_EINVAL;
    uint32_t size = out->size; /* the caller's struct may be older and smaller */
    memcpy(out, &m->p, size);
    out->size = size;
    return VTC_OK;
}

int vtc_model_derived(const vtc_model *m, vtc_derived *out)
{
    if (!m || !out || out->size < sizeof(uint32_t) || out->size > sizeof(vtc_derived))
        return VTC_EINVAL;
    vtc_derived d;
    memset(&d, 0, sizeof d);
    d.size = out->size;
    d.n_modes = m->rail == VTC_RAIL_MODAL ? m->nm : 0;
    d.n_supports = (int32_t)m->ns;
    d.n_rail_dof = (int32_t)m->nr;
    d.n_dof = (int32_t)m->n;
    d.hertz_G_m_N23 = m->G;
    d.static_wheel_load_N = m->P0;
    d.static_compression_m = m->delta0;
    d.contact_stiffness_N_m = m->kH;
    d.ballast_mass_kg = m->Mb;
    d.ballast_stiffness_N_m = m->Kb;
    d.subgrade_stiffness_N_m = m->Kf;
    d.ballast_mass_formula_kg = m->Mb_f;
    d.ballast_stiffness_formula_N_m = m->Kb_f;
    d.subgrade_stiffness_formula_N_m = m->Kf_f;
    d.cone_overlap_depth_m = m->h0;
    const vtc_params *p = &m->p;
    d.primary_static_deflection_m =
        (p->car_mass_kg / 4.0 + p->bogie_mass_kg / 2.0) * p->gravity_m_s2 / (2.0 * p->primary_stiffness_N_m);
    d.secondary_static_deflection_m = (p->car_mass_kg / 2.0) * p->gravity_m_s2 / (2.0 * p->secondary_stiffness_N_m);
    d.rail_length_m = m->L;
    d.element_length_m = m->rail == VTC_RAIL_ELEMENT ? m->h : 0.0;
    d.omega_max_rad_s = m->omega_max;
    d.zeta_max = m->zeta_max;
    d.dt_limit_s = m->dt_limit;
    d.dt_s = m->dt > 0.0 ? m->dt : auto_dt(m);
    memcpy(out, &d, out->size);
    return VTC_OK;
}

double vtci_model_dt(const vtc_model *m)
{
    return m->dt > 0.0 ? m->dt : auto_dt(m);
}

int vtc_model_set_dt(vtc_model *m, double dt)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims > 0)
        return VTC_ESTATE;
    if (!isfinite(dt) || dt < 0.0)
        return VTC_EINVAL;
    int rc = vtci_model_check_dt(m, dt);
    if (rc)
        return rc;
    m->dt = dt;
    return VTC_OK;
}

int vtci_model_check_dt(const vtc_model *m, double dt)
{
    if (dt <= m->dt_limit)
        return VTC_OK;
    vtci_model_msg(m,
                   "time step %.6g s is above the stability limit %.4g s of Zhai's method "
                   "(0.8 Omega_crit/omega_max with omega_max = %.6g rad/s, zeta = %.3g)",
                   dt, m->dt_limit, m->omega_max, m->zeta_max);
    return VTC_ESTEP;
}

size_t vtc_model_ndof(const vtc_model *m)
{
    return m ? m->n : 0;
}

const char *vtc_model_dof_name(const vtc_model *m, size_t i)
{
    if (!m || i >= m->n)
        return NULL;
    return m->dof_names[i];
}

int vtc_model_matrix(const vtc_model *m, int32_t which, vtc_csc *io)
{
    if (!m || !io)
        return VTC_EINVAL;
    const vtc_csc *a = which == VTC_MAT_M ? &m->Mcsc : which == VTC_MAT_C ? &m->C
                     : which == VTC_MAT_K ? &m->K : NULL;
    if (!a)
        return VTC_EINVAL;
    if (!io->colptr) {
        io->nrows = a->nrows;
        io->ncols = a->ncols;
        io->nnz = a->nnz;
        return VTC_OK;
    }
    if (io->nnz < a->nnz || !io->rowind || !io->val)
        return io->nnz < a->nnz ? VTC_ESPACE : VTC_EINVAL;
    io->nrows = a->nrows;
    io->ncols = a->ncols;
    io->nnz = a->nnz;
    memcpy(io->colptr, a->colptr, (size_t)(a->ncols + 1) * sizeof *a->colptr);
    memcpy(io->rowind, a->rowind, (size_t)a->nnz * sizeof *a->rowind);
    memcpy(io->val, a->val, (size_t)a->nnz * sizeof *a->val);
    return VTC_OK;
}

/* ---- irregularities ---- */
static int push_irreg(vtc_model *m, const vtci_irreg *r)
{
    if (m->nirr == m->capirr) {
        size_t cap = m->capirr ? 2 * m->capirr : 4;
        vtci_irreg *ni = realloc(m->irr, cap * sizeof *ni);
        if (!ni)
            return VTC_ENOMEM;
        m->irr = ni;
        m->capirr = cap;
    }
    m->irr[m->nirr++] = *r;
    return VTC_OK;
}

int vtc_model_add_harmonic(vtc_model *m, double L, double A, double from, double to, double phase)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    if (!isfinite(L) || !isfinite(A) || !isfinite(phase) || isnan(from) || isnan(to))
        return VTC_ENONFINITE;
    if (!(L > 0.0) || from > to || from == HUGE_VAL || to == -HUGE_VAL)
        return VTC_ERANGE;
    vtci_irreg r;
    memset(&r, 0, sizeof r);
    r.kind = 0;
    r.wavelength = L;
    r.depth = A;
    r.from = from;
    r.to = to;
    r.phase = phase;
    return push_irreg(m, &r);
}

int vtc_model_add_cosine(vtc_model *m, double L, double A, double at)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    if (!isfinite(L) || !isfinite(A) || !isfinite(at))
        return VTC_ENONFINITE;
    if (!(L > 0.0))
        return VTC_ERANGE;
    vtci_irreg r;
    memset(&r, 0, sizeof r);
    r.kind = 1;
    r.wavelength = L;
    r.depth = A;
    r.from = at;
    return push_irreg(m, &r);
}

int vtc_model_add_profile(vtc_model *m, const double *x, const double *z, size_t n)
{
    if (!m || !x || !z)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    if (n < 2)
        return VTC_ERANGE;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(z[i]))
            return VTC_ENONFINITE;
        if (i && !(x[i] > x[i - 1]))
            return VTC_ERANGE;
    }
    vtci_irreg r;
    memset(&r, 0, sizeof r);
    r.kind = 2;
    r.n = n;
    r.x = malloc(n * sizeof *r.x);
    r.z = malloc(n * sizeof *r.z);
    r.z2 = malloc(n * sizeof *r.z2);
    int rc = (r.x && r.z && r.z2) ? VTC_OK : VTC_ENOMEM;
    if (!rc) {
        memcpy(r.x, x, n * sizeof *x);
        memcpy(r.z, z, n * sizeof *z);
        rc = vtci_profile_spline(&r);
    }
    if (!rc)
        rc = push_irreg(m, &r);
    if (rc) {
        free(r.x);
        free(r.z);
        free(r.z2);
    }
    return rc;
}

int vtc_model_set_irreg_fn(vtc_model *m, vtc_irreg_fn fn, void *user)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    m->fn = fn;
    m->fn_user = user;
    return VTC_OK;
}

int vtci_model_irreg(const vtc_model *m, double x, size_t *hints, double *z)
{
    double s = 0.0;
    for (size_t i = 0; i < m->nirr; i++)
        s += vtci_irreg_eval(&m->irr[i], x, hints ? &hints[i] : NULL);
    if (m->fn) {
        double u = 0.0;
        if (m->fn(m->fn_user, x, &u) < 0 || !isfinite(u))
            return VTC_ECALLBACK;
        s += u;
    }
    *z = s;
    return VTC_OK;
}

int vtc_model_irreg(const vtc_model *m, double x, double *z)
{
    if (!m || !z || !isfinite(x))
        return VTC_EINVAL;
    return vtci_model_irreg(m, x, NULL, z);
}

/* ---- static equilibrium (model.md 6) ---- */
static int solve_dense(double *a, double *b, int n)
{
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r * n + c]) > fabs(a[piv * n + c]))
                piv = r;
        if (a[piv * n + c] == 0.0)
            return VTC_ESOLVER;
        if (piv != c) {
            for (int k = 0; k < n; k++) {
                double t = a[c * n + k];
                a[c * n + k] = a[piv * n + k];
                a[piv * n + k] = t;
            }
            double t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        for (int r = c + 1; r < n; r++) {
            double f = a[r * n + c] / a[c * n + c];
            for (int k = c; k < n; k++)
                a[r * n + k] -= f * a[c * n + k];
            b[r] -= f * b[c];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        double s = b[r];
        for (int k = r + 1; k < n; k++)
            s -= a[r * n + k] * b[k];
        b[r] = s / a[r * n + r];
    }
    return VTC_OK;
}

int vtci_model_static(const vtc_model *m, double *x)
{
    size_t n = m->n, nt = m->iv, cap = m->nr > 4 ? m->nr : 4;
    memset(x, 0, n * sizeof *x);
    /* the track block of K */
    const vtc_csc *K = &m->K;
    int64_t *cp = malloc((nt + 1) * sizeof *cp);
    int64_t *ri = malloc((size_t)(K->nnz ? K->nnz : 1) * sizeof *ri);
    double *va = malloc((size_t)(K->nnz ? K->nnz : 1) * sizeof *va);
    int64_t *ix = malloc(cap * sizeof *ix);
    double *w = malloc(cap * sizeof *w);
    int rc = (cp && ri && va && ix && w) ? VTC_OK : VTC_ENOMEM;
    if (!rc) {
        int64_t q2 = 0;
        cp[0] = 0;
        for (size_t c = 0; c < nt; c++) {
            for (int64_t q = K->colptr[c]; q < K->colptr[c + 1]; q++) {
                if ((size_t)K->rowind[q] < nt) {
                    ri[q2] = K->rowind[q];
                    va[q2] = K->val[q];
                    q2++;
                }
            }
            cp[c + 1] = q2;
        }
        for (int j = 0; j < 4; j++) {
            double xi = m->p.x_start_m + m->woff[j] - m->origin0;
            size_t c = vtci_rail_shape(m, xi, ix, w, NULL);
            for (size_t q = 0; q < c; q++)
                x[ix[q]] += m->P0 * w[q];
        }
        klu_l_common common;
        klu_l_defaults(&common);
        klu_l_symbolic *sym = klu_l_analyze((int64_t)nt, (int64_t *)cp, (int64_t *)ri, &common);
        klu_l_numeric *num = sym ? klu_l_factor((int64_t *)cp, (int64_t *)ri, va, sym, &common) : NULL;
        if (!num || !klu_l_solve(sym, num, (int64_t)nt, 1, x, &common))
            rc = common.status == KLU_OUT_OF_MEMORY ? VTC_ENOMEM : VTC_ESOLVER;
        if (num)
            klu_l_free_numeric(&num, &common);
        if (sym)
            klu_l_free_symbolic(&sym, &common);
    }
    if (!rc) {
        /* wheelsets on the rail with the static Hertz compression, then the
         * six free vehicle DOFs from the vehicle block of K */
        size_t iv = m->iv;
        for (int j = 0; j < 4; j++) {
            double xw = m->p.x_start_m + m->woff[j];
            size_t c = vtci_rail_shape(m, xw - m->origin0, ix, w, NULL);
            double zr = 0.0, z0 = 0.0;
            for (size_t q = 0; q < c; q++)
                zr += w[q] * x[ix[q]];
            rc = vtci_model_irreg(m, xw, NULL, &z0);
            if (rc)
                break;
            x[iv + 6 + (size_t)j] = zr + z0 + m->delta0;
        }
        if (!rc) {
            double a[36], b[6];
            memset(a, 0, sizeof a);
            for (int i = 0; i < 6; i++)
                b[i] = m->fg[iv + (size_t)i];
            for (size_t c = iv; c < n; c++)
                for (int64_t q = K->colptr[c]; q < K->colptr[c + 1]; q++) {
                    size_t r = (size_t)K->rowind[q];
                    if (r < iv || r >= iv + 6)
                        continue;
                    if (c < iv + 6)
                        a[(r - iv) * 6 + (c - iv)] = K->val[q];
                    else
                        b[r - iv] -= K->val[q] * x[c];
                }
            rc = solve_dense(a, b, 6);
            if (!rc)
                for (int i = 0; i < 6; i++)
                    x[iv + (size_t)i] = b[i];
        }
    }
    free(cp);
    free(ri);
    free(va);
    free(ix);
    free(w);
    return rc;
}

/* The rail displacement at xi (phase 0), or add P times the unit-load
 * vector at xi to f (phase 1); no allocation (vtc_model_force). */
static double rail_point(const vtc_model *m, double xi, const double *x, double P, double *f)
{
    double zr = 0.0;
    if (m->rail == VTC_RAIL_MODAL) {
        double c = sqrt(2.0 / (m->p.rail_mass_kg_m * m->L)), th = pi * xi / m->L;
        double cc = 2.0 * cos(th), sm = 0.0, sk = sin(th);
        for (int32_t k = 0; k < m->nm; k++) {
            if (f)
                f[k] += P * c * sk;
            else
                zr += c * sk * x[k];
            double sn = cc * sk - sm;
            sm = sk;
            sk = sn;
        }
        return zr;
    }
    int64_t ix[4];
    double w[4];
    size_t n = vtci_rail_shape(m, xi, ix, w, NULL);
    for (size_t q = 0; q < n; q++) {
        if (f)
            f[ix[q]] += P * w[q];
        else
            zr += w[q] * x[ix[q]];
    }
    return zr;
}

int vtc_model_force(const vtc_model *m, double t, const double *x, double *f)
{
    if (!m || !x || !f || !isfinite(t))
        return VTC_EINVAL;
    memcpy(f, m->fg, m->n * sizeof *f);
    for (int j = 0; j < 4; j++) {
        double xw = m->p.x_start_m + m->woff[j] + m->p.speed_m_s * t, z0 = 0.0;
        double zr = rail_point(m, xw - m->origin0, x, 0.0, NULL);
        int rc = vtci_model_irreg(m, xw, NULL, &z0);
        if (rc)
            return rc;
        double d = x[m->iv + 6 + (size_t)j] - zr - z0;
        double P = d > 0.0 ? pow(d / m->G, 1.5) : 0.0;
        rail_point(m, xw - m->origin0, x, P, f);
        f[m->iv + 6 + (size_t)j] -= 2.0 * P;
    }
    return VTC_OK;
}
