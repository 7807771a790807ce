// A C++11 caller of libemd: compiles only if emd.h is valid C++11, links only
// if its declarations have C linkage (extern "C"), and checks a few values.
#include "emd/emd.h"

#include <cstdio>
#include <cstring>

int
main()
{
    emd_opts o;
    std::memset(&o, 0xff, sizeof o);
    emd_opts_init(&o);
    if (o.size != sizeof(emd_opts)) {
        std::fprintf(stderr, "opts.size %u != sizeof(emd_opts) %zu\n",
                     static_cast<unsigned>(o.size), sizeof(emd_opts));
        return 1;
    }
    if (emd_version_number() != EMD_VERSION_NUMBER) {
        std::fprintf(stderr, "emd_version_number() %u != EMD_VERSION_NUMBER %u\n",
                     static_cast<unsigned>(emd_version_number()),
                     static_cast<unsigned>(EMD_VERSION_NUMBER));
        return 1;
    }
    const char *s = emd_strerror(EMD_EINVAL);
    if (s == nullptr || s[0] == '\0') {
        std::fprintf(stderr, "emd_strerror(EMD_EINVAL) is empty\n");
        return 1;
    }
    std::printf("C++11 caller OK: libemd %s\n", emd_version_string());
    return 0;
}
