/* libvtc internals (rail.c): the rail's shape functions -- where a point
 * load goes and how the rail moves under it, element or modal.  Not
 * installed. */
#ifndef VTC_VTCI_RAIL_H
#define VTC_VTCI_RAIL_H

#include <stddef.h>
#include <stdint.h>

#include "vtci_model.h"

/* Index maps of the element rail (theta_0, w_1, theta_1, ..., theta_J):
 * the unknown of w_j (-1 at the pinned ends j = 0, J) and of theta_j. */
int64_t vtci_rail_w(const vtc_model *m, size_t j);
int64_t vtci_rail_theta(const vtc_model *m, size_t j);
/* Generalised load vector of a unit point load at xi (relative to the rail
 * start): (index, weight) pairs, returns the count (<= 4 for elements, nm
 * for modal); the rail displacement there is sum w x[idx].  work unused. */
size_t vtci_rail_shape(const vtc_model *m, double xi, int64_t *idx, double *w, double *work);
/* The rail displacement at xi (f NULL), or add P times the unit-load
 * vector at xi to f (returns 0); no allocation. */
double vtci_rail_point(const vtc_model *m, double xi, const double *x, double P, double *f);

/* Whether the rail of p is a Timoshenko one: rail_beam = 1, or 2 (the
 * default) with the element rail; the modal rail is an Euler rail. */
int vtci_rail_timoshenko(const vtc_params *p);

/* phi = 12 EI / (kappa G A h^2) of Timoshenko elements of length h (0
 * for the Euler rail), and the element of the rail's beam theory
 * (p->rail_beam): stiffness ke, consistent mass me (Timoshenko: with
 * rotary inertia) and lumped mass ml, DOFs w_a, theta_a, w_b, theta_b
 * (docs/vtc-model.md §3.4). */
double vtci_rail_phi(const vtc_params *p, double h);
void vtci_rail_element(const vtc_params *p, double h, double ke[4][4], double me[4][4],
                       double ml[4]);

/* The Timoshenko rail's compliance at a load point xi between nodes
 * (m/N): the deflection under a point load P there is the interpolated
 * sum w x[idx] plus g P, g the receptance of the element clamped at its
 * nodes (docs/vtc-model.md §8.6); 0 at the nodes, for the Euler and the
 * modal rail. */
double vtci_rail_local(const vtc_model *m, double xi);

/* The element rail's four load points xi[0..4) together: for each j,
 * c[j] = vtci_rail_shape(m, xi[j], ix[j], w[j], NULL) and g[j] =
 * vtci_rail_local(m, xi[j]), bit for bit (the Timoshenko rail's in the
 * lanes of AVX2 vectors where m->simd). */
void vtci_rail_load_points(const vtc_model *m, const double *xi, int64_t (*ix)[4], double (*w)[4],
                           size_t *c, double *g);

#endif
