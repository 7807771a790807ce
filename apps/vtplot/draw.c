/*
 * draw -- the layout and the SVG of vtplot: panels, axes with ticks at
 * 1, 2, 5 x 10^k, labels (label.c: units from the column names), legends,
 * polylines decimated per pixel column, Hilbert spectra with a colour bar.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "vtplot.h"

/* geometry, px */
#define TITLE_H      30.0
#define TOP_PAD      10.0
#define XLABEL_H     22.0
#define ROW_H        170.0
#define LEFT_M       72.0
#define RIGHT_M      16.0
#define CBAR_M       86.0
#define PANEL_TOP    8.0
#define PANEL_BOTTOM 22.0

static const char *const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                      "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

/* ---------------------------------------------------------------------- */
/* XML text: escaped, control characters and bad UTF-8 replaced */

static void
put_text(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    while (*p != '\0') {
        unsigned c = *p;
        size_t len = 0, i;
        switch (c) {
        case '&':
            fputs("&amp;", f);
            p++;
            continue;
        case '<':
            fputs("&lt;", f);
            p++;
            continue;
        case '>':
            fputs("&gt;", f);
            p++;
            continue;
        case '"':
            fputs("&quot;", f);
            p++;
            continue;
        case '\'':
            fputs("&apos;", f);
            p++;
            continue;
        default:
            break;
        }
        if (c < 0x20) {
            fputc('?', f);
            p++;
            continue;
        }
        if (c < 0x80) {
            fputc((int)c, f);
            p++;
            continue;
        }
        if (c >= 0xc2 && c <= 0xdf)
            len = 2;
        else if (c >= 0xe0 && c <= 0xef)
            len = 3;
        else if (c >= 0xf0 && c <= 0xf4)
            len = 4;
        for (i = 1; i < len; i++)
            if ((p[i] & 0xc0) != 0x80)
                break;
        if (len == 0 || i < len || (c == 0xe0 && p[1] < 0xa0) || (c == 0xed && p[1] >= 0xa0) ||
            (c == 0xf0 && p[1] < 0x90) || (c == 0xf4 && p[1] >= 0x90) ||
            (c == 0xef && p[1] == 0xbf && (p[2] == 0xbe || p[2] == 0xbf))) {
            fputs("\xef\xbf\xbd", f); /* U+FFFD */
            p++;
            continue;
        }
        fwrite(p, 1, len, f);
        p += len;
    }
}

/* ---------------------------------------------------------------------- */
/* ticks */

static double
nice_step(double range, double target)
{
    double raw, e, f, nf;
    if (target < 1.0)
        target = 1.0;
    raw = range / target;
    e = floor(log10(raw));
    f = raw / pow(10.0, e);
    nf = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
    return nf * pow(10.0, e);
}

/* the tick label of v for ticks step apart */
static void
tick_text(char *buf, size_t cap, double v, double step)
{
    double mag = fabs(v);
    if (fabs(v) < step * 1e-9)
        v = 0.0;
    if (step >= 1e-4 && mag < 1e7) {
        int dec = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
        snprintf(buf, cap, "%.*f", dec, v);
    } else {
        int sig = 1;
        if (v != 0.0)
            sig = (int)floor(log10(mag)) - (int)floor(log10(step)) + 1;
        if (sig < 1)
            sig = 1;
        if (sig > 6)
            sig = 6;
        snprintf(buf, cap, "%.*g", sig, v);
    }
    if (strcmp(buf, "-0") == 0 || strspn(buf, "-0.") == strlen(buf))
        snprintf(buf, cap, "0");
}

/* widen [lo, hi] to multiples of the tick step */
static void
nice_range(double *lo, double *hi, double target, double *step)
{
    double a = *lo, b = *hi;
    if (!(b > a)) {
        double d = a != 0.0 ? fabs(a) * 0.1 : 1.0;
        a -= d;
        b += d;
    }
    *step = nice_step(b - a, target);
    *lo = floor(a / *step + 1e-9) * *step;
    *hi = ceil(b / *step - 1e-9) * *step;
    if (!(*hi > *lo))
        *hi = *lo + *step;
}

/* ---------------------------------------------------------------------- */
/* one panel */

struct box {
    double l, r, t, b; /* plot area */
    double x0, x1;     /* axis range */
    double y0, y1;     /* value range */
};

static double
map_x(const struct box *bx, double x)
{
    return bx->l + (x - bx->x0) / (bx->x1 - bx->x0) * (bx->r - bx->l);
}

