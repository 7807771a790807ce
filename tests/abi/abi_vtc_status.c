/*
 * abi/vtc/status: the status codes that vtc.h declares literally (enum
 * vtc_status, parsed by CMake into vtc_status_list.h) and the X-macro table
 * lib/vtc/errors.def that the library is built from agree: the same names
 * with the same values, and vtc_strerror() returns the table's text for each
 * code and "unknown status" for every undeclared one.  Errors (VTC_E*) are
 * negative, the rest >= 0, and no two codes share a value or a text.
 * abi/vtc/version: the run-time version equals the compile-time one.
 * docs/conventions.md §5, §9.
 */
#include "vtc/vtc.h"
#include "vtc_status_list.h" /* generated: VTC_STATUS_LIST(X) */

#include <stdio.h>
#include <string.h>

struct code {
    const char *name;
    int value;
};

struct def {
    const char *name;
    int value;
    const char *text;
};

#define X(name) {#name, name},
/* The sentinels keep the arrays valid C even if a parse found nothing. */
static const struct code codes[] = {VTC_STATUS_LIST(X){NULL, 0}};
#undef X
#define N_CODES (sizeof codes / sizeof codes[0] - 1)

/* The literal values of errors.def, not the enum constants of the header. */
#define VTC_STATUS(name, value, text) {#name, value, text},
static const struct def defs[] = {
#include "errors.def"
    {NULL, 0, NULL}};
#undef VTC_STATUS
#define N_DEFS (sizeof defs / sizeof defs[0] - 1)

static const struct code *
header_code(const char *name)
{
    size_t i;

    for (i = 0; i < N_CODES; i++)
        if (strcmp(codes[i].name, name) == 0)
            return &codes[i];
    return NULL;
}

static const struct def *
def_entry(const char *name)
{
    size_t i;

    for (i = 0; i < N_DEFS; i++)
        if (strcmp(defs[i].name, name) == 0)
            return &defs[i];
    return NULL;
}

static int
is_declared(int v)
{
    size_t i;

    for (i = 0; i < N_CODES; i++)
        if (codes[i].value == v)
            return 1;
    return 0;
}

static int
check_status(void)
{
    const char *unknown = vtc_strerror(-10000);
    int fails = 0;
    size_t i, j;
    int v;

    if (N_CODES < 2 || N_DEFS < 2) {
        printf("FAIL: parsed %zu values of enum vtc_status from vtc.h and %zu entries of "
               "errors.def\n",
               (size_t)N_CODES, (size_t)N_DEFS);
        return 1;
    }
    if (unknown == NULL || strcmp(unknown, "unknown status") != 0) {
        printf("FAIL: vtc_strerror(-10000) = \"%s\", expected \"unknown status\"\n",
               unknown ? unknown : "(null)");
        fails++;
        unknown = "unknown status";
    }
    /* errors.def -> vtc.h */
    for (i = 0; i < N_DEFS; i++) {
        const struct code *c = header_code(defs[i].name);
        const char *s = vtc_strerror(defs[i].value);

        if (c == NULL) {
            printf("FAIL: %s = %d is in errors.def but not in enum vtc_status of vtc.h\n",
                   defs[i].name, defs[i].value);
            fails++;
        } else if (c->value != defs[i].value) {
            printf("FAIL: %s is %d in vtc.h but %d in errors.def\n", defs[i].name, c->value,
                   defs[i].value);
            fails++;
        }
        if (s == NULL || strcmp(s, defs[i].text) != 0) {
            printf("FAIL: vtc_strerror(%s = %d) = \"%s\", errors.def says \"%s\"\n", defs[i].name,
                   defs[i].value, s ? s : "(null)", defs[i].text);
            fails++;
        }
        if ((strncmp(defs[i].name, "VTC_E", 5) == 0) != (defs[i].value < 0)) {
            printf("FAIL: %s = %d: errors (VTC_E*) must be < 0, the rest >= 0\n", defs[i].name,
                   defs[i].value);
            fails++;
        }
        for (j = 0; j < i; j++) {
            if (defs[j].value == defs[i].value) {
                printf("FAIL: %s and %s share the value %d\n", defs[j].name, defs[i].name,
                       defs[i].value);
                fails++;
            }
            if (strcmp(defs[j].text, defs[i].text) == 0) {
                printf("FAIL: %s and %s share the text \"%s\"\n", defs[j].name, defs[i].name,
                       defs[i].text);
                fails++;
            }
            if (strcmp(defs[j].name, defs[i].name) == 0) {
                printf("FAIL: %s is listed twice in errors.def\n", defs[i].name);
                fails++;
            }
        }
        printf("  %-16s %3d  %s\n", defs[i].name, defs[i].value, defs[i].text);
    }
    /* vtc.h -> errors.def */
    for (i = 0; i < N_CODES; i++)
        if (def_entry(codes[i].name) == NULL) {
            printf("FAIL: %s = %d is in enum vtc_status of vtc.h but not in errors.def\n",
                   codes[i].name, codes[i].value);
            fails++;
        }
    if (!is_declared(0) || strcmp(vtc_strerror(0), unknown) == 0) {
        printf("FAIL: status 0 (VTC_OK) is not declared or has no text\n");
        fails++;
    }
    for (v = -512; v <= 512; v++) {
        const char *s = vtc_strerror(v);

        if (!is_declared(v) && (s == NULL || strcmp(s, unknown) != 0)) {
            printf("FAIL: vtc_strerror(%d) = \"%s\" but vtc.h declares no such status\n", v,
                   s ? s : "(null)");
            fails++;
        }
    }
    if (fails == 0)
        printf("OK: the %zu status codes of vtc.h match errors.def and vtc_strerror()\n",
               (size_t)N_CODES);
    return fails != 0;
}

static int
check_version(void)
{
    const char *s = vtc_version_string();

    if (vtc_version_number() != VTC_VERSION_NUMBER) {
        printf("FAIL: vtc_version_number() = %u, VTC_VERSION_NUMBER = %u\n",
               (unsigned)vtc_version_number(), (unsigned)VTC_VERSION_NUMBER);
        return 1;
    }
    if (s == NULL || strcmp(s, VTC_VERSION_STRING) != 0) {
        printf("FAIL: vtc_version_string() = \"%s\", VTC_VERSION_STRING = \"%s\"\n",
               s ? s : "(null)", VTC_VERSION_STRING);
        return 1;
    }
    if (VTC_VERSION_NUMBER !=
        VTC_VERSION_MAJOR * 10000 + VTC_VERSION_MINOR * 100 + VTC_VERSION_PATCH) {
        printf("FAIL: VTC_VERSION_NUMBER is not MAJOR*10000+MINOR*100+PATCH\n");
        return 1;
    }
    printf("OK: libvtc %s (%u)\n", s, (unsigned)vtc_version_number());
    return 0;
}

int
main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "status") == 0)
        return check_status();
    if (argc == 2 && strcmp(argv[1], "version") == 0)
        return check_version();
    fprintf(stderr, "usage: abi_vtc_status status|version\n");
    return 2;
}
