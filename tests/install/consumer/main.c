/*
 * A downstream program built against an *installed* libemd (tests/install):
 * decompose a short signal (two tones and a trend) and check that the rows
 * (IMFs + residue) add up to the input.  Hosted C99; the workspace comes from
 * malloc, whose alignment satisfies EMD_ALIGN.
 */
#include <emd/emd.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define N  512
#define PI 3.14159265358979323846

int
main(void)
{
    static double x[N];
    emd_opts o;
    emd_f64 *st = NULL;
    double *rows;
    void *mem;
    size_t bytes, cap, n_rows, i, k;
    double err = 0.0, peak = 0.0;
    int rc;

    for (i = 0; i < N; i++) {
        double t = (double)i / N;
        x[i] = sin(2.0 * PI * 40.0 * t) + 0.5 * sin(2.0 * PI * 6.0 * t) + 0.3 * t;
        if (fabs(x[i]) > peak)
            peak = fabs(x[i]);
    }
    if (emd_version_number() / 10000 != EMD_VERSION_MAJOR) {
        fprintf(stderr, "consumer: header %s but library %s\n", EMD_VERSION_STRING,
                emd_version_string());
        return 1;
    }
    emd_opts_init(&o);
    bytes = emd_workspace_size_f64(N, &o);
    cap = emd_max_rows(N, &o);
    if (bytes == 0 || cap == 0) {
        fprintf(stderr, "consumer: workspace %zu bytes, %zu rows\n", bytes, cap);
        return 1;
    }
    mem = malloc(bytes);
    rows = malloc(cap * N * sizeof *rows);
    if (mem == NULL || rows == NULL)
        return 1;
    rc = emd_init_f64(&st, mem, bytes, N, &o);
    if (rc != EMD_OK) {
        fprintf(stderr, "consumer: emd_init_f64: %s\n", emd_strerror(rc));
        return 1;
    }
    n_rows = cap;
    rc = emd_decompose_f64(st, x, rows, N, &n_rows, NULL);
    if (rc != EMD_OK && rc != EMD_TRUNCATED) {
        fprintf(stderr, "consumer: emd_decompose_f64: %s\n", emd_strerror(rc));
        return 1;
    }
    for (i = 0; i < N; i++) {
        double s = 0.0;
        for (k = 0; k < n_rows; k++)
            s += rows[k * N + i];
        if (fabs(s - x[i]) > err)
            err = fabs(s - x[i]);
    }
    printf("consumer: libemd %s, %zu rows (%zu IMFs + residue), max |sum - x| / max |x| = %.3g\n",
           emd_version_string(), n_rows, n_rows - 1, err / peak);
    free(rows);
    free(mem);
    if (n_rows < 2 || !(err <= 1e-12 * peak)) {
        fprintf(stderr, "consumer: bad decomposition\n");
        return 1;
    }
    return 0;
}