static double
map_y(const struct box *bx, double v)
{
    return bx->b - (v - bx->y0) / (bx->y1 - bx->y0) * (bx->b - bx->t);
}

static void
axes(FILE *f, const struct box *bx, double xstep, double ystep, int xlabels)
{
    double v;
    long k, k0, k1;
    char t[64];
    fprintf(f, "<g class=\"grid\" stroke=\"#e0e0e0\" stroke-width=\"1\">\n");
    k0 = (long)ceil(bx->x0 / xstep - 1e-9);
    k1 = (long)floor(bx->x1 / xstep + 1e-9);
    for (k = k0; k <= k1; k++) {
        double px = map_x(bx, (double)k * xstep);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", px, bx->t, px,
                bx->b);
    }
    k0 = (long)ceil(bx->y0 / ystep - 1e-9);
    k1 = (long)floor(bx->y1 / ystep + 1e-9);
    for (k = k0; k <= k1; k++) {
        double py = map_y(bx, (double)k * ystep);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", bx->l, py, bx->r,
                py);
    }
    fprintf(f, "</g>\n");
    fprintf(f, "<g class=\"xticks\" text-anchor=\"middle\">\n");
    k0 = (long)ceil(bx->x0 / xstep - 1e-9);
    k1 = (long)floor(bx->x1 / xstep + 1e-9);
    for (k = k0; k <= k1; k++) {
        v = (double)k * xstep;
        double px = map_x(bx, v);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000\"/>", px,
                bx->b, px, bx->b + 4.0);
        if (xlabels) {
            tick_text(t, sizeof t, v, xstep);
            fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">%s</text>", px, bx->b + 15.0, t);
        }
        fputc('\n', f);
    }
    fprintf(f, "</g>\n<g class=\"yticks\" text-anchor=\"end\">\n");
    k0 = (long)ceil(bx->y0 / ystep - 1e-9);
    k1 = (long)floor(bx->y1 / ystep + 1e-9);
    for (k = k0; k <= k1; k++) {
        v = (double)k * ystep;
        double py = map_y(bx, v);
        tick_text(t, sizeof t, v, ystep);
        fprintf(f,
                "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000\"/>"
                "<text x=\"%.2f\" y=\"%.2f\">%s</text>\n",
                bx->l - 4.0, py, bx->l, py, bx->l - 6.0, py + 4.0, t);
    }
    fprintf(f, "</g>\n");
}

static void
frame(FILE *f, const struct box *bx)
{
    fprintf(f,
            "<rect class=\"frame\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
            "fill=\"none\" stroke=\"#000\" stroke-width=\"1\"/>\n",
            bx->l, bx->t, bx->r - bx->l, bx->b - bx->t);
}

static void
ylabel(FILE *f, const struct box *bx, const char *text)
{
    double x = bx->l - 52.0, y = (bx->t + bx->b) / 2.0;
    fprintf(f,
            "<text class=\"ylabel\" x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" "
            "transform=\"rotate(-90 %.2f %.2f)\">",
            x, y, x, y);
    put_text(f, text);
    fputs("</text>\n", f);
}

static void
xlabel(FILE *f, const struct box *bx, const char *text)
{
    fprintf(f, "<text class=\"xlabel\" x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">",
            (bx->l + bx->r) / 2.0, bx->b + 32.0);
    put_text(f, text);
    fputs("</text>\n", f);
}

/* the rows lo..hi-1 inside the axis range */
struct rows {
    size_t lo, hi;
};

/* Polyline of one series, decimated per pixel column: the first, the
 * smallest, the largest and the last sample of each column, in order. */
