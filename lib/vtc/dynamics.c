/* libvtc: the equations of motion of a run, shared by
 * Zhai's method and the SUNDIALS integrators: the right-hand side, the
 * contact part of the Jacobian as plain CSC, the divergence check, the
 * wheel positions and the element rail's section travelling with the
 * vehicle. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_assemble.h"
#include "vtci_contact.h"
#include "vtci_csc.h"
#include "vtci_dynamics.h"
#include "vtci_irreg.h"
#include "vtci_model.h"
#include "vtci_params.h"
#include "vtci_rail.h"
#include "vtci_sim.h"
#include "vtci_simd.h"
#include "vtci_support.h"
#include "vtci_speed.h"

double
vtci_wheel_x(const vtc_sim *s, int j, double t)
{
    const vtc_model *m = s->m;
    if (!m->spd.n)
        return m->p.x_start_m + m->woff[j] + s->speed * t;
    if (t < 0.0) { /* the run-in (start.c): the start speed before t = 0 */
        double v0;
        vtci_speed_eval(&m->spd, 0.0, NULL, &v0, NULL);
        return m->p.x_start_m + m->woff[j] + v0 * t;
    }
    /* (x_start + woff) + v t for a constant table: the same operations */
    double d;
    vtci_speed_eval(&m->spd, t, &d, NULL, NULL);
    return m->p.x_start_m + m->woff[j] + d;
}

/* The element rail's contact: the four wheels' rail shapes, gaps and
 * compliances first (gaps), then their Hertz forces together (the
 * Timoshenko rail's Newton iterations interleaved), then the loads in
 * wheel order (loads) -- the operations of one wheel after the other,
 * reordered only between wheels, which read x and write a (check_kern). */
typedef struct contact {
    int64_t ix[4][4];
    double w[4][4], d[4], gl[4], zr[4], z0[4];
    size_t c[4];
} contact;

static int
contact_gaps(vtc_sim *s, double t, const double *x, contact *k)
{
    const vtc_model *m = s->m;
    double xw[4], xi[4];
    for (int j = 0; j < 4; j++) {
        xw[j] = vtci_wheel_x(s, j, t);
        xi[j] = xw[j] - s->origin;
    }
    vtci_rail_load_points(m, xi, k->ix, k->w, k->c, k->gl);
    for (int j = 0; j < 4; j++) {
        k->zr[j] = 0.0;
        k->z0[j] = 0.0;
        for (size_t q = 0; q < k->c[j]; q++)
            k->zr[j] += k->w[j][q] * x[k->ix[j][q]];
        int rc = vtci_irregs_eval(&m->irr, xw[j], s->hints + (size_t)j * m->irr.n, &k->z0[j]);
        if (rc)
            return rc;
        vtci_flats_add_z0(&m->flats, j, xw[j] - m->p.x_start_m - m->woff[j], &k->z0[j]);
        k->d[j] = x[m->iv + 6 + (size_t)j] - k->zr[j] - k->z0[j];
        if (!(k->gl[j] > 0.0))
            k->gl[j] = 0.0;
    }
    return VTC_OK;
}

static void
contact_loads(vtc_sim *s, contact *k, const double *P, double *a)
{
    const vtc_model *m = s->m;
    for (int j = 0; j < 4; j++) {
        if (k->gl[j] > 0.0)
            k->zr[j] += k->gl[j] * P[j]; /* the rail top under the wheel */
        for (size_t q = 0; q < k->c[j]; q++)
            a[k->ix[j][q]] += P[j] * k->w[j][q];
        a[m->iv + 6 + (size_t)j] -= 2.0 * P[j];
        s->P[j] = P[j];
        s->zr[j] = k->zr[j];
        s->z0[j] = k->z0[j];
    }
}

