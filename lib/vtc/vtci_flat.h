/* libvtc internals (flat.c): wheel flats, the irregularities fixed on a
 * wheel: each enters the contact of its own wheelset only, once per
 * revolution.  No model in sight: the caller gives the wheelset and the
 * distance it has rolled since t = 0.  Not installed. */
#ifndef VTC_VTCI_FLAT_H
#define VTC_VTCI_FLAT_H

#include <stddef.h>
#include <stdint.h>

#include "vtc/vtc.h"

typedef struct vtci_flat {
    int32_t wheelset; /* 0..3 */
    int32_t shape;    /* VTC_FLAT_* */
    double length, depth, angle;
    double R;     /* wheel radius */
    double scale; /* fresh: depth / chord depth of the length */
} vtci_flat;

typedef struct vtci_flats {
    vtci_flat *item;
    size_t n, cap;
    unsigned mask; /* bit j: wheelset j + 1 has a flat */
} vtci_flats;

/* The checks and status codes of vtc_model_add_flat (wheelset 1..4); msg
 * (n bytes) gets a one-line reason on VTC_ERANGE / VTC_EINVAL. */
int vtci_flats_add(vtci_flats *f, double R, int32_t wheelset, double length, double depth,
                   int32_t shape, double angle, char *msg, size_t n);
void vtci_flats_free(vtci_flats *f);
/* The flats' z0 under wheelset j (0..3) after rolling s metres from its
 * position at t = 0, added into *z0; *z0 is left untouched (not even
 * + 0.0) where no flat of that wheelset is in contact. */
void vtci_flats_add_z0(const vtci_flats *f, int j, double s, double *z0);
/* One flat's z0 at u metres of travel from its middle (|u| <= length / 2,
 * else 0). */
double vtci_flat_shape(const vtci_flat *f, double u);

#endif
