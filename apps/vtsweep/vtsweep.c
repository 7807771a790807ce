/*
 * vtsweep -- run one vtsim case over a list of speeds (or values of any
 * parameter key) and write one summary row per case: for each chosen
 * channel the largest magnitude, where it occurs (x_m) and the RMS over a
 * window of x_m.  --fit power fits y = c V^b + d to every maximum column
 * (fit.c, GSL).  Fit-only mode (-x, -c or an input file) fits columns of
 * any CSV.  The contract is vtsweep(1); the case set-up is vtsim's
 * (apps/common/vtspec.c), so a case row equals what vtsim prints.
 *
 * Cases run in --jobs threads, each with its own libvtc model and sim; the
 * main thread writes the rows in case order as they complete, so the
 * output is the same for any number of jobs.  Worker threads never exit
 * the program: a failed case is reported by the main thread when its row
 * is due, after the rows before it.
 */
#define _POSIX_C_SOURCE 200809L

#include <vtc/vtc.h>

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "cli.h"
#include "colname.h"
#include "csv.h"
#include "fit.h"
#include "outfile.h"
#include "util.h"
#include "vtspec.h"

#ifndef VTC_VERSION
#define VTC_VERSION "0.0.0"
#endif

static const char usage_line[] =
    "usage: vtsweep [-hV] [-i spec]... [-o file] [-p file]... [-s key=value]... "
    "[--atol a] [--channels list] [--dt s] [--fit power] [--fit-output file] [--from x0] "
    "[--integrator name] [--jobs n] [--length m] [--max-step s] [--param key=list | "
    "--speeds list] [--rtol r] [--speed kmh] [--to x1]\n"
    "       vtsweep --fit power [-x column] [-c column]... [--fit-output file] [file | -]";

static const char help_text[] =
    "\n"
    "Run the vtsim case over a list of speeds (or of values of one parameter) and\n"
    "write one CSV row per case, in case order: the swept value, then for each\n"
    "channel NAME_UNIT its largest magnitude NAME_max_UNIT, where it occurs\n"
    "NAME_xmax_m (x_m, the track position of wheelset 1) and its RMS NAME_rms_UNIT\n"
    "over the window.  A case equals what vtsim prints with the same settings.\n"
    "See vtsweep(1), vtsim(1) and vtc-csv(5).\n"
    "\n"
    "The case (as in vtsim):\n"
    "  -p, --params FILE     'key = value' lines, '#' comments; repeatable\n"
    "  -s, --set KEY=VALUE   set one parameter (key or alias); repeatable\n"
    "  -i, --irregularity SPEC\n"
    "                        harmonic:..., cosine:..., profile:FILE (several add\n"
    "                        up; default: the seed's harmonic)\n"
    "      --speed KMH       speed of a --param sweep in km/h (default 300)\n"
    "      --length M        distance wheelset 1 travels (default as vtsim)\n"
    "      --dt S            Zhai time step in s (default: automatic)\n"
    "      --integrator NAME zhai (default), cvode, arkode or arkode-dirk\n"
    "      --rtol R          SUNDIALS relative tolerance (1e-6)\n"
    "      --atol A          SUNDIALS absolute tolerance in m (1e-9)\n"
    "      --max-step S      SUNDIALS largest step in s (default: no limit)\n"
    "\n"
    "The sweep (LIST: comma list 150,200,250 or inclusive range A:B:STEP):\n"
    "      --speeds LIST     speeds in km/h (default: the one speed set)\n"
    "      --param KEY=LIST  values of one parameter key instead (applied last)\n"
    "      --channels LIST   channels to summarise (default a_w1_m_s2)\n"
    "      --from X0         window on x_m: from X0 m (default: the start)\n"
    "      --to X1           window on x_m: to X1 m (default: the end)\n"
    "      --jobs N          run N cases at a time in threads (default 1); the\n"
    "                        output is the same for any N\n"
    "  -o, --output FILE     write the case table to FILE\n"
    "\n"
    "The fit y = c V^b + d (GSL nonlinear least squares) of every _max_ column:\n"
    "      --fit power       fit and write the fit table: to --fit-output FILE,\n"
    "                        or to standard output when -o FILE takes the cases\n"
    "      --fit-output FILE write the fit table to FILE\n"
    "  -x, --axis COLUMN     fit-only mode: the abscissa of an input CSV (default:\n"
    "                        the first column)\n"
    "  -c, --column COLUMN   fit-only mode: a column to fit, by name or 1-based\n"
    "                        index; repeatable (default: every _max_ column)\n"
    "\n"
    "  -h, --help            print this help and exit\n"
    "  -V, --version         print the versions of vtsweep, libvtc and SUNDIALS and\n"
    "                        exit\n"
    "\n"
    "Progress ('case K/N') is shown on standard error when it is a terminal.\n"
    "Exit status: 0 success, 1 a case or the fit failed, 64 usage error, 65 bad\n"
    "data, 66 cannot open input, 70 internal error, 71 out of memory, 73 cannot\n"
    "create output, 74 I/O error.\n";

enum {
    OPT_SPEEDS = VTSPEC_OPT_END,
    OPT_PARAM,
    OPT_CHANNELS,
    OPT_FROM,
    OPT_TO,
    OPT_FIT,
    OPT_FIT_OUTPUT,
    OPT_JOBS
};

