/* libvtc: the differences between SUNDIALS 6.x (Debian 12: 6.4) and 7.x,
 * for integ_sundials.c only (docs/conventions.md §8). */
#ifndef VTC_SUN_COMPAT_H
#define VTC_SUN_COMPAT_H

#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>

#if SUNDIALS_VERSION_MAJOR >= 7
/* 7.x: an MPI-style communicator argument; error handlers are pushed on the
 * context (the *SetErrHandlerFn calls are gone) */
static inline int
vtci_sun_context_create(SUNContext *ctx)
{
    int f = SUNContext_Create(SUN_COMM_NULL, ctx);
    if (f == 0)
        SUNContext_ClearErrHandlers(*ctx);
    return f;
}
#define VTC_SUN_HAVE_ERRHANDLERFN 0
#else
static inline int
vtci_sun_context_create(SUNContext *ctx)
{
    return SUNContext_Create(NULL, ctx);
}
#define VTC_SUN_HAVE_ERRHANDLERFN 1
#endif

#endif
