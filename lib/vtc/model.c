/* libvtc: the model -- derived parameters, the layout of the
 * element or modal rail, creation (assembly and the step limit are in
 * assemble.c and stability.c), accessors, DOF names, the irregularity API
 * and the nonlinear force F(t, X). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vtci_assemble.h"
#include "vtci_contact.h"
#include "vtci_csc.h"
#include "vtci_irreg.h"
#include "vtci_support.h"
#include "vtci_model.h"
#include "vtci_params.h"
#include "vtci_rail.h"
#include "vtci_stability.h"

static const double pi = 3.14159265358979323846264338327950288;

int
vtc_ballast_pyramid(const vtc_params *pin, double *mass, double *Kb, double *Kf)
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
        /* prism variant (docs/vtc-model.md §5.2): the cones are truncated at the
         * sleeper pitch below h0 */
        double V0 = h0 * (le * lb + (le + lb) * h0 * t + 4.0 / 3.0 * h0 * h0 * t * t);
        mb = rho * (V0 + ls * (le * (hb - h0) + t * (hb * hb - h0 * h0)));
        double k1 = 2.0 * (le - lb) * p.ballast_modulus_Pa * t /
                    log(le * (lb + 2.0 * h0 * t) / (lb * (le + 2.0 * h0 * t)));
        double k2 =
            p.ballast_modulus_Pa * ls * 2.0 * t / log((le + 2.0 * hb * t) / (le + 2.0 * h0 * t));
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

/* ---- names ---- */
static int
make_names(vtc_model *m)
{
    m->dof_names = calloc(m->n, sizeof *m->dof_names);
    if (!m->dof_names)
        return VTC_ENOMEM;
    static const char *const veh[VTCI_NV] = {"z_c_m",  "beta_c_rad",  "z_t1_m", "beta_t1_rad",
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

/* ---- creation ---- */
static double
grid_floor(double x, double x0, double ls)
{
    return x0 + floor((x - x0) / ls + 1e-9) * ls;
}

int
vtc_model_create(vtc_model **out, const vtc_params *pin)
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
    /* the theory used (rail_beam = 2: by the rail model) */
    m->p.rail_beam = vtci_rail_timoshenko(&p) ? VTC_BEAM_TIMOSHENKO : VTC_BEAM_EULER;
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
    m->P0 =
        p.gravity_m_s2 * (p.car_mass_kg / 8.0 + p.bogie_mass_kg / 4.0 + p.wheelset_mass_kg / 2.0);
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
        m->phi = vtci_rail_phi(&p, m->h);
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

    rc = vtci_assemble(m);
    if (!rc)
        rc = make_names(m);
    if (!rc)
        rc = vtci_stability(m);
    if (rc) {
        vtc_model_free(m);
        return rc;
    }
    m->dt = p.dt_s;
    *out = m;
    return VTC_OK;
}

void
vtc_model_free(vtc_model *m)
{
    if (!m)
        return;
    vtci_csc_free(&m->K);
    vtci_csc_free(&m->C);
    vtci_csc_free(&m->Mcsc);
    free(m->M);
    free(m->minv_block);
    free(m->kc_ptr);
    free(m->kc_col);
    free(m->kc_k);
    free(m->kc_c);
    free(m->gen_rows);
    free(m->gen_q0);
    free(m->gen_grp);
    free(m->mband.l);
    free(m->fg);
    vtci_irregs_free(&m->irr);
    vtci_flats_free(&m->flats);
    vtci_support_free(m);
    vtci_speed_free(&m->spd);
    if (m->dof_names)
        for (size_t i = 0; i < m->n; i++)
            free(m->dof_names[i]);
    free(m->dof_names);
    free(m);
}

const char *
vtc_model_errmsg(const vtc_model *m)
{
    return m ? m->msg : "no model";
}

int
vtc_model_params(const vtc_model *m, vtc_params *out)
{
    if (!m || !out || out->size < sizeof(uint32_t) || out->size > sizeof(vtc_params))
        return VTC_EINVAL;
    uint32_t size = out->size; /* the caller's struct may be older and smaller */
    memcpy(out, &m->p, size);
    out->size = size;
    return VTC_OK;
}

int
vtc_model_derived(const vtc_model *m, vtc_derived *out)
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
    d.primary_static_deflection_m = (p->car_mass_kg / 4.0 + p->bogie_mass_kg / 2.0) *
                                    p->gravity_m_s2 / (2.0 * p->primary_stiffness_N_m);
    d.secondary_static_deflection_m =
        (p->car_mass_kg / 2.0) * p->gravity_m_s2 / (2.0 * p->secondary_stiffness_N_m);
    d.rail_length_m = m->L;
    d.element_length_m = m->rail == VTC_RAIL_ELEMENT ? m->h : 0.0;
    d.omega_max_rad_s = m->omega_max;
    d.zeta_max = m->zeta_max;
    d.dt_limit_s = m->dt_limit;
    d.dt_s = vtci_model_dt(m);
    memcpy(out, &d, out->size);
    return VTC_OK;
}