static const struct option long_opts[] = {
    VTSPEC_LONG_OPTIONS,
    {"output", required_argument, NULL, 'o'},
    {"help", no_argument, NULL, 'h'},
    {"version", no_argument, NULL, 'V'},
    {"axis", required_argument, NULL, 'x'},
    {"column", required_argument, NULL, 'c'},
    {"speeds", required_argument, NULL, OPT_SPEEDS},
    {"param", required_argument, NULL, OPT_PARAM},
    {"channels", required_argument, NULL, OPT_CHANNELS},
    {"from", required_argument, NULL, OPT_FROM},
    {"to", required_argument, NULL, OPT_TO},
    {"fit", required_argument, NULL, OPT_FIT},
    {"fit-output", required_argument, NULL, OPT_FIT_OUTPUT},
    {"jobs", required_argument, NULL, OPT_JOBS},
    {NULL, 0, NULL, 0}};

/* ---------------------------------------------------------------------- */
/* state */

struct sweep_case {
    double value;     /* the first column */
    char text[40];    /* the value as given, for settings and messages */
    vtspec_run run;
    /* results, written by the worker that ran the case */
    int done, code;
    char msg[600];
    double *max, *xmax, *rms; /* per channel, into G.res */
};

static struct {
    vtspec spec;
    vtspec_run base;
    const char *speeds, *param, *channels, *output, *fit_output, *axis;
    const char **columns;
    size_t ncolumns, cap_columns;
    const char *from_arg, *to_arg;
    double from, to;
    unsigned jobs;
    int fit;
    const char *sweep_opt; /* first option that only a sweep takes */
    const char *input;     /* fit-only mode: the operand */

    char param_key[128]; /* canonical key of --param */
    const char *first_col;
    struct sweep_case *cases;
    size_t ncases;
    char *chan_copy;
    const char **chan; /* channel names */
    size_t nch;
    size_t *probe; /* probe index of each channel */
    size_t probe_x, nprobe;
    double *res;
    char **colnames; /* the case table's header */
    size_t ncolnames;
    double delta;

    app_out out, fout;
    FILE *in;
    app_csv csv;
    int have_csv;
    double *fx, *fy; /* the data of the fit */
    const char **fnames;
    vts_fit *fits;

    /* threads */
    pthread_t *threads;
    size_t nthreads;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int have_sync;
    int threaded; /* workers run the cases (set before they start) */
    size_t next;
    int abort;

    int progress; /* stderr is a terminal */
    int progress_len;
} G;

static void progress_clear(void)
{
    if (G.progress_len > 0) {
        fprintf(stderr, "\r%*s\r", G.progress_len, "");
        fflush(stderr);
        G.progress_len = 0;
    }
}

static void stop_workers(void)
{
    size_t i;
    if (G.nthreads == 0)
        return;
    pthread_mutex_lock(&G.mu);
    G.abort = 1;
    pthread_mutex_unlock(&G.mu);
    for (i = 0; i < G.nthreads; i++)
        pthread_join(G.threads[i], NULL);
    G.nthreads = 0;
}

static void cleanup(void)
{
    size_t i;
    stop_workers();
    progress_clear();
    if (G.have_sync) {
        pthread_mutex_destroy(&G.mu);
        pthread_cond_destroy(&G.cv);
        G.have_sync = 0;
    }
    free(G.threads);
    G.threads = NULL;
    app_out_cleanup(&G.out);
    app_out_cleanup(&G.fout);
    if (G.have_csv)
        app_csv_free(&G.csv);
    G.have_csv = 0;
    if (G.in != NULL && G.in != stdin)
        fclose(G.in);
    G.in = NULL;
    vtspec_free(&G.spec);
    free(G.cases);
    G.cases = NULL;
    free(G.chan_copy);
    G.chan_copy = NULL;
    free(G.chan);
    G.chan = NULL;
    free(G.probe);
    G.probe = NULL;
    free(G.res);
    G.res = NULL;
    for (i = 0; i < G.ncolnames; i++)
        free(G.colnames[i]);
    free(G.colnames);
    G.colnames = NULL;
    G.ncolnames = 0;
    free(G.columns);
    G.columns = NULL;
    free(G.fx);
    G.fx = NULL;
    free(G.fy);
    G.fy = NULL;
    free(G.fnames);
    G.fnames = NULL;
    free(G.fits);
    G.fits = NULL;
}

/* ---------------------------------------------------------------------- */
/* output (apps/common/outfile): the case table is a stream, the fit table
 * is written whole */

static APP_NORETURN void write_failed(app_out *o)
{
    int err = errno;
    progress_clear();
    errno = err;
    app_out_write_failed(o);
}

#define PUT(o, expr)                                                                         \
    do {                                                                                     \
        if ((expr) == EOF)                                                                   \
            write_failed(o);                                                                 \
    } while (0)

/* Open path for writing ("-" or NULL: stdout). */
static void create_file(app_out *o, const char *path, int mode)
{
    app_out_open(o, path == NULL || strcmp(path, "-") == 0 ? NULL : path, mode);
}

/* ---------------------------------------------------------------------- */
/* lists */

/* Parse LIST (comma list or A:B:STEP) into G.cases; opt names the option
 * in messages.  Values of a range are rounded to 12 significant digits
 * (150:350:10 gives 150, 160, ... exactly). */
