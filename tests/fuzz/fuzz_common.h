/*
 * fuzz_common -- what the fuzz targets share: the die hook (app_die() of
 * the programs ends in a longjmp back into the target instead of exit),
 * the program's diagnostics kept out of the fuzzer's output, a private
 * temporary file for the readers that take a path, and a finding
 * (fuzz_fail: a message and abort(), which libFuzzer and the driver both
 * report).
 */
#ifndef FUZZ_COMMON_H
#define FUZZ_COMMON_H

#include <setjmp.h>
#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/** The jump buffer app_die() returns to (NULL: exit as the programs do). */
extern jmp_buf *fuzz_die_jmp;
/** Once per process: install the hook (app_cli_atexit) and quiet stderr
 *  unless VTC_FUZZ_VERBOSE is set. */
void fuzz_setup(const char *prog);
/** Drop what the programs wrote to stderr for this input. */
void fuzz_quiet_end(void);
/** A private file holding data[size]; its path (static storage). */
const char *fuzz_tmpfile(const uint8_t *data, size_t size);
/** A finding: message on stderr, then abort(). */
void fuzz_fail(const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 1, 2), noreturn))
#endif
    ;
/** data[size] as a NUL-terminated string (valid until the next call;
 *  an embedded NUL ends the string, as it would in argv). */
char *fuzz_cstr(const uint8_t *data, size_t size);

#endif /* FUZZ_COMMON_H */
