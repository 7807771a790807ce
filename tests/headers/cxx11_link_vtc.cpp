// A C++11 caller of libvtc: compiles only if vtc.h is valid C++11, links only
// if its declarations have C linkage (extern "C"), and checks a few values.
#include "vtc/vtc.h"

#include <cstdio>
#include <cstring>

int
main()
{
    vtc_params p;
    std::memset(&p, 0xff, sizeof p);
    vtc_params_init(&p);
    if (p.size != sizeof(vtc_params)) {
        std::fprintf(stderr, "params.size %u != sizeof(vtc_params) %zu\n",
                     static_cast<unsigned>(p.size), sizeof(vtc_params));
        return 1;
    }
    if (vtc_version_number() != VTC_VERSION_NUMBER) {
        std::fprintf(stderr, "vtc_version_number() %u != VTC_VERSION_NUMBER %u\n",
                     static_cast<unsigned>(vtc_version_number()),
                     static_cast<unsigned>(VTC_VERSION_NUMBER));
        return 1;
    }
    const char *s = vtc_strerror(VTC_EKEY);
    if (s == nullptr || s[0] == '\0') {
        std::fprintf(stderr, "vtc_strerror(VTC_EKEY) is empty\n");
        return 1;
    }
    double v = 0.0;
    if (vtc_params_set(&p, "Mc", 40000.0) != VTC_OK ||
        vtc_params_get(&p, "car_mass_kg", &v) != VTC_OK || v != 40000.0) {
        std::fprintf(stderr, "vtc_params_set/get of Mc failed\n");
        return 1;
    }
    std::printf("C++11 caller OK: libvtc %s, %zu parameters\n", vtc_version_string(),
                vtc_param_count());
    return 0;
}
