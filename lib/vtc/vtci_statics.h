/* libvtc internals (statics.c): static equilibrium.  Not installed. */
#ifndef VTC_VTCI_STATICS_H
#define VTC_VTCI_STATICS_H

#include "vtci_model.h"

/* Static equilibrium state at t = 0 (section at origin0): the track under
 * the static wheel loads (KLU), the wheelsets on the rail with the static
 * Hertz compression, the car and bogies from the vehicle block of K.
 * VTC_ENOMEM, VTC_ESOLVER, VTC_ECALLBACK. */
int vtci_model_static(const vtc_model *m, double *x);
/* Solve the dense n x n system a y = b (row-major; a and b overwritten,
 * y into b) by elimination with partial pivoting.  VTC_ESOLVER. */
int vtci_solve_dense(double *a, double *b, int n);
/* The same with wheel loads P[4] on the track and Hertz compressions
 * delta[4] (NULL: P0 and delta0 for every wheel, the same operations as
 * vtci_model_static). */
int vtci_model_static_loads(const vtc_model *m, const double *P, const double *delta, double *x);
/* Only the track part (x zeroed, the track DOFs set): the static deflection
 * under wheel loads P[4] with the wheels moved by shift along the track. */
int vtci_model_track_static(const vtc_model *m, const double *P, double shift, double *x);
/* Vehicle rates quasi-statically from the wheelset rates vw[4]: v's
 * wheelset entries set to vw, its six car and bogie entries from the
 * vehicle block of K (the rest of v untouched).  VTC_ESOLVER. */
int vtci_model_vehicle_rates(const vtc_model *m, const double *vw, double *v);
/* The same for positions under gravity: wheelsets at zw[4], the car and
 * bogies in static equilibrium on them.  VTC_ESOLVER. */
int vtci_model_vehicle_static(const vtc_model *m, const double *zw, double *y);

#endif
