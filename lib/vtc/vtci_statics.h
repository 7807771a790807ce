/* libvtc internals (statics.c): static equilibrium.  Not installed. */
#ifndef VTC_VTCI_STATICS_H
#define VTC_VTCI_STATICS_H

#include "vtci_model.h"

/* Static equilibrium state at t = 0 (section at origin0): the track under
 * the static wheel loads (KLU), the wheelsets on the rail with the static
 * Hertz compression, the car and bogies from the vehicle block of K.
 * VTC_ENOMEM, VTC_ESOLVER, VTC_ECALLBACK. */
int vtci_model_static(const vtc_model *m, double *x);

#endif
