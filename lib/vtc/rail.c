/* libvtc: the rail's shape functions and element matrices: cubic
 * Hermite (Euler) or interdependent-interpolation (Timoshenko) elements
 * between the pinned section ends, or the modes of a simply supported
 * rail. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "vtci_model.h"
#include "vtci_rail.h"
#include "vtci_simd.h"

#if VTCI_SIMD
#include <immintrin.h>
#endif

static const double pi = 3.14159265358979323846264338327950288;

int64_t
vtci_rail_w(const vtc_model *m, size_t j)
{
    return (j == 0 || j >= m->nj) ? -1 : (int64_t)(2 * j - 1);
}

int64_t
vtci_rail_theta(const vtc_model *m, size_t j)
{
    return j == 0 ? 0 : (j >= m->nj ? (int64_t)(2 * m->nj - 1) : (int64_t)(2 * j));
}

/* ---- Timoshenko element (docs/vtc-model.md §3.4) ---- */
int
vtci_rail_timoshenko(const vtc_params *p)
{
    return p->rail_beam == VTC_BEAM_TIMOSHENKO ||
           (p->rail_beam == VTC_BEAM_AUTO && p->rail_model == VTC_RAIL_ELEMENT);
}

double
vtci_rail_phi(const vtc_params *p, double h)
{
    if (!vtci_rail_timoshenko(p))
        return 0.0;
    double A = p->rail_mass_kg_m / p->rail_density_kg_m3;
    return 12.0 * p->rail_EI_N_m2 /
           (p->rail_shear_coefficient * p->rail_shear_modulus_Pa * A * h * h);
}

/* Interdependent interpolation of the Timoshenko element of length h (s =
 * xi / h in [0, 1], DOFs w_a, psi_a, w_b, psi_b): the deflection N, the
 * cross-section rotation P and their s-derivatives dN, dP.  They solve the
 * static homogeneous Timoshenko equations exactly; phi = 0 gives the
 * Hermite cubics and psi = w'. */
static void
timo_shape(double s, double h, double phi, double N[4], double dN[4], double P[4], double dP[4])
{
    double q = 1.0 / (1.0 + phi), s2 = s * s, s3 = s2 * s;
    N[0] = q * (2.0 * s3 - 3.0 * s2 - phi * s + 1.0 + phi);
    N[1] = q * h * (s3 - (2.0 + 0.5 * phi) * s2 + (1.0 + 0.5 * phi) * s);
    N[2] = -q * (2.0 * s3 - 3.0 * s2 - phi * s);
    N[3] = q * h * (s3 - (1.0 - 0.5 * phi) * s2 - 0.5 * phi * s);
    dN[0] = q * (6.0 * s2 - 6.0 * s - phi);
    dN[1] = q * h * (3.0 * s2 - (4.0 + phi) * s + 1.0 + 0.5 * phi);
    dN[2] = -dN[0];
    dN[3] = q * h * (3.0 * s2 - (2.0 - phi) * s - 0.5 * phi);
    P[0] = 6.0 * q / h * (s2 - s);
    P[1] = q * (3.0 * s2 - (4.0 + phi) * s + 1.0 + phi);
    P[2] = -P[0];
    P[3] = q * (3.0 * s2 - (2.0 - phi) * s);
    dP[0] = 6.0 * q / h * (2.0 * s - 1.0);
    dP[1] = q * (6.0 * s - 4.0 - phi);
    dP[2] = -dP[0];
    dP[3] = q * (6.0 * s - 2.0 + phi);
}

