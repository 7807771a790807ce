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

/* out[j] = (in[j] + ... + in[j + m - 1] + f in[j + m]) / (m + f) for
 * j < count: the mean over a window of m + f samples (m >= 2, 0 <= f < 1);
 * the window sum is recomputed every m outputs so that float does not drift */
static EMDI_NOINLINE void
rg_window_mean(const R *in, R *out, size_t count, size_t m, R f)
{
    R inv = (R)1 / ((R)m + f), sum = (R)0;
    size_t left = 0;
    for (size_t j = 0; j < count; j++) {
        if (left == 0) {
            sum = (R)0;
            for (size_t q = 0; q < m; q++)
                sum += in[j + q];
            left = m;
        } else {
            sum += in[j + m - 1u] - in[j - 1u];
        }
        left--;
        out[j] = (sum + f * in[j + m]) * inv;
    }
}

/* The scale of a component for the leak transfer.  Its full waves (two
 * consecutive complete half-waves; the runs at the ends are left out) have
 * lengths D and energies W; *lf is the mode of log D: the W-weighted mean,
 * then three times the W-weighted mean over the full waves within a factor
 * 1.5 of it (a component that holds a strong mode and pieces of another
 * takes the strong mode's length).  *pr is the participation ratio of its
 * samples, (sum c^2)^2 / (n sum c^4) (the inverse of the kurtosis about 0):
 * 2/3 for a steady sine, the fraction of the record it covers for a gated
 * one, small for a train of short pulses.  0 if there are fewer than three
 * complete half-waves. */
static int
rg_wave_stats(const R *c, size_t n, R *lf, R *pr)
{
    R cmax = (R)0;
    for (size_t i = 0; i < n; i++)
        cmax = rabs(c[i]) > cmax ? rabs(c[i]) : cmax;
    if (!(cmax > (R)0))
        return 0;
    R inv = (R)1 / cmax, band = FN(emdi_log)((R)1.5), m = (R)0, s2 = (R)0, s4 = (R)0;
    for (size_t i = 0; i < n; i++) {
        R v = c[i] * inv;
        s2 += v * v;
        s4 += v * v * v * v;
    }
    for (int pass = 0; pass < 4; pass++) {
        R sl = (R)0, sf = (R)0, wprev = (R)0;
        size_t lprev = 0, k = 0;
        for (size_t i = rg_run(c, 0, n); i < n;) {
            size_t e = rg_run(c, i, n);
            if (e >= n)
                break; /* the last run touches the end */
            R w = (R)0;
            for (size_t q = i; q < e; q++)
                w += (c[q] * inv) * (c[q] * inv);
            if (k > 0) {
                R lg = FN(emdi_log)((R)(e - i + lprev));
                if (pass == 0 || rabs(lg - m) < band) {
                    sl += (w + wprev) * lg;
                    sf += w + wprev;
                }
            }
            wprev = w;
            lprev = e - i;
            k++;
            i = e;
        }
        if (k < 3 || !(sf > (R)0))
            return pass > 0 ? (*lf = m, *pr = s2 * s2 / ((R)n * s4), 1) : 0;
        m = sl / sf;
    }
    *lf = m;
    *pr = s2 * s2 / ((R)n * s4);
    return 1;
}

/* The leak transfer (docs/emd-algorithms.md §3.13): a component that is
 * not a train of short bursts (participation ratio >= 0.05) hands its slow part to
 * the next, slower component.  The slow part is its mean over one full wave
 * L (a real length) taken twice (a triangle of 2 L: zero at the wave's own
 * frequency and its harmonics), where the window lies inside the record,
 * held at its first and last such value within L of the ends.  Components 0 .. nc - 2 in turn;
 * the last IMF keeps its slow part (the residue is not touched).  t, u: n
 * reals of scratch. */
static EMDI_NOINLINE void
rg_transfer(R *rows, size_t ld, size_t n, size_t nc, R *t, R *u)
{
    for (size_t j = 0; j + 1 < nc; j++) {
        R *c = rows + j * ld, *d = rows + (j + 1) * ld, lf, pr;
        if (!rg_wave_stats(c, n, &lf, &pr) || pr < (R)0.05)
            continue;
        /* L = exp(lf) = m + f: m by bisection on log, then two Newton steps */
        size_t lo = 1, hi = n;
        while (lo < hi) {
            size_t mid = lo + (hi - lo + 1u) / 2u;
            if (FN(emdi_log)((R)mid) > lf)
                hi = mid - 1u;
            else
                lo = mid;
        }
        if (lo < 2u || 4u * (lo + 1u) > n)
            continue;
        R L = (R)lo;
        for (int it = 0; it < 2; it++)
            L = L * ((R)1 - FN(emdi_log)(L) + lf);
        size_t m = (size_t)L;
        if (m < 2u || 4u * (m + 1u) > n)
            continue;
        R f = L - (R)m;
        /* the triangle: two window means; output j is centred on j + sh */
        size_t cnt = n - 2u * m;
        R c1 = ((R)m * (R)(m - 1u) / (R)2 + f * (R)m) / L;
        size_t sh = (size_t)((R)2 * c1 + (R)0.5);
        rg_window_mean(c, t, n - m, m, f);
        rg_window_mean(t, u, cnt, m, f);
        /* a slow part without three complete half-waves is an offset
         * between this component and the residue (which is not touched):
         * it stays; the last IMF hands on nothing */
        size_t runs = 0;
        for (size_t i = rg_run(u, 0, cnt); i < cnt && runs < 3u; i = rg_run(u, i, cnt))
            runs += rg_run(u, i, cnt) < cnt;
        if (runs < 3u)
            continue;
        for (size_t i = 0; i < n; i++) {
            R v = u[i < sh ? 0 : i - sh >= cnt ? cnt - 1u : i - sh];
            c[i] -= v;
            d[i] += v;
        }
    }
}

/* Regroup rows [0, n_rows - 1) (IMFs; the last row is the residue) in place,
 * then the leak transfer; the rows past the new count are left as they are.
 * Scratch s: at least 5 K reals; home: 2 K reals out (see below); t, u: n
 * reals each.  Returns the new row count. */
static EMDI_NOINLINE size_t
regroup_rows(R *rows, size_t ld, size_t n, size_t n_rows, R ratio, R *s, R *home, R *t, R *u)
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
    rg_transfer(rows, ld, n, nc, t, u);
    return nc + 1;
}
