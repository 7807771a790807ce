/* libvtc internals, bottom layer (params.c, errors.c): the parameter copy
 * and the message buffers of the model and the run.  Not installed. */
#ifndef VTC_VTCI_PARAMS_H
#define VTC_VTCI_PARAMS_H

#include "vtc/vtc.h"

#define VTCI_MSG 256

int vtci_params_copy(const vtc_params *in, vtc_params *out);

/* printf into a message buffer of VTCI_MSG bytes (errors.c) */
void vtci_msg(char *buf, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
