/* libvtc internals (integ_zhai.c): Zhai's new explicit method.  Not
 * installed. */
#ifndef VTC_VTCI_INTEG_ZHAI_H
#define VTC_VTCI_INTEG_ZHAI_H

#include "vtci_sim.h"

/* Advance by whole steps to the step nearest t_out: VTC_EINVAL when t_out
 * is more than half a step behind; a failed step marks the sim failed. */
int vtci_zhai_advance(vtc_sim *s, double t_out);

#endif
