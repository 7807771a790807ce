#define _POSIX_C_SOURCE 200809L
#include "colname.h"

#include <stdlib.h>
#include <string.h>

/* The unit suffixes of docs/cli-contract.md §2 (_km_h: vtsweep's speeds,
 * kilometres per hour). */
static const char *const units[] = {"s",   "m",  "m_s", "m_s2", "km_h", "rad", "rad_s", "N",
                                    "N_m", "Pa", "Hz",  "1_m",  "kg",   "1",   NULL};

const char *const *
app_colname_units(void)
{
    return units;
}

int
app_colname_valid(const char *name)
{
    const char *p = name;
    if (!((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z')))
        return 0;
    for (p++; *p != '\0'; p++) {
        if (!((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') ||
              *p == '_'))
            return 0;
    }
    return 1;
}

size_t
app_colname_split(const char *name, const char **unit)
{
    size_t n = strlen(name), best = 0, i;
    *unit = "";
    for (i = 0; units[i] != NULL; i++) {
        size_t u = strlen(units[i]);
        /* need at least one base character, then '_', then the unit */
        if (u > best && n >= u + 2 && name[n - u - 1] == '_' &&
            memcmp(name + n - u, units[i], u) == 0) {
            best = u;
            *unit = units[i];
        }
    }
    return best == 0 ? n : n - best - 1;
}

char *
app_colname_make(const char *base, size_t baselen, const char *tag, const char *unit)
{
    size_t t = strlen(tag), u = strlen(unit);
    char *s = malloc(baselen + 1 + t + (u != 0 ? 1 + u : 0) + 1);
    char *p = s;
    if (s == NULL)
        return NULL;
    memcpy(p, base, baselen);
    p += baselen;
    *p++ = '_';
    memcpy(p, tag, t);
    p += t;
    if (u != 0) {
        *p++ = '_';
        memcpy(p, unit, u);
        p += u;
    }
    *p = '\0';
    return s;
}