static void
series(FILE *f, const struct box *bx, const double *x, const double *v, struct rows rw,
       const char *colour, size_t clip)
{
    size_t i, start = rw.lo;
    int col = -1;
    size_t keep[4];
    fputs("<polyline class=\"series\"", f);
    if (clip != 0)
        fprintf(f, " clip-path=\"url(#clip-%zu)\"", clip);
    fprintf(f,
            " fill=\"none\" stroke=\"%s\" stroke-width=\"1\" "
            "stroke-linejoin=\"round\" points=\"",
            colour);
    for (i = rw.lo; i <= rw.hi; i++) {
        int c = i < rw.hi ? (int)floor(map_x(bx, x[i]) - bx->l) : -2;
        if (c != col && i > start) {
            /* flush start..i-1 */
            size_t a = start, z = i - 1, mn = start, mx = start, j, m = 0, q;
            for (j = start; j < i; j++) {
                if (v[j] < v[mn])
                    mn = j;
                if (v[j] > v[mx])
                    mx = j;
            }
            keep[m++] = a;
            if (mn < mx) {
                keep[m++] = mn;
                keep[m++] = mx;
            } else {
                keep[m++] = mx;
                keep[m++] = mn;
            }
            keep[m++] = z;
            for (j = 0; j < m; j++) {
                if (j > 0 && keep[j] == keep[j - 1])
                    continue;
                q = keep[j];
                fprintf(f, "%s%.2f,%.2f", (q == rw.lo) ? "" : " ", map_x(bx, x[q]),
                        map_y(bx, v[q]));
            }
            start = i;
        }
        col = c;
    }
    fputs("\"/>\n", f);
}

static void
legend(FILE *f, const struct box *bx, const struct plot *p, const struct panel *pn)
{
    size_t i, wmax = 0;
    double w, h, x, y;
    for (i = 0; i < pn->ncols; i++) {
        size_t base;
        vtplot_unit(p->names[pn->cols[i]], &base);
        if (base > wmax)
            wmax = base;
    }
    w = 34.0 + 6.5 * (double)wmax;
    h = 6.0 + 14.0 * (double)pn->ncols;
    x = bx->r - w - 6.0;
    y = bx->t + 6.0;
    fprintf(f,
            "<g class=\"legend\">\n<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
            "fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#999\"/>\n",
            x, y, w, h);
    for (i = 0; i < pn->ncols; i++) {
        const char *name = p->names[pn->cols[i]];
        size_t base;
        char *b;
        double yy = y + 12.0 + 14.0 * (double)i;
        vtplot_unit(name, &base);
        fprintf(f,
                "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" "
                "stroke-width=\"2\"/><text x=\"%.2f\" y=\"%.2f\">",
                x + 5.0, yy - 4.0, x + 25.0, yy - 4.0, palette[i % 10], x + 30.0, yy);
        b = malloc(base + 1);
        if (b == NULL)
            app_die_nomem();
        memcpy(b, name, base);
        b[base] = '\0';
        put_text(f, b);
        free(b);
        fputs("</text>\n", f);
    }
    fputs("</g>\n", f);
}

/* a frequency unit: the columns of iemd --hilbert's _freq_ */
static int
is_frequency(const char *name)
{
    size_t base;
    const char *u = vtplot_unit(name, &base);
    return strcmp(u, "1_m") == 0 || strcmp(u, "Hz") == 0;
}

static void
lines_panel(FILE *f, struct box *bx, const struct plot *p, const struct panel *pn, struct rows rw,
            int xlabels, const char *axis_label, size_t k)
{
    double lo = HUGE_VAL, hi = -HUGE_VAL, ystep, xstep;
    size_t i, j, clip = 0;
    char label[512];
    for (j = 0; j < pn->ncols; j++) {
        const double *v = p->data[pn->cols[j]];
        for (i = rw.lo; i < rw.hi; i++) {
            if (v[i] < lo)
                lo = v[i];
            if (v[i] > hi)
                hi = v[i];
        }
    }
    if (p->have_fmax && is_frequency(p->names[pn->cols[0]])) {
        /* --fmax: frequencies from 0 to fmax, the rest clipped */
        lo = 0.0;
        hi = p->fmax;
        ystep = nice_step(hi, (bx->b - bx->t) / 32.0);
        clip = k;
        fprintf(f,
                "<clipPath id=\"clip-%zu\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" "
                "height=\"%.2f\"/></clipPath>\n",
                k, bx->l, bx->t, bx->r - bx->l, bx->b - bx->t);
    } else {
        nice_range(&lo, &hi, (bx->b - bx->t) / 32.0, &ystep);
    }
    bx->y0 = lo;
    bx->y1 = hi;
    xstep = nice_step(bx->x1 - bx->x0, (bx->r - bx->l) / 70.0);
    axes(f, bx, xstep, ystep, 1);
    for (j = 0; j < pn->ncols; j++)
        series(f, bx, p->axis, p->data[pn->cols[j]], rw, palette[j % 10], clip);
    frame(f, bx);
    if (pn->ncols == 1) {
        vtplot_label(label, sizeof label, p->names[pn->cols[0]]);
    } else {
        size_t base;
        char u[128];
        vtplot_unit_text(u, sizeof u, vtplot_unit(p->names[pn->cols[0]], &base));
        snprintf(label, sizeof label, u[0] != '\0' ? "(%s)" : "%s", u);
    }
    ylabel(f, bx, label);
    if (xlabels)
        xlabel(f, bx, axis_label);
    if (pn->ncols > 1)
        legend(f, bx, p, pn);
}

