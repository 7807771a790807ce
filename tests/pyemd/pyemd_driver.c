/*
 * pyemd_driver -- decompose one signal with libemd and write the IMFs as CSV.
 *
 * Test helper for tests/pyemd (not installed).  Reads a column of a CSV file
 * (header row, '#' metadata lines before it are skipped) or a raw file of
 * native float64 samples, runs emd_decompose_f64 with a preset (default
 * EMD_PRESET_PYEMD) and writes
 *
 *     [# key=value metadata lines, with --meta]
 *     t_s,imf1_1,...,imfK_1,residual_1
 *     0,<%.17g>,...
 *
 * to stdout.  t_s is the sample index.  Exit 0 on success, 64 usage, 65 bad
 * data, 66 missing input, 70 library error, 71 out of memory.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>

#include "emd/emd.h"

enum {
    EX_OK = 0,
    EX_USAGE_ = 64,
    EX_DATAERR_ = 65,
    EX_NOINPUT_ = 66,
    EX_SOFTWARE_ = 70,
    EX_OSERR_ = 71
};

static const char *prog = "pyemd_driver";

static void
usage(FILE *f)
{
    fprintf(f,
            "usage: %s [--preset pyemd|emd|iemd-efm|iemd-env] [--max-imfs K]\n"
            "       [--sifts S] [--column NAME] [--raw] [--meta] [FILE|-]\n"
            "  --sifts S      stop FIXED with S sifts per IMF (diagnosis of single sifts)\n"
            "  --column NAME  CSV column to decompose (default x_1)\n"
            "  --raw          FILE holds native float64 samples, no header\n"
            "  --meta         write '# key=value' lines (sifts per IMF, ...) before the header\n",
            prog);
}

/* Grow-on-demand array of doubles. */
typedef struct dvec {
    double *v;
    size_t n, cap;
} dvec;

static int
dvec_push(dvec *d, double x)
{
    if (d->n == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 1024;
        double *v = realloc(d->v, cap * sizeof *v);
        if (!v)
            return -1;
        d->v = v;
        d->cap = cap;
    }
    d->v[d->n++] = x;
    return 0;
}

static int
read_raw(FILE *f, dvec *d)
{
    double buf[512];
    size_t got;
    while ((got = fread(buf, sizeof buf[0], sizeof buf / sizeof buf[0], f)) > 0) {
        size_t i;
        for (i = 0; i < got; i++)
            if (dvec_push(d, buf[i]))
                return EX_OSERR_;
    }
    if (ferror(f)) {
        fprintf(stderr, "%s: read error\n", prog);
        return EX_DATAERR_;
    }
    return EX_OK;
}

/* Read one line into *buf (grown as needed); 0 at EOF, -1 on OOM, else 1. */
static int
read_line(FILE *f, char **buf, size_t *cap)
{
    size_t len = 0;
    int c;
    if (!*buf) {
        *cap = 256;
        *buf = malloc(*cap);
        if (!*buf)
            return -1;
    }
    while ((c = getc(f)) != EOF) {
        if (len + 2 > *cap) {
            char *nb = realloc(*buf, 2 * *cap);
            if (!nb)
                return -1;
            *buf = nb;
            *cap *= 2;
        }
        if (c == '\n')
            break;
        (*buf)[len++] = (char)c;
    }
    if (c == EOF && len == 0)
        return 0;
    if (len > 0 && (*buf)[len - 1] == '\r')
        len--;
    (*buf)[len] = '\0';
    return 1;
}

static int
read_csv(FILE *f, const char *column, dvec *d)
{
    char *line = NULL;
    size_t cap = 0;
    long lineno = 0;
    int col = -1, r, rc = EX_OK;

    /* header (skip metadata lines) */
    for (;;) {
        r = read_line(f, &line, &cap);
        lineno++;
        if (r < 0) {
            rc = EX_OSERR_;
            goto out;
        }
        if (r == 0) {
            fprintf(stderr, "%s: no header row\n", prog);
            rc = EX_DATAERR_;
            goto out;
        }
        if (line[0] != '#')
            break;
    }
    {
        int i = 0;
        char *tok = line, *end;
        for (;;) {
            end = strchr(tok, ',');
            if (end)
                *end = '\0';
            if (strcmp(tok, column) == 0) {
                col = i;
                break;
            }
            if (!end)
                break;
            tok = end + 1;
            i++;
        }
    }
    if (col < 0) {
        fprintf(stderr, "%s: no column '%s'\n", prog, column);
        rc = EX_DATAERR_;
        goto out;
    }
    while ((r = read_line(f, &line, &cap)) > 0) {
        int i;
        char *p = line, *end;
        double v;
        lineno++;
        if (line[0] == '\0')
            continue;
        for (i = 0; i < col; i++) {
            p = strchr(p, ',');
            if (!p) {
                fprintf(stderr, "%s: line %ld: too few fields\n", prog, lineno);
                rc = EX_DATAERR_;
                goto out;
            }
            p++;
        }
        errno = 0;
        v = strtod(p, &end);
        if (end == p || (*end != ',' && *end != '\0') || errno == ERANGE) {
            fprintf(stderr, "%s: line %ld: column '%s': not a number\n", prog, lineno, column);
            rc = EX_DATAERR_;
            goto out;
        }
        if (dvec_push(d, v)) {
            rc = EX_OSERR_;
            goto out;
        }
    }
    if (r < 0)
        rc = EX_OSERR_;
out:
    free(line);
    return rc;
}

