/*
 * vtplot -- shared declarations of the program's two parts: vtplot.c
 * (options, input, output file) and draw.c (layout and SVG).
 */
#ifndef VTPLOT_H
#define VTPLOT_H

#include <stddef.h>
#include <stdio.h>

enum { PANEL_LINES = 0, PANEL_SPECTRUM = 1, PANEL_GAP = 2 };

struct panel {
    int kind;
    size_t *cols; /* LINES: header indices of the series */
    size_t ncols;
    /* SPECTRUM: per IMF K, the amplitude and frequency columns */
    const char *prefix;
    size_t *amp, *freq;
    size_t nk;
};

/* what draw.c needs from the input */
struct plot {
    size_t n;                  /* rows */
    const double *axis;        /* n axis values, strictly increasing */
    const double *const *data; /* per header column: n values, or NULL */
    char *const *names;        /* header names */
    size_t axis_idx;
    const struct panel *panels; /* slots in layout order (gaps included) */
    size_t nslots;
    unsigned columns;       /* 1 or 2 */
    const char *title;      /* NULL: none */
    unsigned width, height; /* px; height 0: automatic */
    int have_xmin, have_xmax;
    double xmin, xmax;
    int have_fmax;
    double fmax;
    unsigned bins;
    const char *src; /* input name for messages */
    unsigned long hdr_line;
};

/* Write the SVG document of p to f.  On a data problem (e.g. no rows in the
 * --xmin/--xmax range) prints the diagnostic and returns the exit status;
 * 0 on success.  Write errors are the caller's (ferror). */
int vtplot_draw(FILE *f, const struct plot *p);

/* "a_w1 (m/s²)" style label of a column name into buf (UTF-8). */
void vtplot_label(char *buf, size_t cap, const char *name);
/* The unit suffix of a column name without its '_' ("m_s2"; "" when none),
 * the vtc-csv(5) vocabulary plus "km_h"; *baselen: length of the rest. */
const char *vtplot_unit(const char *name, size_t *baselen);
/* Display text of a unit suffix ("m_s2" -> "m/s²") into buf. */
void vtplot_unit_text(char *buf, size_t cap, const char *unit);

#endif /* VTPLOT_H */