/* viridis, 9 stops, linear interpolation */
static void
colour(double t, char out[8])
{
    static const unsigned char stops[9][3] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},
                                              {44, 114, 142}, {33, 145, 140}, {40, 174, 128},
                                              {94, 201, 98},  {173, 220, 48}, {253, 231, 37}};
    double s;
    int k, c;
    unsigned rgb[3];
    if (!(t > 0.0))
        t = 0.0;
    if (t > 1.0)
        t = 1.0;
    s = t * 8.0;
    k = (int)floor(s);
    if (k > 7)
        k = 7;
    s -= k;
    for (c = 0; c < 3; c++)
        rgb[c] = (unsigned)lround(stops[k][c] + s * (stops[k + 1][c] - stops[k][c]));
    snprintf(out, 8, "#%02x%02x%02x", rgb[0] & 0xff, rgb[1] & 0xff, rgb[2] & 0xff);
}

#define NLEVELS 64

/* the colour level of a cell value, -1 for an empty cell */
static int
level(double g, double vmax)
{
    int k;
    if (!(g > 0.0))
        return -1;
    k = (int)floor(g / vmax * NLEVELS);
    return k >= NLEVELS ? NLEVELS - 1 : k;
}

static int
cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y ? 1 : 0;
}

static int
spectrum_panel(FILE *f, struct box *bx, const struct plot *p, const struct panel *pn,
               struct rows rw, int xlabels, const char *axis_label)
{
    size_t nf = p->bins, nx = 2 * (size_t)p->bins, i, k, ix, jf;
    double fmax = p->fmax, vmax = 0.0, xstep, fstep, cstep, lo, hi;
    double *grid, *count;
    size_t base;
    char fu[128], au[128], label[256], col[8], t[64];
    long q, q1;
    int lev;

    if (!p->have_fmax) {
        size_t m = 0;
        double *all = malloc((rw.hi - rw.lo) * pn->nk * sizeof *all + 1);
        if (all == NULL)
            app_die_nomem();
        for (k = 0; k < pn->nk; k++)
            for (i = rw.lo; i < rw.hi; i++)
                if (p->data[pn->freq[k]][i] > 0.0)
                    all[m++] = p->data[pn->freq[k]][i];
        if (m == 0) {
            free(all);
            app_diag_at(p->src, p->hdr_line, "--spectrum '%s': no positive frequencies to draw",
                        pn->prefix);
            return EX_DATAERR;
        }
        qsort(all, m, sizeof *all, cmp_double);
        fmax = all[(size_t)floor(0.99 * (double)(m - 1))];
        free(all);
    }
    grid = calloc(nx * nf, sizeof *grid);
    count = calloc(nx, sizeof *count);
    if (grid == NULL || count == NULL) {
        free(grid);
        free(count);
        app_die_nomem();
    }
    for (i = rw.lo; i < rw.hi; i++) {
        double u = (p->axis[i] - bx->x0) / (bx->x1 - bx->x0);
        ix = u >= 1.0 ? nx - 1 : (size_t)floor(u * (double)nx);
        count[ix] += 1.0;
        for (k = 0; k < pn->nk; k++) {
            double fr = p->data[pn->freq[k]][i], a = p->data[pn->amp[k]][i];
            if (!(fr > 0.0) || fr > fmax)
                continue;
            jf = fr >= fmax ? nf - 1 : (size_t)floor(fr / fmax * (double)nf);
            grid[ix * nf + jf] += a;
        }
    }
    for (ix = 0; ix < nx; ix++)
        for (jf = 0; jf < nf; jf++) {
            double *g = &grid[ix * nf + jf];
            if (count[ix] > 0.0)
                *g /= count[ix];
            if (*g > vmax)
                vmax = *g;
        }
    bx->y0 = 0.0;
    bx->y1 = fmax;
    xstep = nice_step(bx->x1 - bx->x0, (bx->r - bx->l) / 70.0);
    fstep = nice_step(fmax, (bx->b - bx->t) / 32.0);
    axes(f, bx, xstep, fstep, 1);
    /* one path per colour level (NLEVELS of them, as in the colour bar);
     * runs of cells of one level in a frequency column are one rectangle */
    fputs("<g class=\"spectrum\" shape-rendering=\"crispEdges\">\n", f);
    for (lev = 0; lev < NLEVELS; lev++) {
        int open = 0;
        for (ix = 0; ix < nx; ix++) {
            double xa = bx->l + (bx->r - bx->l) * (double)ix / (double)nx;
            double xb = bx->l + (bx->r - bx->l) * (double)(ix + 1) / (double)nx;
            for (jf = 0; jf < nf; jf++) {
                size_t j2;
                double ya, yb;
                if (level(grid[ix * nf + jf], vmax) != lev)
                    continue;
                for (j2 = jf + 1; j2 < nf && level(grid[ix * nf + j2], vmax) == lev; j2++)
                    ;
                yb = bx->b - (bx->b - bx->t) * (double)jf / (double)nf;
                ya = bx->b - (bx->b - bx->t) * (double)j2 / (double)nf;
                if (!open) {
                    colour(((double)lev + 0.5) / NLEVELS, col);
                    fprintf(f, "<path fill=\"%s\" d=\"", col);
                    open = 1;
                }
                fprintf(f, "M%.2f %.2fH%.2fV%.2fH%.2fz", xa, ya, xb, yb, xa);
                jf = j2 - 1;
            }
        }
        if (open)
            fputs("\"/>\n", f);
    }
    fputs("</g>\n", f);
    free(grid);
    free(count);
    frame(f, bx);
    vtplot_unit_text(fu, sizeof fu, vtplot_unit(p->names[pn->freq[0]], &base));
    snprintf(label, sizeof label, fu[0] != '\0' ? "frequency (%s)" : "frequency%s", fu);
    ylabel(f, bx, label);
    if (xlabels)
        xlabel(f, bx, axis_label);

