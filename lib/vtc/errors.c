/* libvtc: status texts and versions. */
#include "vtc_internal.h"

const char *vtc_strerror(int status)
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

const char *vtc_version_string(void)
{
    return VTC_VERSION_STRING;
}

uint32_t vtc_version_number(void)
{
    return (uint32_t)VTC_VERSION_NUMBER;
}

const char *vtc_sundials_version_string(void)
{
    return vtci_sun_version();
}

int vtc_method_available(int32_t method)
{
    return method == VTC_METHOD_ZHAI ? 1 : vtci_sun_available(method);
}