static void
timoshenko(const vtc_params *p, double h, double ke[4][4], double me[4][4], double ml[4])
{
    double EI = p->rail_EI_N_m2, mr = p->rail_mass_kg_m;
    double A = mr / p->rail_density_kg_m3,
           kGA = p->rail_shear_coefficient * p->rail_shear_modulus_Pa * A;
    double rI = mr * EI / (p->rail_youngs_modulus_Pa * A); /* rho I = m_r I / A */
    double phi = vtci_rail_phi(p, h);
    /* 4-point Gauss-Legendre: exact for the degree-6 integrands */
    static const double gx[4] = {-0.861136311594052575, -0.339981043584856265, 0.339981043584856265,
                                 0.861136311594052575};
    static const double gw[4] = {0.347854845137453857, 0.652145154862546143, 0.652145154862546143,
                                 0.347854845137453857};
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++)
            ke[a][b] = me[a][b] = 0.0;
    for (int g = 0; g < 4; g++) {
        double N[4], dN[4], P[4], dP[4], wq = 0.5 * h * gw[g];
        timo_shape(0.5 * (1.0 + gx[g]), h, phi, N, dN, P, dP);
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) {
                double ga = dN[a] / h - P[a], gb = dN[b] / h - P[b];
                ke[a][b] += wq * (EI * dP[a] * dP[b] / (h * h) + kGA * ga * gb);
                me[a][b] += wq * (mr * N[a] * N[b] + rI * P[a] * P[b]);
            }
    }
    /* lumped: half the mass on each w; the Euler lumping's m h^3 / 4 per
     * element end plus the element's own rotary inertia rho I h / 2 */
    ml[0] = ml[2] = 0.5 * mr * h;
    ml[1] = ml[3] = 0.25 * mr * h * h * h + 0.5 * rI * h;
}

void
vtci_rail_element(const vtc_params *p, double h, double ke[4][4], double me[4][4], double ml[4])
{
    if (vtci_rail_timoshenko(p)) {
        timoshenko(p, h, ke, me, ml);
        return;
    }
    /* Euler: the cubic Hermite element */
    double EI = p->rail_EI_N_m2, mr = p->rail_mass_kg_m;
    const double k0[4][4] = {{12, 6 * h, -12, 6 * h},
                             {6 * h, 4 * h * h, -6 * h, 2 * h * h},
                             {-12, -6 * h, 12, -6 * h},
                             {6 * h, 2 * h * h, -6 * h, 4 * h * h}};
    const double m0[4][4] = {{156, 22 * h, 54, -13 * h},
                             {22 * h, 4 * h * h, 13 * h, -3 * h * h},
                             {54, 13 * h, 156, -22 * h},
                             {-13 * h, -3 * h * h, -22 * h, 4 * h * h}};
    double kf = EI / (h * h * h), mf = mr * h / 420.0;
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) {
            ke[a][b] = kf * k0[a][b];
            me[a][b] = mf * m0[a][b];
        }
    /* lumped: half the element's mass on each node's w; rotary inertia
     * m h^3 / 4 per element end (m h^3 / 2 per interior node) */
    ml[0] = ml[2] = 0.5 * mr * h;
    ml[1] = ml[3] = 0.25 * mr * h * h * h;
}

double
vtci_rail_local(const vtc_model *m, double xi)
{
    const vtc_params *p = &m->p;
    if (m->rail != VTC_RAIL_ELEMENT || !vtci_rail_timoshenko(p))
        return 0.0;
    double h = m->h, u = xi / h;
    if (u < 0.0)
        u = 0.0;
    size_t k = (size_t)u;
    if (k >= m->nj)
        k = m->nj - 1;
    double s = u - (double)k;
    if (!(s > 1e-9) || !(s < 1.0 - 1e-9))
        return 0.0;
    /* the element clamped at both nodes, split at the load: the two
     * sub-elements' stiffness at the load point (a 2 x 2 of w, psi) */
    double EI = p->rail_EI_N_m2, A = p->rail_mass_kg_m / p->rail_density_kg_m3;
    double kGA = p->rail_shear_coefficient * p->rail_shear_modulus_Pa * A;
    double a = s * h, b = (1.0 - s) * h;
    double pa = 12.0 * EI / (kGA * a * a), pb = 12.0 * EI / (kGA * b * b);
    double ca = EI / ((1.0 + pa) * a * a * a), cb = EI / ((1.0 + pb) * b * b * b);
    double k11 = 12.0 * (ca + cb), k12 = 6.0 * (b * cb - a * ca);
    double k22 = (4.0 + pa) * a * a * ca + (4.0 + pb) * b * b * cb;
    return k22 / (k11 * k22 - k12 * k12);
}