static void parse_list(const char *opt, const char *list, int numeric_only)
{
    const char *colon = strchr(list, ':');
    const char *whole = list;
    size_t cap = 0;
    if (*list == '\0')
        app_die_usage("%s: empty list", opt);
    if (colon != NULL) {
        char a[64], b[64], st[64];
        const char *c2 = strchr(colon + 1, ':');
        double A, B, S, count;
        size_t i, n;
        if (c2 == NULL || strchr(c2 + 1, ':') != NULL || (size_t)(colon - list) >= sizeof a ||
            (size_t)(c2 - colon - 1) >= sizeof b || strlen(c2 + 1) >= sizeof st)
            app_die_usage("%s: bad range '%s' (want A:B:STEP)", opt, list);
        memcpy(a, list, (size_t)(colon - list));
        a[colon - list] = '\0';
        memcpy(b, colon + 1, (size_t)(c2 - colon - 1));
        b[c2 - colon - 1] = '\0';
        strcpy(st, c2 + 1);
        if (app_parse_real(a, &A) != 0 || app_parse_real(b, &B) != 0 ||
            app_parse_real(st, &S) != 0)
            app_die_usage("%s: bad range '%s' (want numbers A:B:STEP)", opt, list);
        if (!(S > 0.0) || !(B >= A))
            app_die_usage("%s: bad range '%s' (want A <= B and STEP > 0)", opt, list);
        count = floor((B - A) / S * (1.0 + 1e-12) + 1e-9) + 1.0;
        if (count > 100000.0)
            app_die_usage("%s: range '%s' has more than 100000 values", opt, list);
        n = (size_t)count;
        G.cases = app_xcalloc(n, sizeof *G.cases);
        for (i = 0; i < n; i++) {
            struct sweep_case *c = &G.cases[i];
            snprintf(c->text, sizeof c->text, "%.12g", A + (double)i * S);
            c->value = strtod(c->text, NULL);
        }
        G.ncases = n;
        return;
    }
    for (;;) {
        const char *comma = strchr(list, ',');
        size_t len = comma != NULL ? (size_t)(comma - list) : strlen(list);
        struct sweep_case *c;
        G.cases = app_grow(G.cases, &cap, G.ncases, sizeof *G.cases);
        c = &G.cases[G.ncases++];
        memset(c, 0, sizeof *c);
        if (len == 0)
            app_die_usage("%s: empty value in '%s'", opt, whole);
        if (len >= sizeof c->text)
            app_die_usage("%s: value too long: '%.*s'", opt, (int)len, list);
        memcpy(c->text, list, len);
        c->text[len] = '\0';
        if (app_parse_real(c->text, &c->value) != 0) {
            if (numeric_only)
                app_die_usage("%s: not a number: '%s'", opt, c->text);
            c->value = NAN; /* a name (rail_model=element): set below */
        }
        if (comma == NULL)
            break;
        list = comma + 1;
    }
}

/* ---------------------------------------------------------------------- */
/* options */

static void print_version(void)
{
    printf("vtsweep %s (libvtc %s, SUNDIALS %s)\n", VTC_VERSION, vtc_version_string(),
           vtc_sundials_version_string());
    app_finish_stdout();
}

static void parse_args(int argc, char **argv)
{
    int ch;
    uint32_t v;

    G.jobs = 1;
    opterr = 0;
    while ((ch = getopt_long(argc, argv, ":c:hi:o:p:s:Vx:", long_opts, NULL)) != -1) {
        if (vtspec_option(&G.spec, ch, optarg)) {
            if (G.sweep_opt == NULL)
                G.sweep_opt = argv[optind - 1];
            continue;
        }
        switch (ch) {
        case 'o':
            if (*optarg == '\0')
                app_die_usage("-o: empty file name");
            G.output = optarg;
            break;
        case 'h':
            fputs(usage_line, stdout);
            fputs("\n", stdout);
            fputs(help_text, stdout);
            app_finish_stdout();
            app_die(EX_OK);
        case 'V':
            print_version();
            app_die(EX_OK);
        case 'x':
            G.axis = optarg;
            break;
        case 'c':
            G.columns = app_grow(G.columns, &G.cap_columns, G.ncolumns, sizeof *G.columns);
            G.columns[G.ncolumns++] = optarg;
            break;
        case OPT_SPEEDS:
            G.speeds = optarg;
            break;
        case OPT_PARAM:
            G.param = optarg;
            break;
        case OPT_CHANNELS:
            G.channels = optarg;
            break;
        case OPT_FROM:
            if (app_parse_real(optarg, &G.from) != 0)
                app_die_usage("--from: not a number: '%s'", optarg);
            G.from_arg = optarg;
            break;
        case OPT_TO:
            if (app_parse_real(optarg, &G.to) != 0)
                app_die_usage("--to: not a number: '%s'", optarg);
            G.to_arg = optarg;
            break;
        case OPT_FIT:
            if (strcmp(optarg, "power") != 0)
                app_die_usage("--fit: unknown model '%s' (power)", optarg);
            G.fit = 1;
            break;
        case OPT_FIT_OUTPUT:
            if (*optarg == '\0')
                app_die_usage("--fit-output: empty file name");
            G.fit_output = optarg;
            break;
        case OPT_JOBS:
            if (app_parse_u32(optarg, 1, 256, &v) != 0)
                app_die_usage("--jobs: bad number '%s' (want 1 to 256)", optarg);
            G.jobs = v;
            break;
        case ':':
        default:
            app_die_getopt(ch, argv);
        }
        if (ch == OPT_SPEEDS || ch == OPT_PARAM || ch == OPT_CHANNELS || ch == OPT_FROM ||
            ch == OPT_TO || ch == OPT_JOBS) {
            if (G.sweep_opt == NULL)
                G.sweep_opt = argv[optind - 1];
        }
    }
    if (optind < argc)
        G.input = argv[optind++];
    if (optind < argc)
        app_die_usage("unexpected operand '%s' (one input file at most)", argv[optind]);
}

