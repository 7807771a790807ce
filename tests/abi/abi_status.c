/*
 * abi/status: the status codes declared in emd.h (enum emd_status, parsed by
 * CMake into emd_status_list.h) and the texts of emd_strerror() agree both
 * ways: every declared code has its own text, and no undeclared code has one.
 * abi/version: the run-time version equals the compile-time one.
 * docs/conventions.md §5, §9.
 */
#include "emd/emd.h"
#include "emd_status_list.h" /* generated: EMD_STATUS_LIST(X) */

#include <stdio.h>
#include <string.h>

struct code {
    const char *name;
    int value;
};

#define X(name) {#name, name},
/* The sentinel keeps the array valid C even if the parse found nothing. */
static const struct code codes[] = {EMD_STATUS_LIST(X){NULL, 0}};
#undef X
#define N_CODES (sizeof codes / sizeof codes[0] - 1)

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
    const size_t n = N_CODES;
    const char *unknown = emd_strerror(-10000);
    int fails = 0;
    size_t i, j;
    int v;

    if (n < 2) {
        printf("FAIL: parsed only %zu values of enum emd_status from emd.h\n", n);
        return 1;
    }
    if (unknown == NULL || strcmp(unknown, "unknown status") != 0) {
        printf("FAIL: emd_strerror(-10000) = \"%s\", expected \"unknown status\"\n",
               unknown ? unknown : "(null)");
        fails++;
        unknown = "unknown status";
    }
    for (i = 0; i < n; i++) {
        const char *s = emd_strerror(codes[i].value);
        int is_error = strncmp(codes[i].name, "EMD_E", 5) == 0;

        if (s == NULL || s[0] == '\0' || strcmp(s, unknown) == 0) {
            printf("FAIL: %s (%d) has no text of its own: \"%s\"\n", codes[i].name, codes[i].value,
                   s ? s : "(null)");
            fails++;
            continue;
        }
        if (is_error != (codes[i].value < 0)) {
            printf("FAIL: %s = %d: errors (EMD_E*) must be < 0, the rest >= 0\n", codes[i].name,
                   codes[i].value);
            fails++;
        }
        for (j = 0; j < i; j++) {
            if (codes[j].value == codes[i].value) {
                printf("FAIL: %s and %s share the value %d\n", codes[j].name, codes[i].name,
                       codes[i].value);
                fails++;
            } else if (emd_strerror(codes[j].value) != NULL &&
                       strcmp(emd_strerror(codes[j].value), s) == 0) {
                printf("FAIL: %s and %s share the text \"%s\"\n", codes[j].name, codes[i].name, s);
                fails++;
            }
        }
        printf("  %-16s %3d  %s\n", codes[i].name, codes[i].value, s);
    }
    if (!is_declared(0) || strcmp(emd_strerror(0), unknown) == 0) {
        printf("FAIL: status 0 (EMD_OK) is not declared or has no text\n");
        fails++;
    }
    for (v = -512; v <= 512; v++) {
        const char *s = emd_strerror(v);

        if (!is_declared(v) && (s == NULL || strcmp(s, unknown) != 0)) {
            printf("FAIL: emd_strerror(%d) = \"%s\" but emd.h declares no such status\n", v,
                   s ? s : "(null)");
            fails++;
        }
    }
    if (fails == 0)
        printf("OK: %zu status codes of emd.h match emd_strerror()\n", n);
    return fails != 0;
}

static int
check_version(void)
{
    const char *s = emd_version_string();

    if (emd_version_number() != EMD_VERSION_NUMBER) {
        printf("FAIL: emd_version_number() = %u, EMD_VERSION_NUMBER = %u\n",
               (unsigned)emd_version_number(), (unsigned)EMD_VERSION_NUMBER);
        return 1;
    }
    if (s == NULL || strcmp(s, EMD_VERSION_STRING) != 0) {
        printf("FAIL: emd_version_string() = \"%s\", EMD_VERSION_STRING = \"%s\"\n",
               s ? s : "(null)", EMD_VERSION_STRING);
        return 1;
    }
    if (EMD_VERSION_NUMBER !=
        EMD_VERSION_MAJOR * 10000 + EMD_VERSION_MINOR * 100 + EMD_VERSION_PATCH) {
        printf("FAIL: EMD_VERSION_NUMBER is not MAJOR*10000+MINOR*100+PATCH\n");
        return 1;
    }
    printf("OK: libemd %s (%u)\n", s, (unsigned)emd_version_number());
    return 0;
}

int
main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "status") == 0)
        return check_status();
    if (argc == 2 && strcmp(argv[1], "version") == 0)
        return check_version();
    fprintf(stderr, "usage: abi_status status|version\n");
    return 2;
}
