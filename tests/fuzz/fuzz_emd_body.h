/*
 * fuzz_emd_body -- one precision of fuzz_emd.c, included twice with
 * REAL (float, double), SUF (f32, f64), REAL_EPS and REAL_TRUE_MIN (the
 * smallest subnormal).
 */
#define CAT2(a, b) a##_##b
#define CAT(a, b)  CAT2(a, b)
#define F(name)    CAT(name, SUF)

/* |sum of rows[0..nr)[j] - x[j]| within the rounding of nr additions.
 * merge: the options let IEMD merge candidates into one IMF (method IEMD,
 * merge 1).  Each merged candidate is added to the IMF and taken from the
 * residue, and the candidates can be far larger than the rows they add up
 * to (they cancel): their rounding is relative to values the rows do not
 * show (340 times the largest row in regress-block-iemd-merge-cancel), so
 * no bound in the rows' magnitude holds.  Then the check is that the sum
 * keeps half the digits, sqrt(eps) max: a lost, doubled or misplaced row
 * is still an error of the order of the rows. */
static long double
F(max_abs)(const REAL *rows, size_t nr, size_t ld, size_t n)
{
    size_t j, k;
    long double big = 0.0L;
    for (k = 0; k < nr; k++)
        for (j = 0; j < n; j++)
            if (fabsl((long double)rows[k * ld + j]) > big)
                big = fabsl((long double)rows[k * ld + j]);
    return big;
}

/* big0: the largest value of the rows the call started from (regroup adds
 * the rows it was given: its rounding is relative to them), else 0 */
static void
F(check_sum)(const char *what, const REAL *x, const REAL *rows, size_t nr, size_t ld, size_t n,
             int merge, long double big0)
{
    size_t j, k;
    long double big = big0, tol;
    for (k = 0; k < nr; k++)
        for (j = 0; j < n; j++) {
            long double a = fabsl((long double)rows[k * ld + j]);
            if (!isfinite(rows[k * ld + j]))
                fuzz_fail("%s " STR(SUF) ": row %zu col %zu not finite (%g) on success", what, k, j,
                          (double)rows[k * ld + j]);
            if (a > big)
                big = a;
        }
    for (j = 0; j < n; j++)
        if (fabsl((long double)x[j]) > big)
            big = fabsl((long double)x[j]);
    /* relative to the largest value, and at least a few of the smallest
     * subnormals (the block API's cross-fade rounds there) */
    tol = (long double)(4 * (nr + 1)) * (REAL_EPS * big + REAL_TRUE_MIN);
    if (merge && tol < sqrtl((long double)REAL_EPS) * big)
        tol = sqrtl((long double)REAL_EPS) * big;
    for (j = 0; j < n; j++) {
        long double s = 0.0L, err;
        for (k = 0; k < nr; k++)
            s += rows[k * ld + j];
        err = fabsl(s - (long double)x[j]);
        if (err > tol)
            fuzz_fail("%s " STR(SUF) ": rows (%zu) do not add up to x at %zu: %Lg vs %g (max %Lg)",
                      what, nr, j, s, (double)x[j], big);
    }
}

