/*
 * iemd -- decompose columns of a CSV stream into intrinsic mode functions
 * with libemd.  The contract is docs/cli-contract.md and iemd(1); the CSV dialect is
 * vtc-csv(5).  Retains all records: the whole input is read, validated and
 * decomposed before the first byte of output is written.  The parts are
 * described in iemd.h; this file is the flow.
 */
#define _POSIX_C_SOURCE 200809L

#include "iemd.h"

#include <stdlib.h>
#include <string.h>

#include "util.h"

struct iemd_state G;

static void
cleanup(void)
{
    size_t i, k;
    app_out_cleanup(&G.out);
    if (G.have_csv)
        app_csv_free(&G.csv);
    G.have_csv = 0;
    app_close_input(&G.in);
    for (i = 0; i < G.ncol; i++) {
        struct column *c = &G.col[i];
        free(c->x);
        if (c->comp != NULL) {
            for (k = 0; k <= c->n_imf; k++)
                free(c->comp[k]);
            free(c->comp);
        }
        free(c->info);
        free(c->amp);
        free(c->freq);
    }
    free(G.col);
    G.col = NULL;
    G.ncol = 0;
    free(G.axis);
    G.axis = NULL;
    free(G.cfg.cols);
    G.cfg.cols = NULL;
}

int
main(int argc, char **argv)
{
    emd_opts o;
    emd_ens_opts e;
    size_t j;
    int need_hht;

    memset(&e, 0, sizeof e);
    app_cli_init("iemd", iemd_usage_line);
    app_cli_atexit(cleanup);
    G.cfg.preset = EMD_PRESET_IEMD;
    G.cfg.ens = ENS_NONE;
    G.cfg.hht_method = HHT_FFT;
    G.cfg.threads = 1;
    iemd_parse_args(argc, argv, &G.cfg);
    emd_opts_init(&o);
    iemd_build_opts(&G.cfg, &o);
    if (G.cfg.ens != ENS_NONE)
        iemd_build_ens(&G.cfg, &e);
    if (G.cfg.show_opts) {
        app_out_open(&G.out, NULL, APP_OUT_ATOMIC);
        iemd_show_opts(&G.cfg, &o, G.cfg.ens != ENS_NONE ? &e : NULL);
        if (ferror(stdout))
            app_out_write_failed(&G.out);
        app_out_finish(&G.out);
        cleanup();
        return EX_OK;
    }

    iemd_open_input();
    /* -o FILE: written whole, through a temporary file renamed into place */
    app_out_open(&G.out, G.cfg.output, APP_OUT_ATOMIC);
    iemd_select_columns();
    iemd_read_rows();

    need_hht = G.cfg.hilbert || G.cfg.stats || G.cfg.have_marginal;
    if (need_hht || G.cfg.have_lowpass)
        iemd_check_uniform();
    if (G.cfg.have_lowpass)
        iemd_lowpass();
    for (j = 0; j < G.ncol; j++) {
        iemd_decompose(&G.col[j], &o, &e);
        iemd_check_finite(&G.col[j]);
        if (need_hht)
            iemd_hilbert(&G.col[j]);
    }

    if (G.cfg.stats)
        iemd_write_stats();
    else if (G.cfg.have_marginal)
        iemd_write_marginal();
    else
        iemd_write_samples();
    app_out_finish(&G.out);
    cleanup();
    return EX_OK;
}
