/*
 * iemd -- decompose columns of a CSV stream into intrinsic mode functions
 * with libemd.  The contract is cli.md and iemd(1); the CSV dialect is
 * vtc-csv(5).  Retains all records: the whole input is read, validated and
 * decomposed before the first byte of output is written.
 */
#define _POSIX_C_SOURCE 200809L

#include <emd/emd.h>

#include <float.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "cli.h"
#include "outfile.h"
#include "colname.h"
#include "csv.h"
#include "butter.h"
#include "ens_host.h"
#include "hilbert_fft.h"
#include "util.h"

#ifndef VTC_VERSION
#define VTC_VERSION "0.0.0"
#endif

static const char usage_line[] =
    "usage: iemd [-hV] [-c column]... [-m method] [-n max_imfs] [-o file] [-x axis] "
    "[--block n] [--classic] [--ends rule] [--ensemble n] [--float] [--hilbert] [--hilbert-method method] [--lowpass f] "
    "[--marginal bins] [--max-sifts n] [--no-refine] [--noise r] [--overlap m] [--plateau rule] [--seed s] "
    "[--show-opts] [--spline type] [--stats] [--stop rule] [--strict] [--threads n] "
    "[file | -]";

static const char help_text[] =
    "\n"
    "Decompose columns of a CSV stream into intrinsic mode functions (IMFs) and a\n"
    "residue with libemd.  Reads FILE, or standard input when FILE is missing or\n"
    "'-', completely; writes CSV to standard output.  See iemd(1) and vtc-csv(5).\n"
    "\n"
    "Input and output:\n"
    "  -x, --axis AXIS       independent variable, name or 1-based index\n"
    "                        (default: the first column); must increase strictly\n"
    "  -c, --column COLUMN   column to decompose, name or 1-based index;\n"
    "                        repeatable (default: the second column)\n"
    "  -o, --output FILE     write to FILE, replaced only when iemd succeeds\n"
    "      --stats           one row per IMF and residue instead of the samples\n"
    "      --float           decompose in single precision (libemd _f32 API)\n"
    "\n"
    "Hilbert spectral analysis (needs equally spaced samples):\n"
    "      --hilbert         add the instantaneous amplitude and frequency of each IMF\n"
    "      --hilbert-method METHOD\n"
    "                        fft (default): FFT analytic signal; nht: libemd's\n"
    "                        normalised Hilbert transform + direct quadrature\n"
    "      --marginal BINS   the marginal spectrum in BINS bins from 0 to the Nyquist\n"
    "                        frequency instead of the samples\n"
    "      --lowpass F       filter each column first: zero-phase 4th-order\n"
    "                        Butterworth, cut-off F per axis unit (1/m, Hz)\n"
    "\n"
    "Method (each method's defaults are listed in iemd(1)):\n"
    "  -m, --method METHOD   iemd (default), iemd-env, emd, pyemd, eemd, ceemdan\n"
    "  -n, --max-imfs N      at most N IMFs; 0 = until the residue has fewer\n"
    "                        than 3 extrema (default 0)\n"
    "      --stop RULE       rilling[:T1,T2,ALPHA], sd[:TOL], snumber[:S], fixed[:K]\n"
    "      --ends RULE       mirror[:N], wu-huang, endpoints, none\n"
    "      --spline TYPE     not-a-knot, natural\n"
    "      --plateau RULE    center, round, drop\n"
    "      --no-refine       no parabolic sub-sample refinement of extrema\n"
    "      --max-sifts N     cap of sifts per IMF, N >= 1\n"
    "      --classic         emd.m's exact stop conditions (|N_ext - N_zc| <= 1,\n"
    "                        Rilling's sigma <= T2 at every sample)\n"
    "      --strict          fail (exit 1) when an IMF reaches the sift cap\n"
    "      --block N         decompose as a logger would: successive blocks of N\n"
    "                        samples (libemd emd_block_*), rows stitched by a\n"
    "                        cross-fade over the overlap; -n N IMFs per block\n"
    "                        (default floor(log2 N) - 1)\n"
    "      --overlap M       samples shared by consecutive blocks, 0 <= M <= N/2\n"
    "                        (default N/4)\n"
    "      --show-opts       print the resolved libemd options and exit\n"
    "\n"
    "Ensembles (-m eemd, -m ceemdan):\n"
    "      --ensemble N      members, N >= 1 (default 100)\n"
    "      --noise R         noise amplitude relative to the standard deviation,\n"
    "                        R >= 0 (default 0.2)\n"
    "      --seed S          noise seed, 0 <= S < 2^64 (default 0)\n"
    "      --threads N       worker threads, 0 = one per CPU (default 1); the\n"
    "                        result does not depend on it\n"
    "\n"
    "  -h, --help            print this help and exit\n"
    "  -V, --version         print the versions of iemd and libemd and exit\n"
    "\n"
    "Exit status: 0 success, 1 decomposition failed (--strict), 64 usage error,\n"
    "65 bad data, 66 cannot open input, 70 internal error, 71 out of memory,\n"
    "73 cannot create output, 74 I/O error.\n";

/* ---------------------------------------------------------------------- */
/* options */

enum {
    OPT_STOP = 256,
    OPT_ENDS,
    OPT_SPLINE,
    OPT_PLATEAU,
    OPT_NO_REFINE,
    OPT_MAX_SIFTS,
    OPT_STRICT,
    OPT_CLASSIC,
    OPT_FLOAT,
    OPT_STATS,
    OPT_SHOW_OPTS,
    OPT_ENSEMBLE,
    OPT_NOISE,
    OPT_SEED,
    OPT_THREADS,
    OPT_HILBERT,
    OPT_HILBERT_METHOD,
    OPT_MARGINAL,
    OPT_LOWPASS,
    OPT_BLOCK,
    OPT_OVERLAP
};

static const struct option long_opts[] = {
    {"axis", required_argument, NULL, 'x'},
    {"column", required_argument, NULL, 'c'},
    {"method", required_argument, NULL, 'm'},
    {"max-imfs", required_argument, NULL, 'n'},
    {"output", required_argument, NULL, 'o'},
    {"help", no_argument, NULL, 'h'},
    {"version", no_argument, NULL, 'V'},
    {"stop", required_argument, NULL, OPT_STOP},
    {"ends", required_argument, NULL, OPT_ENDS},
    {"spline", required_argument, NULL, OPT_SPLINE},
    {"plateau", required_argument, NULL, OPT_PLATEAU},
    {"no-refine", no_argument, NULL, OPT_NO_REFINE},
    {"max-sifts", required_argument, NULL, OPT_MAX_SIFTS},
    {"strict", no_argument, NULL, OPT_STRICT},
    {"classic", no_argument, NULL, OPT_CLASSIC},
    {"float", no_argument, NULL, OPT_FLOAT},
    {"stats", no_argument, NULL, OPT_STATS},
    {"show-opts", no_argument, NULL, OPT_SHOW_OPTS},
    {"ensemble", required_argument, NULL, OPT_ENSEMBLE},
    {"noise", required_argument, NULL, OPT_NOISE},
    {"seed", required_argument, NULL, OPT_SEED},
    {"threads", required_argument, NULL, OPT_THREADS},
    {"hilbert", no_argument, NULL, OPT_HILBERT},
    {"hilbert-method", required_argument, NULL, OPT_HILBERT_METHOD},
    {"marginal", required_argument, NULL, OPT_MARGINAL},
    {"lowpass", required_argument, NULL, OPT_LOWPASS},
    {"block", required_argument, NULL, OPT_BLOCK},
    {"overlap", required_argument, NULL, OPT_OVERLAP},
    {NULL, 0, NULL, 0}};

struct name_val {
    const char *name;
    int32_t val;
};

/* -m: a libemd preset; the ensembles are EMD_PRESET_EEMD + an emd_ens method */
enum { ENS_NONE = -1 };
static const struct name_val methods[] = {{"iemd", EMD_PRESET_IEMD_EFM},
                                          {"iemd-env", EMD_PRESET_IEMD_ENV},
                                          {"emd", EMD_PRESET_EMD},
                                          {"pyemd", EMD_PRESET_PYEMD},
                                          {"eemd", EMD_PRESET_EEMD},
                                          {"ceemdan", EMD_PRESET_EEMD},
                                          {NULL, 0}};
static const struct name_val ens_methods[] = {
    {"eemd", EMD_ENS_EEMD}, {"ceemdan", EMD_ENS_CEEMDAN}, {NULL, 0}};
