/* libvtc internals (integ_sundials.c): the SUNDIALS adapter (stubs when
 * built without SUNDIALS).  Not installed. */
#ifndef VTC_VTCI_INTEG_SUNDIALS_H
#define VTC_VTCI_INTEG_SUNDIALS_H

#include <stdint.h>

#include "vtci_sim.h"

int vtci_sun_create(vtc_sim *s);
int vtci_sun_advance(vtc_sim *s, double t_out);
void vtci_sun_free(vtc_sim *s);
void vtci_sun_stats(const vtc_sim *s, vtc_sim_stats *st);
int vtci_sun_available(int32_t method);
const char *vtci_sun_version(void);
/* Dense copy of the analytic Jacobian of the first-order form at (t, x)
 * (tests); J[2n x 2n] row-major.  The sim must use CVODE or ARKODE DIRK. */
int vtci_sun_jacobian_dense(vtc_sim *s, double t, const double *x, double *J);

#endif