int
vtc_model_set_dt(vtc_model *m, double dt)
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

size_t
vtc_model_ndof(const vtc_model *m)
{
    return m ? m->n : 0;
}

const char *
vtc_model_dof_name(const vtc_model *m, size_t i)
{
    if (!m || i >= m->n)
        return NULL;
    return m->dof_names[i];
}

int
vtc_model_matrix(const vtc_model *m, int32_t which, vtc_csc *io)
{
    if (!m || !io)
        return VTC_EINVAL;
    const vtc_csc *a = which == VTC_MAT_M   ? &m->Mcsc
                       : which == VTC_MAT_C ? &m->C
                       : which == VTC_MAT_K ? &m->K
                                            : NULL;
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
/* ---- irregularities (irreg.c) ---- */
int
vtc_model_add_harmonic(vtc_model *m, double L, double A, double from, double to, double phase)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    return vtci_irregs_add_harmonic(&m->irr, L, A, from, to, phase);
}

int
vtc_model_add_cosine(vtc_model *m, double L, double A, double at)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    return vtci_irregs_add_cosine(&m->irr, L, A, at);
}

int
vtc_model_add_joint(vtc_model *m, double at, double angle, double depth)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    return vtci_irregs_add_joint(&m->irr, at, angle, depth);
}

int
vtc_model_add_profile(vtc_model *m, const double *x, const double *z, size_t n)
{
    if (!m || !x || !z)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    return vtci_irregs_add_profile(&m->irr, x, z, n);
}

int
vtc_model_add_psd(vtc_model *m, const vtc_psd_spec *s)
{
    if (!m || !s)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    return vtci_irregs_add_psd(&m->irr, s);
}

int
vtc_model_set_irreg_fn(vtc_model *m, vtc_irreg_fn fn, void *user)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    m->irr.fn = fn;
    m->irr.fn_user = user;
    return VTC_OK;
}

int
vtc_model_irreg(const vtc_model *m, double x, double *z)
{
    if (!m || !z || !isfinite(x))
        return VTC_EINVAL;
    return vtci_irregs_eval(&m->irr, x, NULL, z);
}

/* ---- support defects (support.c) ---- */
int
vtc_model_add_void(vtc_model *m, double at, int32_t sleepers, double gap)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    return vtci_support_add_void(m, at, sleepers, gap);
}

int
vtc_model_add_fastener(vtc_model *m, double at, double scale)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    return vtci_support_add_fastener(m, at, scale);
}

/* ---- wheel flats (flat.c) ---- */
int
vtc_model_add_flat(vtc_model *m, int32_t wheelset, double L, double D, int32_t shape, double angle)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    char msg[VTCI_MSG];
    msg[0] = '\0';
    int rc = vtci_flats_add(&m->flats, m->p.wheel_radius_m, wheelset, L, D, shape, angle, msg,
                            sizeof msg);
    if (rc && msg[0])
        vtci_model_msg(m, "%s", msg);
    return rc;
}

int
vtc_model_flat_z0(const vtc_model *m, int32_t wheelset, double s, double *z)
{
    if (!m || !z || !isfinite(s) || wheelset < 1 || wheelset > 4)
        return VTC_EINVAL;
    *z = 0.0;
    vtci_flats_add_z0(&m->flats, wheelset - 1, s, z);
    return VTC_OK;
}

