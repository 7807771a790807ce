/*
 * app_spec_flat -- the flat:wheelset=K,length=L[,depth=D][,shape=fresh|rounded]
 * [,angle=RAD] spec of vtsim's -i (vtspec.h): a wheel flat on one wheelset.
 * The range checks that need the wheel radius are libvtc's
 * (vtc_model_add_flat).
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "util.h"

static APP_NORETURN void bad_flat(const struct app_spec_irreg *r, const char *fmt, ...)
    APP_PRINTF(2, 3);
static void
bad_flat(const struct app_spec_irreg *r, const char *fmt, ...)
{
    char msg[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    app_die_usage("-i '%s': %s", r->spec, msg);
}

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
        bad_flat(r, "no fields after 'flat:'");
    for (;;) {
        const char *comma = strchr(p, ',');
        size_t flen = comma != NULL ? (size_t)(comma - p) : strlen(p);
        const char *eq = memchr(p, '=', flen);
        char num[64];
        size_t nlen, vlen;
        int k;
        if (flen == 0)
            bad_flat(r, "empty field");
        if (eq == NULL)
            bad_flat(r, "expected NAME=VALUE, found '%.*s'", (int)flen, p);
        nlen = (size_t)(eq - p);
        for (k = 0; names[k] != NULL; k++)
            if (strlen(names[k]) == nlen && strncmp(names[k], p, nlen) == 0)
                break;
        if (names[k] == NULL)
            bad_flat(r, "unknown field '%.*s' (wheelset, length, depth, shape, angle)", (int)nlen,
                     p);
        if (seen & (1u << k))
            bad_flat(r, "field '%s' given twice", names[k]);
        seen |= 1u << k;
        vlen = flen - nlen - 1;
        if (vlen >= sizeof num || vlen == 0)
            bad_flat(r, "%s: empty or too long: '%.*s'", names[k], (int)vlen, eq + 1);
        memcpy(num, eq + 1, vlen);
        num[vlen] = '\0';
        if (k == 3) {
            if (strcmp(num, "fresh") == 0)
                r->shape = VTC_FLAT_FRESH;
            else if (strcmp(num, "rounded") == 0)
                r->shape = VTC_FLAT_ROUNDED;
            else
                bad_flat(r, "shape: '%s' is not fresh or rounded", num);
        } else if (app_parse_real(num, &val[k]) != 0) {
            bad_flat(r, "%s: not a number: '%s'", names[k], num);
        }
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    if (!(seen & 1u))
        bad_flat(r, "missing wheelset=K");
    if (!(seen & 2u))
        bad_flat(r, "missing length=L");
    if (!(val[0] >= 1.0 && val[0] <= 4.0 && val[0] == floor(val[0])))
        bad_flat(r, "wheelset must be 1, 2, 3 or 4");
    r->wheelset = (int)val[0];
    r->length = val[1];
    if (!(r->length > 0.0))
        bad_flat(r, "length must be > 0");
    r->depth = (seen & 4u) ? val[2] : 0.0;
    if ((seen & 4u) && !(r->depth > 0.0))
        bad_flat(r, "depth must be > 0 (leave it out for the depth from the length)");
    r->phase = (seen & 16u) ? val[4] : pi;
}
