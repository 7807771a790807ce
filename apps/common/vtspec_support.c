/*
 * app_spec_support -- the support defects of vtsim's -i (vtspec.h):
 * void:at=X[,sleepers=N][,gap=G], a hanging sleeper (ballast support lost,
 * or behind a gap), and fastener:at=X,scale=F, a rail pad scaled.
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "util.h"

static APP_NORETURN void bad_support(const struct app_spec_irreg *r, const char *fmt, ...)
    APP_PRINTF(2, 3);
static void
bad_support(const struct app_spec_irreg *r, const char *fmt, ...)
{
    char msg[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    app_die_usage("-i '%s': %s", r->spec, msg);
}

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
        bad_support(r, "no fields after '%s:'", kname);
    for (;;) {
        const char *comma = strchr(p, ',');
        size_t flen = comma != NULL ? (size_t)(comma - p) : strlen(p);
        const char *eq = memchr(p, '=', flen);
        char num[64];
        size_t nlen, vlen;
        int k;
        if (flen == 0)
            bad_support(r, "empty field");
        if (eq == NULL)
            bad_support(r, "expected NAME=VALUE, found '%.*s'", (int)flen, p);
        nlen = (size_t)(eq - p);
        for (k = 0; names[k] != NULL; k++)
            if (strlen(names[k]) == nlen && strncmp(names[k], p, nlen) == 0)
                break;
        if (names[k] == NULL)
            bad_support(r, "unknown field '%.*s' (%s)", (int)nlen, p,
                        kind == APP_SPEC_IRR_VOID ? "at, sleepers, gap" : "at, scale");
        if (seen & (1u << k))
            bad_support(r, "field '%s' given twice", names[k]);
        seen |= 1u << k;
        vlen = flen - nlen - 1;
        if (vlen >= sizeof num || vlen == 0 ||
            (memcpy(num, eq + 1, vlen), num[vlen] = '\0', app_parse_real(num, &val[k]) != 0))
            bad_support(r, "%s: not a number: '%.*s'", names[k], (int)vlen, eq + 1);
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    if (!(seen & 1u))
        bad_support(r, "missing at=X");
    r->at = val[0];
    if (kind == APP_SPEC_IRR_FASTENER) {
        if (!(seen & 2u))
            bad_support(r, "missing scale=F");
        r->scale = val[1];
        if (!(r->scale >= 0.0))
            bad_support(r, "scale must be >= 0 (0: the fastener missing)");
        return;
    }
    r->sleepers = 1;
    if (seen & 2u) {
        if (!(val[1] >= 1.0 && val[1] <= 100000.0 && val[1] == floor(val[1])))
            bad_support(r, "sleepers must be a whole number from 1 to 100000");
        r->sleepers = (int)val[1];
    }
    r->gap = -1.0; /* the ballast support lost */
    if (seen & 4u) {
        if (!(val[2] >= 0.0))
            bad_support(r, "gap must be >= 0 (leave it out for no support at all)");
        r->gap = val[2];
    }
}