/* a = M^-1 (F(t, x) - C v - K x); records P, z_r, z0 under the wheels */
int
vtci_sim_accel(vtc_sim *s, double t, const double *x, const double *v, double *a)
{
    const vtc_model *m = s->m;
    if (m->rail == VTC_RAIL_ELEMENT) {
        contact k;
        double P[4];
        int rc = contact_gaps(s, t, x, &k);
#if VTCI_SIMD
        if (!rc && m->simd && (k.gl[0] > 0.0 || k.gl[1] > 0.0 || k.gl[2] > 0.0 || k.gl[3] > 0.0)) {
            /* the Newton iterations beside the restoring forces: their
             * chains of divisions and square roots overlap the stencil's
             * arithmetic (the same values: the loads go in afterwards) */
            vtci_hertz4 hz;
            vtci_hertz4_start_avx2(&hz, k.d, m->G, k.gl);
            vtci_model_kc_fast_hook(m, x, v, a, vtci_hertz4_step_avx2, &hz);
            vtci_support_forces(m, s->origin, x, v, a);
            vtci_hertz4_finish_avx2(&hz, P);
            contact_loads(s, &k, P, a);
            vtci_model_minv(m, a);
            return VTC_OK;
        }
#endif
        vtci_model_kc_fast(m, x, v, a); /* a = F_g - K x - C v */
        vtci_support_forces(m, s->origin, x, v, a);
        if (rc)
            return rc;
        vtci_hertz_series_n(4, k.d, m->G, k.gl, P);
        contact_loads(s, &k, P, a);
        vtci_model_minv(m, a);
        return VTC_OK;
    }
    vtci_model_kc_fast(m, x, v, a); /* a = F_g - K x - C v */
    vtci_support_forces(m, s->origin, x, v, a);
    for (int j = 0; j < 4; j++) {
        double xw = vtci_wheel_x(s, j, t);
        size_t c = vtci_rail_shape(m, xw - s->origin, s->ix, s->w, NULL);
        double zr = 0.0, z0 = 0.0;
        for (size_t q = 0; q < c; q++)
            zr += s->w[q] * x[s->ix[q]];
        int rc = vtci_irregs_eval(&m->irr, xw, s->hints + (size_t)j * m->irr.n, &z0);
        if (rc)
            return rc;
        vtci_flats_add_z0(&m->flats, j, xw - m->p.x_start_m - m->woff[j], &z0);
        double d = x[m->iv + 6 + (size_t)j] - zr - z0, P;
        double gl = vtci_rail_local(m, xw - s->origin);
        if (gl > 0.0) {
            double k;
            P = vtci_hertz_series(d, m->G, gl, &k);
            zr += gl * P; /* the rail top under the wheel */
        } else {
            P = vtci_hertz_force(d, m->G);
        }
        for (size_t q = 0; q < c; q++)
            a[s->ix[q]] += P * s->w[q];
        a[m->iv + 6 + (size_t)j] -= 2.0 * P;
        s->P[j] = P;
        s->zr[j] = zr;
        s->z0[j] = z0;
    }
    vtci_model_minv(m, a);
    return VTC_OK;
}

/* Shift the element rail's section by one bay: drop the rear bay, append a
 * bay at rest in front (the mesh is uniform, so M, C, K are unchanged). */
void
vtci_shift_array(const vtc_model *m, double *y)
{
    size_t J = m->nj, e = (size_t)m->e;
    /* rail nodes: new node j <- old node j + e */
    for (size_t j = 0; j <= J; j++) {
        size_t o = j + e;
        double wv = 0.0, tv = 0.0;
        if (o <= J) {
            if (o != J)
                wv = y[2 * o - 1];
            tv = (o == J) ? y[2 * J - 1] : y[2 * o];
        }
        if (j != 0 && j != J)
            y[2 * j - 1] = wv;
        if (j == 0)
            y[0] = tv;
        else if (j == J)
            y[2 * J - 1] = tv;
        else
            y[2 * j] = tv;
    }
    size_t ns = m->ns;
    memmove(y + m->is, y + m->is + 1, (ns - 1) * sizeof *y);
    y[m->is + ns - 1] = 0.0;
    memmove(y + m->ib, y + m->ib + 1, (ns - 1) * sizeof *y);
    y[m->ib + ns - 1] = 0.0;
}

/* The divergence check's sum: x[i]^2 + a[i]^2 1e-12 from i0 on, then
 * z_r + P of each wheel; only whether it is finite matters. */
static double
check_sum(const vtc_sim *s, size_t i0)
{
    double sum = 0.0;
    for (size_t i = i0; i < s->m->n; i++)
        sum += s->x[i] * s->x[i] + s->a[i] * s->a[i] * 1e-12;
    for (int j = 0; j < 4; j++)
        sum += s->zr[j] + s->P[j];
    return sum;
}

static int
fours_tame(const double *v)
{
    return fabs(v[0]) < 1e300 && fabs(v[1]) < 1e300 && fabs(v[2]) < 1e300 && fabs(v[3]) < 1e300;
}