/* ---------------------------------------------------------------------- */
/* the fit table */

/* Common unit of the names, "" when they have none; a usage error when
 * they differ. */
static const char *common_unit(const char *const *names, size_t n)
{
    const char *unit = NULL, *u;
    size_t i;
    for (i = 0; i < n; i++) {
        app_colname_split(names[i], &u);
        if (unit == NULL)
            unit = u;
        else if (strcmp(unit, u) != 0)
            app_die_usage("--fit: the fitted columns have different units ('%s', '%s'): fit "
                          "them separately",
                          names[0], names[i]);
    }
    return unit != NULL ? unit : "";
}

static void put_name(app_out *f, const char *base, const char *unit, int first)
{
    char buf[160];
    snprintf(buf, sizeof buf, "%s%s%s", base, unit[0] != '\0' ? "_" : "", unit);
    PUT(f, app_csv_put_text(f->fp, buf, first));
}

static void fit_header(app_out *f, const char *unit)
{
    PUT(f, app_csv_put_text(f->fp, "column_1", 1));
    PUT(f, app_csv_put_text(f->fp, "n_1", 0));
    PUT(f, app_csv_put_text(f->fp, "c_1", 0));
    PUT(f, app_csv_put_text(f->fp, "c_se_1", 0));
    PUT(f, app_csv_put_text(f->fp, "b_1", 0));
    PUT(f, app_csv_put_text(f->fp, "b_se_1", 0));
    put_name(f, "d", unit, 0);
    put_name(f, "d_se", unit, 0);
    put_name(f, "rms_resid", unit, 0);
    PUT(f, app_csv_put_text(f->fp, "r2_1", 0));
    PUT(f, app_csv_end_row(f->fp));
}

/* Fit column name (data x, y, n); exit 1 on failure (nothing written). */
static void fit_one(const char *name, const char *xname, const double *x, const double *y,
                    size_t n, vts_fit *r)
{
    char msg[256];
    int rc = vts_fit_power(x, y, n, r, msg, sizeof msg);
    if (rc == VTS_FIT_ENOMEM)
        app_die_nomem();
    if (rc != VTS_FIT_OK) {
        progress_clear();
        app_diag("--fit power: %s against %s: %s", name, xname, msg);
        app_die(EX_FAIL);
    }
}

static void fit_row(app_out *f, const char *name, const vts_fit *r)
{
    char nb[32];
    snprintf(nb, sizeof nb, "%zu", r->n);
    PUT(f, app_csv_put_text(f->fp, name, 1));
    PUT(f, app_csv_put_text(f->fp, nb, 0));
    PUT(f, app_csv_put_number(f->fp, r->c, 17, 0));
    PUT(f, app_csv_put_number(f->fp, r->c_se, 17, 0));
    PUT(f, app_csv_put_number(f->fp, r->b, 17, 0));
    PUT(f, app_csv_put_number(f->fp, r->b_se, 17, 0));
    PUT(f, app_csv_put_number(f->fp, r->d, 17, 0));
    PUT(f, app_csv_put_number(f->fp, r->d_se, 17, 0));
    PUT(f, app_csv_put_number(f->fp, r->rms_resid, 17, 0));
    PUT(f, app_csv_put_number(f->fp, r->r2, 17, 0));
    PUT(f, app_csv_end_row(f->fp));
}

/* Fit every column (ny columns of n values, one after the other in y),
 * then write the table to f. */
static void fit_table(app_out *f, const char *const *names, size_t ny, const char *xname,
                      const double *x, const double *y, size_t n)
{
    vts_fit *r = app_xcalloc(ny, sizeof *r);
    const char *unit = common_unit(names, ny);
    size_t j;
    G.fits = r; /* freed by cleanup */
    for (j = 0; j < ny; j++)
        fit_one(names[j], xname, x, y + j * n, n, &r[j]);
    fit_header(f, unit);
    for (j = 0; j < ny; j++)
        fit_row(f, names[j], &r[j]);
    app_out_finish(f);
}

/* Before a sweep: at least 4 distinct positive values. */
static void fit_precheck(void)
{
    size_t i, j, distinct = 0;
    for (i = 0; i < G.ncases; i++) {
        if (!(G.cases[i].value > 0.0)) {
            app_diag("--fit power: %s = %s: the power law needs values > 0", G.first_col,
                     G.cases[i].text);
            app_die(EX_FAIL);
        }
        for (j = 0; j < i; j++)
            if (G.cases[j].value == G.cases[i].value)
                break;
        if (j == i)
            distinct++;
    }
    if (distinct < 4) {
        app_diag("--fit power: %zu distinct value%s of %s, at least 4 needed for c, b and d",
                 distinct, distinct == 1 ? "" : "s", G.first_col);
        app_die(EX_FAIL);
    }
}

