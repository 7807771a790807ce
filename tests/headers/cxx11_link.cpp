// A C++11 caller of libemd: compiles only if emd.h is valid C++11, links only
// if its declarations have C linkage (extern "C"), and checks a few values.
// Also: the sizes of emd_static.h are C++ constant expressions (array
// bounds, static_assert, constexpr) and equal the library's at run time.
#include "emd/emd.h"
#include "emd/emd_static.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

enum { N_STATIC = 512 };
static std::uint64_t ws_static[EMD_WORDS(EMD_WORKSPACE_F32_IEMD_ENV(N_STATIC))];
constexpr std::size_t hht_bytes = EMD_HHT_WORKSPACE_F64(N_STATIC);
static_assert(EMD_WORKSPACE_MAX_F32(N_STATIC) >= EMD_WORKSPACE_F32_IEMD_EFM(N_STATIC),
              "EMD_WORKSPACE_MAX_F32 bounds the presets");
static_assert(EMD_WORKSPACE_F32_EMD(3) == 0, "n < EMD_MIN_SAMPLES gives 0");
static_assert(EMD_MAX_ROWS(N_STATIC, 0) == 2 * 9 + 8, "EMD_MAX_ROWS");
static_assert(hht_bytes % 8 == 0, "EMD_HHT_WORKSPACE_F64 is aligned");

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
    emd_opts p;
    emd_f32 *st = nullptr;
    if (emd_opts_preset(&p, EMD_PRESET_IEMD_ENV) != EMD_OK ||
        emd_workspace_size_f32(N_STATIC, &p) != sizeof ws_static ||
        emd_init_f32(&st, ws_static, sizeof ws_static, N_STATIC, &p) != EMD_OK ||
        emd_hht_workspace_size_f64(N_STATIC) != hht_bytes ||
        emd_max_rows(N_STATIC, &p) != EMD_MAX_ROWS(N_STATIC, 0)) {
        std::fprintf(stderr, "emd_static.h sizes differ from the library's\n");
        return 1;
    }
    std::printf("C++11 caller OK: libemd %s\n", emd_version_string());
    return 0;
}
