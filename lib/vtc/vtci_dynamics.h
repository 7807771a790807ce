/* libvtc internals (dynamics.c): the equations of motion of a run -- the
 * right-hand side, the contact Jacobian, the divergence check, the wheel
 * positions and the element rail's travelling section -- for every
 * integrator.  Not installed. */
#ifndef VTC_VTCI_DYNAMICS_H
#define VTC_VTCI_DYNAMICS_H

#include "vtci_sim.h"

double vtci_wheel_x(const vtc_sim *s, int j, double t);
/* a = M^-1 (F(t, x) - C v - K x); records P, z_r, z0 */
int vtci_sim_accel(vtc_sim *s, double t, const double *x, const double *v, double *a);
/* non-finite state or runaway: VTC_EDIVERGED with the message */
int vtci_sim_check(vtc_sim *s);
/* element rail: shift the section by one bay in y[0..n) */
void vtci_shift_array(const vtc_model *m, double *y);
/* time at which the element section must next move (HUGE_VAL: never) */
double vtci_next_shift_time(const vtc_sim *s);

/* The pattern (n x n, rows sorted, values 0) of the contact part of
 * dF/dx: for each wheel, its DOF and every rail DOF it can load between two
 * section shifts (all modes of the modal rail).  vtci_csc_free() it.
 * VTC_ENOMEM. */
int vtci_sim_contact_pattern(const vtc_sim *s, vtc_csc *P);
/* Add the contact part of the Jacobian at (t, x) to J (a pattern holding
 * vtci_sim_contact_pattern's): J[r][c] += scale[r] dF_r/dx_c over the
 * wheels in contact, in wheel order (scale NULL: 1).  Uses the sim's
 * scratch (ix, w).  VTC_ECALLBACK (irregularity callback), VTC_ESPACE
 * (entry not in J's pattern). */
int vtci_sim_contact_jacobian(vtc_sim *s, double t, const double *x, const double *scale,
                              vtc_csc *J);

#endif