    /* the colour bar */
    {
        double cl = bx->r + 12.0, cw = 14.0, ch = bx->b - bx->t;
        int s, nsteps = NLEVELS;
        fputs("<g class=\"colorbar\" shape-rendering=\"crispEdges\">\n", f);
        for (s = 0; s < nsteps; s++) {
            colour(((double)s + 0.5) / nsteps, col);
            fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\"/>\n",
                    cl, bx->b - ch * (s + 1) / nsteps, cw, ch / nsteps, col);
        }
        fprintf(f,
                "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" "
                "stroke=\"#000\"/>\n",
                cl, bx->t, cw, ch);
        lo = 0.0;
        hi = vmax > 0.0 ? vmax : 1.0;
        cstep = nice_step(hi, ch / 32.0);
        q1 = (long)floor(hi / cstep + 1e-9);
        for (q = 0; q <= q1; q++) {
            double v = (double)q * cstep;
            double py = bx->b - (v - lo) / (hi - lo) * ch;
            tick_text(t, sizeof t, v, cstep);
            fprintf(f,
                    "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000\"/>"
                    "<text x=\"%.2f\" y=\"%.2f\">%s</text>\n",
                    cl + cw, py, cl + cw + 3.0, py, cl + cw + 5.0, py + 4.0, t);
        }
        vtplot_unit_text(au, sizeof au, vtplot_unit(p->names[pn->amp[0]], &base));
        snprintf(label, sizeof label, au[0] != '\0' ? "amplitude (%s)" : "amplitude%s", au);
        {
            double x = cl + cw + 58.0, y = (bx->t + bx->b) / 2.0;
            fprintf(f,
                    "<text class=\"cbarlabel\" x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" "
                    "transform=\"rotate(-90 %.2f %.2f)\">",
                    x, y, x, y);
            put_text(f, label);
            fputs("</text>\n", f);
        }
        fputs("</g>\n", f);
    }
    return 0;
}

/* ---------------------------------------------------------------------- */
/* the document */

static char *
fmt_num(char buf[32], double v)
{
    snprintf(buf, 32, "%.10g", v);
    return buf;
}

