/* libemd engine, the generalized-IMF segmentation of IEMD
 * (docs/emd-algorithms.md §3.6): the segments of the finest mode of the
 * residue, one segment [0, n-1] when there is no gap.
 * Uses util, ctx and extrema (scan_into, merge_lists). */

/* Appends the in-mode half-waves (d[i] <= T) of d[from..to) to v[q..];
 * returns the new count (one loop for the four medians of the segmentation) */
static EMDI_NOINLINE size_t
gather(const R *d, size_t from, size_t to, R T, R *v, size_t q)
{
    for (size_t i = from; i < to; i++)
        if (d[i] <= T)
            v[q++] = d[i];
    return q;
}

/* in-mode neighbours' median (up to 3 each side of half-waves [i0, j0]);
 * out of line, as edge_gap: small frames on an MCU */
static EMDI_NOINLINE R
nb_median(const R *d, size_t nd, size_t i0, size_t j0, R T, int use_before, int use_after,
          size_t *cnt)
{
    R v[6];
    size_t q = 0;
    if (use_before)
        q = gather(d, i0 >= 3 ? i0 - 3 : 0, i0, T, v, q);
    if (use_after)
        q = gather(d, j0 + 1, j0 + 4 < nd ? j0 + 4 : nd, T, v, q);
    *cnt = q;
    return median(v, q);
}

/* A lead (trail) of len samples before the first (after the last) extremum
 * is a gap when it exceeds rho and gf rho times the median of the in-mode
 * half-waves among d[from..to) (the first or last three). */
static EMDI_NOINLINE int
edge_gap(const R *d, size_t from, size_t to, R T, R rho, R gf, R len)
{
    R v[3];
    size_t q = gather(d, from, to, T, v, 0);
    R m = median(v, q);
    return q > 0 && len > rho * m && len >= gf * rho * m;
}

/* Segments of the finest mode of r; one segment [0, n-1] when no gap. */
static EMDI_NOINLINE void
segment(ctx *c, int first)
{
    const emd_opts *o = c->o;
    size_t n = c->n;
    c->nseg = 1;
    c->seg[0] = 0;
    c->seg[1] = (uint32_t)(n - 1);
    if (!EMD_WITH_SEGMENTS || o->method != EMD_METHOD_IEMD)
        return;
    scanres sr;
    scan_into(c, c->r, n, 0, &sr);
    size_t pad = (size_t)o->mirror_n + 2u;
    R *p = c->k[2], *d = c->k[3];
    int fm;
    size_t K =
        merge_lists(c->k[0] + pad, NULL, sr.nM, c->k[0] + c->half + pad, NULL, sr.nm, p, NULL, &fm);
    size_t mseg = o->min_seg_halfwaves;
    if (K < 2 * mseg)
        return;
    size_t nd = K - 1;
    for (size_t i = 0; i < nd; i++)
        d[i] = p[i + 1] - p[i];
    R *scr = c->m;
    R rho = ROPT(c, rho), gf = ROPT(c, gap_factor), T, s0 = (R)0;
    int fixed = first && ROPT(c, fixed_period) > (R)0;
    if (fixed) {
        T = ROPT(c, fixed_period);
    } else {
        for (size_t i = 0; i < nd; i++)
            scr[i] = d[i];
        s0 = median(scr, nd);
        for (int it = 0; it < 5; it++) {
            size_t q = gather(d, 0, nd, rho * s0, scr, 0);
            if (q < mseg)
                break;
            R sn = median(scr, q);
            if (sn == s0)
                break;
            s0 = sn;
        }
        T = rho * s0;
    }
    /* candidate gaps: runs of out-of-mode half-waves; flags in a[] */
    R *gap = c->a;
    int any_gap = 0;
    for (size_t i = 0; i < nd; i++)
        gap[i] = (R)0;
    for (size_t i = 0; i < nd;) {
        if (!(d[i] > T)) {
            i++;
            continue;
        }
        size_t j = i;
        while (j + 1 < nd && d[j + 1] > T)
            j++;
        R len = p[j + 1] - p[i];
        int keep = len >= gf * T;
        if (keep && !fixed) {
            size_t cnt;
            R snb = nb_median(d, nd, i, j, T, 1, 1, &cnt);
            R dmin = d[i];
            for (size_t q = i + 1; q <= j; q++)
                if (d[q] < dmin)
                    dmin = d[q];
            keep = cnt > 0 && dmin > rho * snb && len >= gf * rho * snb;
        }
        if (keep) {
            for (size_t q = i; q <= j; q++)
                gap[q] = (R)1;
            any_gap = 1;
        }
        i = j + 1;
    }
    R lead = p[0], trail = (R)(n - 1) - p[K - 1];
    int lead_gap = lead >= gf * T, trail_gap = trail >= gf * T;
    if (!fixed) {
        if (lead_gap) /* the first three half-waves */
            lead_gap = edge_gap(d, 0, nd < 3 ? nd : 3, T, rho, gf, lead);
        if (trail_gap) /* the last three */
            trail_gap = edge_gap(d, nd >= 3 ? nd - 3 : 0, nd, T, rho, gf, trail);
    }
    if (!any_gap && !lead_gap && !trail_gap)
        return;
    /* mode segments: runs of non-gap half-waves with >= mseg members */
    size_t ns = 0;
    uint32_t prev_hi = 0;
    for (size_t i = 0; i < nd;) {
        if (gap[i] != (R)0) {
            i++;
            continue;
        }
        size_t j = i;
        while (j + 1 < nd && gap[j + 1] == (R)0)
            j++;
        int consistent = 1;
        if (!fixed && j - i + 1 >= mseg) {
            /* the spec's definition 2 (iii): a segment's own scale (median
             * in-mode half-wave) lies within rho_merge of s0 */
            size_t q = gather(d, i, j + 1, T, scr, 0);
            R sseg = median(scr, q), rm = ROPT(c, rho_merge);
            consistent = q > 0 && sseg * rm >= s0 && sseg <= rm * s0;
        }
        if (j - i + 1 >= mseg && consistent && ns < c->cap_seg) {
            R a = p[i] - (R)0.5 * d[i], b = p[j + 1] + (R)0.5 * d[j];
            if (i == 0 && !lead_gap)
                a = (R)0;
            if (j == nd - 1 && !trail_gap)
                b = (R)(n - 1);
            size_t ai = a <= (R)0 ? 0 : (size_t)a;
            size_t bi = ceil_idx(b);
            if (bi > n - 1)
                bi = n - 1;
            if (ns > 0 && ai <= prev_hi)
                ai = (size_t)prev_hi + 1u;
            if (ai + 3 <= bi) {
                c->seg[2 * ns] = (uint32_t)ai;
                c->seg[2 * ns + 1] = (uint32_t)bi;
                prev_hi = (uint32_t)bi;
                ns++;
            }
        }
        i = j + 1;
    }
    if (ns == 0) {
        c->nseg = 1;
        c->seg[0] = 0;
        c->seg[1] = (uint32_t)(n - 1);
        return;
    }
    c->nseg = ns;
}

static int
is_full_segment(const ctx *c)
{
    return c->nseg == 1 && c->seg[0] == 0 && (size_t)c->seg[1] == c->n - 1;
}
