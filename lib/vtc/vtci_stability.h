/* libvtc internals (stability.c): the highest frequency of the linearised
 * model and the step limit of Zhai's method.  Not installed. */
#ifndef VTC_VTCI_STABILITY_H
#define VTC_VTCI_STABILITY_H

#include "vtci_model.h"

/* omega_max, zeta_max (power iteration on the assembled model with the
 * contact linearised at the static load) and dt_limit.  VTC_ENOMEM,
 * VTC_ESOLVER. */
int vtci_stability(vtc_model *m);
/* the time step: the model's dt, or the automatic one below the limit */
double vtci_model_dt(const vtc_model *m);
/* VTC_ESTEP with the message naming the limit when dt is above it. */
int vtci_model_check_dt(const vtc_model *m, double dt);

#endif