/* Whether the sum of x[i]^2 + a[i]^2 1e-12 over i < n (the check's terms
 * of the track, each >= 0), added in any order, is below 1e300 (so each
 * term is finite).  When it is, and the sum of the other terms is below
 * 1e300 with each z_r and P below 1e300, every partial sum of the whole
 * sum in the check's order is below about 1e301: the whole sum is finite,
 * and the check may leave the track's terms out; otherwise it adds them
 * all in its order.  Four partial sums here (vectorised); the check's
 * decision is the same. */
static int
state_tame(const double *x, const double *a, size_t n)
{
    double p[4] = {0.0, 0.0, 0.0, 0.0};
    size_t i = 0;
    for (; i + 4 <= n; i += 4)
        for (int q = 0; q < 4; q++)
            p[q] += x[i + q] * x[i + q] + a[i + q] * a[i + q] * 1e-12;
    for (; i < n; i++)
        p[0] += x[i] * x[i] + a[i] * a[i] * 1e-12;
    double t = (p[0] + p[1]) + (p[2] + p[3]);
    return t < 1e300; /* false for inf and NaN */
}

int
vtci_sim_check(vtc_sim *s)
{
    const vtc_model *m = s->m;
    /* the whole state every 32 steps (a non-finite value anywhere reaches
     * the wheels through the coupling within a few steps); the vehicle,
     * the rail under the wheels and the contact forces every step */
    size_t i0 = (s->step % 32 == 0) ? 0 : m->iv;
    int tame = i0 == 0 && state_tame(s->x, s->a, m->iv);
    double sum = check_sum(s, tame ? m->iv : i0);
    if (tame && !(fabs(sum) < 1e300 && fours_tame(s->zr) && fours_tame(s->P)))
        sum = check_sum(s, 0); /* near overflow: the sum as it is, in its order */
    if (!isfinite(sum)) {
        vtci_sim_msg(s, "diverged at t=%.6g s, x=%.6g m: the state is not finite", s->t,
                     vtci_wheel_x(s, 0, s->t));
        return VTC_EDIVERGED;
    }
    double lim = m->p.runaway_m;
    static const char *const nm[VTCI_NV] = {"z_c",     "beta_c", "z_t1", "beta_t1", "z_t2",
                                            "beta_t2", "z_w1",   "z_w2", "z_w3",    "z_w4"};
    for (size_t k = 0; k < VTCI_NV; k++)
        if (fabs(s->x[m->iv + k]) > lim) {
            vtci_sim_msg(s, "diverged at t=%.6g s, x=%.6g m: |%s| = %.4g exceeds runaway_m = %g m",
                         s->t, vtci_wheel_x(s, 0, s->t), nm[k], fabs(s->x[m->iv + k]), lim);
            return VTC_EDIVERGED;
        }
    for (int j = 0; j < 4; j++)
        if (fabs(s->zr[j]) > lim) {
            vtci_sim_msg(
                s,
                "diverged at t=%.6g s, x=%.6g m: rail under wheel %d moved %.4g m (runaway_m = %g m)",
                s->t, vtci_wheel_x(s, 0, s->t), j + 1, fabs(s->zr[j]), lim);
            return VTC_EDIVERGED;
        }
    return VTC_OK;
}

double
vtci_next_shift_time(const vtc_sim *s)
{
    const vtc_model *m = s->m;
    if (m->rail != VTC_RAIL_ELEMENT)
        return HUGE_VAL;
    /* x_w4(t) - origin = margin + l_s */
    double d = s->origin + m->margin + m->p.sleeper_spacing_m - m->p.x_start_m - m->woff[3];
    return m->spd.n ? vtci_speed_time(&m->spd, d) : d / s->speed;
}

/* ---- the contact Jacobian ---- */
/* rail DOFs a wheel can load between two section shifts (element rail), or
 * all modes (modal rail) */
static size_t
wheel_dofs(const vtc_sim *s, int j, int64_t *out, size_t cap)
{
    const vtc_model *m = s->m;
    size_t k = 0;
    if (m->rail == VTC_RAIL_MODAL) {
        for (int32_t q = 0; q < m->nm && k < cap; q++)
            out[k++] = q;
        return k;
    }
    double ls = m->p.sleeper_spacing_m, d = m->woff[j] - m->woff[3];
    double lo = m->margin + d - ls, hi = m->margin + d + 2.0 * ls;
    long e0 = (long)floor(lo / m->h), e1 = (long)ceil(hi / m->h);
    if (e0 < 0)
        e0 = 0;
    if (e1 > (long)m->nj)
        e1 = (long)m->nj;
    for (long node = e0; node <= e1 && k + 2 <= cap; node++) {
        /* w_j at 2j-1 (not at the pinned ends), theta_j at 2j (theta_J at 2J-1) */
        size_t jn = (size_t)node;
        if (jn != 0 && jn != m->nj)
            out[k++] = (int64_t)(2 * jn - 1);
        out[k++] = jn == 0 ? 0 : (jn == m->nj ? (int64_t)(2 * m->nj - 1) : (int64_t)(2 * jn));
    }
    return k;
}