static int
parse_preset(const char *s, int32_t *p)
{
    static const struct {
        const char *name;
        int32_t preset;
    } tab[] = {{"pyemd", EMD_PRESET_PYEMD},
               {"emd", EMD_PRESET_EMD},
               {"iemd-efm", EMD_PRESET_IEMD_EFM},
               {"iemd-env", EMD_PRESET_IEMD_ENV}};
    size_t i;
    for (i = 0; i < sizeof tab / sizeof tab[0]; i++)
        if (strcmp(s, tab[i].name) == 0) {
            *p = tab[i].preset;
            return 0;
        }
    return -1;
}

int
main(int argc, char **argv)
{
    const char *column = "x_1", *path = NULL;
    int raw = 0, meta = 0, i, rc, st;
    int32_t preset = EMD_PRESET_PYEMD;
    long max_imfs = -1, sifts = -1;
    dvec x = {NULL, 0, 0};
    FILE *in;
    emd_opts o;
    emd_f64 *ws = NULL;
    void *mem = NULL;
    double *rows = NULL;
    emd_imf_info *info = NULL;
    size_t n, bytes, cap, nrows, r, j;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return EX_OK;
        } else if (strcmp(a, "--raw") == 0) {
            raw = 1;
        } else if (strcmp(a, "--meta") == 0) {
            meta = 1;
        } else if ((strcmp(a, "--column") == 0 || strcmp(a, "-c") == 0) && i + 1 < argc) {
            column = argv[++i];
        } else if (strcmp(a, "--preset") == 0 && i + 1 < argc) {
            if (parse_preset(argv[++i], &preset)) {
                fprintf(stderr, "%s: unknown preset '%s'\n", prog, argv[i]);
                return EX_USAGE_;
            }
        } else if (strcmp(a, "--max-imfs") == 0 && i + 1 < argc) {
            char *end;
            max_imfs = strtol(argv[++i], &end, 10);
            if (*end || max_imfs < 0) {
                fprintf(stderr, "%s: bad --max-imfs\n", prog);
                return EX_USAGE_;
            }
        } else if (strcmp(a, "--sifts") == 0 && i + 1 < argc) {
            char *end;
            sifts = strtol(argv[++i], &end, 10);
            if (*end || sifts < 1) {
                fprintf(stderr, "%s: bad --sifts\n", prog);
                return EX_USAGE_;
            }
        } else if (a[0] == '-' && a[1] != '\0') {
            usage(stderr);
            return EX_USAGE_;
        } else if (!path) {
            path = a;
        } else {
            usage(stderr);
            return EX_USAGE_;
        }
    }

    if (!path || strcmp(path, "-") == 0) {
        in = stdin;
    } else {
        in = fopen(path, raw ? "rb" : "r");
        if (!in) {
            fprintf(stderr, "%s: %s: %s\n", prog, path, strerror(errno));
            return EX_NOINPUT_;
        }
    }
    rc = raw ? read_raw(in, &x) : read_csv(in, column, &x);
    if (in != stdin)
        fclose(in);
    if (rc)
        goto done;
    n = x.n;

    if (emd_opts_preset(&o, preset) != EMD_OK) {
        fprintf(stderr, "%s: emd_opts_preset failed\n", prog);
        rc = EX_SOFTWARE_;
        goto done;
    }
    if (max_imfs >= 0)
        o.max_imfs = (uint32_t)max_imfs;
    if (sifts > 0) {
        o.stop = EMD_STOP_FIXED;
        o.fixed_sifts = (uint32_t)sifts;
    }
    bytes = emd_workspace_size_f64(n, &o);
    if (bytes == 0) {
        fprintf(stderr, "%s: emd_workspace_size_f64(%zu) = 0\n", prog, n);
        rc = EX_DATAERR_;
        goto done;
    }
    cap = emd_max_rows(n, &o);
    mem = malloc(bytes); /* malloc alignment >= EMD_ALIGN */
    rows = malloc(cap * n * sizeof *rows);
    info = calloc(cap, sizeof *info);
    if (!mem || !rows || !info) {
        rc = EX_OSERR_;
        goto done;
    }
    for (r = 0; r < cap; r++)
        info[r].size = (uint32_t)sizeof info[r];
    st = emd_init_f64(&ws, mem, bytes, n, &o);
    if (st != EMD_OK) {
        fprintf(stderr, "%s: emd_init_f64: %s\n", prog, emd_strerror(st));
        rc = EX_SOFTWARE_;
        goto done;
    }
    nrows = cap;
    st = emd_decompose_f64(ws, x.v, rows, n, &nrows, info);
    if (st != EMD_OK && st != EMD_TRUNCATED) {
        fprintf(stderr, "%s: emd_decompose_f64: %s\n", prog, emd_strerror(st));
        rc = EX_SOFTWARE_;
        goto done;
    }

    if (meta) {
        printf("# libemd=%s\n# status=%d\n# n=%zu\n# imfs=%zu\n# sifts=", emd_version_string(), st,
               n, nrows - 1);
        for (r = 0; r + 1 < nrows; r++)
            printf("%s%u", r ? "," : "", (unsigned)info[r].sifts);
        printf("\n# workspace_bytes=%zu\n", bytes);
    }
    fputs("t_s", stdout);
    for (r = 0; r + 1 < nrows; r++)
        printf(",imf%zu_1", r + 1);
    fputs(",residual_1\n", stdout);
    for (j = 0; j < n; j++) {
        printf("%zu", j);
        for (r = 0; r < nrows; r++)
            printf(",%.17g", rows[r * n + j]);
        putchar('\n');
    }
    if (ferror(stdout) || fflush(stdout)) {
        fprintf(stderr, "%s: write error\n", prog);
        rc = 74;
    }
done:
    free(x.v);
    free(mem);
    free(rows);
    free(info);
    return rc;
}
