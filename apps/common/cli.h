/*
 * cli -- small helpers shared by the vtc programs: program name, one-line
 * diagnostics, usage errors, strict number parsing of option values and the
 * end-of-output checks of style.md B10.  Not installed; not a library API.
 */
#ifndef VTC_CLI_H
#define VTC_CLI_H

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>

#include "exitcodes.h"

#if defined(__GNUC__) || defined(__clang__)
#define VTC_NORETURN __attribute__((noreturn))
#define VTC_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define VTC_NORETURN
#define VTC_PRINTF(f, a)
#endif

/** Set the program name used by every diagnostic (e.g. "iemd") and the
 *  one-line usage synopsis printed by vtc_usage_error(). */
void vtc_cli_init(const char *prog, const char *usage_line);
const char *vtc_cli_prog(void);

/** "prog: message\n" on stderr. */
void vtc_diag(const char *fmt, ...) VTC_PRINTF(1, 2);
/** "prog: file:line: message\n" on stderr (line 0: "prog: file: message"). */
void vtc_diag_at(const char *file, unsigned long line, const char *fmt, ...) VTC_PRINTF(3, 4);

/** Print "prog: message", the usage line and "Try 'prog --help'." to stderr. */
void vtc_usage_msg(const char *fmt, ...) VTC_PRINTF(1, 2);
void vtc_usage_vmsg(const char *fmt, va_list ap) VTC_PRINTF(1, 0);

/** Register the function vtc_die() runs before exit (free memory, remove
 *  temporary files).  NULL: none. */
void vtc_cli_atexit(void (*cleanup)(void));
/** Run the registered cleanup, then exit(code). */
VTC_NORETURN void vtc_die(int code);
/** "prog: out of memory" on stderr, then vtc_die(EX_OSERR). */
VTC_NORETURN void vtc_die_nomem(void);
/** A usage error (vtc_usage_vmsg()), then vtc_die(EX_USAGE). */
VTC_NORETURN void vtc_die_usage(const char *fmt, ...) VTC_PRINTF(1, 2);

struct vtc_csv;
/** A CSV reader error (csv.h status rc) as every program reports it: out of
 *  memory (exit 71); "prog: FILE:LINE: read error: ..." (74); the reader's
 *  message at its line (65). */
VTC_NORETURN void vtc_die_csv(const struct vtc_csv *c, int rc);
/** Field idx of the current row of c as the value t of an axis that must
 *  increase strictly: n values read so far, the last one prev.  VTC_CSV_OK,
 *  or a csv.h error status with the reader's message set ("axis 'NAME' is
 *  not strictly increasing: T after PREV"), for vtc_die_csv(). */
int vtc_csv_axis(struct vtc_csv *c, size_t idx, size_t n, double prev, double *t);
/** getopt_long() returned ':' (missing argument) or '?' (unknown option, or
 *  an argument given to an option that takes none): the usage error. */
VTC_NORETURN void vtc_die_getopt(int ch, char *const argv[]);

/** Strict unsigned integer: decimal digits only, whole string, lo..hi.
 *  0 on success, -1 otherwise. */
int vtc_parse_u32(const char *s, uint32_t lo, uint32_t hi, uint32_t *out);
/** Strict finite decimal number (vtc-csv(5) number syntax).  0 or -1. */
int vtc_parse_real(const char *s, double *out);

/** Shortest "%.Ng" text (N = 1..17) of v that reads back as v exactly;
 *  buf must hold 32 bytes.  Returns buf.  For diagnostics and listings. */
char *vtc_fmt_real(char *buf, double v);

#endif /* VTC_CLI_H */
