/*
 * iemd -- the parts of the program (iemd(1)): iemd.c runs the flow (parse
 * -> read -> low-pass -> decompose -> Hilbert -> write) over the state G;
 * iemd_args.c reads the options into a struct config and builds libemd's
 * options from it; iemd_input.c reads the CSV input; iemd_decomp.c runs
 * the decompositions (one driver per kind, the precision a parameter) and
 * the Hilbert analysis; iemd_output.c writes the samples, the statistics
 * or the marginal spectrum.  Every error ends the program through cli.h.
 */
#ifndef IEMD_H
#define IEMD_H

#include <emd/emd.h>

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "cli.h"
#include "csv.h"
#include "outfile.h"

/* -m: a libemd preset; the ensembles are EMD_PRESET_EEMD + an emd_ens method */
enum { ENS_NONE = -1 };
enum { HHT_FFT = 0, HHT_NHT = 1 };

/* Overrides given on the command line, applied on top of the preset. */
struct config {
    const char *axis;  /* -x, NULL = column 1 */
    const char **cols; /* -c, repeated */
    size_t ncols;
    const char *output; /* -o */
    const char *input;  /* operand, NULL or "-" = stdin */
    int32_t preset;
    int use_float, stats, show_opts;
    /* each override: flag, value, and the argument text for messages */
    int have_max_imfs;
    uint32_t max_imfs;
    const char *max_imfs_arg;
    int have_stop;
    int32_t stop;
    int stop_nparams;
    double stop_p[3];
    uint32_t stop_u;
    const char *stop_arg;
    int have_ends;
    int32_t ends;
    int have_mirror_n;
    uint32_t mirror_n;
    const char *ends_arg;
    int have_spline;
    int32_t spline;
    int have_plateau;
    int32_t plateau;
    int no_refine;
    int have_max_sifts;
    int have_regroup;
    double regroup;
    const char *regroup_arg;
    uint32_t max_sifts;
    const char *max_sifts_arg;
    int strict;
    int classic;
    /* ensembles */
    int32_t ens;         /* ENS_NONE or enum emd_ens_method */
    const char *ens_opt; /* the first ensemble option given (for messages) */
    int have_members;
    uint32_t members;
    int have_noise;
    double noise;
    int have_seed;
    uint64_t seed;
    unsigned threads; /* 0 = one per CPU */
    /* Hilbert */
    int hilbert;
    int32_t hht_method;
    int have_marginal;
    int have_lowpass; /* --lowpass F: cut-off in cycles per axis unit */
    double lowpass;
    const char *lowpass_arg;
    uint32_t bins;
    /* --block N --overlap M: emd_block_* */
    int have_block, have_overlap;
    uint32_t block, overlap;
};

/* One selected column: its samples and what the decomposition gives. */
struct column {
    size_t idx;         /* index in the CSV header */
    const char *name;   /* header name (owned by the reader) */
    double *x;          /* input samples */
    double **comp;      /* n_imf IMFs, then the residue */
    emd_imf_info *info; /* n_imf entries */
    size_t n_imf, cap;
    double *amp, *freq; /* Hilbert: n_imf rows of n, instantaneous amplitude, frequency */
};

/* The process state, released by cleanup() (iemd.c) on every exit path. */
struct iemd_state {
    struct config cfg;
    app_csv csv;
    int have_csv;
    FILE *in;
    const char *src; /* input name for messages */
    app_out out;
    double *axis;
    struct column *col;
    size_t ncol;
    size_t axis_idx;
    size_t n, cap;
    double dx;         /* Hilbert: sample spacing (1 for an axis that is not _m or _s) */
    const char *funit; /* unit of frequencies: "1_m", "Hz" or "1" (cycles per sample) */
};

extern struct iemd_state G;

/* iemd_args.c */
extern const char iemd_usage_line[];
/** The options into cfg (usage errors exit 64; --help, --version exit 0). */
void iemd_parse_args(int argc, char **argv, struct config *cfg);
/** The preset, then the overrides one by one (each checked by libemd). */
void iemd_build_opts(const struct config *cfg, emd_opts *o);
/** The ensemble options (-m eemd, -m ceemdan). */
void iemd_build_ens(const struct config *cfg, emd_ens_opts *e);
/** --show-opts: the resolved options on standard output (e NULL: no
 *  ensemble). */
void iemd_show_opts(const struct config *cfg, const emd_opts *o, const emd_ens_opts *e);

/* iemd_input.c */
APP_NORETURN void iemd_die_csv(int rc);
/** Open the input (G.in, G.src). */
void iemd_open_input(void);
/** Read the header (G.csv), then find the axis and the columns -x and -c
 *  name (G.axis_idx, G.col). */
void iemd_select_columns(void);
/** Every row into G.axis and the columns' samples (G.n). */
void iemd_read_rows(void);
/** The frequency unit of the axis and its spacing (G.funit, G.dx). */
void iemd_check_uniform(void);
/** --lowpass F: every selected column through the Butterworth low-pass. */
void iemd_lowpass(void);

/* iemd_decomp.c */
/** --block: rows of emd_block_* (IMFs + residue). */
size_t iemd_block_rows(const struct config *cfg);
/** Decompose col as the options say (ensemble, blocks or whole record,
 *  double or single precision); e is used only for an ensemble. */
void iemd_decompose(struct column *col, const emd_opts *o, const emd_ens_opts *e);
/** Every component of col finite, else exit 65. */
void iemd_check_finite(const struct column *col);
/** Instantaneous amplitude and frequency of every IMF of col. */
void iemd_hilbert(struct column *col);

/* iemd_output.c */
void iemd_write_samples(void);
void iemd_write_stats(void);
void iemd_write_marginal(void);

#endif /* IEMD_H */
