/*
 * csv -- reader and writer for the vtc CSV dialect, vtc-csv(5):
 * comma separated, one header row (quoting accepted in the header only),
 * '\n' or "\r\n" line ends, '#' comment lines before the header, C locale
 * numbers parsed with strtod and a full-field check; nan, inf and empty
 * fields are rejected.
 *
 * The reader keeps one line in memory; rows are split in place.  Only the
 * fields a program asks for are parsed as numbers, but every row must have
 * as many fields as the header.
 */
#ifndef VTC_CSV_H
#define VTC_CSV_H

#include <stddef.h>
#include <stdio.h>

/** Reader statuses. */
enum {
    VTC_CSV_OK = 0,
    VTC_CSV_EOF = 1,     /* no more rows */
    VTC_CSV_EDATA = -1,  /* malformed input: msg/err_line describe it */
    VTC_CSV_EIO = -2,    /* read error: sys_errno is set */
    VTC_CSV_ENOMEM = -3  /* out of memory */
};

/** Number parser statuses. */
enum {
    VTC_NUM_OK = 0,
    VTC_NUM_EMPTY = 1,     /* empty field */
    VTC_NUM_BAD = 2,       /* not a decimal number */
    VTC_NUM_NONFINITE = 3, /* nan, inf, infinity */
    VTC_NUM_RANGE = 4      /* overflows a double */
};

typedef struct vtc_csv {
    FILE *fp;
    const char *name;       /* for messages: the path, or "<stdin>" */
    unsigned long line;     /* 1-based number of the line last read */
    unsigned long hdr_line; /* line of the header */
    size_t nfields;         /* columns in the header */
    char **names;           /* header names (unquoted), owned */
    char **fields;          /* current row: pointers into buf */
    char *buf;              /* getline() buffer */
    size_t cap;
    int sys_errno;          /* VTC_CSV_EIO: errno of the failed read */
    unsigned long err_line; /* VTC_CSV_EDATA: line of the problem */
    char msg[320];          /* VTC_CSV_EDATA: what went wrong */
} vtc_csv;

/** Attach a reader to an open stream (not closed by vtc_csv_free). */
void vtc_csv_init(vtc_csv *c, FILE *fp, const char *name);
/** Release everything the reader allocated. */
void vtc_csv_free(vtc_csv *c);

/** Skip comment lines and read the header.  VTC_CSV_OK, VTC_CSV_EDATA
 *  (including empty input), VTC_CSV_EIO, VTC_CSV_ENOMEM. */
int vtc_csv_read_header(vtc_csv *c);
/** Read the next row into c->fields.  VTC_CSV_OK, VTC_CSV_EOF,
 *  VTC_CSV_EDATA (wrong field count, empty line, NUL byte), VTC_CSV_EIO,
 *  VTC_CSV_ENOMEM. */
int vtc_csv_read_row(vtc_csv *c);

/** Resolve a column given by name or by 1-based index ("3") to a 0-based
 *  index.  VTC_CSV_OK or VTC_CSV_EDATA (no such column, ambiguous name). */
int vtc_csv_find_column(vtc_csv *c, const char *spec, size_t *idx);

/** Parse field col of the current row as a finite number.  VTC_CSV_OK or
 *  VTC_CSV_EDATA with a message naming the column and the field. */
int vtc_csv_number(vtc_csv *c, size_t col, double *v);

/** Set an VTC_CSV_EDATA message at line (0: the current line).  Returns
 *  VTC_CSV_EDATA. */
int vtc_csv_fail(vtc_csv *c, unsigned long line, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/** Strict number syntax: optional sign, digits with an optional '.', an
 *  optional exponent; nothing else (no blanks, no hex).  VTC_NUM_*. */
int vtc_csv_parse_number(const char *s, double *v);

/* ---- writer: the caller checks ferror()/fclose() at the end ---- */

/** Write a field separator unless first, then a name or text field as is
 *  (the caller guarantees it needs no quoting).  Returns EOF on error. */
int vtc_csv_put_text(FILE *f, const char *s, int first);
/** Write a number with %.17g (digits 17) or %.9g (digits 9).  The caller
 *  guarantees it is finite.  Returns EOF on error. */
int vtc_csv_put_number(FILE *f, double v, int digits, int first);
/** End the row with '\n'.  Returns EOF on error. */
int vtc_csv_end_row(FILE *f);

#endif /* VTC_CSV_H */