/* ---------------------------------------------------------------------- */
/* fit-only mode */

static APP_NORETURN void die_csv(int rc)
{
    app_die_csv(&G.csv, rc);
}

static void fit_only(void)
{
    const char *name;
    size_t ix, *iy, ny, i, j, n = 0, cap = 0;
    const char **ynames;
    double *Y;
    int rc;

    if (!G.fit)
        app_die_usage("-x, -c and an input file go with --fit power");
    if (G.sweep_opt != NULL)
        app_die_usage("option '%s' is for a sweep, not for fit-only mode (-x, -c, FILE)",
                      G.sweep_opt);
    if (G.output != NULL && G.fit_output != NULL)
        app_die_usage("-o and --fit-output both name the fit table");
    G.in = app_open_input(G.input, 1, &name);
    app_csv_init(&G.csv, G.in, name);
    G.have_csv = 1;
    if ((rc = app_csv_read_header(&G.csv)) != APP_CSV_OK)
        die_csv(rc);
    if ((rc = app_csv_find_column(&G.csv, G.axis != NULL ? G.axis : "1", &ix)) != APP_CSV_OK)
        die_csv(rc);
    iy = app_xcalloc(G.csv.nfields, sizeof *iy);
    G.probe = iy; /* freed by cleanup */
    ny = 0;
    if (G.ncolumns > 0) {
        for (i = 0; i < G.ncolumns; i++) {
            if ((rc = app_csv_find_column(&G.csv, G.columns[i], &iy[ny])) != APP_CSV_OK)
                die_csv(rc);
            for (j = 0; j < ny; j++)
                if (iy[j] == iy[ny])
                    app_die_usage("-c: column '%s' is given twice", G.columns[i]);
            ny++;
        }
    } else {
        for (i = 0; i < G.csv.nfields; i++)
            if (i != ix && strstr(G.csv.names[i], "_max_") != NULL)
                iy[ny++] = i;
        if (ny == 0) {
            app_csv_fail(&G.csv, G.csv.hdr_line, "no column named *_max_*: name one with -c");
            die_csv(APP_CSV_EDATA);
        }
    }
    ynames = app_xcalloc(ny, sizeof *ynames);
    G.chan = ynames; /* freed by cleanup */
    for (j = 0; j < ny; j++) {
        ynames[j] = G.csv.names[iy[j]];
        if (!app_colname_valid(ynames[j])) {
            app_csv_fail(&G.csv, G.csv.hdr_line, "column name '%s' is not [A-Za-z][A-Za-z0-9_]*",
                         ynames[j]);
            die_csv(APP_CSV_EDATA);
        }
    }
    for (;;) {
        rc = app_csv_read_row(&G.csv);
        if (rc == APP_CSV_EOF)
            break;
        if (rc != APP_CSV_OK)
            die_csv(rc);
        if (n == cap) {
            size_t nc = cap != 0 ? 2 * cap : 64;
            double *p;
            if (nc > SIZE_MAX / sizeof *p / ny)
                app_die_nomem();
            p = realloc(G.fx, nc * sizeof *p);
            if (p == NULL)
                app_die_nomem();
            G.fx = p;
            p = realloc(G.fy, nc * ny * sizeof *p);
            if (p == NULL)
                app_die_nomem();
            G.fy = p;
            cap = nc;
        }
        if ((rc = app_csv_number(&G.csv, ix, &G.fx[n])) != APP_CSV_OK)
            die_csv(rc);
        for (j = 0; j < ny; j++)
            if ((rc = app_csv_number(&G.csv, iy[j], &G.fy[n * ny + j])) != APP_CSV_OK)
                die_csv(rc);
        n++;
    }
    /* columns of Y, one after the other */
    Y = app_xcalloc(n * ny, sizeof *Y);
    for (i = 0; i < n; i++)
        for (j = 0; j < ny; j++)
            Y[j * n + i] = G.fy[i * ny + j];
    free(G.fy);
    G.fy = Y;
    (void)common_unit(ynames, ny);
    create_file(&G.fout, G.fit_output != NULL ? G.fit_output : G.output, APP_OUT_ATOMIC);
    fit_table(&G.fout, ynames, ny, G.csv.names[ix], G.fx, G.fy, n);
}

/* ---------------------------------------------------------------------- */
/* sweep set-up */

