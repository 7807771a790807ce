/*
 * app_spec -- the case description shared by vtsim and vtsweep (vtspec.h):
 * the options and the state they fill.  The parameters are in
 * vtspec_params.c, the irregularities in vtspec_irreg.c and the model
 * set-up in vtspec_model.c (vtspec_impl.h joins them).
 */
#define _POSIX_C_SOURCE 200809L

#include "vtspec_impl.h"

#include <stdlib.h>
#include <string.h>

#include "util.h"

double
app_spec_positive_arg(const char *opt, const char *arg, const char *what)
{
    double v;
    if (app_parse_real(arg, &v) != 0 || !(v > 0.0))
        app_die_usage("%s: bad %s '%s' (want a number > 0)", opt, what, arg);
    return v;
}

void
app_spec_init(app_spec *sp)
{
    memset(sp, 0, sizeof *sp);
}

void
app_spec_free(app_spec *sp)
{
    size_t i;
    if (sp->have_csv)
        app_csv_free(&sp->csv);
    sp->have_csv = 0;
    app_close_input(&sp->pf);
    free(sp->line);
    sp->line = NULL;
    for (i = 0; i < sp->nirr; i++) {
        free(sp->irr[i].x);
        free(sp->irr[i].z);
        free(sp->irr[i].path_buf);
    }
    free(sp->irr);
    sp->irr = NULL;
    sp->nirr = 0;
    free(sp->pfiles);
    sp->pfiles = NULL;
    free(sp->sets);
    sp->sets = NULL;
}

int
app_spec_option(app_spec *sp, int ch, const char *arg)
{
    switch (ch) {
    case 'p':
        if (*arg == '\0')
            app_die_usage("-p: empty file name");
        sp->pfiles = app_grow(sp->pfiles, &sp->cap_pfiles, sp->npfiles, sizeof *sp->pfiles);
        sp->pfiles[sp->npfiles++] = arg;
        return 1;
    case 's':
        sp->sets = app_grow(sp->sets, &sp->cap_sets, sp->nsets, sizeof *sp->sets);
        sp->sets[sp->nsets++] = arg;
        return 1;
    case 'i':
        sp->irr = app_grow(sp->irr, &sp->cap_irr, sp->nirr, sizeof *sp->irr);
        /* counted before the parse (which zeroes it first): what a spec
         * that fails half-way allocated is freed by app_spec_free() */
        sp->nirr++;
        spec_parse_irreg(&sp->irr[sp->nirr - 1], arg);
        return 1;
    case APP_SPEC_OPT_SPEED:
        sp->speed_kmh = app_spec_positive_arg("--speed", arg, "speed");
        sp->speed_arg = arg;
        return 1;
    case APP_SPEC_OPT_LENGTH:
        sp->length = app_spec_positive_arg("--length", arg, "length");
        sp->length_arg = arg;
        return 1;
    case APP_SPEC_OPT_DT:
        sp->dt = app_spec_positive_arg("--dt", arg, "step");
        sp->dt_arg = arg;
        return 1;
    case APP_SPEC_OPT_INTEGRATOR:
        if (strcmp(arg, "zhai") != 0 && strcmp(arg, "cvode") != 0 && strcmp(arg, "arkode") != 0 &&
            strcmp(arg, "arkode-dirk") != 0)
            app_die_usage("--integrator: unknown integrator '%s' "
                          "(zhai, cvode, arkode, arkode-dirk)",
                          arg);
        sp->integrator_arg = arg;
        return 1;
    case APP_SPEC_OPT_RTOL:
        sp->rtol_arg = arg;
        return 1;
    case APP_SPEC_OPT_ATOL:
        sp->atol_arg = arg;
        return 1;
    case APP_SPEC_OPT_MAX_STEP:
        sp->max_step_arg = arg;
        return 1;
    default:
        return 0;
    }
}

void
app_spec_set(app_spec_run *r, const char *key, const char *text, const char *opt)
{
    struct spec_origin o;
    o.file = NULL;
    o.line = 0;
    o.opt = opt;
    spec_apply_setting(r, key, text, &o);
}

void
app_spec_set_speed(app_spec_run *r, double kmh, const char *arg)
{
    struct spec_origin o;
    char opt[96], buf[48];
    o.file = NULL;
    o.line = 0;
    snprintf(opt, sizeof opt, "--speed %s: ", arg);
    o.opt = opt;
    app_fmt_g(buf, kmh / 3.6, 6);
    spec_apply_setting(r, "speed_m_s", buf, &o);
}
