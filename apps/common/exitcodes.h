/*
 * Exit statuses of the vtc programs (docs/conventions.md §10): 0, 1 and a documented
 * subset of sysexits(3).  <sysexits.h> is used when the system has it; the
 * values below are the BSD ones and never change.
 */
#ifndef APP_EXITCODES_H
#define APP_EXITCODES_H

#ifdef VTC_HAVE_SYSEXITS_H /* set by apps/CMakeLists.txt (check_include_file) */
#include <sysexits.h>
#endif

/** The computation failed on valid input (e.g. EMD_EMAXSIFT with --strict). */
#define EX_FAIL 1

#ifndef EX_OK
#define EX_OK 0
#endif
#ifndef EX_USAGE
#define EX_USAGE 64
#endif
#ifndef EX_DATAERR
#define EX_DATAERR 65
#endif
#ifndef EX_NOINPUT
#define EX_NOINPUT 66
#endif
#ifndef EX_SOFTWARE
#define EX_SOFTWARE 70
#endif
#ifndef EX_OSERR
#define EX_OSERR 71
#endif
#ifndef EX_CANTCREAT
#define EX_CANTCREAT 73
#endif
#ifndef EX_IOERR
#define EX_IOERR 74
#endif

#endif /* APP_EXITCODES_H */