enum { HHT_FFT = 0, HHT_NHT = 1 };
static const struct name_val hht_methods[] = {{"fft", HHT_FFT}, {"nht", HHT_NHT}, {NULL, 0}};
static const struct name_val splines[] = {
    {"not-a-knot", EMD_SPLINE_NOT_A_KNOT}, {"natural", EMD_SPLINE_NATURAL}, {NULL, 0}};
static const struct name_val plateaus[] = {{"center", EMD_PLATEAU_CENTER},
                                           {"round", EMD_PLATEAU_ROUND},
                                           {"drop", EMD_PLATEAU_DROP},
                                           {NULL, 0}};
static const struct name_val stops[] = {{"rilling", EMD_STOP_RILLING},
                                        {"sd", EMD_STOP_SD},
                                        {"snumber", EMD_STOP_SNUMBER},
                                        {"fixed", EMD_STOP_FIXED},
                                        {NULL, 0}};
static const struct name_val endses[] = {{"mirror", EMD_ENDS_MIRROR},
                                         {"wu-huang", EMD_ENDS_WU_HUANG},
                                         {"endpoints", EMD_ENDS_ENDPOINTS},
                                         {"none", EMD_ENDS_NONE},
                                         {NULL, 0}};
static const struct name_val means[] = {{"env", EMD_MEAN_ENV}, {"efm", EMD_MEAN_EFM}, {NULL, 0}};
static const struct name_val kinds[] = {{"emd", EMD_METHOD_EMD}, {"iemd", EMD_METHOD_IEMD},
                                        {NULL, 0}};

static int lookup(const struct name_val *t, const char *s, int32_t *v)
{
    for (; t->name != NULL; t++) {
        if (strcmp(t->name, s) == 0) {
            *v = t->val;
            return 0;
        }
    }
    return -1;
}

static const char *rlookup(const struct name_val *t, int32_t v)
{
    for (; t->name != NULL; t++)
        if (t->val == v)
            return t->name;
    return NULL;
}

/* Overrides given on the command line, applied on top of the preset. */
struct config {
    const char *axis;     /* -x, NULL = column 1 */
    const char **cols;    /* -c, repeated */
    size_t ncols;
    const char *output;   /* -o */
    const char *input;    /* operand, NULL or "-" = stdin */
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
    uint32_t max_sifts;
    const char *max_sifts_arg;
    int strict;
    int classic;
    /* ensembles */
    int32_t ens;          /* ENS_NONE or enum emd_ens_method */
    const char *ens_opt;  /* the first ensemble option given (for messages) */
    int have_members;
    uint32_t members;
    int have_noise;
    double noise;
    int have_seed;
    uint64_t seed;
    unsigned threads;     /* 0 = one per CPU */
    /* Hilbert */
    int hilbert;
    int32_t hht_method;
    int have_marginal;
    int have_lowpass;   /* --lowpass F: cut-off in cycles per axis unit */
    double lowpass;
    const char *lowpass_arg;
    uint32_t bins;
    /* --block N --overlap M: emd_block_* */
    int have_block, have_overlap;
    uint32_t block, overlap;
};

/* ---------------------------------------------------------------------- */
/* process state, released by cleanup() on every exit path */

struct column {
    size_t idx;         /* index in the CSV header */
    const char *name;   /* header name (owned by the reader) */
    double *x;          /* input samples */
    double **comp;      /* n_imf IMFs, then the residue */
    emd_imf_info *info; /* n_imf entries */
    size_t n_imf, cap;
    double *amp, *freq; /* Hilbert: n_imf rows of n, instantaneous amplitude, frequency */
};

static struct {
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
    double dx;        /* Hilbert: sample spacing (1 for an axis that is not _m or _s) */
    const char *funit; /* unit of frequencies: "1_m", "Hz" or "1" (cycles per sample) */
} G;


