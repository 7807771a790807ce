/*
 * fuzz_irreg -- the -i specs (apps/common/vtspec_irreg.c): harmonic:,
 * cosine:, profile:FILE and psd:... (spectra, band, seed, window, rms,
 * taper, waves, table:FILE).  Input: one byte of mode, then one -i
 * argument per line.  Specs that name a file are parsed only (the files
 * are fuzz_profile's); the others are checked by libvtc as the programs
 * check them (the PSD band, the window), warned about, and with mode bit 1
 * added to a model.
 * Invariants (fuzz_spec.c): an accepted spec has wavelength > 0 and
 * from < to; the model takes it or returns a named error.
 */
#include <stdint.h>
#include <string.h>

#include "fuzz_common.h"
#include "fuzz_spec.h"

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *lines[16];
    char *text;
    size_t n, i;
    int flags = FUZZ_SPEC_LOAD;
    fuzz_setup("fuzz_irreg");
    if (size < 1)
        return 0;
    if (data[0] & 1)
        flags |= FUZZ_SPEC_MODEL;
    text = fuzz_cstr(data + 1, size - 1);
    n = fuzz_split_lines(text, lines, sizeof lines / sizeof lines[0]);
    /* no file is opened here: a spec naming one is parsed alone */
    for (i = 0; i < n; i++)
        if (strncmp(lines[i], "profile:", 8) == 0 || strstr(lines[i], "table:") != NULL)
            flags = 0;
    fuzz_spec_run(NULL, 0, NULL, 0, lines, n, flags);
    return 0;
}
