/* libvtc internals (assemble.c): M, C and K of the track and the vehicle,
 * the CSR of K and C, and the restoring forces by matrix or by stencil.
 * Not installed. */
#ifndef VTC_VTCI_ASSEMBLE_H
#define VTC_VTCI_ASSEMBLE_H

#include "vtci_model.h"

/* K, C, M (CSC), the diagonal and banded mass, gravity, the CSR of K and C
 * and M^-1 of a model whose layout (sizes, indices, derived parameters) is
 * set.  VTC_ENOMEM, VTC_ESOLVER (mass not positive definite). */
int vtci_assemble(vtc_model *m);
/* r -= K x + C v: every row through the CSR union (reference) ... */
void vtci_model_kc(const vtc_model *m, const double *x, const double *v, double *r);
/* ... and r = F_gravity - K x - C v with the uniform track by stencils
 * (used by the sim; r is overwritten) */
void vtci_model_kc_fast(const vtc_model *m, const double *x, const double *v, double *r);
/* The same, calling hook(ctx) a few times on the way (the structured
 * model: before each of three pieces of the rail's rows, before the
 * supports and before the CSR rows; none otherwise), so that independent
 * work with long latencies can run beside it (the contact's Newton
 * iterations, dynamics.c); the same r. */
void vtci_model_kc_fast_hook(const vtc_model *m, const double *x, const double *v, double *r,
                             void (*hook)(void *), void *ctx);
/* M^-1 r in place. */
void vtci_model_minv(const vtc_model *m, double *r);

#endif