static void cleanup(void)
{
    size_t i, k;
    app_out_cleanup(&G.out);
    if (G.have_csv)
        app_csv_free(&G.csv);
    G.have_csv = 0;
    if (G.in != NULL && G.in != stdin)
        fclose(G.in);
    G.in = NULL;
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



/* ---------------------------------------------------------------------- */
/* option parsing */

static void parse_stop(struct config *cfg, const char *arg)
{
    char rule[16];
    const char *colon = strchr(arg, ':');
    size_t len = colon != NULL ? (size_t)(colon - arg) : strlen(arg);
    int32_t v;

    if (len >= sizeof rule)
        goto bad;
    memcpy(rule, arg, len);
    rule[len] = '\0';
    if (lookup(stops, rule, &v) != 0)
        goto bad;
    cfg->have_stop = 1;
    cfg->stop = v;
    cfg->stop_nparams = 0;
    cfg->stop_arg = arg;
    if (colon == NULL)
        return;
    if (v == EMD_STOP_RILLING) {
        char buf[128], *p, *q;
        int i;
        if (strlen(colon + 1) >= sizeof buf)
            goto badval;
        strcpy(buf, colon + 1);
        p = buf;
        for (i = 0; i < 3; i++) {
            q = strchr(p, ',');
            if ((q == NULL) != (i == 2))
                goto badval;
            if (q != NULL)
                *q = '\0';
            if (app_parse_real(p, &cfg->stop_p[i]) != 0)
                goto badval;
            p = q != NULL ? q + 1 : p;
        }
        cfg->stop_nparams = 3;
    } else if (v == EMD_STOP_SD) {
        if (app_parse_real(colon + 1, &cfg->stop_p[0]) != 0)
            goto badval;
        cfg->stop_nparams = 1;
    } else {
        if (app_parse_u32(colon + 1, 0, UINT32_MAX, &cfg->stop_u) != 0)
            goto badval;
        cfg->stop_nparams = 1;
    }
    return;
bad:
    app_die_usage("--stop: unknown rule '%s' (rilling[:T1,T2,ALPHA], sd[:TOL], snumber[:S], "
              "fixed[:K])",
              arg);
badval:
    app_die_usage("--stop: bad parameters in '%s'%s", arg,
              v == EMD_STOP_RILLING ? " (want rilling:T1,T2,ALPHA)"
              : v == EMD_STOP_SD    ? " (want sd:TOL)"
              : v == EMD_STOP_FIXED ? " (want fixed:K)"
                                    : " (want snumber:S)");
}

static void parse_ends(struct config *cfg, const char *arg)
{
    int32_t v;
    cfg->ends_arg = arg;
    if (strncmp(arg, "mirror:", 7) == 0) {
        if (app_parse_u32(arg + 7, 0, UINT32_MAX, &cfg->mirror_n) != 0)
            app_die_usage("--ends: bad count in '%s' (want mirror:N, N = 1..16)", arg);
        cfg->have_ends = 1;
        cfg->ends = EMD_ENDS_MIRROR;
        cfg->have_mirror_n = 1;
        return;
    }
    if (lookup(endses, arg, &v) != 0)
        app_die_usage("--ends: unknown rule '%s' (mirror[:N], wu-huang, endpoints, none)", arg);
    cfg->have_ends = 1;
    cfg->ends = v;
    cfg->have_mirror_n = 0;
}

enum { MAX_THREADS = 1024, MAX_BINS = 1000000 };

static void parse_args(int argc, char **argv, struct config *cfg)
{
    int ch;
    size_t cap = 0;
    int32_t v;

    opterr = 0;
    while ((ch = getopt_long(argc, argv, ":c:hm:n:o:Vx:", long_opts, NULL)) != -1) {
        switch (ch) {
        case 'x':
            if (*optarg == '\0' || strcmp(optarg, "0") == 0)
                app_die_usage("-x: bad axis '%s' (a name or a 1-based index)", optarg);
            cfg->axis = optarg;
            break;
        case 'c':
            if (*optarg == '\0' || strspn(optarg, "0") == strlen(optarg))
                app_die_usage("-c: bad column '%s' (a name or a 1-based index)", optarg);
            if (cfg->ncols == cap) {
                const char **grown;
                cap = cap != 0 ? 2 * cap : 4;
                grown = realloc(cfg->cols, cap * sizeof *grown);
                if (grown == NULL)
                    app_die_nomem();
                cfg->cols = grown;
            }
            cfg->cols[cfg->ncols++] = optarg;
            break;
        case 'm':
            if (lookup(methods, optarg, &v) != 0)
                app_die_usage("-m: unknown method '%s' (iemd, iemd-env, emd, pyemd, eemd, "
                              "ceemdan)",
                              optarg);
            cfg->preset = v;
            if (lookup(ens_methods, optarg, &cfg->ens) != 0)
                cfg->ens = ENS_NONE;
            break;
        case 'n':
            if (app_parse_u32(optarg, 0, UINT32_MAX, &cfg->max_imfs) != 0)
                app_die_usage("-n: bad number of IMFs '%s' (want an integer >= 0)", optarg);
            cfg->have_max_imfs = 1;
            cfg->max_imfs_arg = optarg;
            break;
        case 'o':
            if (*optarg == '\0')
                app_die_usage("-o: empty file name");
            cfg->output = optarg;
            break;
        case 'h':
            fputs(usage_line, stdout);
            fputs("\n", stdout);
            fputs(help_text, stdout);
            app_finish_stdout();
            app_die(EX_OK);
        case 'V':
            printf("iemd %s (libemd %s)\n", VTC_VERSION, emd_version_string());
            app_finish_stdout();
            app_die(EX_OK);
        case OPT_STOP:
            parse_stop(cfg, optarg);
            break;
        case OPT_ENDS:
            parse_ends(cfg, optarg);
            break;
        case OPT_SPLINE:
            if (lookup(splines, optarg, &cfg->spline) != 0)
                app_die_usage("--spline: unknown type '%s' (not-a-knot, natural)", optarg);
            cfg->have_spline = 1;
            break;
        case OPT_PLATEAU:
            if (lookup(plateaus, optarg, &cfg->plateau) != 0)
                app_die_usage("--plateau: unknown rule '%s' (center, round, drop)", optarg);
            cfg->have_plateau = 1;
            break;
        case OPT_NO_REFINE:
            cfg->no_refine = 1;
            break;
        case OPT_MAX_SIFTS:
            if (app_parse_u32(optarg, 1, UINT32_MAX, &cfg->max_sifts) != 0)
                app_die_usage("--max-sifts: bad count '%s' (want an integer >= 1)", optarg);
            cfg->have_max_sifts = 1;
            cfg->max_sifts_arg = optarg;
            break;
        case OPT_STRICT:
            cfg->strict = 1;
            break;
        case OPT_CLASSIC:
            cfg->classic = 1;
            break;
        case OPT_FLOAT:
            cfg->use_float = 1;
            break;
        case OPT_STATS:
            cfg->stats = 1;
            break;
        case OPT_SHOW_OPTS:
            cfg->show_opts = 1;
            break;
        case OPT_ENSEMBLE:
            if (app_parse_u32(optarg, 1, UINT32_MAX, &cfg->members) != 0)
                app_die_usage("--ensemble: bad number of members '%s' (want an integer >= 1)",
                              optarg);
            cfg->have_members = 1;
            if (cfg->ens_opt == NULL)
                cfg->ens_opt = "--ensemble";
            break;
        case OPT_NOISE:
            if (app_parse_real(optarg, &cfg->noise) != 0 || !(cfg->noise >= 0.0))
                app_die_usage("--noise: bad amplitude '%s' (want a finite number >= 0)", optarg);
            cfg->have_noise = 1;
            if (cfg->ens_opt == NULL)
                cfg->ens_opt = "--noise";
            break;
        case OPT_SEED:
            if (app_parse_u64(optarg, &cfg->seed) != 0)
                app_die_usage("--seed: bad seed '%s' (want an integer 0 .. 18446744073709551615)",
                              optarg);
            cfg->have_seed = 1;
            if (cfg->ens_opt == NULL)
                cfg->ens_opt = "--seed";
            break;
        case OPT_THREADS: {
            uint32_t t;
            if (app_parse_u32(optarg, 0, MAX_THREADS, &t) != 0)
                app_die_usage("--threads: bad count '%s' (want an integer 0 .. %d, 0 = one per "
                              "CPU)",
                              optarg, MAX_THREADS);
            cfg->threads = (unsigned)t;
            break;
        }
        case OPT_HILBERT:
            cfg->hilbert = 1;
            break;
        case OPT_HILBERT_METHOD:
            if (lookup(hht_methods, optarg, &cfg->hht_method) != 0)
                app_die_usage("--hilbert-method: unknown method '%s' (fft, nht)", optarg);
            break;
        case OPT_MARGINAL:
            if (app_parse_u32(optarg, 1, MAX_BINS, &cfg->bins) != 0)
                app_die_usage("--marginal: bad number of bins '%s' (want an integer 1 .. %d)",
                              optarg, MAX_BINS);
            cfg->have_marginal = 1;
            break;
        case OPT_LOWPASS:
            if (app_parse_real(optarg, &cfg->lowpass) != 0 || !(cfg->lowpass > 0.0))
                app_die_usage("--lowpass: bad cut-off '%s' (want a number > 0, cycles per "
                              "axis unit)", optarg);
            cfg->have_lowpass = 1;
            cfg->lowpass_arg = optarg;
            break;
        case OPT_BLOCK:
            if (app_parse_u32(optarg, EMD_MIN_SAMPLES, UINT32_MAX, &cfg->block) != 0)
                app_die_usage("--block: bad block length '%s' (want an integer >= %d samples)",
                              optarg, (int)EMD_MIN_SAMPLES);
            cfg->have_block = 1;
            break;
        case OPT_OVERLAP:
            if (app_parse_u32(optarg, 0, UINT32_MAX, &cfg->overlap) != 0)
                app_die_usage("--overlap: bad overlap '%s' (want an integer >= 0 samples)",
                              optarg);
            cfg->have_overlap = 1;
            break;
        case ':':
        default:
            app_die_getopt(ch, argv);
        }
    }
    if (argc - optind > 1)
        app_die_usage("too many operands: '%s' (one input file at most)", argv[optind + 1]);
    if (argc - optind == 1)
        cfg->input = argv[optind];
    if (cfg->ens == ENS_NONE && cfg->ens_opt != NULL)
        app_die_usage("%s: only with an ensemble method (-m eemd, -m ceemdan)", cfg->ens_opt);
    if (cfg->have_overlap && !cfg->have_block)
        app_die_usage("--overlap: only with --block");
    if (cfg->have_block) {
        if (!cfg->have_overlap)
            cfg->overlap = cfg->block / 4;
        if (cfg->overlap > cfg->block / 2)
            app_die_usage("--overlap: %u samples is more than half the block (%u)",
                          (unsigned)cfg->overlap, (unsigned)cfg->block);
        if (cfg->ens != ENS_NONE)
            app_die_usage("--block: not with an ensemble method (-m eemd, -m ceemdan)");
    }
    if (cfg->stats && cfg->have_marginal)
        app_die_usage("--stats and --marginal exclude each other (both replace the samples)");
}

/* Preset, then the command-line overrides one by one: emd_opts_check()
 * after each names the option that made the set invalid. */
static void build_opts(const struct config *cfg, emd_opts *o)
{
    if (emd_opts_preset(o, cfg->preset) != EMD_OK || emd_opts_check(o) != EMD_OK) {
        app_diag("libemd rejects its own preset %d", (int)cfg->preset);
        app_die(EX_SOFTWARE);
    }
    if (cfg->have_max_imfs) {
        o->max_imfs = cfg->max_imfs;
        if (emd_opts_check(o) != EMD_OK)
            app_die_usage("-n: value '%s' rejected by libemd", cfg->max_imfs_arg);
    }
    if (cfg->have_stop) {
        o->stop = cfg->stop;
        if (cfg->stop_nparams > 0) {
            switch (cfg->stop) {
            case EMD_STOP_RILLING:
                o->rilling_t1 = cfg->stop_p[0];
                o->rilling_t2 = cfg->stop_p[1];
                o->rilling_alpha = cfg->stop_p[2];
                break;
            case EMD_STOP_SD:
                o->sd_tol = cfg->stop_p[0];
                break;
            case EMD_STOP_SNUMBER:
                o->s_number = cfg->stop_u;
                break;
            default:
                o->fixed_sifts = cfg->stop_u;
                break;
            }
        }
        if (emd_opts_check(o) != EMD_OK)
            app_die_usage("--stop: parameters of '%s' rejected by libemd (see iemd(1))",
                      cfg->stop_arg);
    }
    if (cfg->have_ends) {
        o->ends = cfg->ends;
        if (cfg->have_mirror_n)
            o->mirror_n = cfg->mirror_n;
        if (emd_opts_check(o) != EMD_OK)
            app_die_usage("--ends: '%s' rejected by libemd (mirror:N needs N = 1..16)",
                      cfg->ends_arg);
    }
    if (cfg->have_spline)
        o->spline = cfg->spline;
    if (cfg->have_plateau)
        o->plateau = cfg->plateau;
    if (cfg->no_refine)
        o->refine = 0;
    if (cfg->have_max_sifts) {
        o->max_sifts = cfg->max_sifts;
        if (emd_opts_check(o) != EMD_OK)
            app_die_usage("--max-sifts: value '%s' rejected by libemd", cfg->max_sifts_arg);
    }
    if (cfg->strict)
        o->flags |= (uint32_t)EMD_F_STRICT;
    if (cfg->classic)
        o->flags |= (uint32_t)EMD_F_CLASSIC;
    if (emd_opts_check(o) != EMD_OK)
        app_die_usage("libemd rejects this combination of options");
}

/* The ensemble options (-m eemd, -m ceemdan). */
static void build_ens(const struct config *cfg, emd_ens_opts *e)
{
    emd_ens_opts_init(e);
    e->method = cfg->ens;
    if (cfg->have_members)
        e->members = cfg->members;
    if (cfg->have_noise)
        e->noise = cfg->noise;
    if (cfg->have_seed)
        e->seed = cfg->seed;
    if (cfg->have_max_imfs && cfg->max_imfs > 0) {
        if (cfg->max_imfs >= UINT32_MAX)
            app_die_usage("-n: value '%s' too large for an ensemble", cfg->max_imfs_arg);
        e->rows = cfg->max_imfs + 1;
    }
    if (emd_ens_opts_check(e) != EMD_OK)
        app_die_usage("libemd rejects these ensemble options");
}

static void show_kv(const char *k, const char *v)
{
    printf("%s = %s\n", k, v != NULL ? v : "?");
}

static void show_u(const char *k, uint32_t v)
{
    printf("%s = %lu\n", k, (unsigned long)v);
}

static void show_r(const char *k, double v)
{
    char buf[32];
    printf("%s = %s\n", k, app_fmt_real(buf, v));
}

static void show_opts(const emd_opts *o)
{
    show_kv("method", rlookup(kinds, o->method));
    show_kv("mean", rlookup(means, o->mean));
    show_kv("ends", rlookup(endses, o->ends));
    show_u("mirror_n", o->mirror_n);
    show_kv("spline", rlookup(splines, o->spline));
    show_kv("plateau", rlookup(plateaus, o->plateau));
    show_u("refine", (uint32_t)o->refine);
    show_kv("stop", rlookup(stops, o->stop));
    show_u("s_number", o->s_number);
    show_u("fixed_sifts", o->fixed_sifts);
    show_u("max_sifts", o->max_sifts);
    show_u("max_imfs", o->max_imfs);
    show_u("min_seg_halfwaves", o->min_seg_halfwaves);
    show_u("merge", o->merge);
    show_u("strict", (o->flags & (uint32_t)EMD_F_STRICT) != 0);
    show_u("small_natural", (o->flags & (uint32_t)EMD_F_SMALL_NATURAL) != 0);
    show_u("classic", (o->flags & (uint32_t)EMD_F_CLASSIC) != 0);
    show_r("rilling_t1", o->rilling_t1);
    show_r("rilling_t2", o->rilling_t2);
    show_r("rilling_alpha", o->rilling_alpha);
    show_r("sd_tol", o->sd_tol);
    show_r("rho", o->rho);
    show_r("gap_factor", o->gap_factor);
    show_r("fixed_period", o->fixed_period);
    show_r("rho_merge", o->rho_merge);
    show_r("residue_tol", o->residue_tol);
}

static void show_ens(const emd_ens_opts *e)
{
    show_kv("ensemble", rlookup(ens_methods, e->method));
    show_u("members", e->members);
    show_u("rows", e->rows);
    printf("seed = %llu\n", (unsigned long long)e->seed);
    show_r("noise", e->noise);
}

/* ---------------------------------------------------------------------- */
/* input */

static APP_NORETURN void die_csv(int rc)
{
    app_die_csv(&G.csv, rc);
}

static void open_input(void)
{
    G.in = app_open_input(G.cfg.input, 1, &G.src);
}

static void select_columns(void)
{
    app_csv *c = &G.csv;
    size_t axis = 0, i, j;
    int rc;
    size_t nsel = G.cfg.ncols != 0 ? G.cfg.ncols : 1;

    if (G.cfg.axis != NULL && (rc = app_csv_find_column(c, G.cfg.axis, &axis)) != APP_CSV_OK)
        die_csv(rc);
    if (!app_colname_valid(c->names[axis])) {
        app_csv_fail(c, c->hdr_line, "axis name \"%s\" does not match [A-Za-z][A-Za-z0-9_]*",
                     c->names[axis]);
        die_csv(APP_CSV_EDATA);
    }
    G.col = calloc(nsel, sizeof *G.col);
    if (G.col == NULL)
        app_die_nomem();
    G.ncol = nsel;
    for (i = 0; i < nsel; i++) {
        const char *spec = G.cfg.ncols != 0 ? G.cfg.cols[i] : "2";
        size_t idx;
        if ((rc = app_csv_find_column(c, spec, &idx)) != APP_CSV_OK)
            die_csv(rc);
        if (!app_colname_valid(c->names[idx])) {
            app_csv_fail(c, c->hdr_line,
                         "column name \"%s\" does not match [A-Za-z][A-Za-z0-9_]*",
                         c->names[idx]);
            die_csv(APP_CSV_EDATA);
        }
        for (j = 0; j < i; j++)
            if (G.col[j].idx == idx)
                app_die_usage("-c: column '%s' is selected twice", c->names[idx]);
        G.col[i].idx = idx;
        G.col[i].name = c->names[idx];
    }
    G.axis_idx = axis;
}

static void read_rows(void)
{
    app_csv *c = &G.csv;
    size_t i;
    int rc;
    const double fmax = (double)FLT_MAX;

    for (;;) {
        double t;
        rc = app_csv_read_row(c);
        if (rc == APP_CSV_EOF)
            break;
        if (rc != APP_CSV_OK)
            die_csv(rc);
        rc = app_csv_axis(c, G.axis_idx, G.n, G.n > 0 ? G.axis[G.n - 1] : 0.0, &t);
        if (rc != APP_CSV_OK)
            die_csv(rc);
        if (G.n == G.cap) {
            size_t cap = G.cap != 0 ? 2 * G.cap : 1024;
            double *grown;
            if (cap > SIZE_MAX / sizeof(double))
                app_die_nomem();
            grown = realloc(G.axis, cap * sizeof *grown);
            if (grown == NULL)
                app_die_nomem();
            G.axis = grown;
            for (i = 0; i < G.ncol; i++) {
                grown = realloc(G.col[i].x, cap * sizeof *grown);
                if (grown == NULL)
                    app_die_nomem();
                G.col[i].x = grown;
            }
            G.cap = cap;
        }
        G.axis[G.n] = t;
        for (i = 0; i < G.ncol; i++) {
            double v;
            if ((rc = app_csv_number(c, G.col[i].idx, &v)) != APP_CSV_OK)
                die_csv(rc);
            if (G.cfg.use_float && fabs(v) > fmax) {
                app_csv_fail(c, 0, "column '%s': out of range for --float: \"%s\"",
                             G.col[i].name, c->fields[G.col[i].idx]);
                die_csv(APP_CSV_EDATA);
            }
            G.col[i].x[G.n] = v;
        }
        G.n++;
    }
    if (G.n == 0) {
        app_csv_fail(c, c->line + 1, "no data rows after the header");
        die_csv(APP_CSV_EDATA);
    }
    if (G.n < (size_t)EMD_MIN_SAMPLES) {
        app_csv_fail(c, c->line + 1, "%zu data row%s, at least %d needed", G.n,
                     G.n == 1 ? "" : "s", (int)EMD_MIN_SAMPLES);
        die_csv(APP_CSV_EDATA);
    }
}

/* ---------------------------------------------------------------------- */
/* decomposition */

static APP_NORETURN void die_lib(const struct column *col, const char *fn, int rc)
{
    if (rc == EMD_EMAXSIFT) {
        app_diag("%s: column '%s': IMF %zu reached the sift cap (--max-sifts) with --strict",
                 G.src, col->name, col->n_imf + 1);
        app_die(EX_FAIL);
    }
    app_diag("%s: column '%s': %s: %s (status %d)", G.src, col->name, fn, emd_strerror(rc), rc);
    app_die(rc == EMD_ENONFINITE || rc == EMD_ESHORT ? EX_DATAERR : EX_SOFTWARE);
}

static void *alloc_workspace(size_t bytes)
{
    return app_alloc_aligned(bytes, (size_t)EMD_ALIGN);
}

/* Make room for one more component (an IMF or the residue) of col. */
static double *new_component(struct column *col)
{
    double *p;
    if (col->n_imf + 1 >= col->cap) {
        size_t cap = col->cap != 0 ? 2 * col->cap : 16;
        double **gc = realloc(col->comp, cap * sizeof *gc);
        emd_imf_info *gi;
        if (gc == NULL)
            app_die_nomem();
        memset(gc + col->cap, 0, (cap - col->cap) * sizeof *gc);
        col->comp = gc;
        gi = realloc(col->info, cap * sizeof *gi);
        if (gi == NULL)
            app_die_nomem();
        col->info = gi;
        col->cap = cap;
    }
    p = malloc(G.n * sizeof *p);
    if (p == NULL)
        app_die_nomem();
    col->comp[col->n_imf] = p;
    return p;
}

/* A guard against a library that never says EMD_DONE. */
static size_t imf_limit(const emd_opts *o)
{
    return 4 * emd_max_rows(G.n, o) + 64;
}

static void decompose_f64(struct column *col, const emd_opts *o)
{
    size_t n = G.n;
    size_t bytes = emd_workspace_size_f64(n, o);
    void *mem = alloc_workspace(bytes);
    emd_f64 *st = NULL;
    int rc;

    if (bytes == 0) {
        app_diag("%s: column '%s': libemd cannot decompose %zu samples in double precision "
                 "(emd_workspace_size_f64 returned 0)",
                 G.src, col->name, n);
        app_die(EX_FAIL);
    }
    if (mem == NULL)
        app_die_nomem();
    if ((rc = emd_init_f64(&st, mem, bytes, n, o)) != EMD_OK) {
        free(mem);
        die_lib(col, "emd_init_f64", rc);
    }
    if ((rc = emd_begin_f64(st, col->x)) != EMD_OK) {
        free(mem);
        die_lib(col, "emd_begin_f64", rc);
    }
    for (;;) {
        double *imf = new_component(col);
        emd_imf_info *info = &col->info[col->n_imf];
        memset(info, 0, sizeof *info);
        info->size = (uint32_t)sizeof *info;
        rc = emd_next_f64(st, imf, info);
        if (rc == EMD_DONE || rc == EMD_TRUNCATED) /* truncated: -n reached, the residue */
            break;                                  /* holds the rest */
        if (rc != EMD_OK) {
            free(mem);
            die_lib(col, "emd_next_f64", rc);
        }
        col->n_imf++;
        if (col->n_imf > imf_limit(o)) {
            free(mem);
            app_diag("%s: column '%s': emd_next_f64 returned more than %zu IMFs", G.src,
                     col->name, imf_limit(o));
            app_die(EX_SOFTWARE);
        }
    }
    /* the last buffer from new_component() holds the residue */
    rc = emd_residual_f64(st, col->comp[col->n_imf]);
    free(mem);
    if (rc != EMD_OK)
        die_lib(col, "emd_residual_f64", rc);
}

static void decompose_f32(struct column *col, const emd_opts *o)
{
    size_t n = G.n, i;
    size_t bytes = emd_workspace_size_f32(n, o);
    void *mem = alloc_workspace(bytes);
    float *xf = malloc(n * sizeof *xf);
    float *buf = malloc(n * sizeof *buf);
    emd_f32 *st = NULL;
    const char *fn = "emd_init_f32";
    int rc;

    if (bytes == 0) {
        app_diag("%s: column '%s': libemd cannot decompose %zu samples in single precision "
                 "(emd_workspace_size_f32 returned 0)",
                 G.src, col->name, n);
        free(mem);
        free(xf);
        free(buf);
        app_die(EX_FAIL);
    }
    if (mem == NULL || xf == NULL || buf == NULL) {
        free(mem);
        free(xf);
        free(buf);
        app_die_nomem();
    }
    for (i = 0; i < n; i++)
        xf[i] = (float)col->x[i];
    rc = emd_init_f32(&st, mem, bytes, n, o);
    if (rc == EMD_OK) {
        fn = "emd_begin_f32";
        rc = emd_begin_f32(st, xf);
    }
    while (rc == EMD_OK) {
        double *imf = new_component(col);
        emd_imf_info *info = &col->info[col->n_imf];
        memset(info, 0, sizeof *info);
        info->size = (uint32_t)sizeof *info;
        fn = "emd_next_f32";
        rc = emd_next_f32(st, buf, info);
        if (rc != EMD_OK)
            break;
        for (i = 0; i < n; i++)
            imf[i] = (double)buf[i];
        col->n_imf++;
        if (col->n_imf > imf_limit(o)) {
            app_diag("%s: column '%s': emd_next_f32 returned more than %zu IMFs", G.src,
                     col->name, imf_limit(o));
            free(mem);
            free(xf);
            free(buf);
            app_die(EX_SOFTWARE);
        }
    }
    if (rc == EMD_DONE || rc == EMD_TRUNCATED) {
        fn = "emd_residual_f32";
        rc = emd_residual_f32(st, buf);
        for (i = 0; i < n; i++)
            col->comp[col->n_imf][i] = (double)buf[i];
    }
    free(mem);
    free(xf);
    free(buf);
    if (rc != EMD_OK)
        die_lib(col, fn, rc);
}

/* --block: the rows of emd_block_* (IMFs + residue) for the stream col->x,
 * fed in chunks of block - overlap samples as a logger's DMA would. */
static size_t block_rows(const struct config *cfg)
{
    size_t l = 0;
    if (cfg->have_max_imfs && cfg->max_imfs > 0 && cfg->max_imfs < UINT32_MAX)
        return (size_t)cfg->max_imfs + 1;
    while (((size_t)2 << l) <= (size_t)cfg->block)
        l++;
    return l < 2 ? 2 : l;
}

static void decompose_block(struct column *col, const emd_opts *o)
{
    const struct config *cfg = &G.cfg;
    size_t N = cfg->block, M = cfg->overlap, rows = block_rows(cfg), n = G.n;
    int f32 = cfg->use_float;
    size_t bytes = f32 ? emd_block_size_f32(N, M, rows, o) : emd_block_size_f64(N, M, rows, o);
    size_t elem = f32 ? sizeof(float) : sizeof(double), pos = 0, done = 0, k, i;
    const char *fn = f32 ? "emd_block_push_f32" : "emd_block_push_f64";
    void *mem, *out, *xf = NULL;
    emd_block_f32 *s32 = NULL;
    emd_block_f64 *s64 = NULL;
    int rc;

    if (bytes == 0) {
        app_diag("%s: column '%s': libemd cannot process blocks of %zu samples with overlap "
                 "%zu and %zu rows (emd_block_size returned 0)",
                 G.src, col->name, N, M, rows);
        app_die(EX_FAIL);
    }
    mem = alloc_workspace(bytes);
    out = malloc(rows * N * elem);
    if (f32)
        xf = malloc(n * sizeof(float));
    if (mem == NULL || out == NULL || (f32 && xf == NULL)) {
        free(mem);
        free(out);
        free(xf);
        app_die_nomem();
    }
    for (k = 0; k < rows; k++) {
        double *c = new_component(col);
        memset(c, 0, n * sizeof *c);
        memset(&col->info[col->n_imf], 0, sizeof col->info[0]);
        col->info[col->n_imf].size = (uint32_t)sizeof col->info[0];
        if (k + 1 < rows)
            col->n_imf++;
    }
    if (f32) {
        for (i = 0; i < n; i++)
            ((float *)xf)[i] = (float)col->x[i];
        rc = emd_block_init_f32(&s32, mem, bytes, N, M, rows, o);
    } else {
        rc = emd_block_init_f64(&s64, mem, bytes, N, M, rows, o);
    }
    if (rc != EMD_OK) {
        free(mem);
        free(out);
        free(xf);
        die_lib(col, f32 ? "emd_block_init_f32" : "emd_block_init_f64", rc);
    }
    for (;;) {
        size_t want = N - M, used = 0, nout = 0;
        int last = pos >= n;
        if (want > n - pos)
            want = n - pos;
        if (last) {
            fn = f32 ? "emd_block_flush_f32" : "emd_block_flush_f64";
            rc = f32 ? emd_block_flush_f32(s32, out, N, &nout)
                     : emd_block_flush_f64(s64, out, N, &nout);
        } else if (f32) {
            rc = emd_block_push_f32(s32, (float *)xf + pos, want, &used, out, N, &nout);
        } else {
            rc = emd_block_push_f64(s64, col->x + pos, want, &used, out, N, &nout);
        }
        if (rc < 0 || done + nout > n) {
            free(mem);
            free(out);
            free(xf);
            if (rc >= 0)
                rc = EMD_ESTATE;
            die_lib(col, fn, rc);
        }
        pos += used;
        for (k = 0; k < rows; k++) {
            double *c = col->comp[k];
            if (f32) {
                const float *r = (const float *)out + k * N;
                for (i = 0; i < nout; i++)
                    c[done + i] = (double)r[i];
            } else {
                memcpy(c + done, (const double *)out + k * N, nout * sizeof *c);
            }
        }
        done += nout;
        if (last)
            break;
    }
    free(mem);
    free(out);
    free(xf);
    if (done != n) {
        app_diag("%s: column '%s': block processing wrote %zu of %zu samples", G.src, col->name,
                 done, n);
        app_die(EX_SOFTWARE);
    }
    /* IMF rows that no block reached (zero everywhere) are dropped from the end */
    while (col->n_imf > 0) {
        const double *c = col->comp[col->n_imf - 1];
        for (i = 0; i < n && c[i] == 0.0; i++)
            ;
        if (i < n)
            break;
        free(col->comp[col->n_imf - 1]);
        col->comp[col->n_imf - 1] = col->comp[col->n_imf];
        col->comp[col->n_imf] = NULL;
        col->n_imf--;
    }
}

static void check_finite(const struct column *col)
{
    size_t k, i;
    for (k = 0; k <= col->n_imf; k++) {
        const double *c = col->comp[k];
        for (i = 0; i < G.n; i++) {
            if (!isfinite(c[i])) {
                if (k < col->n_imf)
                    app_diag("%s: column '%s': IMF %zu is not finite at %s = %.17g "
                             "(try another --ends rule)",
                             G.src, col->name, k + 1, G.csv.names[G.axis_idx], G.axis[i]);
                else
                    app_diag("%s: column '%s': the residue is not finite at %s = %.17g "
                             "(try another --ends rule)",
                             G.src, col->name, G.csv.names[G.axis_idx], G.axis[i]);
                app_die(EX_DATAERR);
            }
        }
    }
}


/* ---------------------------------------------------------------------- */
/* ensembles and Hilbert analysis */

/* The frequency unit of the axis, and its spacing: the Hilbert analysis
 * needs equally spaced samples.  An axis whose unit is neither _m nor _s is
 * not looked at: frequencies are then in cycles per sample. */
static void check_uniform(void)
{
    const char *unit;
    double d0;
    size_t i;

    app_colname_split(G.csv.names[G.axis_idx], &unit);
    if (strcmp(unit, "s") == 0) {
        G.funit = "Hz";
    } else if (strcmp(unit, "m") == 0) {
        G.funit = "1_m";
    } else {
        G.funit = "1";
        G.dx = 1.0;
        return;
    }
    d0 = G.axis[1] - G.axis[0];
    for (i = 2; i < G.n; i++) {
        double d = G.axis[i] - G.axis[i - 1];
        if (fabs(d - d0) > 1e-6 * d0) {
            char a[32], b[32], c[32];
            app_diag_at(G.src, G.csv.hdr_line + 1 + (unsigned long)i,
                        "axis '%s' is not uniform: step %s from %s, the first step is %s "
                        "(the Hilbert analysis needs equally spaced samples; resample first)",
                        G.csv.names[G.axis_idx], app_fmt_real(a, d),
                        app_fmt_real(b, G.axis[i - 1]), app_fmt_real(c, d0));
            app_die(EX_DATAERR);
        }
    }
    G.dx = (G.axis[G.n - 1] - G.axis[0]) / (double)(G.n - 1);
}

/* --lowpass F: every selected column through the zero-phase Butterworth
 * low-pass before the decomposition (an anti-alias / band-limiting step:
 * the sum of the IMFs and the residue is then the filtered column). */
static void lowpass(void)
{
    double r = G.cfg.lowpass * G.dx;
    if (!(r < 0.5)) {
        char a[32];
        app_die_usage("--lowpass %s: not below the Nyquist frequency %s of axis '%s'",
                      G.cfg.lowpass_arg, app_fmt_real(a, 0.5 / G.dx), G.csv.names[G.axis_idx]);
    }
    double *w = malloc(app_butter_work(G.n, r) * sizeof *w);
    if (!w)
        app_die_nomem();
    for (size_t j = 0; j < G.ncol; j++)
        if (app_butter_lowpass(G.col[j].x, G.n, r, w) != 0) {
            free(w);
            app_diag("--lowpass: fewer than 2 samples");
            app_die(EX_DATAERR);
        }
    free(w);
}

static APP_NORETURN void die_ens(const struct column *col, const char *fn, int rc)
{
    if (rc == APP_HOST_ENOMEM)
        app_die_nomem();
    if (rc == EMD_EMAXSIFT) {
        app_diag("%s: column '%s': an IMF of an ensemble member reached the sift cap "
                 "(--max-sifts) with --strict",
                 G.src, col->name);
        app_die(EX_FAIL);
    }
    app_diag("%s: column '%s': %s: %s (status %d)", G.src, col->name, fn,
             app_host_strerror(rc), rc);
    app_die(rc == EMD_ENONFINITE || rc == EMD_ESHORT ? EX_DATAERR : EX_SOFTWARE);
}

/* EEMD or CEEMDAN of one column with the host's threads: M - 1 IMF rows
 * (trailing ones may be 0) and the residue. */
static void decompose_ens(struct column *col, const emd_opts *o, const emd_ens_opts *e)
{
    size_t n = G.n, m = emd_ens_rows(n, e), got = m, k, i;
    double *rows = NULL;
    float *xf = NULL, *rf = NULL;
    uint32_t sifts = 0;
    int rc;

    if (m < 2) {
        app_diag("%s: column '%s': libemd cannot decompose %zu samples with this ensemble "
                 "(emd_ens_rows returned %zu)",
                 G.src, col->name, n, m);
        app_die(EX_FAIL);
    }
    if (m > SIZE_MAX / sizeof(double) / n)
        app_die_nomem();
    if (G.cfg.use_float) {
        xf = malloc(n * sizeof *xf);
        rf = malloc(m * n * sizeof *rf);
        if (xf == NULL || rf == NULL) {
            free(xf);
            free(rf);
            app_die_nomem();
        }
        for (i = 0; i < n; i++)
            xf[i] = (float)col->x[i];
        rc = app_ens_decompose_f32(xf, n, o, e, G.cfg.threads, rf, n, &got);
        free(xf);
        if (rc != EMD_OK) {
            free(rf);
            die_ens(col, "app_ens_decompose_f32", rc);
        }
    } else {
        rows = malloc(m * n * sizeof *rows);
        if (rows == NULL)
            app_die_nomem();
        rc = app_ens_decompose_f64(col->x, n, o, e, G.cfg.threads, rows, n, &got);
        if (rc != EMD_OK) {
            free(rows);
            die_ens(col, "app_ens_decompose_f64", rc);
        }
    }
    /* the members' IMFs got exactly fixed_sifts sifts under a fixed rule; the
     * other rules differ between members and are not reported */
    if (o->stop == EMD_STOP_FIXED)
        sifts = o->fixed_sifts < o->max_sifts ? o->fixed_sifts : o->max_sifts;
    for (k = 0; k < m; k++) {
        double *c = new_component(col);
        if (rows != NULL)
            memcpy(c, rows + k * n, n * sizeof *c);
        else
            for (i = 0; i < n; i++)
                c[i] = (double)rf[k * n + i];
        if (k + 1 < m) {
            emd_imf_info *inf = &col->info[col->n_imf];
            memset(inf, 0, sizeof *inf);
            inf->size = (uint32_t)sizeof *inf;
            inf->sifts = sifts;
            inf->n_segments = 1;
            col->n_imf++;
        }
    }
    free(rows);
    free(rf);
}

static int all_zero(const double *c, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (c[i] != 0.0)
            return 0;
    return 1;
}

/* Instantaneous amplitude and frequency of every IMF of col. */
static void hilbert(struct column *col)
{
    size_t n = G.n, kn = col->n_imf, k, i;
    void *mem = NULL;
    size_t bytes = 0;
    emd_hht_opts h;
    const char *fn;

    if (kn == 0)
        return;
    if (kn > SIZE_MAX / sizeof(double) / n)
        app_die_nomem();
    col->amp = malloc(kn * n * sizeof *col->amp);
    col->freq = malloc(kn * n * sizeof *col->freq);
    if (col->amp == NULL || col->freq == NULL)
        app_die_nomem();
    emd_hht_opts_init(&h);
    h.dx = G.dx;
    if (G.cfg.hht_method == HHT_NHT) {
        fn = "emd_hht_f64";
        bytes = emd_hht_workspace_size_f64(n);
        mem = alloc_workspace(bytes);
        if (mem == NULL)
            app_die_nomem();
    } else {
        fn = "app_hilbert_fft_f64";
    }
    for (k = 0; k < kn; k++) {
        double *a = col->amp + k * n, *f = col->freq + k * n;
        int rc;
        if (all_zero(col->comp[k], n)) {
            /* an ensemble's IMF row that no member reached */
            memset(a, 0, n * sizeof *a);
            memset(f, 0, n * sizeof *f);
            continue;
        }
        if (mem != NULL)
            rc = emd_hht_f64(&h, mem, bytes, col->comp[k], n, a, f, NULL);
        else
            rc = app_hilbert_fft_f64(col->comp[k], n, G.dx, a, f, NULL);
        if (rc != EMD_OK) {
            free(mem);
            if (rc == APP_HOST_ENOMEM)
                app_die_nomem();
            app_diag("%s: column '%s': IMF %zu: %s: %s (status %d)", G.src, col->name, k + 1,
                     fn, app_host_strerror(rc), rc);
            app_die(EX_SOFTWARE);
        }
        for (i = 0; i < n; i++) {
            if (!isfinite(a[i]) || !isfinite(f[i])) {
                free(mem);
                app_diag("%s: column '%s': the instantaneous %s of IMF %zu is not finite at "
                         "%s = %.17g",
                         G.src, col->name, isfinite(a[i]) ? "frequency" : "amplitude", k + 1,
                         G.csv.names[G.axis_idx], G.axis[i]);
                app_die(EX_DATAERR);
            }
        }
    }
    free(mem);
}

/* ---------------------------------------------------------------------- */
/* output */

static APP_NORETURN void write_failed(void)
{
    app_out_write_failed(&G.out);
}

#define PUT(expr)                                                                            \
    do {                                                                                     \
        if ((expr) == EOF)                                                                   \
            write_failed();                                                                  \
    } while (0)

static void write_samples(void)
{
    const int digits = G.cfg.use_float ? 9 : 17;
    size_t i, j, k;
    char tag[32];

    PUT(app_csv_put_text(G.out.fp, G.csv.names[G.axis_idx], 1));
    for (j = 0; j < G.ncol; j++) {
        const struct column *c = &G.col[j];
        const char *unit;
        size_t base = app_colname_split(c->name, &unit);
        for (k = 0; k <= c->n_imf; k++) {
            char *name;
            int rc;
            if (k < c->n_imf)
                snprintf(tag, sizeof tag, "imf%zu", k + 1);
            else
                strcpy(tag, "res");
            name = app_colname_make(c->name, base, tag, unit);
            if (name == NULL)
                app_die_nomem();
            rc = app_csv_put_text(G.out.fp, name, 0);
            free(name);
            PUT(rc);
        }
        /* --hilbert: NAME_imfK_amp_UNIT, NAME_imfK_freq_FUNIT per IMF */
        for (k = 0; G.cfg.hilbert && k < c->n_imf; k++) {
            char *name;
            int rc;
            snprintf(tag, sizeof tag, "imf%zu_amp", k + 1);
            name = app_colname_make(c->name, base, tag, unit);
            if (name == NULL)
                app_die_nomem();
            rc = app_csv_put_text(G.out.fp, name, 0);
            free(name);
            PUT(rc);
            snprintf(tag, sizeof tag, "imf%zu_freq", k + 1);
            name = app_colname_make(c->name, base, tag, G.funit);
            if (name == NULL)
                app_die_nomem();
            rc = app_csv_put_text(G.out.fp, name, 0);
            free(name);
            PUT(rc);
        }
    }
    PUT(app_csv_end_row(G.out.fp));
    for (i = 0; i < G.n; i++) {
        PUT(app_csv_put_number(G.out.fp, G.axis[i], 17, 1));
        for (j = 0; j < G.ncol; j++) {
            const struct column *c = &G.col[j];
            for (k = 0; k <= c->n_imf; k++)
                PUT(app_csv_put_number(G.out.fp, c->comp[k][i], digits, 0));
            for (k = 0; G.cfg.hilbert && k < c->n_imf; k++) {
                PUT(app_csv_put_number(G.out.fp, c->amp[k * G.n + i], digits, 0));
                PUT(app_csv_put_number(G.out.fp, c->freq[k * G.n + i], digits, 0));
            }
        }
        PUT(app_csv_end_row(G.out.fp));
    }
}

/* Sign changes between consecutive samples, exact zeros skipped. */
static size_t zero_crossings(const double *c, size_t n)
{
    size_t i, nzc = 0;
    int last = 0;
    for (i = 0; i < n; i++) {
        int s = c[i] > 0.0 ? 1 : c[i] < 0.0 ? -1 : 0;
        if (s == 0)
            continue;
        if (last != 0 && s != last)
            nzc++;
        last = s;
    }
    return nzc;
}

/* Amplitude-weighted mean, minimum and maximum of the instantaneous
 * frequency of IMF k over the interior: the record less one mean period at
 * each end, the period being that of the zero crossings, 2 (n - 1) / N_zc
 * samples (the whole record when that leaves nothing or N_zc = 0). */
static void freq_stats(const struct column *c, size_t k, size_t nzc, double out[3])
{
    const double *a = c->amp + k * G.n, *f = c->freq + k * G.n;
    size_t lo = 0, hi = G.n, i;
    double sa = 0.0, saf = 0.0, fmin, fmax;

    if (nzc > 0) {
        double per = 2.0 * (double)(G.n - 1) / (double)nzc;
        size_t skip = (size_t)ceil(per);
        if (skip < G.n / 2) {
            lo = skip;
            hi = G.n - skip;
        }
    }
    fmin = fmax = f[lo];
    for (i = lo; i < hi; i++) {
        sa += a[i];
        saf += a[i] * f[i];
        if (f[i] < fmin)
            fmin = f[i];
        if (f[i] > fmax)
            fmax = f[i];
    }
    out[0] = sa > 0.0 ? saf / sa : 0.0;
    out[1] = fmin;
    out[2] = fmax;
}

static void write_stats(void)
{
    const char *fname;
    double span;
    size_t i, j, k;
    char hname[32];
    static const char *const fstat[3] = {"mean", "min", "max"};

    if (strcmp(G.funit, "1") != 0) {
        span = G.axis[G.n - 1] - G.axis[0];
        fname = strcmp(G.funit, "Hz") == 0 ? "zc_freq_Hz" : "zc_freq_1_m";
    } else {
        fname = "zc_freq_1"; /* cycles per sample */
        span = (double)(G.n - 1);
    }
    PUT(app_csv_put_text(G.out.fp, "column_1", 1));
    PUT(app_csv_put_text(G.out.fp, "component_1", 0));
    PUT(app_csv_put_text(G.out.fp, "energy_pct_1", 0));
    PUT(app_csv_put_text(G.out.fp, "sifts_1", 0));
    PUT(app_csv_put_text(G.out.fp, "segments_1", 0));
    PUT(app_csv_put_text(G.out.fp, "merged_1", 0));
    PUT(app_csv_put_text(G.out.fp, "max_sift_hit_1", 0));
    PUT(app_csv_put_text(G.out.fp, fname, 0));
    PUT(app_csv_put_text(G.out.fp, "orthogonality_1", 0));
    for (k = 0; k < 3; k++) {
        snprintf(hname, sizeof hname, "freq_%s_%s", fstat[k], G.funit);
        PUT(app_csv_put_text(G.out.fp, hname, 0));
    }
    PUT(app_csv_put_text(G.out.fp, "end_ratio_start_1", 0));
    PUT(app_csv_put_text(G.out.fp, "end_ratio_end_1", 0));
    PUT(app_csv_put_text(G.out.fp, "orthogonality_emd_1", 0));
    PUT(app_csv_end_row(G.out.fp));

    for (j = 0; j < G.ncol; j++) {
        const struct column *c = &G.col[j];
        size_t m = c->n_imf + 1;
        double *pct = calloc(m, sizeof *pct);
        double *rows = m <= SIZE_MAX / sizeof(double) / G.n ? malloc(m * G.n * sizeof *rows)
                                                              : NULL;
        double cross = 0.0, xx = 0.0, io, io_emd = 0.0;
        int rc;
        if (pct == NULL || rows == NULL) {
            free(pct);
            free(rows);
            app_die_nomem();
        }
        for (k = 0; k < m; k++)
            memcpy(rows + k * G.n, c->comp[k], G.n * sizeof *rows);
        rc = emd_energy_f64(rows, m, G.n, G.n, pct);
        if (rc == EMD_OK)
            rc = emd_orthogonality_f64(rows, m, G.n, G.n, &io_emd);
        free(rows);
        if (rc != EMD_OK) {
            free(pct);
            app_diag("%s: column '%s': IMF metrics: %s (status %d)", G.src, c->name,
                     emd_strerror(rc), rc);
            app_die(EX_SOFTWARE);
        }
        /* Huang et al. (1998): sum_t sum_{j != k} c_j c_k / sum_t x^2, signed */
        for (i = 0; i < G.n; i++) {
            xx += c->x[i] * c->x[i];
            for (k = 0; k < m; k++) {
                size_t l;
                double ck = c->comp[k][i];
                for (l = k + 1; l < m; l++)
                    cross += ck * c->comp[l][i];
            }
        }
        io = xx > 0.0 ? 2.0 * cross / xx : 0.0;
        for (k = 0; k < m; k++) {
            int is_res = k == c->n_imf;
            const emd_imf_info *inf = is_res ? NULL : &c->info[k];
            size_t nzc = zero_crossings(c->comp[k], G.n);
            double zc = (double)nzc / (2.0 * span);
            double fs[3] = {0.0, 0.0, 0.0}, ends[2] = {0.0, 0.0};
            size_t q;
            if (!is_res) {
                freq_stats(c, k, nzc, fs);
                rc = emd_end_effect_f64(c->comp[k], G.n, ends);
                if (rc != EMD_OK && rc != EMD_DONE) {
                    free(pct);
                    app_diag("%s: column '%s': IMF %zu: emd_end_effect_f64: %s (status %d)",
                             G.src, c->name, k + 1, emd_strerror(rc), rc);
                    app_die(EX_SOFTWARE);
                }
            }
            rc = app_csv_put_text(G.out.fp, c->name, 1);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, is_res ? 0.0 : (double)(k + 1), 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, pct[k], 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, is_res ? 0.0 : (double)inf->sifts, 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, is_res ? 0.0 : (double)inf->n_segments, 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, is_res ? 0.0 : (double)inf->n_merged, 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, is_res ? 0.0 : (double)inf->max_sift_hit, 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, zc, 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, io, 17, 0);
            for (q = 0; q < 3 && rc != EOF; q++)
                rc = app_csv_put_number(G.out.fp, fs[q], 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, ends[0], 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, ends[1], 17, 0);
            if (rc != EOF)
                rc = app_csv_put_number(G.out.fp, io_emd, 17, 0);
            if (rc != EOF)
                rc = app_csv_end_row(G.out.fp);
            if (rc == EOF) {
                free(pct);
                write_failed();
            }
        }
        free(pct);
    }
}

