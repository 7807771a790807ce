/*
 * label -- vtplot's axis labels from the column names: the unit suffix of a
 * name (docs/cli-contract.md §2, plus km_h) written as text, m_s2 -> m/s²,
 * 1_m -> 1/m, N_m -> N·m.
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <string.h>

#include "colname.h"
#include "vtplot.h"

/* ---------------------------------------------------------------------- */
/* names and units */

static const char *const extra_units[] = {"km_h", NULL};

const char *
vtplot_unit(const char *name, size_t *baselen)
{
    const char *unit;
    size_t n = strlen(name), i;
    *baselen = app_colname_split(name, &unit);
    for (i = 0; extra_units[i] != NULL; i++) {
        size_t u = strlen(extra_units[i]);
        if (u > strlen(unit) && n >= u + 2 && name[n - u - 1] == '_' &&
            strcmp(name + n - u, extra_units[i]) == 0) {
            *baselen = n - u - 1;
            return name + n - u;
        }
    }
    return unit;
}

static void
append(char *buf, size_t cap, size_t *len, const char *s)
{
    size_t n = strlen(s);
    if (*len + n + 1 > cap)
        n = cap - *len - 1;
    memcpy(buf + *len, s, n);
    *len += n;
    buf[*len] = '\0';
}

void
vtplot_unit_text(char *buf, size_t cap, const char *unit)
{
    static const char *const sup[] = {
        "\xe2\x81\xb0", "\xc2\xb9",     "\xc2\xb2",     "\xc2\xb3",     "\xe2\x81\xb4",
        "\xe2\x81\xb5", "\xe2\x81\xb6", "\xe2\x81\xb7", "\xe2\x81\xb8", "\xe2\x81\xb9"};
    static const struct {
        const char *suffix, *text;
    } known[] = {{"N_m", "N\xc2\xb7m"}, {"1", ""}, {NULL, NULL}};
    size_t len = 0, i;
    const char *p;
    int token = 0;
    buf[0] = '\0';
    for (i = 0; known[i].suffix != NULL; i++) {
        if (strcmp(unit, known[i].suffix) == 0) {
            append(buf, cap, &len, known[i].text);
            return;
        }
    }
    /* m_s2 -> m/s², 1_m -> 1/m, km_h -> km/h: the first part over the rest */
    for (p = unit; *p != '\0'; p++) {
        char one[2] = {0, 0};
        if (*p == '_') {
            append(buf, cap, &len, token == 0 ? "/" : "\xc2\xb7");
            token++;
        } else if (*p >= '0' && *p <= '9' && p != unit && p[-1] != '_') {
            append(buf, cap, &len, sup[*p - '0']);
        } else {
            one[0] = *p;
            append(buf, cap, &len, one);
        }
    }
}

void
vtplot_label(char *buf, size_t cap, const char *name)
{
    size_t base, len = 0;
    const char *unit = vtplot_unit(name, &base);
    char u[128];
    vtplot_unit_text(u, sizeof u, unit);
    if (base >= cap)
        base = cap - 1;
    memcpy(buf, name, base);
    buf[base] = '\0';
    len = base;
    if (u[0] != '\0') {
        append(buf, cap, &len, " (");
        append(buf, cap, &len, u);
        append(buf, cap, &len, ")");
    }
}
