/* libvtc internals: the state of a run (struct vtc_sim), shared by the
 * dynamics, the integrators and the public vtc_sim_* functions.  Not
 * installed. */
#ifndef VTC_VTCI_SIM_H
#define VTC_VTCI_SIM_H

#include <stddef.h>
#include <stdint.h>

#include "vtc/vtc.h"
#include "vtci_params.h"

struct vtci_sun; /* SUNDIALS state (integ_sundials.c) */

struct vtc_sim {
    vtc_model *m;
    double dt, psi, phi, speed;
    long long step;
    double t;
    double origin; /* track position of the rail / section start */
    double *x, *v, *a, *ao, *work;
    void *state; /* the block holding x, v, a, ao, each on a 64-byte line */
    int64_t *ix;
    double *w;
    size_t *hints; /* 4 wheels x irregularities */
    double P[4], zr[4], z0[4];
    int failed;
    int counted;            /* holds the model read-only */
    int32_t method;         /* enum vtc_method */
    struct vtci_sun *sun;   /* NULL for Zhai */
    int64_t n_steps, n_rhs; /* Zhai's counters */
    char msg[VTCI_MSG];
};

#define vtci_sim_msg(s, ...) vtci_msg((s)->msg, __VA_ARGS__)

#endif
