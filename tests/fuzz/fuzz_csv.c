/*
 * fuzz_csv -- the vtc-csv reader (apps/common/csv.c): the input is a CSV
 * stream.  The header, every row, every field as a number, every column
 * by name and by index, the axis check on column 1 and the writer's
 * round trip of each number read.
 * Invariants: each call returns one of its documented statuses; a header
 * has at least one column; a row has the header's field count; an error
 * has a message and a line no later than the next one; a number accepted
 * is finite, equals strtod() of the field, and %.17g writes it back to
 * the same double.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "csv.h"
#include "fuzz_common.h"

static void
check_status(const app_csv *c, int rc, int eof_ok, const char *what)
{
    if (rc == APP_CSV_OK || rc == APP_CSV_ENOMEM || (eof_ok && rc == APP_CSV_EOF))
        return;
    if (rc == APP_CSV_EIO)
        fuzz_fail("%s: read error on a file", what);
    if (rc != APP_CSV_EDATA)
        fuzz_fail("%s: undocumented status %d", what, rc);
    if (c->msg[0] == '\0' || memchr(c->msg, '\0', sizeof c->msg) == NULL)
        fuzz_fail("%s: EDATA without a message", what);
    if (c->err_line > c->line + 1)
        fuzz_fail("%s: error at line %lu after line %lu", what, c->err_line, c->line);
}

static void
check_number(const char *s, double v)
{
    char buf[64];
    FILE *f;
    char *mem = NULL;
    size_t len = 0;
    double back;
    if (!isfinite(v))
        fuzz_fail("number '%s' accepted as %g", s, v);
    if (strtod(s, NULL) != v)
        fuzz_fail("number '%s': %.17g, strtod %.17g", s, v, strtod(s, NULL));
    f = open_memstream(&mem, &len);
    if (f == NULL)
        return;
    if (app_csv_put_number(f, v, 17, 1) == EOF || fclose(f) != 0) {
        free(mem);
        fuzz_fail("writer failed on %.17g", v);
    }
    snprintf(buf, sizeof buf, "%s", mem);
    free(mem);
    if (app_csv_parse_number(buf, &back) != APP_NUM_OK || back != v)
        fuzz_fail("round trip of '%s': wrote '%s'", s, buf);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    app_csv c;
    FILE *fp;
    char *copy;
    size_t i;
    int rc;
    unsigned long rows = 0;
    double prev = 0.0;

    fuzz_setup("fuzz_csv");
    /* fmemopen needs a writable buffer: a copy of exactly size bytes */
    copy = malloc(size > 0 ? size : 1);
    if (copy == NULL)
        return 0;
    if (size > 0)
        memcpy(copy, data, size);
    fp = size > 0 ? fmemopen(copy, size, "r") : fopen("/dev/null", "r");
    if (fp == NULL) {
        free(copy);
        return 0;
    }
    app_csv_init(&c, fp, "<fuzz>");
    rc = app_csv_read_header(&c);
    check_status(&c, rc, 0, "header");
    if (rc == APP_CSV_OK) {
        char spec[32];
        if (c.nfields < 1 || c.names == NULL)
            fuzz_fail("header with %zu columns", c.nfields);
        for (i = 0; i < c.nfields; i++) {
            size_t idx;
            if (c.names[i] == NULL)
                fuzz_fail("column %zu has no name", i + 1);
            rc = app_csv_find_column(&c, c.names[i], &idx);
            check_status(&c, rc, 0, "find_column");
            /* a name of digits only is read as a 1-based index (csv.h) */
            if (c.names[i][0] != '\0' && strspn(c.names[i], "0123456789") == strlen(c.names[i]))
                continue;
            if (rc == APP_CSV_OK && (idx >= c.nfields || strcmp(c.names[idx], c.names[i]) != 0))
                fuzz_fail("column '%s' found at %zu", c.names[i], idx);
        }
        for (i = 0; i <= c.nfields + 1; i++) {
            size_t idx;
            snprintf(spec, sizeof spec, "%zu", i);
            rc = app_csv_find_column(&c, spec, &idx);
            check_status(&c, rc, 0, "find_column");
            if ((rc == APP_CSV_OK) != (i >= 1 && i <= c.nfields) ||
                (rc == APP_CSV_OK && idx != i - 1))
                fuzz_fail("column '%s' found at %zu of %zu", spec, idx, c.nfields);
        }
        for (;;) {
            double t;
            rc = app_csv_read_row(&c);
            check_status(&c, rc, 1, "row");
            if (rc != APP_CSV_OK)
                break;
            for (i = 0; i < c.nfields; i++) {
                double v;
                int nr;
                if (c.fields[i] == NULL)
                    fuzz_fail("row %lu: field %zu missing", c.line, i + 1);
                nr = app_csv_parse_number(c.fields[i], &v);
                if (nr < APP_NUM_OK || nr > APP_NUM_RANGE)
                    fuzz_fail("parse_number: undocumented status %d", nr);
                if (nr == APP_NUM_OK)
                    check_number(c.fields[i], v);
                rc = app_csv_number(&c, i, &v);
                check_status(&c, rc, 0, "number");
                if ((rc == APP_CSV_OK) != (nr == APP_NUM_OK))
                    fuzz_fail("number and parse_number disagree on '%s'", c.fields[i]);
            }
            rc = app_csv_axis(&c, 0, rows, prev, &t);
            check_status(&c, rc, 0, "axis");
            if (rc == APP_CSV_OK) {
                if (rows > 0 && !(t > prev))
                    fuzz_fail("axis accepted %g after %g", t, prev);
                prev = t;
                rows++;
            }
        }
    }
    app_csv_free(&c);
    fclose(fp);
    free(copy);
    fuzz_quiet_end();
    return 0;
}
