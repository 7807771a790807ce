/* libemd engine, the generalized IMFs of a finished decomposition
 * (opts.regroup > 1, docs/emd-algorithms.md §3.13): every IMF row is cut at
 * its zero crossings into half-waves, and each half-wave goes to the
 * component of its own scale.  Uses util, ctx, and emd_math_tmpl.h (log). */

/* [i, end): the run of one sign (0 counts as positive) that starts at i */
static size_t
rg_run(const R *c, size_t i, size_t n)
{
    int pos = c[i] >= (R)0;
    size_t j = i + 1;
    while (j < n && (c[j] >= (R)0) == pos)
        j++;
    return j;
}

/* the index of the log-scale in cs[0..nc) nearest to lg (nc >= 1; the
 * first of equals) */
static size_t
rg_nearest(const R *cs, size_t nc, R lg)
{
    size_t best = 0;
    R bd = rabs(lg - cs[0]);
    for (size_t j = 1; j < nc; j++) {
        R d = rabs(lg - cs[j]);
        if (d < bd) {
            bd = d;
            best = j;
        }
    }
    return best;
}

/* Merge ascending log-scales closer than lr to the last member of the class
 * being built; each class at its members' mean.  In place; returns the count. */
static size_t
rg_merge(R *cs, size_t nc, R lr)
{
    size_t m = 0, i = 0;
    while (i < nc) {
        R sum = cs[i], last = cs[i];
        size_t cnt = 1, j = i + 1;
        while (j < nc && cs[j] - last < lr) {
            last = cs[j];
            sum += cs[j];
            cnt++;
            j++;
        }
        cs[m++] = sum / (R)cnt;
        i = j;
    }
    return m;
}

/* ascending insertion sort of v[0..k) (k is at most the row count) */
static void
rg_sort(R *v, size_t k)
{
    for (size_t i = 1; i < k; i++) {
        R x = v[i];
        size_t j = i;
        while (j > 0 && v[j - 1] > x) {
            v[j] = v[j - 1];
            j--;
        }
        v[j] = x;
    }
}

/* Energy-weighted mean log half-wave length of every half-wave of rows
 * [0, K) that is nearest to each class (acl / acw per class; nc classes). */
static EMDI_NOINLINE void
rg_accumulate(const R *rows, size_t ld, size_t n, size_t K, const R *cs, size_t nc, R *acl, R *acw)
{
    for (size_t j = 0; j < nc; j++)
        acl[j] = acw[j] = (R)0;
    for (size_t k = 0; k < K; k++) {
        const R *c = rows + k * ld;
        for (size_t i = 0; i < n;) {
            size_t e = rg_run(c, i, n);
            R w = (R)0;
            for (size_t q = i; q < e; q++)
                w += c[q] * c[q];
            if (w > (R)0) {
                R lg = FN(emdi_log)((R)(e - i));
                size_t j = rg_nearest(cs, nc, lg);
                acl[j] += w * lg;
                acw[j] += w;
            }
            i = e;
        }
    }
}

/* Regroup rows [0, n_rows - 1) (IMFs; the last row is the residue) in place;
 * the rows past the new count are left as they are.  Scratch s: at least
 * 5 K reals; home: 2 K reals out (see below).  Returns the new row count. */
static EMDI_NOINLINE size_t
regroup_rows(R *rows, size_t ld, size_t n, size_t n_rows, R ratio, R *s, R *home)
{
    if (n_rows < 3 || !(ratio > (R)1))
        return n_rows;
    size_t K = n_rows - 1;
    R *cs = s, *acl = s + K, *acw = s + 2 * K, *pcl = s + 3 * K, *end = s + 4 * K;
    R lr = FN(emdi_log)(ratio);
    /* every row its own class first, at the energy-weighted mean log-length
     * of its half-waves (log n for a row without energy).  The energy weight follows the mode that carries the row;
     * the count-median would follow the oscillation that makes most of its
     * extrema: better on weak bursts in a strong mode, worse on the impacts
     * and the harmonics of the records (docs/emd-algorithms.md §3.13) */
    for (size_t k = 0; k < K; k++) {
        R one = (R)0;
        rg_accumulate(rows + k * ld, ld, n, 1, &one, 1, acl, acw);
        cs[k] = acw[0] > (R)0 ? acl[0] / acw[0] : FN(emdi_log)((R)n);
        home[k] = cs[k];
    }
    rg_sort(cs, K);
    size_t nc = rg_merge(cs, K, lr);
    /* the half-waves to the nearest class, the classes to their members'
     * weighted mean, merged again: three rounds */
    for (int it = 0; it < 3; it++) {
        rg_accumulate(rows, ld, n, K, cs, nc, acl, acw);
        size_t m = 0;
        for (size_t j = 0; j < nc; j++)
            if (acw[j] > (R)0)
                cs[m++] = acl[j] / acw[j];
        if (m == 0)
            return n_rows;
        rg_sort(cs, m);
        nc = rg_merge(cs, m, lr);
    }
    /* home[k]: the component of IMF k's own scale; home[K + j]: the IMF that
     * stands for component j in the info (its first home IMF, else the IMF
     * of nearest scale) */
    for (size_t k = 0; k < K; k++) {
        acl[k] = home[k];
        home[k] = (R)rg_nearest(cs, nc, home[k]);
    }
    for (size_t j = 0; j < nc; j++) {
        size_t r = rg_nearest(acl, K, cs[j]);
        for (size_t k = K; k-- > 0;)
            if ((size_t)home[k] == j)
                r = k;
        home[K + j] = (R)r;
    }
    /* column by column: every row's sample i added to its half-wave's
     * component (acl), then the components written over the rows */
    for (size_t k = 0; k < K; k++)
        end[k] = (R)0;
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < nc; j++)
            acl[j] = (R)0;
        for (size_t k = 0; k < K; k++) {
            const R *c = rows + k * ld;
            if ((size_t)end[k] == i) {
                size_t e = rg_run(c, i, n);
                end[k] = (R)e;
                pcl[k] = (R)rg_nearest(cs, nc, FN(emdi_log)((R)(e - i)));
            }
            acl[(size_t)pcl[k]] += c[i];
        }
        for (size_t j = 0; j < nc; j++)
            rows[j * ld + i] = acl[j];
    }
    return nc + 1;
}
