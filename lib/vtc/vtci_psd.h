/* libvtc internals (psd.c): the spectra of random vertical track profiles
 * and the profile synthesised from one (a fixed sum of random-phase
 * cosines).  Not installed. */
#ifndef VTC_VTCI_PSD_H
#define VTC_VTCI_PSD_H

#include <stddef.h>

#include "vtc/vtc.h"

/* The caller's spec (any size) completed with the defaults into *out;
 * VTC_EINVAL for a NULL pointer, a size below the first fields (up to
 * seed) or above sizeof(vtc_psd_spec). */
int vtci_psd_spec_copy(const vtc_psd_spec *in, vtc_psd_spec *out);

/* Create a profile (vtc_psd_profile_create()'s checks and status codes). */
int vtci_psd_create(vtc_psd_profile **out, const vtc_psd_spec *spec);
void vtci_psd_free(vtc_psd_profile *p);
/* z0 at x (0 outside the window). */
double vtci_psd_eval(const vtc_psd_profile *p, double x);

#endif
