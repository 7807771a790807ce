/*
 * fuzz_params -- the parameter file (-p) and the -s KEY=VALUE settings of
 * vtsim and vtsweep (apps/common/vtspec_params.c).  Input: one byte of
 * mode, then text.  Mode bit 0: the text is a parameter file, else one -s
 * argument per line; bit 1: build the model too.
 * Invariants (fuzz_spec.c): a case either ends in a usage or data error
 * (app_die) or has parameters that libvtc accepts; the model is created or
 * a named error returned; no leak (every exit frees through
 * app_spec_free, as the programs' do).
 */
#include <stdint.h>

#include "fuzz_common.h"
#include "fuzz_spec.h"

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *lines[64];
    char *text;
    int mode;
    fuzz_setup("fuzz_params");
    if (size < 1)
        return 0;
    mode = data[0];
    if (mode & 1) {
        const char *pf = fuzz_tmpfile(data + 1, size - 1);
        fuzz_spec_run(&pf, 1, NULL, 0, NULL, 0, FUZZ_SPEC_LOAD | (mode & 2 ? FUZZ_SPEC_MODEL : 0));
    } else {
        size_t n;
        text = fuzz_cstr(data + 1, size - 1);
        n = fuzz_split_lines(text, lines, sizeof lines / sizeof lines[0]);
        fuzz_spec_run(NULL, 0, lines, n, NULL, 0,
                      FUZZ_SPEC_LOAD | (mode & 2 ? FUZZ_SPEC_MODEL : 0));
    }
    return 0;
}
