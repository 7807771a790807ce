/* libvtc: status texts and the message buffers. */
#include <stdarg.h>
#include <stdio.h>

#include "vtci_params.h"

const char *
vtc_strerror(int status)
{
    switch (status) {
#define VTC_STATUS(name, value, text) \
    case value:                       \
        return text;
#include "errors.def"
#undef VTC_STATUS
    default:
        return "unknown status";
    }
}

void
vtci_msg(char *buf, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, VTCI_MSG, fmt, ap);
    va_end(ap);
}
