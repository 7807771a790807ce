/* Test-only: the main() of every Check suite. */
#ifndef VTC_TRUN_H
#define VTC_TRUN_H

#include <check.h>
#include <stdlib.h>

/* Run the suite (CK_FORK from the environment, fork by default) and map the
 * result to the exit status CTest reads. */
static inline int
ts_run_suite(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

#endif
