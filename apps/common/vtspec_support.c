/*
 * app_spec_support -- the support defects of vtsim's -i (vtspec.h):
 * void:at=X[,sleepers=N][,gap=G], a hanging sleeper (ballast support lost,
 * or behind a gap), and fastener:at=X,scale=F, a rail pad scaled.
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "util.h"

void
spec_parse_support(struct app_spec_irreg *r, int kind, const char *fields)
{
    static const char *const vnames[] = {"at", "sleepers", "gap", NULL};
    static const char *const fnames[] = {"at", "scale", NULL};
    const char *const *names = kind == APP_SPEC_IRR_VOID ? vnames : fnames;
    const char *kname = kind == APP_SPEC_IRR_VOID ? "void" : "fastener";
    const char *p = fields;
    unsigned seen = 0;
    double val[3] = {0, 0, 0};

    r->kind = kind;
    if (*p == '\0')
        spec_bad(r, "no fields after '%s:'", kname);
    while (p != NULL) {
        const char *v;
        size_t vlen;
        int k =
            spec_field(r, &p, names, kind == APP_SPEC_IRR_VOID ? "at, sleepers, gap" : "at, scale",
                       &seen, &v, &vlen);
        val[k] = spec_real(r, names[k], v, vlen);
    }
    if (!(seen & 1u))
        spec_bad(r, "missing at=X");
    r->at = val[0];
    if (kind == APP_SPEC_IRR_FASTENER) {
        if (!(seen & 2u))
            spec_bad(r, "missing scale=F");
        r->scale = val[1];
        if (!(r->scale >= 0.0))
            spec_bad(r, "scale must be >= 0 (0: the fastener missing)");
        return;
    }
    r->sleepers = 1;
    if (seen & 2u) {
        if (!(val[1] >= 1.0 && val[1] <= 100000.0 && val[1] == floor(val[1])))
            spec_bad(r, "sleepers must be a whole number from 1 to 100000");
        r->sleepers = (int)val[1];
    }
    r->gap = -1.0; /* the ballast support lost */
    if (seen & 4u) {
        if (!(val[2] >= 0.0))
            spec_bad(r, "gap must be >= 0 (leave it out for no support at all)");
        r->gap = val[2];
    }
}
