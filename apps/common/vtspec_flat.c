/*
 * app_spec_flat -- the flat:wheelset=K,length=L[,depth=D][,shape=fresh|rounded]
 * [,angle=RAD] spec of vtsim's -i (vtspec.h): a wheel flat on one wheelset.
 * The range checks that need the wheel radius are libvtc's
 * (vtc_model_add_flat).
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "util.h"

void
spec_parse_flat(struct app_spec_irreg *r, const char *fields)
{
    static const char *const names[] = {"wheelset", "length", "depth", "shape", "angle", NULL};
    static const double pi = 3.14159265358979323846;
    const char *p = fields;
    unsigned seen = 0;
    double val[5] = {0, 0, 0, 0, 0};

    r->kind = APP_SPEC_IRR_FLAT;
    r->shape = VTC_FLAT_FRESH;
    if (*p == '\0')
        spec_bad(r, "no fields after 'flat:'");
    while (p != NULL) {
        const char *v;
        size_t vlen;
        char num[64];
        int k = spec_field(r, &p, names, "wheelset, length, depth, shape, angle", &seen, &v, &vlen);
        if (vlen >= sizeof num || vlen == 0)
            spec_bad(r, "%s: empty or too long: '%.*s'", names[k], (int)vlen, v);
        memcpy(num, v, vlen);
        num[vlen] = '\0';
        if (k == 3) {
            if (strcmp(num, "fresh") == 0)
                r->shape = VTC_FLAT_FRESH;
            else if (strcmp(num, "rounded") == 0)
                r->shape = VTC_FLAT_ROUNDED;
            else
                spec_bad(r, "shape: '%s' is not fresh or rounded", num);
        } else if (app_parse_real(num, &val[k]) != 0) {
            spec_bad(r, "%s: not a number: '%s'", names[k], num);
        }
    }
    if (!(seen & 1u))
        spec_bad(r, "missing wheelset=K");
    if (!(seen & 2u))
        spec_bad(r, "missing length=L");
    if (!(val[0] >= 1.0 && val[0] <= 4.0 && val[0] == floor(val[0])))
        spec_bad(r, "wheelset must be 1, 2, 3 or 4");
    r->wheelset = (int)val[0];
    r->length = val[1];
    if (!(r->length > 0.0))
        spec_bad(r, "length must be > 0");
    r->depth = (seen & 4u) ? val[2] : 0.0;
    if ((seen & 4u) && !(r->depth > 0.0))
        spec_bad(r, "depth must be > 0 (leave it out for the depth from the length)");
    r->phase = (seen & 16u) ? val[4] : pi;
}