static void make_cases(void)
{
    size_t i;
    if (G.speeds != NULL && G.param != NULL)
        app_die_usage("--speeds and --param exclude each other");
    if (G.speeds != NULL && G.spec.speed_arg != NULL)
        app_die_usage("--speed and --speeds exclude each other (--speed goes with --param)");
    if (G.from_arg != NULL && G.to_arg != NULL && !(G.from < G.to))
        app_die_usage("--from %s --to %s: want X0 < X1", G.from_arg, G.to_arg);

    vtspec_apply(&G.spec, &G.base);
    vtspec_irregularities(&G.spec);

    if (G.param != NULL) {
        const char *eq = strchr(G.param, '=');
        size_t klen, idx;
        vtc_param_desc d;
        if (eq == NULL || eq == G.param)
            app_die_usage("--param: expected KEY=LIST, found '%s'", G.param);
        klen = (size_t)(eq - G.param);
        if (klen >= sizeof G.param_key)
            app_die_usage("--param: unknown parameter '%.*s'", (int)klen, G.param);
        memcpy(G.param_key, G.param, klen);
        G.param_key[klen] = '\0';
        if (vtc_param_index(G.param_key, &idx) != VTC_OK ||
            vtc_param_describe(idx, &d) != VTC_OK)
            app_die_usage("--param: unknown parameter '%s' (see vtsim --list-params)",
                          G.param_key);
        snprintf(G.param_key, sizeof G.param_key, "%s", d.key);
        G.first_col = G.param_key;
        parse_list("--param", eq + 1, 0);
        for (i = 0; i < G.ncases; i++) {
            struct sweep_case *c = &G.cases[i];
            char opt[200];
            c->run = G.base;
            snprintf(opt, sizeof opt, "--param %s: ", G.param_key);
            vtspec_set(&c->run, G.param_key, c->text, opt);
            if (vtc_params_get(&c->run.p, G.param_key, &c->value) != VTC_OK)
                app_die(EX_SOFTWARE);
        }
    } else if (G.speeds != NULL) {
        G.first_col = "V_km_h";
        parse_list("--speeds", G.speeds, 1);
        for (i = 0; i < G.ncases; i++) {
            struct sweep_case *c = &G.cases[i];
            if (!(c->value > 0.0))
                app_die_usage("--speeds: bad speed '%s' (want a number > 0)", c->text);
            c->run = G.base;
            vtspec_set_speed(&c->run, c->value, c->text);
        }
    } else {
        struct sweep_case *c;
        G.first_col = "V_km_h";
        G.cases = app_xcalloc(1, sizeof *G.cases);
        G.ncases = 1;
        c = &G.cases[0];
        c->run = G.base;
        if (G.spec.speed_arg != NULL) {
            snprintf(c->text, sizeof c->text, "%s", G.spec.speed_arg);
            c->value = G.spec.speed_kmh;
        } else {
            snprintf(c->text, sizeof c->text, "%.12g", G.base.p.speed_m_s * 3.6);
            c->value = strtod(c->text, NULL);
        }
    }
    G.delta = 1e-4; /* vtsim's default output interval */
    for (i = 0; i < G.ncases; i++) {
        struct sweep_case *c = &G.cases[i];
        double x0, x1;
        vtspec_length(&G.spec, &c->run);
        x0 = c->run.p.x_start_m;
        x1 = x0 + c->run.length_m;
        if ((G.from_arg != NULL && G.from > x1) || (G.to_arg != NULL && G.to < x0))
            app_die_usage("the window [%s, %s] m misses the run of wheelset 1, x_m from %g to "
                          "%g m",
                          G.from_arg != NULL ? G.from_arg : "-inf",
                          G.to_arg != NULL ? G.to_arg : "inf", x0, x1);
    }
}

/* Channels, checked against the probes of the first case's sim; the
 * header names. */
