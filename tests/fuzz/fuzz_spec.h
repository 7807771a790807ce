/*
 * fuzz_spec -- the case description of vtsim and vtsweep (apps/common/
 * vtspec*.c) driven as the programs drive it, for fuzz_params, fuzz_irreg
 * and fuzz_profile: options, app_spec_apply, the irregularities, the run
 * length and (optionally) the model, with app_die() jumping back.
 */
#ifndef FUZZ_SPEC_H
#define FUZZ_SPEC_H

#include <stddef.h>

#include "vtspec.h"

/* flags of fuzz_spec_run */
enum {
    FUZZ_SPEC_LOAD = 1, /* read the profiles and tables (app_spec_irregularities) */
    FUZZ_SPEC_MODEL = 2 /* build the model (app_spec_model) when all else passed */
};

/** One case: -p files (npf), -s settings (nset) and -i specs (nirr), all
 *  strings owned by the caller.  Returns 0 when the case was accepted, 1
 *  when it ended in app_die() (a usage or data error).  Checks: an
 *  accepted case has parameters libvtc accepts and a run length > 0; the
 *  model is created or a named error returned. */
int fuzz_spec_run(const char *const *pf, size_t npf, char *const *set, size_t nset,
                  char *const *irr, size_t nirr, int flags);

/** Split s in place at '\n' into at most max pieces (empty pieces kept). */
size_t fuzz_split_lines(char *s, char **out, size_t max);

#endif /* FUZZ_SPEC_H */
