/*
 * colname -- the column-name grammar of vtc-csv(5): names match
 * [A-Za-z][A-Za-z0-9_]* and end in a unit suffix from a closed vocabulary;
 * when parsing, the longest matching suffix wins.
 */
#ifndef APP_COLNAME_H
#define APP_COLNAME_H

#include <stddef.h>

/** 1 if name matches [A-Za-z][A-Za-z0-9_]*, else 0. */
int app_colname_valid(const char *name);

/** Split name into a base and a unit: returns the length of the base and
 *  sets *unit to the unit without its leading '_' ("m_s2"), or to "" when
 *  the name ends in no known suffix (then the base is the whole name).  The
 *  base is never empty: "m" alone has no unit. */
size_t app_colname_split(const char *name, const char **unit);

/** The unit vocabulary, NULL-terminated, without leading '_'. */
const char *const *app_colname_units(void);

/** malloc'd "BASE_TAG_UNIT" (or "BASE_TAG" when unit is ""), from the first
 *  baselen characters of base.  NULL when out of memory. */
char *app_colname_make(const char *base, size_t baselen, const char *tag, const char *unit);

#endif /* APP_COLNAME_H */
