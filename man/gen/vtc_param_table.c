/*
 * vtc_param_table: print the parameter table of libvtc(3) -- one mdoc list
 * item per field of vtc_params, in the struct's order -- from the library
 * itself (vtc_param_count() and vtc_param_describe(), i.e. lib/vtc/params.def).
 *
 * The rows of man/man3/libvtc.3 between the lines
 *     .\" vtc_param_table begin
 *     .\" vtc_param_table end
 * are this program's output; the test man/libvtc3/param_table fails when they
 * differ.  To regenerate them after a change of lib/vtc/params.def:
 *
 *     cmake --build build --target vtc_param_table
 *     sh tests/man/param_table_vtc.sh --update build/tests/man/vtc_param_table \
 *         man/man3/libvtc.3
 *
 * Each item reads
 *     .It Va key Pq Li symbol
 *     Group; unit U (or: enumeration); default D; range [lo, hi] (or (lo, hi]
 *     when lo is excluded)[; 0 = automatic][; integer].
 *     Help text.
 * The symbol (the seed paper's, also accepted as a key) is left out when
 * there is none; unit 1 means dimensionless.
 */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "vtc/vtc.h"

/* roff text: backslashes escaped, minus signs (before a digit, a letter
 * after a space, or in "--") as \-, a leading '.' or '\'' neutralised. */
static void
put_text(const char *s)
{
    const char *p;

    if (s[0] == '.' || s[0] == '\'')
        fputs("\\&", stdout);
    for (p = s; *p; p++) {
        if (*p == '\\') {
            fputs("\\e", stdout);
        } else if (*p == '-' &&
                   ((p[1] >= '0' && p[1] <= '9') || p[1] == '-' || (p > s && p[-1] == '-') ||
                    ((p == s || p[-1] == ' ') && p[1] >= 'a' && p[1] <= 'z'))) {
            fputs("\\-", stdout);
        } else {
            putchar(*p);
        }
    }
}

/* %.6g without the exponent's '+' and leading zeros: 1e+07 -> 1e7, 4.5e-08 -> 4.5e-8 */
static void
put_number(double v)
{
    char buf[64], out[64];
    char *e;
    size_t k = 0;

    snprintf(buf, sizeof buf, "%.6g", v);
    e = strchr(buf, 'e');
    if (e == NULL) {
        put_text(buf);
        return;
    }
    memcpy(out, buf, (size_t)(e - buf) + 1);
    k = (size_t)(e - buf) + 1;
    e++;
    if (*e == '+') {
        e++;
    } else if (*e == '-') {
        out[k++] = '-';
        e++;
    }
    while (*e == '0' && e[1] != '\0')
        e++;
    while (*e)
        out[k++] = *e++;
    out[k] = '\0';
    put_text(out);
}

int
main(void)
{
    size_t i, n = vtc_param_count();
    vtc_param_desc d;

    for (i = 0; i < n; i++) {
        if (vtc_param_describe(i, &d) != VTC_OK) {
            fprintf(stderr, "vtc_param_table: vtc_param_describe(%zu) failed\n", i);
            return 1;
        }
        printf(".It Va %s", d.key);
        if (d.symbol[0] != '\0')
            printf(" Pq Li \\&%s", d.symbol); /* \& : "Mt", "Ms", "Ef" are macros */
        putchar('\n');
        putchar(toupper((unsigned char)d.group[0]));
        if (strcmp(d.unit, "enum") == 0)
            printf("%s; enumeration; default ", d.group + 1);
        else
            printf("%s; unit %s; default ", d.group + 1, d.unit);
        put_number(d.def);
        printf("; range %c", d.lo_open ? '(' : '[');
        put_number(d.lo);
        printf(", ");
        put_number(d.hi);
        printf("]%s%s.\n", d.zero_auto ? "; 0 = automatic" : "",
               d.is_integer && strcmp(d.unit, "enum") != 0 ? "; integer" : "");
        if (d.help[0] >= 'a' && d.help[0] <= 'z') {
            putchar(toupper((unsigned char)d.help[0]));
            put_text(d.help + 1);
        } else {
            put_text(d.help);
        }
        printf(".\n");
    }
    return 0;
}