int
vtplot_draw(FILE *f, const struct plot *p)
{
    unsigned ncolumns = p->columns;
    size_t rows, s, npanel = 0, last[2] = {0, 0};
    double x0, x1, title_h = p->title != NULL ? TITLE_H : 0.0, height, cell_h, colw;
    int cbar[2] = {0, 0};
    struct rows rw;
    char axis_label[512];
    int rc;

    if (ncolumns == 2 && p->nslots < 2)
        ncolumns = 1;
    rows = (p->nslots + ncolumns - 1) / ncolumns;

    /* the axis range and the rows inside it */
    x0 = p->have_xmin ? p->xmin : p->axis[0];
    x1 = p->have_xmax ? p->xmax : p->axis[p->n - 1];
    for (rw.lo = 0; rw.lo < p->n && p->axis[rw.lo] < x0; rw.lo++)
        ;
    for (rw.hi = rw.lo; rw.hi < p->n && p->axis[rw.hi] <= x1; rw.hi++)
        ;
    if (rw.hi == rw.lo || !(x0 <= x1)) {
        char a[32], b[32];
        if (p->have_xmin && p->have_xmax)
            app_diag("%s: no rows with '%s' in [%s, %s]", p->src, p->names[p->axis_idx],
                     fmt_num(a, x0), fmt_num(b, x1));
        else
            app_diag("%s: no rows with '%s' %s %s", p->src, p->names[p->axis_idx],
                     p->have_xmin ? ">=" : "<=", fmt_num(a, p->have_xmin ? x0 : x1));
        return EX_DATAERR;
    }
    if (!(x1 > x0)) {
        double d = x0 != 0.0 ? fabs(x0) * 0.1 : 1.0;
        x0 -= d;
        x1 += d;
    }
    vtplot_label(axis_label, sizeof axis_label, p->names[p->axis_idx]);

    for (s = 0; s < p->nslots; s++) {
        unsigned c = (unsigned)(s / rows);
        if (p->panels[s].kind == PANEL_SPECTRUM)
            cbar[c] = 1;
        if (p->panels[s].kind != PANEL_GAP)
            last[c] = s;
    }
    if (p->height != 0) {
        height = p->height;
        cell_h = (height - title_h - TOP_PAD - XLABEL_H) / (double)rows;
        if (cell_h < 60.0) {
            app_usage_msg("--height: %u px is too small for %zu panel row%s (at least %.0f)",
                          p->height, rows, rows == 1 ? "" : "s",
                          ceil(title_h + TOP_PAD + XLABEL_H + 60.0 * (double)rows));
            return EX_USAGE;
        }
    } else {
        cell_h = ROW_H;
        height = title_h + TOP_PAD + XLABEL_H + ROW_H * (double)rows;
    }
    colw = (double)p->width / ncolumns;

    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n");
    fprintf(f,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%u\" "
            "height=\"%.0f\" viewBox=\"0 0 %u %.0f\" font-family=\"sans-serif\" "
            "font-size=\"11\">\n",
            p->width, height, p->width, height);
    if (p->title != NULL) {
        fputs("<title>", f);
        put_text(f, p->title);
        fputs("</title>\n", f);
    }
    fprintf(f, "<rect width=\"%u\" height=\"%.0f\" fill=\"#fff\"/>\n", p->width, height);
    if (p->title != NULL) {
        fprintf(f,
                "<text class=\"title\" x=\"%.2f\" y=\"20\" text-anchor=\"middle\" "
                "font-size=\"15\">",
                p->width / 2.0);
        put_text(f, p->title);
        fputs("</text>\n", f);
    }
    for (s = 0; s < p->nslots; s++) {
        const struct panel *pn = &p->panels[s];
        unsigned c = (unsigned)(s / rows);
        size_t r = s % rows;
        struct box bx;
        double top = title_h + TOP_PAD + cell_h * (double)r;
        if (pn->kind == PANEL_GAP)
            continue;
        npanel++;
        bx.l = colw * c + LEFT_M;
        bx.r = colw * (c + 1) - RIGHT_M - (cbar[c] ? CBAR_M : 0.0);
        bx.t = top + PANEL_TOP;
        bx.b = top + cell_h - PANEL_BOTTOM;
        bx.x0 = x0;
        bx.x1 = x1;
        fprintf(f, "<g class=\"panel\" id=\"panel-%zu\">\n", npanel);
        if (pn->kind == PANEL_SPECTRUM) {
            rc = spectrum_panel(f, &bx, p, pn, rw, s == last[c], axis_label);
            if (rc != 0)
                return rc;
        } else {
            lines_panel(f, &bx, p, pn, rw, s == last[c], axis_label, npanel);
        }
        fputs("</g>\n", f);
    }
    fputs("</svg>\n", f);
    return 0;
}