/* --marginal B: the bin centres and one marginal spectrum per column. */
static void write_marginal(void)
{
    const int digits = G.cfg.use_float ? 9 : 17;
    size_t bins = G.cfg.bins, j, b;
    double *h = calloc(G.ncol * bins, sizeof *h);
    char name[32];

    if (h == NULL)
        app_die_nomem();
    for (j = 0; j < G.ncol; j++) {
        const struct column *c = &G.col[j];
        if (c->n_imf > 0 &&
            app_marginal_f64(c->amp, c->freq, c->n_imf, G.n, G.n, G.dx, bins, h + j * bins,
                             NULL) != EMD_OK) {
            free(h);
            app_diag("%s: column '%s': app_marginal_f64 failed", G.src, c->name);
            app_die(EX_SOFTWARE);
        }
    }
    snprintf(name, sizeof name, "freq_%s", G.funit);
    if (app_csv_put_text(G.out.fp, name, 1) == EOF)
        goto fail;
    for (j = 0; j < G.ncol; j++) {
        const char *unit;
        size_t base = app_colname_split(G.col[j].name, &unit);
        char *cn = app_colname_make(G.col[j].name, base, "marginal", unit);
        int rc;
        if (cn == NULL) {
            free(h);
            app_die_nomem();
        }
        rc = app_csv_put_text(G.out.fp, cn, 0);
        free(cn);
        if (rc == EOF)
            goto fail;
    }
    if (app_csv_end_row(G.out.fp) == EOF)
        goto fail;
    for (b = 0; b < bins; b++) {
        if (app_csv_put_number(G.out.fp, app_marginal_bin_centre(b, bins, G.dx), 17, 1) == EOF)
            goto fail;
        for (j = 0; j < G.ncol; j++)
            if (app_csv_put_number(G.out.fp, h[j * bins + b], digits, 0) == EOF)
                goto fail;
        if (app_csv_end_row(G.out.fp) == EOF)
            goto fail;
    }
    free(h);
    return;
fail:
    free(h);
    write_failed();
}

