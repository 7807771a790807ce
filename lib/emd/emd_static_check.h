/* Compile-time check that the numbers of the public include/emd/emd_static.h
 * match the library's own layout: a translation unit that includes this file
 * does not compile when they drift (C99: an array of negative size).
 * Included by the library (emd_common.c), the host test check_static_sizes.c
 * and the firmware build (compiled for the Cortex-M4F there).  Not installed.
 *
 * Only what is visible outside the real-type templates is checked here: the
 * EMD workspace header and the option limits.  The ensemble header (a
 * template struct of ens_tmpl.h) and the whole formulas are checked by
 * check_static_sizes.c, against the run-time functions. */
#ifndef EMD_EMD_STATIC_CHECK_H
#define EMD_EMD_STATIC_CHECK_H

#include "emd_internal.h"
#include "emd/emd_static.h"

typedef char emdi_static_hdr_bytes
    [EMD_STATIC_HDR_BYTES == (sizeof(emdi_hdr) + (EMD_ALIGN - 1)) / EMD_ALIGN * EMD_ALIGN ? 1 : -1];
typedef char emdi_static_max_mirror[EMD_STATIC_MAX_MIRROR == EMDI_MAX_MIRROR ? 1 : -1];
typedef char emdi_static_align[EMD_ALIGN == 8 ? 1 : -1];

#endif
