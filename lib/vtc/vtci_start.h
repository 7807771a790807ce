/* libvtc internals (start.c): the start state of a run on an irregular
 * track.  Not installed. */
#ifndef VTC_VTCI_START_H
#define VTC_VTCI_START_H

#include "vtci_sim.h"

/* Replace the static state of s (x, v, a at t = 0) by the quasi-static
 * state of the vehicle moving over the irregularity under its wheels
 * (docs/vtc-model.md §6.2); nothing changes when the irregularity is zero
 * within 5 mm of every wheel.  VTC_ECALLBACK, VTC_ESOLVER, VTC_ERANGE (a
 * wheel would leave the rail; s->msg says which). */
int vtci_sim_start(vtc_sim *s);

#endif