/* ---------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    emd_opts o;
    emd_ens_opts e;
    size_t j;
    int rc, need_hht;

    memset(&e, 0, sizeof e);
    app_cli_init("iemd", usage_line);
    app_cli_atexit(cleanup);
    G.cfg.preset = EMD_PRESET_IEMD_EFM;
    G.cfg.ens = ENS_NONE;
    G.cfg.hht_method = HHT_FFT;
    G.cfg.threads = 1;
    parse_args(argc, argv, &G.cfg);
    emd_opts_init(&o);
    build_opts(&G.cfg, &o);
    if (G.cfg.ens != ENS_NONE)
        build_ens(&G.cfg, &e);
    if (G.cfg.show_opts) {
        app_out_open(&G.out, NULL, APP_OUT_ATOMIC);
        show_opts(&o);
        if (G.cfg.ens != ENS_NONE)
            show_ens(&e);
        if (G.cfg.have_block) {
            show_u("block", G.cfg.block);
            show_u("overlap", G.cfg.overlap);
            show_u("block_rows", (uint32_t)block_rows(&G.cfg));
        }
        if (ferror(stdout))
            write_failed();
        app_out_finish(&G.out);
        cleanup();
        return EX_OK;
    }

    open_input();
    /* -o FILE: written whole, through a temporary file renamed into place */
    app_out_open(&G.out, G.cfg.output, APP_OUT_ATOMIC);
    app_csv_init(&G.csv, G.in, G.src);
    G.have_csv = 1;
    if ((rc = app_csv_read_header(&G.csv)) != APP_CSV_OK)
        die_csv(rc);
    select_columns();
    read_rows();

    need_hht = G.cfg.hilbert || G.cfg.stats || G.cfg.have_marginal;
    if (need_hht || G.cfg.have_lowpass)
        check_uniform();
    if (G.cfg.have_lowpass)
        lowpass();
    for (j = 0; j < G.ncol; j++) {
        if (G.cfg.ens != ENS_NONE)
            decompose_ens(&G.col[j], &o, &e);
        else if (G.cfg.have_block)
            decompose_block(&G.col[j], &o);
        else if (G.cfg.use_float)
            decompose_f32(&G.col[j], &o);
        else
            decompose_f64(&G.col[j], &o);
        check_finite(&G.col[j]);
        if (need_hht)
            hilbert(&G.col[j]);
    }

    if (G.cfg.stats)
        write_stats();
    else if (G.cfg.have_marginal)
        write_marginal();
    else
        write_samples();
    app_out_finish(&G.out);
    cleanup();
    return EX_OK;
}
