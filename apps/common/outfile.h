/*
 * outfile -- the output stream of the programs (style.md B10): standard
 * output, or `-o FILE` written to a temporary file in FILE's directory and
 * renamed over FILE only when the program finishes well, so a failed run
 * never leaves a truncated file.  A symbolic link is followed (the file it
 * names is replaced); a device or FIFO is written directly.  SIGHUP, SIGINT
 * and SIGTERM remove the temporary file.  One output per program.  Not
 * installed; not a library API.
 */
#ifndef APP_OUTFILE_H
#define APP_OUTFILE_H

#include <stdio.h>

#include "cli.h"

/** Open the output: NULL = standard output.  Exits 73 when FILE cannot be
 *  created (one line naming it). */
void app_out_open(const char *path);

/** The output stream (NULL before app_out_open and after app_out_finish). */
FILE *app_out(void);

/** A write failed: EPIPE on standard output is a quiet success (exit 0),
 *  anything else "prog: FILE: write error: ..." and exit 74. */
APP_NORETURN void app_out_write_failed(void);

/** Flush and close the output and rename the temporary file into place;
 *  exits 74 or 73 on failure. */
void app_out_finish(void);

/** Close the output without renaming and remove the temporary file (for
 *  the program's cleanup on an error path).  Safe to call at any time. */
void app_out_cleanup(void);

#endif /* APP_OUTFILE_H */