static void select_channels(void)
{
    vtc_model *m = NULL;
    vtc_sim *s = NULL;
    char msg[600], *p;
    size_t n, i, j, k;
    int code, rc;

    code = vtspec_model(&G.spec, &G.cases[0].run, G.delta, &m, msg, sizeof msg);
    if (code != 0)
        vtspec_die(code, msg);
    rc = vtc_sim_create(&s, m);
    if (rc != VTC_OK) {
        code = vtspec_model_error(m, rc, "vtc_sim_create", msg, sizeof msg);
        vtc_model_free(m);
        vtspec_die(code, msg);
    }
    n = vtc_sim_probe_count(s);
    G.nprobe = n;
    G.chan_copy = app_xcalloc(strlen(G.channels != NULL ? G.channels : "a_w1_m_s2") + 1, 1);
    strcpy(G.chan_copy, G.channels != NULL ? G.channels : "a_w1_m_s2");
    G.chan = app_xcalloc(strlen(G.chan_copy) / 2 + 1, sizeof *G.chan);
    G.probe = app_xcalloc(strlen(G.chan_copy) / 2 + 1, sizeof *G.probe);
    G.probe_x = n;
    for (i = 0; i < n; i++)
        if (strcmp(vtc_sim_probe_name(s, i), "x_m") == 0)
            G.probe_x = i;
    p = G.chan_copy;
    for (;;) {
        char *comma = strchr(p, ',');
        if (comma != NULL)
            *comma = '\0';
        if (*p == '\0') {
            vtc_sim_free(s);
            vtc_model_free(m);
            app_die_usage("--channels: empty channel name in '%s'", G.channels);
        }
        for (i = 0; i < n; i++)
            if (strcmp(vtc_sim_probe_name(s, i), p) == 0)
                break;
        for (j = 0; j < G.nch && i < n; j++)
            if (G.probe[j] == i)
                break;
        if (i == n || j < G.nch) {
            vtc_sim_free(s);
            vtc_model_free(m);
            if (i == n)
                app_die_usage("--channels: unknown channel '%s' (see vtsim --list-channels)", p);
            app_die_usage("--channels: channel '%s' is selected twice", p);
        }
        G.chan[G.nch] = p;
        G.probe[G.nch++] = i;
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    vtc_sim_free(s);
    vtc_model_free(m);
    if (G.probe_x == n)
        app_die(EX_SOFTWARE);

    G.colnames = app_xcalloc(1 + 3 * G.nch, sizeof *G.colnames);
    for (k = 0; k < G.nch; k++) {
        const char *unit;
        size_t bl = app_colname_split(G.chan[k], &unit);
        char *a = app_colname_make(G.chan[k], bl, "max", unit);
        char *b = app_colname_make(G.chan[k], bl, "xmax", "m");
        char *c = app_colname_make(G.chan[k], bl, "rms", unit);
        G.colnames[G.ncolnames++] = a;
        G.colnames[G.ncolnames++] = b;
        G.colnames[G.ncolnames++] = c;
        if (a == NULL || b == NULL || c == NULL)
            app_die_nomem();
    }
    G.res = app_xcalloc(G.ncases * 3 * G.nch, sizeof *G.res);
    for (i = 0; i < G.ncases; i++) {
        G.cases[i].max = G.res + 3 * G.nch * i;
        G.cases[i].xmax = G.cases[i].max + G.nch;
        G.cases[i].rms = G.cases[i].xmax + G.nch;
    }
}

/* ---------------------------------------------------------------------- */
/* one case (any thread: no exit, no output) */

static int aborted(void)
{
    int a;
    if (!G.threaded)
        return 0;
    pthread_mutex_lock(&G.mu);
    a = G.abort;
    pthread_mutex_unlock(&G.mu);
    return a;
}

static void case_fail(struct sweep_case *c, int code, const char *what)
{
    c->code = code;
    snprintf(c->msg, sizeof c->msg, "case %zu (%s = %s): %s", (size_t)(c - G.cases) + 1,
             G.first_col, c->text, what);
}

static void run_case(struct sweep_case *c)
{
    vtc_model *m = NULL;
    vtc_sim *s = NULL;
    double *row = NULL, *sum2 = NULL, kk, kmax;
    size_t j, n = 0;
    char msg[512];
    int code, rc;

    code = vtspec_model(&G.spec, &c->run, G.delta, &m, msg, sizeof msg);
    if (code != 0) {
        case_fail(c, code, msg);
        return;
    }
    rc = vtc_sim_create(&s, m);
    if (rc != VTC_OK) {
        s = NULL;
        code = vtspec_model_error(m, rc, "vtc_sim_create", msg, sizeof msg);
        case_fail(c, code, msg);
        goto done;
    }
    row = malloc(G.nprobe * sizeof *row);
    sum2 = calloc(G.nch, sizeof *sum2);
    if (row == NULL || sum2 == NULL) {
        case_fail(c, EX_OSERR, "out of memory");
        goto done;
    }
    for (j = 0; j < G.nch; j++) {
        c->max[j] = -1.0;
        c->xmax[j] = 0.0;
    }
    kmax = vtspec_ceil_tol(c->run.length_m / (c->run.p.speed_m_s * G.delta));
    for (kk = 0.0; kk <= kmax; kk += 1.0) {
        double x;
        if (((size_t)kk & 1023u) == 0 && aborted())
            goto done;
        rc = vtc_sim_advance(s, kk * G.delta);
        if (rc >= 0)
            rc = vtc_sim_probes(s, row, G.nprobe);
        if (rc < 0) {
            const char *sm = vtc_sim_errmsg(s);
            int ex = vtspec_lib_exit(rc);
            if (sm == NULL || *sm == '\0')
                sm = vtc_strerror(rc);
            if (ex == EX_SOFTWARE)
                snprintf(msg, sizeof msg, "vtc_sim_advance: %s (status %d)", sm, rc);
            else
                snprintf(msg, sizeof msg, "%s", sm);
            case_fail(c, ex == EX_USAGE ? EX_SOFTWARE : ex, msg);
            goto done;
        }
        for (j = 0; j < G.nch; j++) {
            if (!isfinite(row[G.probe[j]])) {
                snprintf(msg, sizeof msg, "t = %.6g s: channel '%s' is not finite",
                         kk * G.delta, G.chan[j]);
                case_fail(c, EX_FAIL, msg);
                goto done;
            }
        }
        x = row[G.probe_x];
        if ((G.from_arg != NULL && x < G.from) || (G.to_arg != NULL && x > G.to))
            continue;
        n++;
        for (j = 0; j < G.nch; j++) {
            double v = row[G.probe[j]], a = fabs(v);
            if (a > c->max[j]) {
                c->max[j] = a;
                c->xmax[j] = x;
            }
            sum2[j] += v * v;
        }
    }
    if (n == 0) {
        case_fail(c, EX_FAIL, "no output row has x_m in the window --from/--to");
        goto done;
    }
    for (j = 0; j < G.nch; j++)
        c->rms[j] = sqrt(sum2[j] / (double)n);
done:
    free(row);
    free(sum2);
    vtc_sim_free(s);
    vtc_model_free(m);
}

static void *worker(void *arg)
{
    (void)arg;
    pthread_mutex_lock(&G.mu);
    while (!G.abort && G.next < G.ncases) {
        struct sweep_case *c = &G.cases[G.next++];
        pthread_mutex_unlock(&G.mu);
        run_case(c);
        pthread_mutex_lock(&G.mu);
        c->done = 1;
        pthread_cond_broadcast(&G.cv);
    }
    pthread_mutex_unlock(&G.mu);
    return NULL;
}

static void start_workers(void)
{
    size_t i, n = G.jobs < G.ncases ? G.jobs : G.ncases;
    if (n <= 1)
        return;
    if (pthread_mutex_init(&G.mu, NULL) != 0)
        app_die(EX_OSERR);
    if (pthread_cond_init(&G.cv, NULL) != 0) {
        pthread_mutex_destroy(&G.mu);
        app_die(EX_OSERR);
    }
    G.have_sync = 1;
    G.threaded = 1; /* before any worker reads it */
    G.threads = app_xcalloc(n, sizeof *G.threads);
    for (i = 0; i < n; i++) {
        int e = pthread_create(&G.threads[i], NULL, worker, NULL);
        if (e != 0) {
            app_diag("cannot start a thread: %s", strerror(e));
            app_die(EX_OSERR);
        }
        G.nthreads++;
    }
}

static void wait_case(size_t k)
{
    if (!G.threaded) {
        run_case(&G.cases[k]);
        return;
    }
    pthread_mutex_lock(&G.mu);
    while (!G.cases[k].done)
        pthread_cond_wait(&G.cv, &G.mu);
    pthread_mutex_unlock(&G.mu);
}

static void progress(size_t k)
{
    int len;
    if (!G.progress)
        return;
    len = fprintf(stderr, "\rvtsweep: case %zu/%zu (%s = %s) ...", k + 1, G.ncases,
                  G.first_col, G.cases[k].text);
    if (len > 0 && len - 1 < G.progress_len)
        fprintf(stderr, "%*s", G.progress_len - (len - 1), "");
    if (len > 0 && len - 1 > G.progress_len)
        G.progress_len = len - 1;
    fflush(stderr);
}

static void sweep(void)
{
    size_t k, j;
    make_cases();
    select_channels();
    if (G.fit) {
        if (G.fit_output == NULL && G.output == NULL)
            app_die_usage("--fit: the case table and the fit table would both go to the "
                          "standard output: give -o FILE or --fit-output FILE (fit-only mode: -x, -c "
                          "or FILE)");
        if (G.fit_output != NULL && strcmp(G.fit_output, "-") == 0 && G.output == NULL)
            app_die_usage("--fit-output -: the case table goes there too: give -o FILE");
        if (G.fit_output != NULL && G.output != NULL && strcmp(G.fit_output, G.output) == 0)
            app_die_usage("-o and --fit-output name the same file");
        (void)common_unit(G.chan, G.nch);
        fit_precheck();
    } else if (G.fit_output != NULL) {
        app_die_usage("--fit-output goes with --fit power");
    }
    create_file(&G.out, G.output, APP_OUT_STREAM);
    if (G.fit)
        create_file(&G.fout, G.fit_output, APP_OUT_ATOMIC);
    G.progress = isatty(2);

    PUT(&G.out, app_csv_put_text(G.out.fp, G.first_col, 1));
    for (j = 0; j < G.ncolnames; j++)
        PUT(&G.out, app_csv_put_text(G.out.fp, G.colnames[j], 0));
    PUT(&G.out, app_csv_end_row(G.out.fp));
    if (fflush(G.out.fp) == EOF)
        write_failed(&G.out);

    start_workers();
    for (k = 0; k < G.ncases; k++) {
        struct sweep_case *c = &G.cases[k];
        progress(k);
        wait_case(k);
        if (c->code != 0) {
            if (fflush(G.out.fp) == EOF || ferror(G.out.fp)) {
                if (!(G.out.fp == stdout && errno == EPIPE))
                    app_diag("%s: write error: %s", G.output ? G.output : "<stdout>",
                             strerror(errno));
            }
            stop_workers();
            progress_clear();
            app_diag("%s", c->msg);
            app_die(c->code);
        }
        PUT(&G.out, app_csv_put_number(G.out.fp, c->value, 17, 1));
        for (j = 0; j < G.nch; j++) {
            PUT(&G.out, app_csv_put_number(G.out.fp, c->max[j], 17, 0));
            PUT(&G.out, app_csv_put_number(G.out.fp, c->xmax[j], 17, 0));
            PUT(&G.out, app_csv_put_number(G.out.fp, c->rms[j], 17, 0));
        }
        PUT(&G.out, app_csv_end_row(G.out.fp));
        if (fflush(G.out.fp) == EOF) /* streamed: each row as its case completes */
            write_failed(&G.out);
    }
    stop_workers();
    progress_clear();
    app_out_finish(&G.out);

    if (G.fit) {
        double *x = app_xcalloc(G.ncases, sizeof *x), *y = app_xcalloc(G.ncases * G.nch, sizeof *y);
        const char **names = app_xcalloc(G.nch, sizeof *names);
        G.fx = x;
        G.fy = y;
        G.fnames = names;
        for (k = 0; k < G.ncases; k++)
            x[k] = G.cases[k].value;
        for (j = 0; j < G.nch; j++) {
            names[j] = G.colnames[3 * j];
            for (k = 0; k < G.ncases; k++)
                y[j * G.ncases + k] = G.cases[k].max[j];
        }
        fit_table(&G.fout, names, G.nch, G.first_col, x, y, G.ncases);
    }
}

/* ---------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    app_cli_init("vtsweep", usage_line);
    app_cli_atexit(cleanup);
    vtspec_init(&G.spec);
    parse_args(argc, argv);
    if (G.axis != NULL || G.ncolumns > 0 || G.input != NULL)
        fit_only();
    else
        sweep();
    cleanup();
    return EX_OK;
}
