/*
 * fuzz_profile -- the readers of a measured profile (-i profile:FILE,
 * columns x_m and z_m) and of a PSD table (-i psd:spectrum=table:FILE,
 * f_1_m/S_m2_1_m or omega_rad_m/S_m2_rad_m) in apps/common/vtspec_irreg.c.
 * Input: one byte of mode, then the file.  Mode bit 0: a PSD table, else
 * a profile; bit 1: build the model too.
 * Invariants (fuzz_spec.c): an accepted profile has >= 2 finite points
 * with x increasing; the table passes libvtc's band check; the model
 * takes it or returns a named error; the reader's state is freed on
 * every exit.
 */
#include <stdint.h>
#include <stdio.h>

#include "fuzz_common.h"
#include "fuzz_spec.h"

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char spec[4200];
    char *irr[1];
    const char *path;
    fuzz_setup("fuzz_profile");
    if (size < 1)
        return 0;
    path = fuzz_tmpfile(data + 1, size - 1);
    if (data[0] & 1)
        snprintf(spec, sizeof spec, "psd:spectrum=table:%s,waves=16", path);
    else
        snprintf(spec, sizeof spec, "profile:%s", path);
    irr[0] = spec;
    fuzz_spec_run(NULL, 0, NULL, 0, irr, 1, FUZZ_SPEC_LOAD | (data[0] & 2 ? FUZZ_SPEC_MODEL : 0));
    return 0;
}
