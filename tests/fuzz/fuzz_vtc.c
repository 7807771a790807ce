/*
 * fuzz_vtc -- libvtc's parameters: random parameter sets through
 * vtc_params_set, vtc_params_check / vtc_params_explain and
 * vtc_model_create.  Input: one byte of mode (bit 6: build the model
 * of an accepted set; bit 7: the rest of the input is copied over the
 * struct after its size field, any bits a C caller may leave there, so
 * that vtc_params_check sees what vtc_params_set refuses), then per
 * parameter (in vtc_param_describe order) one byte choosing the value
 * (default, the ends of the range and just beyond, 0, -1, NaN, +-inf,
 * huge, tiny, a point inside the range from the next two bytes), until the
 * input ends; the rest keep their defaults.
 * Invariants: every call returns a documented status; set refuses a value
 * outside the described range; check names a valid index and explain a
 * non-empty reason; a set that check accepts gives a model (or
 * VTC_ENOMEM / a named error with a message), never a crash.  Models of
 * more than 20000 rail elements or 2000 modes are not built (accepted
 * sets at the ends of the ranges: a 1000 km rail takes seconds).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <vtc/vtc.h>

#include "fuzz_common.h"

static int
documented(int rc)
{
    return rc <= 0 && rc >= VTC_ETRACK;
}

static double
pick(const vtc_param_desc *d, const uint8_t *b, size_t avail, size_t *used)
{
    double span = d->hi - d->lo;
    *used = 1;
    switch (b[0] % 16) {
    case 0:
        return d->def;
    case 1:
        return d->lo;
    case 2:
        return d->hi;
    case 3:
        return nextafter(d->lo, -HUGE_VAL);
    case 4:
        return nextafter(d->hi, HUGE_VAL);
    case 5:
        return 0.0;
    case 6:
        return -1.0;
    case 7:
        return NAN;
    case 8:
        return HUGE_VAL;
    case 9:
        return -HUGE_VAL;
    case 10:
        return DBL_MAX;
    case 11:
        return DBL_MIN / 4.0; /* subnormal */
    case 12:
        return nextafter(d->lo, HUGE_VAL);
    case 13:
        return d->def * (1.0 + (double)(b[0] >> 4) / 4.0);
    default: {
        double u = 0.5;
        if (avail >= 3) {
            u = (double)(b[1] | (b[2] << 8)) / 65535.0;
            *used = 3;
        }
        if (!isfinite(span))
            return d->def * (0.5 + u);
        return d->is_integer ? floor(d->lo + u * span) : d->lo + u * span;
    }
    }
}

/* a model too large to build per input: supports (rail or run length over
 * the sleeper spacing) or modes beyond a few thousand */
static int
huge(const vtc_params *p)
{
    double L = 0.0, run = 0.0, margin = 0.0, ls = 1.0, modes = 0.0, per_bay = 0.0, modal = 0.0;
    vtc_params_get(p, "rail_length_m", &L);
    vtc_params_get(p, "run_length_m", &run);
    vtc_params_get(p, "rail_margin_m", &margin);
    vtc_params_get(p, "sleeper_spacing_m", &ls);
    vtc_params_get(p, "rail_modes", &modes);
    vtc_params_get(p, "rail_elements_per_bay", &per_bay);
    vtc_params_get(p, "rail_model", &modal);
    if (!(ls > 0.0))
        return 1;
    double bays = (L + run + 2.0 * margin) / ls;
    /* the modal rail couples every mode (as many as supports unless set) with
     * every support: 3 500 of each take 8 s to build in the Release build */
    if (modal == 1.0 && (modes > 0.0 ? modes : bays) * bays > 4e6)
        return 1;
    return bays * (per_bay > 1.0 ? per_bay : 1.0) > 20000.0 || modes > 2000.0;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    vtc_params p;
    size_t np = vtc_param_count(), i = 0, pos = 0, bad = (size_t)-1;
    char why[256];
    int direct = 0, build, rc, rc2, verbose;

    fuzz_setup("fuzz_vtc");
    verbose = getenv("VTC_FUZZ_VERBOSE") != NULL;
    vtc_params_init(&p);
    if (size < 1)
        return 0;
    build = (data[0] & 0x40) != 0;
    pos = 1;
    if (data[0] & 0x80) {
        size_t k = sizeof p - sizeof p.size;
        direct = 1;
        memcpy((unsigned char *)&p + sizeof p.size, data + 1, size - 1 < k ? size - 1 : k);
    }
    for (i = 0; !direct && i < np && pos < size; i++) {
        vtc_param_desc d;
        size_t used;
        double v;
        if (vtc_param_describe(i, &d) != VTC_OK)
            fuzz_fail("describe %zu of %zu failed", i, np);
        v = pick(&d, data + pos, size - pos, &used);
        pos += used;
        rc = vtc_params_set(&p, d.key, v);
        if (verbose)
            fprintf(stderr, "fuzz_vtc: set %s = %.17g: %d\n", d.key, v, rc);
        if (!documented(rc))
            fuzz_fail("set %s = %g: status %d", d.key, v, rc);
        if (rc == VTC_OK) {
            int inside = v >= d.lo && v <= d.hi && !(d.lo_open && v == d.lo);
            if (!inside && !(d.zero_auto && v == 0.0))
                fuzz_fail("set %s = %.17g accepted outside [%g, %g]", d.key, v, d.lo, d.hi);
        }
    }
    rc = vtc_params_check(&p, &bad);
    if (!documented(rc))
        fuzz_fail("check: status %d", rc);
    rc2 = vtc_params_explain(&p, NULL, why, sizeof why);
    if (rc2 != rc)
        fuzz_fail("check %d, explain %d", rc, rc2);
    if (memchr(why, '\0', sizeof why) == NULL)
        fuzz_fail("explain: reason not terminated");
    if (rc != VTC_OK) {
        if (bad >= np)
            fuzz_fail("check %d names parameter %zu of %zu", rc, bad, np);
    } else if (!build) {
        /* the set alone (building a model costs 10 ms .. 10 s under ASan) */
    } else if (huge(&p)) {
        /* accepted, but a model of that size takes seconds to build (a
         * 1000 km rail, 1e5 modes): not a finding, and no time for others */
    } else {
        vtc_model *m = NULL;
        rc = vtc_model_create(&m, &p);
        if (!documented(rc))
            fuzz_fail("model_create: status %d", rc);
        if (rc == VTC_OK && m == NULL)
            fuzz_fail("model_create: OK without a model");
        if (rc != VTC_OK && rc != VTC_ENOMEM && vtc_strerror(rc) == NULL)
            fuzz_fail("model_create: %d unnamed", rc);
        vtc_model_free(m);
    }
    fuzz_quiet_end();
    return 0;
}