static int
cmp_i64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

int
vtci_sim_contact_pattern(const vtc_sim *s, vtc_csc *P)
{
    /* the union over the wheels of the dense blocks S_j x S_j, S_j = the
     * wheel's rail DOFs and its own */
    const vtc_model *m = s->m;
    size_t n = m->n, ns[4];
    memset(P, 0, sizeof *P);
    int64_t *set[4] = {NULL, NULL, NULL, NULL};
    unsigned char *in = calloc(4 * (n ? n : 1), 1);
    int64_t *mark = malloc((n ? n : 1) * sizeof *mark);
    P->colptr = calloc(n + 1, sizeof *P->colptr);
    int rc = (in && mark && P->colptr) ? VTC_OK : VTC_ENOMEM;
    for (int j = 0; j < 4 && !rc; j++) {
        set[j] = malloc(4097 * sizeof *set[j]);
        if (!set[j]) {
            rc = VTC_ENOMEM;
            break;
        }
        ns[j] = wheel_dofs(s, j, set[j], 4096);
        set[j][ns[j]++] = (int64_t)(m->iv + 6 + (size_t)j);
        for (size_t a = 0; a < ns[j]; a++)
            in[(size_t)j * n + (size_t)set[j][a]] = 1;
    }
    /* two passes over the columns: count, then fill and sort */
    for (int pass = 0; pass < 2 && !rc; pass++) {
        for (size_t i = 0; i < n; i++)
            mark[i] = -1;
        int64_t w = 0;
        for (size_t c = 0; c < n; c++) {
            int64_t c0 = w;
            for (int j = 0; j < 4; j++) {
                if (!in[(size_t)j * n + c])
                    continue;
                for (size_t a = 0; a < ns[j]; a++) {
                    int64_t r = set[j][a];
                    if (mark[r] == (int64_t)c)
                        continue;
                    mark[r] = (int64_t)c;
                    if (pass)
                        P->rowind[w] = r;
                    w++;
                }
            }
            if (pass)
                qsort(P->rowind + c0, (size_t)(w - c0), sizeof *P->rowind, cmp_i64);
            else
                P->colptr[c + 1] = w;
        }
        if (!pass) {
            P->nnz = w;
            P->rowind = malloc((size_t)(w ? w : 1) * sizeof *P->rowind);
            P->val = calloc((size_t)(w ? w : 1), sizeof *P->val);
            if (!P->rowind || !P->val)
                rc = VTC_ENOMEM;
        }
    }
    for (int j = 0; j < 4; j++)
        free(set[j]);
    free(in);
    free(mark);
    if (rc) {
        vtci_csc_free(P);
        return rc;
    }
    P->nrows = P->ncols = (int64_t)n;
    return VTC_OK;
}

int
vtci_sim_contact_jacobian(vtc_sim *s, double t, const double *x, const double *scale, vtc_csc *J)
{
    const vtc_model *m = s->m;
    for (int j = 0; j < 4; j++) {
        double xw = vtci_wheel_x(s, j, t), z0 = 0.0, zr = 0.0;
        size_t cnt = vtci_rail_shape(m, xw - s->origin, s->ix, s->w, NULL);
        for (size_t q = 0; q < cnt; q++)
            zr += s->w[q] * x[s->ix[q]];
        if (vtci_irregs_eval(&m->irr, xw, NULL, &z0))
            return VTC_ECALLBACK;
        vtci_flats_add_z0(&m->flats, j, xw - m->p.x_start_m - m->woff[j], &z0);
        size_t zw = m->iv + 6 + (size_t)j;
        double d = x[zw] - zr - z0;
        if (!(d > 0.0))
            continue;
        double gl = vtci_rail_local(m, xw - s->origin), k = vtci_hertz_slope(d, m->G);
        if (gl > 0.0)
            vtci_hertz_series(d, m->G, gl, &k);
        int rc = vtci_contact_block_add(J, s->ix, s->w, cnt, (int64_t)zw, k, scale);
        if (rc)
            return rc;
    }
    return VTC_OK;
}
