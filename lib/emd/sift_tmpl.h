/* libemd engine, sifting one candidate: the stop rules (Rilling, the count
 * rules S-number and SD in count_stop), the whole-signal and the segmented sift,
 * and the IMF scale.  Uses util, ctx, extrema, mean and segment
 * (is_full_segment). */

static int
rilling_ok(const R *m, const R *a, size_t n, const emd_opts *o, R athr, const ctx *c, int seg)
{
    R t1 = ROPT(c, rilling_t1), t2 = ROPT(c, rilling_t2);
    size_t cnt = 0, tot = 0, big = 0;
    size_t si = 0;
    for (size_t i = 0; i < n; i++) {
        if (seg) {
            while (si < c->nseg && i > (size_t)c->seg[2 * si + 1])
                si++;
            if (si >= c->nseg || i < (size_t)c->seg[2 * si])
                continue;
            if (a[i] < athr)
                continue;
        }
        R den = a[i] > R_MIN ? a[i] : R_MIN;
        R sg = rabs(m[i]) / den;
        big += sg > t2;
        cnt += sg > t1;
        tot++;
    }
    if (tot == 0)
        return 1;
    /* sigma <= theta2 everywhere (EMD_F_CLASSIC), else at all but 1 sample in
     * 1000: the maximum of a long record grows with its length */
    size_t allowed = (o->flags & EMD_F_CLASSIC) ? 0u : tot / 1000u;
    return big <= allowed && (R)cnt <= ROPT(c, rilling_alpha) * (R)tot;
}

static size_t
absdiff(size_t a, size_t b)
{
    return a > b ? a - b : b - a;
}

/* |N_ext - N_zc| <= 1, plus 1 per 1000 extrema unless EMD_F_CLASSIC: the IMF
 * count condition made length-invariant (a record of 1e6 samples need not be
 * a perfect IMF at every one of its ~6e5 extrema) */
static int
count_ok(size_t E, size_t Z, const emd_opts *o)
{
    size_t tol = (o->flags & EMD_F_CLASSIC) ? 1u : 1u + E / 1000u;
    return absdiff(E, Z) <= tol;
}

/* The stop rules that need only the counts (S-number, SD with the last
 * sift's ratio): 1 = stop.  The whole-signal sift (and lean_sift) tests them
 * before the mean of sift it, the segmented sift after the segments' means. */
typedef struct cstop {
    uint32_t s_cnt;
    size_t prevE, prevZ;
} cstop;

static int
count_stop(const ctx *c, cstop *q, uint32_t it, size_t E, size_t Z, int cnt_ok, R sd_last)
{
    const emd_opts *o = c->o;
    if (EMD_WITH_COUNT_STOPS && o->stop == EMD_STOP_SNUMBER) {
        if (it > 0 && E == q->prevE && Z == q->prevZ && cnt_ok) {
            if (++q->s_cnt >= o->s_number)
                return 1;
        } else {
            q->s_cnt = 0;
        }
        q->prevE = E;
        q->prevZ = Z;
    }
    return EMD_WITH_COUNT_STOPS && o->stop == EMD_STOP_SD && it > 0 && sd_last < ROPT(c, sd_tol) &&
           cnt_ok;
}

/* A candidate at the rounding level is not an IMF: the residue is a fixed
 * point of the mean operator and cannot be decomposed further. */
static int
candidate_ok(const ctx *c, const R *h)
{
#if EMDI_HOST_FAST
    R hm = fast_max_abs(h, c->n);
#else
    R hm = (R)0;
    for (size_t i = 0; i < c->n; i++)
        if (rabs(h[i]) > hm)
            hm = rabs(h[i]);
#endif
    return hm > c->tiny && hm > (R)0;
}

/* Sift r into h.  Returns 1 with an IMF candidate in h, 0 if there is none
 * (r or the sifted h has fewer than 3 extrema, or h vanished). */
