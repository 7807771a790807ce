/*
 * iemd_output -- the output of iemd (iemd.h): the samples (IMFs, residue
 * and, with --hilbert, instantaneous amplitude and frequency), --stats (one
 * row per IMF and residue) or --marginal (the marginal spectrum), to G.out.
 */
#define _POSIX_C_SOURCE 200809L

#include "iemd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "colname.h"
#include "hilbert_fft.h"

static APP_NORETURN void
write_failed(void)
{
    app_out_write_failed(&G.out);
}

#define PUT(expr)           \
    do {                    \
        if ((expr) == EOF)  \
            write_failed(); \
    } while (0)

/* The header field BASE_TAG_UNIT of column name (base: its length). */
static void
put_name(const char *name, size_t base, const char *tag, const char *unit)
{
    char *field = app_colname_make(name, base, tag, unit);
    int rc;
    if (field == NULL)
        app_die_nomem();
    rc = app_csv_put_text(G.out.fp, field, 0);
    free(field);
    PUT(rc);
}

void
iemd_write_samples(void)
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
            if (k < c->n_imf)
                snprintf(tag, sizeof tag, "imf%zu", k + 1);
            else
                strcpy(tag, "res");
            put_name(c->name, base, tag, unit);
        }
        /* --hilbert: NAME_imfK_amp_UNIT, NAME_imfK_freq_FUNIT per IMF */
        for (k = 0; G.cfg.hilbert && k < c->n_imf; k++) {
            snprintf(tag, sizeof tag, "imf%zu_amp", k + 1);
            put_name(c->name, base, tag, unit);
            snprintf(tag, sizeof tag, "imf%zu_freq", k + 1);
            put_name(c->name, base, tag, G.funit);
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
static size_t
zero_crossings(const double *c, size_t n)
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
static void
freq_stats(const struct column *c, size_t k, size_t nzc, double out[3])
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

void
iemd_write_stats(void)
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
        double *rows = m <= SIZE_MAX / sizeof(double) / G.n ? malloc(m * G.n * sizeof *rows) : NULL;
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
                    app_diag("%s: column '%s': IMF %zu: emd_end_effect_f64: %s (status %d)", G.src,
                             c->name, k + 1, emd_strerror(rc), rc);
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
void
iemd_write_marginal(void)
{
    const int digits = G.cfg.use_float ? 9 : 17;
    size_t bins = G.cfg.bins, j, b;
    double *h = calloc(G.ncol * bins, sizeof *h);
    char name[32];

    if (h == NULL)
        app_die_nomem();
    for (j = 0; j < G.ncol; j++) {
        const struct column *c = &G.col[j];
        if (c->n_imf > 0 && app_marginal_f64(c->amp, c->freq, c->n_imf, G.n, G.n, G.dx, bins,
                                             h + j * bins, NULL) != EMD_OK) {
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