int
vtc_model_force(const vtc_model *m, double t, const double *x, double *f)
{
    if (!m || !x || !f || !isfinite(t))
        return VTC_EINVAL;
    memcpy(f, m->fg, m->n * sizeof *f);
    vtci_support_forces(m, m->origin0, x, NULL, f);
    for (int j = 0; j < 4; j++) {
        double xw = m->p.x_start_m + m->woff[j] + m->p.speed_m_s * t, z0 = 0.0;
        if (m->spd.n) {
            double d;
            vtci_speed_eval(&m->spd, t, &d, NULL, NULL);
            xw = m->p.x_start_m + m->woff[j] + d;
        }
        double zr = vtci_rail_point(m, xw - m->origin0, x, 0.0, NULL);
        int rc = vtci_irregs_eval(&m->irr, xw, NULL, &z0);
        if (rc)
            return rc;
        vtci_flats_add_z0(&m->flats, j, m->p.speed_m_s * t, &z0);
        double d = x[m->iv + 6 + (size_t)j] - zr - z0;
        double P = d > 0.0 ? pow(d / m->G, 1.5) : 0.0;
        double gl = vtci_rail_local(m, xw - m->origin0), k;
        if (gl > 0.0)
            P = vtci_hertz_series(d, m->G, gl, &k);
        vtci_rail_point(m, xw - m->origin0, x, P, f);
        f[m->iv + 6 + (size_t)j] -= 2.0 * P;
    }
    return VTC_OK;
}

/* ---- variable speed ---- */

int
vtc_model_set_speed_profile(vtc_model *m, const double *x, const double *v, size_t n)
{
    if (!m)
        return VTC_EINVAL;
    if (m->nsims)
        return VTC_ESTATE;
    if (n == 0 && !x && !v) {
        vtci_speed_free(&m->spd);
        return VTC_OK;
    }
    size_t bad = 0;
    int rc = vtci_speed_build(&m->spd, x, v, n, m->p.x_start_m, &bad);
    if (rc == VTC_EINVAL)
        vtci_model_msg(m, "speed profile: %s", n < 2 ? "fewer than 2 rows" : "NULL array");
    else if (rc == VTC_ENONFINITE)
        vtci_model_msg(m, "speed profile: row %zu is not finite", bad + 1);
    else if (rc == VTC_ERANGE && bad == n)
        vtci_model_msg(m, "speed profile: the speed at the start (x_start_m = %.6g m) is 0",
                       m->p.x_start_m);
    else if (rc == VTC_ERANGE && v[bad] < 0.0)
        vtci_model_msg(m, "speed profile: row %zu: negative speed %.6g m/s", bad + 1, v[bad]);
    else if (rc == VTC_ERANGE)
        vtci_model_msg(m, "speed profile: row %zu: x = %.6g m does not increase", bad + 1, x[bad]);
    return rc;
}

int
vtc_model_set_acceleration(vtc_model *m, double a)
{
    if (!m)
        return VTC_EINVAL;
    if (!isfinite(a))
        return VTC_ENONFINITE;
    double v0 = m->p.speed_m_s, x0 = m->p.x_start_m, d = m->p.run_length_m;
    double x[2] = {x0, x0}, v[2] = {v0, v0};
    if (a < 0.0 && v0 * v0 / (-2.0 * a) <= d) {
        /* to rest */
        x[1] = x0 + v0 * v0 / (-2.0 * a);
        v[1] = 0.0;
    } else {
        x[1] = x0 + d;
        v[1] = sqrt(v0 * v0 + 2.0 * a * d);
    }
    if (!(x[1] > x[0])) {
        vtci_model_msg(m, "acceleration %.6g m/s^2: the run has no length", a);
        return VTC_ERANGE;
    }
    return vtc_model_set_speed_profile(m, x, v, 2);
}

double
vtc_model_stop_distance(const vtc_model *m)
{
    return m && m->spd.n ? m->spd.stop_s : HUGE_VAL;
}

double
vtc_model_travel_time(const vtc_model *m, double dist_m)
{
    if (!m || !(dist_m >= 0.0))
        return NAN;
    if (!m->spd.n)
        return dist_m / m->p.speed_m_s;
    return vtci_speed_time(&m->spd, dist_m);
}

double
vtc_model_speed_at(const vtc_model *m, double t_s, double *dist_m)
{
    if (!m || !(t_s >= 0.0))
        return NAN;
    double d, v;
    if (!m->spd.n) {
        d = m->p.speed_m_s * t_s;
        v = m->p.speed_m_s;
    } else {
        vtci_speed_eval(&m->spd, t_s, &d, &v, NULL);
    }
    if (dist_m)
        *dist_m = d;
    return v;
}