static void
F(run)(const struct fz *z, const double *xd)
{
    size_t n = z->n, ws, nr, ld = z->n + z->ld_extra, i;
    REAL *x = NULL, *rows = NULL;
    void *mem = NULL;
    F(emd) *st = NULL;
    emd_opts o = z->o;
    int rc, chk, lean;
    int merge = z->o.method == EMD_METHOD_IEMD && z->o.merge != 0; /* F(check_sum) */
    long double big0;

    x = xmalloc(n * sizeof *x);
    for (i = 0; i < n; i++)
        x[i] = (REAL)xd[i];
    if (z->entry == ENTRY_LEAN)
        o.flags |= EMD_F_LEAN;
    chk = emd_opts_check(&o);
    if (chk != EMD_OK && chk != EMD_EINVAL)
        fuzz_fail("opts_check: status %d", chk);

    if (z->entry == ENTRY_BLOCK) {
        size_t block = n < EMD_MIN_SAMPLES ? EMD_MIN_SAMPLES + n : n;
        size_t overlap = z->aux % (block / 2 + 2), brows = 2 + z->aux2 % 5;
        size_t stream = n + z->aux2 % (2 * n + 1), done = 0, got = 0, used, n_out;
        REAL *sx = xmalloc(stream * sizeof *sx), *out;
        F(emd_block) *bs = NULL;
        for (i = 0; i < stream; i++)
            sx[i] = x[i % n];
        ws = F(emd_block_size)(block, overlap, brows, &o);
        if (chk != EMD_OK && ws != 0)
            fuzz_fail("block_size %zu with options the check refuses", ws);
        if (ws == 0) {
            free(sx);
            goto out;
        }
        mem = xmalloc(ws);
        rc = F(emd_block_init)(&bs, mem, ws, block, overlap, brows, &o);
        if (rc != EMD_OK)
            fuzz_fail("block_init: %d with block_size %zu", rc, ws);
        out = xmalloc(brows * block * sizeof *out);
        while (done < stream) {
            size_t chunk = 1 + (z->aux + done) % (block + 3);
            if (chunk > stream - done)
                chunk = stream - done;
            rc = F(emd_block_push)(bs, sx + done, chunk, &used, out, block, &n_out);
            if (rc < 0) {
                if (rc != EMD_ENONFINITE && rc != EMD_EMAXSIFT)
                    fuzz_fail("block_push: status %d", rc);
                break;
            }
            if (rc > EMD_TRUNCATED || used > chunk || n_out > block)
                fuzz_fail("block_push: status %d, used %zu of %zu, out %zu", rc, used, chunk,
                          n_out);
            if (n_out > 0) {
                if (got + n_out > stream)
                    fuzz_fail("block: %zu samples out of %zu in", got + n_out, stream);
                F(check_sum)("block_push", sx + got, out, brows, block, n_out, merge, 0.0L);
                got += n_out;
            }
            done += used;
            if (used == 0 && n_out == 0)
                fuzz_fail("block_push: no progress");
        }
        if (done == stream) {
            rc = F(emd_block_flush)(bs, out, block, &n_out);
            if (rc == EMD_OK || rc == EMD_TRUNCATED) {
                if (got + n_out != stream)
                    fuzz_fail("block: %zu samples out, %zu in", got + n_out, stream);
                F(check_sum)("block_flush", sx + got, out, brows, block, n_out, merge, 0.0L);
            } else if (rc != EMD_EMAXSIFT && rc != EMD_ENONFINITE) {
                /* ENONFINITE: a row of the last block overflowed (push has
                 * checked that the samples are finite), as in push */
                fuzz_fail("block_flush: status %d", rc);
            }
        }
        free(out);
        free(sx);
        goto out;
    }

    if (z->entry == ENTRY_EEMD || z->entry == ENTRY_CEEMDAN) {
        F(emd_ens) *es = NULL;
        size_t m;
        ws = F(emd_ens_workspace_size)(n, &o, &z->e);
        if (ws == 0)
            goto out;
        if (chk != EMD_OK)
            fuzz_fail("ens_workspace_size %zu with options the check refuses", ws);
        mem = xmalloc(ws);
        rc = F(emd_ens_init)(&es, mem, ws, n, &o, &z->e);
        if (rc != EMD_OK)
            fuzz_fail("ens_init: %d with size %zu", rc, ws);
        m = emd_ens_rows(n, &z->e);
        if (m < 2)
            fuzz_fail("ens_rows %zu", m);
        nr = m;
        rows = xmalloc(m * ld * sizeof *rows);
        rc = F(emd_ens_decompose)(es, x, rows, ld, &nr);
        if (rc == EMD_OK) {
            if (nr != m)
                fuzz_fail("ens_decompose: %zu rows, ens_rows %zu", nr, m);
            if (z->e.method == EMD_ENS_CEEMDAN)
                F(check_sum)("ceemdan", x, rows, nr, ld, n, merge, 0.0L);
            else
                for (i = 0; i < nr * ld; i++)
                    if (i % ld < n && !isfinite(rows[i]))
                        fuzz_fail("eemd: row %zu not finite", i / ld);
        } else if (rc != EMD_ENONFINITE && rc != EMD_EMAXSIFT && rc != EMD_EINVAL) {
            fuzz_fail("ens_decompose: status %d", rc);
        }
        goto out;
    }

    ws = F(emd_workspace_size)(n, &o);
    if (ws != 0 && (chk != EMD_OK || n < EMD_MIN_SAMPLES))
        fuzz_fail("workspace_size %zu for n %zu, check %d", ws, n, chk);
    if (ws == 0) {
        if (chk == EMD_OK && n >= EMD_MIN_SAMPLES && (sizeof(REAL) == 8 || n <= (1u << 24)))
            fuzz_fail("workspace_size 0 for valid options, n %zu", n);
        /* init refuses as well */
        {
            double dummy[64];
            rc = F(emd_init)(&st, dummy, sizeof dummy, n, &o);
            if (rc == EMD_OK)
                fuzz_fail("init OK where workspace_size is 0");
        }
        goto out;
    }
    mem = xmalloc(ws);
    rc = F(emd_init)(&st, mem, ws, n, &o);
    if (rc != EMD_OK)
        fuzz_fail("init: %d with workspace_size %zu", rc, ws);
    nr = emd_max_rows(n, &o);
    if (nr < 1)
        fuzz_fail("max_rows 0");
    /* max_imfs + 1 for a max_imfs of up to 2^32 - 1: the capacity the
     * caller gives is its own choice (fewer rows: EMD_TRUNCATED) */
    if (nr > 64)
        nr = 64;
    if (z->rows_cut > 0 && z->rows_cut < nr)
        nr = z->rows_cut;
    rows = xmalloc(nr * ld * sizeof *rows);

    if (z->entry == ENTRY_STEP) {
        size_t cap = nr, k = 0;
        emd_imf_info info;
        rc = F(emd_begin)(st, x);
        if (rc != EMD_OK) {
            if (rc != EMD_ENONFINITE && rc != EMD_ESTATE)
                fuzz_fail("begin: status %d", rc);
            goto out;
        }
        for (;;) {
            if (k + 1 >= cap) {
                rc = EMD_TRUNCATED;
                break;
            }
            memset(&info, 0, sizeof info);
            info.size = sizeof info;
            rc = F(emd_next)(st, rows + k * ld, &info);
            if (rc != EMD_OK)
                break;
            k++;
        }
        /* a lean workspace has no sifting buffer of its own (EMD_ESTATE); an
         * IMF or residue that overflowed is refused (EMD_ENONFINITE) */
        lean = (o.flags & EMD_F_LEAN) && o.size >= offsetof(emd_opts, flags) + sizeof o.flags;
        if (rc != EMD_DONE && rc != EMD_TRUNCATED && rc != EMD_EMAXSIFT && rc != EMD_ENONFINITE &&
            !(rc == EMD_ESTATE && lean && k == 0))
            fuzz_fail("next: status %d", rc);
        if (rc == EMD_EMAXSIFT || rc == EMD_ENONFINITE || rc == EMD_ESTATE)
            goto out;
        rc = F(emd_residual)(st, rows + k * ld);
        if (rc != EMD_OK)
            fuzz_fail("residual: status %d", rc);
        nr = k + 1;
        F(check_sum)("step", x, rows, nr, ld, n, merge, 0.0L);
        big0 = F(max_abs)(rows, nr, ld, n);
        rc = F(emd_regroup)(st, rows, ld, &nr, NULL);
        if (rc == EMD_ENONFINITE)
            goto out; /* a sum of rows overflowed */
        if (rc != EMD_OK)
            fuzz_fail("regroup: status %d", rc);
        if (nr < 1 || nr > k + 1)
            fuzz_fail("regroup: %zu rows of %zu", nr, k + 1);
        F(check_sum)("regroup", x, rows, nr, ld, n, merge, big0);
        goto out;
    }

    /* the lean flag counts only inside the caller's size (append-only
     * options: the fields beyond it take their defaults) */
    lean = (o.flags & EMD_F_LEAN) && o.size >= offsetof(emd_opts, flags) + sizeof o.flags;
    if (z->entry == ENTRY_LEAN)
        rc = F(emd_decompose_lean)(st, x, rows, ld, &nr, NULL);
    else
        rc = F(emd_decompose)(st, x, rows, ld, &nr, NULL);
    if (rc == EMD_OK || rc == EMD_TRUNCATED) {
        if (nr < 1)
            fuzz_fail("decompose: %d with %zu rows", rc, nr);
        F(check_sum)
        (z->entry == ENTRY_LEAN ? "decompose_lean" : "decompose", x, rows, nr, ld, n, merge, 0.0L);
    } else if (rc != EMD_ENONFINITE && rc != EMD_EMAXSIFT &&
               !(rc == EMD_ESTATE && lean != (z->entry == ENTRY_LEAN))) {
        fuzz_fail("decompose: status %d", rc);
    }

out:
    free(rows);
    free(mem);
    free(x);
}

#undef F
#undef CAT
#undef CAT2