static int
sift(ctx *c, uint32_t *n_sift, uint32_t *maxhit)
{
    const emd_opts *o = c->o;
    size_t n = c->n;
    R *h = c->h;
    memcpy(h, c->r, n * sizeof(R));
    uint32_t it = 0;
    cstop cs = {0, SIZE_MAX, SIZE_MAX};
    R sd_last = (R)0;
    int segmented = EMD_WITH_SEGMENTS && !is_full_segment(c);
    int want_zc = o->stop != EMD_STOP_FIXED;
    *maxhit = 0;
    for (;;) {
        if (o->stop == EMD_STOP_FIXED && it >= o->fixed_sifts)
            break;
        if (it >= o->max_sifts) {
            *maxhit = 1;
            break;
        }
        size_t E = 0, Z = 0;
        int cnt_ok = 1;
        sums sm = {(R)0, (R)0};
        if (!segmented) {
            scanres sr;
            scan_into(c, h, n, want_zc, &sr);
            if (sr.nM == 0 || sr.nm == 0 || sr.nM + sr.nm < 3) {
                *n_sift = it;
                return 0;
            }
            E = sr.nM + sr.nm;
            Z = sr.nzc;
            cnt_ok = count_ok(E, Z, o);
            if (count_stop(c, &cs, it, E, Z, cnt_ok, sd_last))
                break;
            if (o->stop == EMD_STOP_RILLING) {
                if (!local_mean(c, h, n, &sr, o->ends, o->ends, MODE_STORE, c->m, c->a, NULL)) {
                    *n_sift = it;
                    return 0;
                }
                if (it > 0 && cnt_ok && rilling_ok(c->m, c->a, n, o, (R)0, c, 0))
                    break;
                for (size_t i = 0; i < n; i++)
                    h[i] -= c->m[i];
            } else {
                int mode = EMD_WITH_COUNT_STOPS && o->stop == EMD_STOP_SD ? MODE_SUBSUM : MODE_SUB;
                if (!local_mean(c, h, n, &sr, o->ends, o->ends, mode, NULL, NULL, &sm)) {
                    *n_sift = it;
                    return 0;
                }
                sd_last = sm.hh > (R)0 ? sm.mm / sm.hh : (R)0;
            }
        } else {
            R *m = c->m, *a = c->a;
            for (size_t i = 0; i < n; i++) {
                m[i] = h[i];
                a[i] = (R)0;
            }
            int any = 0;
            for (size_t s = 0; s < c->nseg; s++) {
                size_t lo = c->seg[2 * s], hi = c->seg[2 * s + 1], L = hi - lo + 1;
                scanres sr;
                scan_into(c, h + lo, L, 1, &sr);
                int eL = lo == 0 ? o->ends : EMD_ENDS_MIRROR;
                int eR = hi == n - 1 ? o->ends : EMD_ENDS_MIRROR;
                if (!local_mean(c, h + lo, L, &sr, eL, eR, MODE_STORE, m + lo, a + lo, NULL))
                    continue;
                any = 1;
                E += sr.nM + sr.nm;
                Z += sr.nzc;
                if (!count_ok(sr.nM + sr.nm, sr.nzc, o))
                    cnt_ok = 0;
            }
            if (!any) {
                *n_sift = it;
                if (it == 0)
                    return 0;
                break;
            }
            for (size_t i = 0; i < n; i++) {
                sm.mm += m[i] * m[i];
                sm.hh += h[i] * h[i];
            }
            /* the count rules on the totals over the segments; the count
             * condition of the S-number rule is on the totals, that of SD
             * (and Rilling) on every segment (cnt_ok) */
            int tot_ok = o->stop == EMD_STOP_SNUMBER ? count_ok(E, Z, o) : cnt_ok;
            int stop = count_stop(c, &cs, it, E, Z, tot_ok, sd_last);
            if (!stop && o->stop == EMD_STOP_RILLING && it > 0 && cnt_ok) {
                /* evaluate where amp >= 0.1 median(amp) over the support */
                R *scr = c->k[0];
                size_t q = 0;
                for (size_t s = 0; s < c->nseg; s++)
                    for (size_t i = c->seg[2 * s]; i <= (size_t)c->seg[2 * s + 1]; i++)
                        scr[q++] = a[i];
                R athr = (R)0.1 * median(scr, q);
                stop = rilling_ok(m, a, n, o, athr, c, 1);
            }
            if (stop)
                break;
            sd_last = sm.hh > (R)0 ? sm.mm / sm.hh : (R)0;
            for (size_t i = 0; i < n; i++)
                h[i] -= m[i];
        }
        it++;
    }
    *n_sift = it;
    return candidate_ok(c, h);
}

/* median half-wave length of h on the current support (<= 0: undefined) */
static EMDI_NOINLINE R
imf_scale(ctx *c)
{
    size_t n = c->n;
    scanres sr;
    scan_into(c, c->h, n, 0, &sr);
    size_t pad = (size_t)c->o->mirror_n + 2u;
    R *p = c->k[2], *v = c->k[3];
    int fm;
    size_t K =
        merge_lists(c->k[0] + pad, NULL, sr.nM, c->k[0] + c->half + pad, NULL, sr.nm, p, NULL, &fm);
    if (K < 3)
        return (R)0;
    size_t q = 0, si = 0;
    for (size_t i = 0; i + 1 < K; i++) {
        size_t mid = (size_t)((R)0.5 * (p[i] + p[i + 1]));
        while (si < c->nseg && mid > (size_t)c->seg[2 * si + 1])
            si++;
        if (si < c->nseg && mid >= (size_t)c->seg[2 * si])
            v[q++] = p[i + 1] - p[i];
    }
    if (q < 2)
        return (R)0;
    return median(v, q);
}
