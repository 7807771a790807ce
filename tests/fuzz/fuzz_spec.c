/* fuzz_spec -- see fuzz_spec.h. */
#define _POSIX_C_SOURCE 200809L

#include "fuzz_spec.h"

#include <math.h>
#include <string.h>

#include "fuzz_common.h"

static app_spec g_sp;
static app_spec_run g_run;

size_t
fuzz_split_lines(char *s, char **out, size_t max)
{
    size_t n = 0;
    while (n < max) {
        char *nl = strchr(s, '\n');
        out[n++] = s;
        if (nl == NULL)
            break;
        *nl = '\0';
        s = nl + 1;
    }
    return n;
}

static void
check_irregularities(const app_spec *sp)
{
    size_t i, k;
    for (i = 0; i < sp->nirr; i++) {
        const struct app_spec_irreg *r = &sp->irr[i];
        if (r->kind == APP_SPEC_IRR_PROFILE) {
            if (r->n < 2 || r->x == NULL || r->z == NULL)
                fuzz_fail("profile accepted with %zu points", r->n);
            for (k = 0; k < r->n; k++) {
                if (!isfinite(r->x[k]) || !isfinite(r->z[k]))
                    fuzz_fail("profile point %zu not finite", k);
                if (k > 0 && !(r->x[k] > r->x[k - 1]))
                    fuzz_fail("profile x not increasing at %zu", k);
            }
        } else if (r->kind == APP_SPEC_IRR_HARMONIC) {
            if (!(r->wavelength > 0.0) || !(r->from < r->to))
                fuzz_fail("harmonic accepted: wavelength %g, from %g, to %g", r->wavelength,
                          r->from, r->to);
        } else if (r->kind == APP_SPEC_IRR_COSINE) {
            if (!(r->wavelength > 0.0))
                fuzz_fail("cosine accepted: wavelength %g", r->wavelength);
        } else if (r->kind == APP_SPEC_IRR_PSD) {
            if (!(r->psd.from_m < r->psd.to_m))
                fuzz_fail("psd accepted: from %g, to %g", r->psd.from_m, r->psd.to_m);
        } else {
            fuzz_fail("irregularity of kind %d", r->kind);
        }
    }
}

int
fuzz_spec_run(const char *const *pf, size_t npf, char *const *set, size_t nset, char *const *irr,
              size_t nirr, int flags)
{
    jmp_buf jb;
    volatile int died = 1;
    size_t i;

    app_spec_init(&g_sp);
    memset(&g_run, 0, sizeof g_run);
    if (setjmp(jb) == 0) {
        fuzz_die_jmp = &jb;
        for (i = 0; i < npf; i++)
            app_spec_option(&g_sp, 'p', pf[i]);
        for (i = 0; i < nset; i++)
            app_spec_option(&g_sp, 's', set[i]);
        for (i = 0; i < nirr; i++)
            app_spec_option(&g_sp, 'i', irr[i]);
        app_spec_apply(&g_sp, &g_run);
        if (flags & FUZZ_SPEC_LOAD) {
            app_spec_irregularities(&g_sp);
            check_irregularities(&g_sp);
            app_spec_irreg_warnings(&g_sp);
            app_spec_length(&g_sp, &g_run);
            if (!(g_run.length_m > 0.0) || vtc_params_check(&g_run.p, NULL) != VTC_OK)
                fuzz_fail("case accepted with run length %g m, parameters %d", g_run.length_m,
                          vtc_params_check(&g_run.p, NULL));
            if (flags & FUZZ_SPEC_MODEL) {
                vtc_model *m = NULL;
                char msg[512];
                int code;
                msg[0] = '\0';
                code = app_spec_model(&g_sp, &g_run, 1e-3, &m, msg, sizeof msg);
                if (code == 0 && m == NULL)
                    fuzz_fail("app_spec_model: 0 without a model");
                if (code != 0 && (m != NULL || msg[0] == '\0'))
                    fuzz_fail("app_spec_model: exit %d without a message", code);
                vtc_model_free(m);
            }
        }
        died = 0;
    }
    fuzz_die_jmp = NULL;
    app_spec_free(&g_sp);
    fuzz_quiet_end();
    return died;
}