size_t
vtci_rail_shape(const vtc_model *m, double xi, int64_t *idx, double *w, double *work)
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
    if (vtci_rail_timoshenko(&m->p)) {
        double dN[4], P[4], dP[4];
        timo_shape(s, h, m->phi, N, dN, P, dP);
    }
    int64_t g[4] = {vtci_rail_w(m, k), vtci_rail_theta(m, k), vtci_rail_w(m, k + 1),
                    vtci_rail_theta(m, k + 1)};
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

double
vtci_rail_point(const vtc_model *m, double xi, const double *x, double P, double *f)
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

/* ---- the four wheels' load points together (the element rail's contact) ---- */
static void
load_points_one_by_one(const vtc_model *m, const double *xi, int64_t (*ix)[4], double (*w)[4],
                       size_t *c, double *g)
{
    for (int j = 0; j < 4; j++) {
        c[j] = vtci_rail_shape(m, xi[j], ix[j], w[j], NULL);
        g[j] = vtci_rail_local(m, xi[j]);
    }
}

#if VTCI_SIMD
/* the (index, weight) pairs of the four points from their elements kk[j]
 * and the weights n[r][j] of the element's DOFs, as vtci_rail_shape */
static void
scatter_points(const vtc_model *m, const double *kk, double (*n)[4], int64_t (*ix)[4],
               double (*w)[4], size_t *c)
{
    for (int j = 0; j < 4; j++) {
        size_t k = (size_t)kk[j];
        int64_t gi[4] = {vtci_rail_w(m, k), vtci_rail_theta(m, k), vtci_rail_w(m, k + 1),
                         vtci_rail_theta(m, k + 1)};
        size_t cnt = 0;
        for (int r = 0; r < 4; r++) {
            if (gi[r] < 0)
                continue;
            ix[j][cnt] = gi[r];
            w[j][cnt] = n[r][j];
            cnt++;
        }
        c[j] = cnt;
    }
}

/* The element rail's shapes and (Timoshenko) compliances at four load
 * points, one per lane: the operations of vtci_rail_shape (the Hermite
 * cubics, or timo_shape's N) and vtci_rail_local on each, in the same
 * order (no FMA: the same bits). */
