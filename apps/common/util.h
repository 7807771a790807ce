/*
 * util -- small helpers every program needs once: aligned allocation,
 * growth of arrays, the shortest round-trip %g text of a number, strict
 * decimal parsers and opening the input.  Allocation and input failures
 * end the program through cli.h (71, 66).  Not installed; not a library
 * API.
 */
#ifndef APP_UTIL_H
#define APP_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/** bytes aligned to align (raised to sizeof(void *) when smaller), to be
 *  released with free(); NULL when bytes is 0 or memory is short. */
void *app_alloc_aligned(size_t bytes, size_t align);

/** Room for element n of p (elements of size sz, capacity *cap, doubled
 *  from 4); exits 71 when out of memory. */
void *app_grow(void *p, size_t *cap, size_t n, size_t sz);
/** realloc(p, n * sz) (n = 0 counts as 1); exits 71 when out of memory
 *  or when n * sz overflows. */
void *app_xrealloc(void *p, size_t n, size_t sz);
/** calloc(n, sz) (n = 0 counts as 1); exits 71 when out of memory. */
void *app_xcalloc(size_t n, size_t sz);

/** Shortest "%.Ng" text (N = min_digits..17) of v that reads back as v
 *  exactly; buf must hold 32 bytes.  Returns buf. */
char *app_fmt_g(char *buf, double v, int min_digits);
/** app_fmt_g(buf, v, 1): for diagnostics and listings. */
char *app_fmt_real(char *buf, double v);

/** Strict unsigned integer: decimal digits only, whole string, lo..hi.
 *  0 on success, -1 otherwise. */
int app_parse_u32(const char *s, uint32_t lo, uint32_t hi, uint32_t *out);
/** Strict unsigned 64-bit integer: decimal digits only, whole string.
 *  0 or -1. */
int app_parse_u64(const char *s, uint64_t *out);
/** Strict finite decimal number (vtc-csv(5) number syntax).  0 or -1. */
int app_parse_real(const char *s, double *out);

/** Open path for reading; NULL or "-" is the standard input when
 *  dash_is_stdin (else "-" is a file name).  *name (may be NULL) is set to
 *  the name for messages ("<stdin>" or path).  A file that cannot be
 *  opened, or a directory, is "prog: PATH: cannot open: ..." and exit 66. */
FILE *app_open_input(const char *path, int dash_is_stdin, const char **name);

/** Close *fp unless it is NULL or the standard input; *fp = NULL. */
void app_close_input(FILE **fp);

#endif /* APP_UTIL_H */