VTCI_AVX2 static void
load_points_avx2(const vtc_model *m, const double *xi, int64_t (*ix)[4], double (*w)[4], size_t *c,
                 double *g)
{
    const vtc_params *p = &m->p;
    double h = m->h, phi = m->phi, q = 1.0 / (1.0 + phi);
    double EI = p->rail_EI_N_m2, A = p->rail_mass_kg_m / p->rail_density_kg_m3;
    double kGA = p->rail_shear_coefficient * p->rail_shear_modulus_Pa * A;
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), vh = _mm256_set1_pd(h);
    __m256d u = _mm256_div_pd(_mm256_loadu_pd(xi), vh);
    u = _mm256_blendv_pd(u, zero, _mm256_cmp_pd(u, zero, _CMP_LT_OQ));
    __m256d kd = _mm256_round_pd(u, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
    kd = _mm256_min_pd(kd, _mm256_set1_pd((double)(m->nj - 1)));
    __m256d s = _mm256_sub_pd(u, kd);
    __m256d s2 = _mm256_mul_pd(s, s), s3 = _mm256_mul_pd(s2, s);
    const __m256d two = _mm256_set1_pd(2.0), three = _mm256_set1_pd(3.0);
    double kk[4], n[4][4];
    _mm256_storeu_pd(kk, kd);
    if (!vtci_rail_timoshenko(p)) {
        /* the Hermite cubics; no compliance */
        __m256d N0 =
            _mm256_add_pd(_mm256_sub_pd(one, _mm256_mul_pd(three, s2)), _mm256_mul_pd(two, s3));
        __m256d N1 = _mm256_mul_pd(vh, _mm256_add_pd(_mm256_sub_pd(s, _mm256_mul_pd(two, s2)), s3));
        __m256d N2 = _mm256_sub_pd(_mm256_mul_pd(three, s2), _mm256_mul_pd(two, s3));
        __m256d N3 = _mm256_mul_pd(vh, _mm256_sub_pd(s3, s2));
        _mm256_storeu_pd(g, zero);
        _mm256_storeu_pd(n[0], N0);
        _mm256_storeu_pd(n[1], N1);
        _mm256_storeu_pd(n[2], N2);
        _mm256_storeu_pd(n[3], N3);
        _mm256_zeroupper(); /* the rest is SSE code (gcc leaves it out here) */
        scatter_points(m, kk, n, ix, w, c);
        return;
    }
    /* timo_shape's N */
    __m256d vphi = _mm256_set1_pd(phi);
    __m256d vq = _mm256_set1_pd(q), qh = _mm256_set1_pd(q * h);
    __m256d cub = _mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(two, s3), _mm256_mul_pd(three, s2)),
                                _mm256_mul_pd(vphi, s));
    __m256d N0 = _mm256_mul_pd(vq, _mm256_add_pd(_mm256_add_pd(cub, one), vphi));
    __m256d N1 = _mm256_mul_pd(
        qh, _mm256_add_pd(_mm256_sub_pd(s3, _mm256_mul_pd(_mm256_set1_pd(2.0 + 0.5 * phi), s2)),
                          _mm256_mul_pd(_mm256_set1_pd(1.0 + 0.5 * phi), s)));
    __m256d N2 = _mm256_mul_pd(_mm256_set1_pd(-q), cub);
    __m256d N3 = _mm256_mul_pd(
        qh, _mm256_sub_pd(_mm256_sub_pd(s3, _mm256_mul_pd(_mm256_set1_pd(1.0 - 0.5 * phi), s2)),
                          _mm256_mul_pd(_mm256_set1_pd(0.5 * phi), s)));
    /* vtci_rail_local */
    __m256d ok = _mm256_and_pd(_mm256_cmp_pd(s, _mm256_set1_pd(1e-9), _CMP_GT_OQ),
                               _mm256_cmp_pd(s, _mm256_set1_pd(1.0 - 1e-9), _CMP_LT_OQ));
    __m256d a = _mm256_mul_pd(s, vh), b = _mm256_mul_pd(_mm256_sub_pd(one, s), vh);
    __m256d vk = _mm256_set1_pd(kGA), c12 = _mm256_set1_pd(12.0 * EI), vEI = _mm256_set1_pd(EI);
    __m256d pa = _mm256_div_pd(c12, _mm256_mul_pd(_mm256_mul_pd(vk, a), a));
    __m256d pb = _mm256_div_pd(c12, _mm256_mul_pd(_mm256_mul_pd(vk, b), b));
    __m256d ca = _mm256_div_pd(
        vEI, _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_add_pd(one, pa), a), a), a));
    __m256d cb = _mm256_div_pd(
        vEI, _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_add_pd(one, pb), b), b), b));
    __m256d k11 = _mm256_mul_pd(_mm256_set1_pd(12.0), _mm256_add_pd(ca, cb));
    __m256d k12 = _mm256_mul_pd(_mm256_set1_pd(6.0),
                                _mm256_sub_pd(_mm256_mul_pd(b, cb), _mm256_mul_pd(a, ca)));
    __m256d four = _mm256_set1_pd(4.0);
    __m256d k22 = _mm256_add_pd(
        _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_add_pd(four, pa), a), a), ca),
        _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_add_pd(four, pb), b), b), cb));
    __m256d gv =
        _mm256_div_pd(k22, _mm256_sub_pd(_mm256_mul_pd(k11, k22), _mm256_mul_pd(k12, k12)));
    _mm256_storeu_pd(g, _mm256_and_pd(gv, ok));
    _mm256_storeu_pd(n[0], N0);
    _mm256_storeu_pd(n[1], N1);
    _mm256_storeu_pd(n[2], N2);
    _mm256_storeu_pd(n[3], N3);
    _mm256_zeroupper();
    scatter_points(m, kk, n, ix, w, c);
}
#endif

void
vtci_rail_load_points(const vtc_model *m, const double *xi, int64_t (*ix)[4], double (*w)[4],
                      size_t *c, double *g)
{
#if VTCI_SIMD
    if (m->simd && m->rail == VTC_RAIL_ELEMENT) {
        load_points_avx2(m, xi, ix, w, c, g);
        return;
    }
#endif
    load_points_one_by_one(m, xi, ix, w, c, g);
}
