/* libemd engine, the public FN(emd_*) functions of the engine: workspace
 * size, init, attach, begin, next (extraction and IEMD merging), residual and
 * decompose.  Uses every engine template before it in emd_inst.h; lean_tmpl.h
 * comes after it and uses it, never the other way round. */

static int
check_handle(const ST *st)
{
    if (st == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)(const void *)st & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (st->h.magic != MAGIC || st->h.abi != EMDI_ABI || st->h.elem != sizeof(R))
        return EMD_ESTATE;
    if (st->h.state < EMDI_READY || st->h.state > EMDI_FINISHED)
        return EMD_ESTATE;
    return EMD_OK;
}

EMD_API size_t
FN(emd_workspace_size)(size_t n, const emd_opts *o)
{
    emd_opts c;
    if (emdi_opts_load(&c, o) != EMD_OK)
        return 0;
    return emdi_layout(n, &c, sizeof(R), NULL);
}

EMD_API int
FN(emd_init)(ST **out, void *mem, size_t bytes, size_t n, const emd_opts *o)
{
    if (out == NULL || mem == NULL || o == NULL)
        return EMD_EINVAL;
    emd_opts c;
    int rc = emdi_opts_load(&c, o);
    if (rc != EMD_OK)
        return rc; /* EMD_EINVAL or EMD_ENOTBUILT */
    if (n < EMD_MIN_SAMPLES)
        return EMD_ESHORT;
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    /* the header is built in place once every check has passed (nothing
     * is written otherwise), not in a local copy: small frames on an MCU */
    size_t need = emdi_layout(n, &c, sizeof(R), NULL);
    if (need == 0)
        return EMD_EINVAL;
    if (bytes < need)
        return EMD_ESPACE;
    ST *st = (ST *)mem;
    memset(&st->h, 0, sizeof(st->h));
    (void)emdi_layout(n, &c, sizeof(R), &st->h);
    st->h.magic = MAGIC;
    st->h.abi = EMDI_ABI;
    st->h.elem = (uint32_t)sizeof(R);
    st->h.state = EMDI_READY;
    st->h.n = (uint64_t)n;
    st->h.bytes = (uint64_t)need;
    st->h.o = c;
    emdi_hdr_round(&st->h);
#if EMDI_SIMD
    st->h.avx2 = (uint32_t)emdi_cpu_avx2();
#endif
    *out = st;
    return EMD_OK;
}

EMD_API int
FN(emd_attach)(ST **out, void *mem, size_t bytes)
{
    if (out == NULL || mem == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (bytes < sizeof(emdi_hdr))
        return EMD_ESPACE;
    ST *st = (ST *)mem;
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (st->h.o.size != sizeof(emd_opts) || emd_opts_check(&st->h.o) != EMD_OK)
        return EMD_ESTATE;
    size_t need = emdi_layout_check(&st->h);
    if (need == 0)
        return EMD_ESTATE;
    if (bytes < need)
        return EMD_ESPACE;
#if EMDI_SIMD
    st->h.avx2 = (uint32_t)emdi_cpu_avx2();
#endif
    *out = st;
    return EMD_OK;
}

EMD_API size_t
FN(emd_length)(const ST *st)
{
    return check_handle(st) == EMD_OK ? (size_t)st->h.n : 0;
}

EMD_API int
FN(emd_begin)(ST *st, const R *x)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL)
        return EMD_EINVAL;
    size_t n = (size_t)st->h.n;
#if EMDI_HOST_FAST
    if (!fast_all_finite(x, n))
        return EMD_ENONFINITE;
    R mx = fast_max_abs(x, n);
#else
    R mx = (R)0;
    for (size_t i = 0; i < n; i++) {
        if (!rfinite(x[i]))
            return EMD_ENONFINITE;
        if (rabs(x[i]) > mx)
            mx = rabs(x[i]);
    }
#endif
    if (!(st->h.o.flags & EMD_F_LEAN)) /* lean: x is copied into the rows */
        memcpy(PTR(st, st->h.off_r), x, n * sizeof(R));
    RRUN(&st->h, xmax) = mx;
    st->h.n_imfs = 0;
    st->h.n_extract = 0;
    st->h.pending = 0;
    st->h.truncated = 0;
    st->h.exhausted = 0;
    RRUN(&st->h, prev_scale) = (R)0;
#if EMDI_SIMD
    st->h.avx2 = (uint32_t)emdi_cpu_avx2();
#endif
    st->h.state = EMDI_RUNNING;
    return EMD_OK;
}

/* residue small or without 3 extrema: no further candidate */
static int
residue_done(ctx *c, const ST *st)
{
    (void)st;
    R thr = c->tiny;
#if EMDI_HOST_FAST
    R mx = fast_max_abs(c->r, c->n);
#else
    R mx = (R)0;
    for (size_t i = 0; i < c->n; i++)
        if (rabs(c->r[i]) > mx)
            mx = rabs(c->r[i]);
#endif
    if (mx <= thr)
        return 1;
#if EMDI_HOST_FAST
    return few_extrema(c->r, c->n, c->o->plateau);
#else
    scanres sr;
    scan_into(c, c->r, c->n, 0, &sr);
    return sr.nM == 0 || sr.nm == 0 || sr.nM + sr.nm < 3;
#endif
}

/* one candidate: segmentation + sifting; 1 = candidate in h */
static int
extract(ctx *c, ST *st, uint32_t *sifts, uint32_t *nseg, uint32_t *maxhit, R *scale)
{
    if (residue_done(c, st))
        return 0;
    segment(c, st->h.n_extract == 0);
    int got = sift(c, sifts, maxhit);
    if (EMD_WITH_SEGMENTS && !got && !is_full_segment(c)) {
        /* the generalized candidate vanished (every segment too poor for a
         * mean): extract this one as a classic IMF; the residue oscillates */
        c->nseg = 1;
        c->seg[0] = 0;
        c->seg[1] = (uint32_t)(c->n - 1);
        got = sift(c, sifts, maxhit);
    }
    *nseg = (uint32_t)c->nseg;
    *scale = (R)0;
    if (EMD_WITH_SEGMENTS && got && c->o->method == EMD_METHOD_IEMD)
        *scale = imf_scale(c);
    return got;
}

/* info->size (set by the caller) bounds what is written */
static void
fill_info(emd_imf_info *info, size_t sz, uint32_t sifts, uint32_t nseg, uint32_t merged,
          uint32_t maxhit, double scale)
{
    if (info == NULL)
        return;
    emd_imf_info v;
    memset(&v, 0, sizeof(v));
    v.size = (uint32_t)sz;
    v.sifts = sifts;
    v.n_segments = nseg;
    v.n_merged = merged;
    v.max_sift_hit = maxhit;
    v.scale = scale;
    memcpy(info, &v, sz < sizeof(v) ? sz : sizeof(v));
}

static int
info_size(const emd_imf_info *info, size_t *sz)
{
    *sz = 0;
    if (info == NULL)
        return EMD_OK;
    if (info->size < 2u * sizeof(uint32_t) || (info->size & 3u) != 0)
        return EMD_EINVAL;
    *sz = info->size;
    return EMD_OK;
}

/* The candidate h into the IMF row (add: onto it, a merge) and out of the
 * residue; 0 when a sample of either is not finite (the envelopes of samples
 * near the largest value overflowed) */
static int
absorb(ctx *c, R *imf, int add)
{
    int bad = 0;
    for (size_t i = 0; i < c->n; i++) {
        imf[i] = add ? imf[i] + c->h[i] : c->h[i];
        c->r[i] -= c->h[i];
        bad |= !rfinite(imf[i]) || !rfinite(c->r[i]);
    }
    return !bad;
}

EMD_API int
FN(emd_next)(ST *st, R *imf, emd_imf_info *info)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (st->h.o.flags & EMD_F_LEAN) /* no residue or sifting buffer of its own */
        return EMD_ESTATE;
    size_t isz;
    if (imf == NULL || info_size(info, &isz) != EMD_OK)
        return EMD_EINVAL;
    if (st->h.state == EMDI_FINISHED)
        return st->h.truncated ? EMD_TRUNCATED : EMD_DONE;
    if (st->h.state != EMDI_RUNNING)
        return EMD_ESTATE;
    ctx c;
    ctx_load(&c, st);
    const emd_opts *o = c.o;
    size_t n = c.n;
    size_t cap = emd_max_rows(n, o) - 1u; /* IMF count limit */
    uint32_t sifts, nseg, maxhit;
    R scale;
    if (!st->h.pending) {
        if (st->h.exhausted) {
            st->h.state = EMDI_FINISHED;
            return EMD_DONE;
        }
        if (st->h.n_imfs >= cap) {
            st->h.truncated = !residue_done(&c, st);
            st->h.state = EMDI_FINISHED;
            return st->h.truncated ? EMD_TRUNCATED : EMD_DONE;
        }
        if (!extract(&c, st, &sifts, &nseg, &maxhit, &scale)) {
            st->h.state = EMDI_FINISHED;
            return EMD_DONE;
        }
    } else if (st->h.n_imfs >= cap) {
        st->h.truncated = 1; /* a candidate is waiting: more IMFs were possible */
        st->h.state = EMDI_FINISHED;
        return EMD_TRUNCATED;
    } else {
        sifts = st->h.pend_sifts;
        nseg = st->h.pend_segments;
        maxhit = st->h.pend_maxhit;
        scale = RRUN(&st->h, pend_scale);
        st->h.pending = 0;
    }
    if (maxhit && (o->flags & EMD_F_STRICT)) {
        st->h.state = EMDI_FINISHED;
        return EMD_EMAXSIFT;
    }
#if EMDI_HOST_FAST
    if (fast_take_imf(c.h, c.r, imf, n)) {
#else
    if (!absorb(&c, imf, 0)) {
#endif
        /* the envelopes of samples near the largest value overflowed */
        st->h.state = EMDI_FINISHED;
        return EMD_ENONFINITE;
    }
    st->h.n_extract++;
    uint32_t merged = 0;
    R cur_scale = scale;
    if (EMD_WITH_SEGMENTS && o->method == EMD_METHOD_IEMD && o->merge && st->h.n_imfs + 1u < cap) {
        while (merged < 8u) {
            uint32_t s2, g2, mh2;
            R sc2;
            if (!extract(&c, st, &s2, &g2, &mh2, &sc2)) {
                st->h.exhausted = 1; /* the next call returns EMD_DONE */
                break;
            }
            if (mh2 && (o->flags & EMD_F_STRICT)) {
                st->h.state = EMDI_FINISHED;
                return EMD_EMAXSIFT;
            }
            if (cur_scale > (R)0 && sc2 > (R)0 && sc2 < ROPT(&c, rho_merge) * cur_scale) {
                if (!absorb(&c, imf, 1)) {
                    st->h.state = EMDI_FINISHED;
                    return EMD_ENONFINITE;
                }
                st->h.n_extract++;
                sifts += s2;
                maxhit |= mh2;
                if (g2 > nseg)
                    nseg = g2;
                merged++;
                continue;
            }
            st->h.pending = 1;
            st->h.pend_sifts = s2;
            st->h.pend_segments = g2;
            st->h.pend_maxhit = mh2;
            RRUN(&st->h, pend_scale) = sc2;
            break;
        }
    }
    RRUN(&st->h, prev_scale) = cur_scale;
    st->h.n_imfs++;
#if EMD_R_IS_F32
    fill_info(info, isz, sifts, nseg, merged, maxhit, emdi_f2d(cur_scale)); /* exact */
#else
    fill_info(info, isz, sifts, nseg, merged, maxhit, cur_scale);
#endif
    return EMD_OK;
}

EMD_API int
FN(emd_residual)(const ST *st, R *res)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (st->h.o.flags & EMD_F_LEAN)
        return EMD_ESTATE;
    if (res == NULL)
        return EMD_EINVAL;
    if (st->h.state == EMDI_READY)
        return EMD_ESTATE;
    memcpy(res, CPTR(st, st->h.off_r), (size_t)st->h.n * sizeof(R));
    return EMD_OK;
}

/* The argument checks of emd_decompose and emd_decompose_lean: lean = the
 * workspace kind the function takes (want_lean; EMD_ESTATE for the other); *isz: the
 * info stride. */
static int
decompose_args(const ST *st, const R *x, const R *rows, size_t ld, const size_t *n_rows,
               const emd_imf_info *info, int want_lean, size_t *isz)
{
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL || rows == NULL || n_rows == NULL || info_size(info, isz) != EMD_OK)
        return EMD_EINVAL;
    size_t n = (size_t)st->h.n, cap = *n_rows;
    if (ld < n || cap < 1)
        return EMD_EINVAL;
    if (cap > 1 && ld > SIZE_MAX / cap)
        return EMD_EINVAL;
    if (((st->h.o.flags & EMD_F_LEAN) != 0) != (want_lean != 0))
        return EMD_ESTATE;
    return EMD_OK;
}

/* The info entries of the regrouped rows (nc components from K IMFs, home[k]
 * the component of IMF k, home[K + j] the IMF standing for component j): per
 * component the sifts and merges summed and the segments' maximum over its
 * IMFs, the first such IMF's scale; a component that is no IMF's own takes
 * the entry of the IMF of nearest scale.  Scratch s: 4 nc reals, home: 4 K
 * reals (the scales from home + 2 K). */
static EMDI_NOINLINE void
regroup_info(emd_imf_info *info, size_t isz, size_t K, size_t nc, R *home, R *s)
{
    for (size_t j = 0; j < nc; j++) {
        uint32_t sifts = 0, nseg = 0, merged = 0, hit = 0, cnt = 0;
        double scale = 0.0;
        size_t rep = (size_t)home[K + j];
        for (size_t k = 0; k < K; k++) {
            if ((size_t)home[k] != j && !(k == rep && (size_t)home[rep] != j))
                continue;
            emd_imf_info v;
            memset(&v, 0, sizeof(v));
            memcpy(&v, (unsigned char *)info + k * isz, isz < sizeof(v) ? isz : sizeof(v));
            sifts += v.sifts;
            nseg = v.n_segments > nseg ? v.n_segments : nseg;
            merged += v.n_merged + (cnt > 0);
            hit |= v.max_sift_hit;
            if (cnt++ == 0)
                scale = v.scale;
        }
        s[4 * j] = (R)sifts, s[4 * j + 1] = (R)nseg, s[4 * j + 2] = (R)merged,
              s[4 * j + 3] = (R)hit;
        memcpy(&home[2 * K + 2 * j], &scale, sizeof scale);
    }
    for (size_t j = 0; j < nc; j++) {
        double scale;
        memcpy(&scale, &home[2 * K + 2 * j], sizeof scale);
        fill_info((emd_imf_info *)(void *)((unsigned char *)info + j * isz), isz,
                  (uint32_t)s[4 * j], (uint32_t)s[4 * j + 1], (uint32_t)s[4 * j + 2],
                  (uint32_t)s[4 * j + 3], scale);
    }
}

EMD_API int
FN(emd_regroup)(ST *st, R *rows, size_t ld, size_t *n_rows, emd_imf_info *info)
{
    size_t isz;
    int rc = check_handle(st);
    if (rc != EMD_OK)
        return rc;
    if (rows == NULL || n_rows == NULL || info_size(info, &isz) != EMD_OK)
        return EMD_EINVAL;
    size_t n = (size_t)st->h.n, nr = *n_rows;
    if (ld < n || nr < 1 || (nr > 1 && ld > SIZE_MAX / nr))
        return EMD_EINVAL;
    ctx c;
    ctx_load(&c, st);
    R ratio = ROPT(&c, regroup);
    size_t K = nr - 1;
    if (!(ratio > (R)1) || nr < 3 || 5u * K > c.cap_k || c.k[3] == NULL || c.cap_k < n)
        return EMD_OK;
    R *s = c.k[0], *home = c.k[1];
    size_t nr2 = regroup_rows(rows, ld, n, nr, ratio, s, home, c.k[2], c.k[3]);
    for (size_t j = 0; j + 1 < nr2; j++) /* a sum of rows that overflowed */
        for (size_t i = 0; i < n; i++)
            if (!rfinite(rows[j * ld + i]))
                return EMD_ENONFINITE;
    if (nr2 < nr)
        memmove(rows + (nr2 - 1) * ld, rows + K * ld, n * sizeof(R));
    if (info != NULL && nr2 < nr)
        regroup_info(info, isz, K, nr2 - 1, home, s);
    *n_rows = nr2;
    return EMD_OK;
}

EMD_API int
FN(emd_decompose)(ST *st, const R *x, R *rows, size_t ld, size_t *n_rows, emd_imf_info *info)
{
    size_t isz;
    int rc = decompose_args(st, x, rows, ld, n_rows, info, 0, &isz);
    if (rc != EMD_OK)
        return rc;
    size_t n = (size_t)st->h.n, cap = *n_rows;
    rc = FN(emd_begin)(st, x);
    if (rc != EMD_OK)
        return rc;
    size_t k = 0;
    int status = EMD_OK;
    for (;;) {
        if (k + 1 >= cap) {
            ctx c;
            ctx_load(&c, st);
            if (st->h.pending || !residue_done(&c, st))
                status = EMD_TRUNCATED;
            break;
        }
        emd_imf_info *ik = NULL;
        if (info != NULL) { /* stride = info[0].size; each entry gets the size */
            ik = (emd_imf_info *)(void *)((unsigned char *)info + k * isz);
            ik->size = (uint32_t)isz;
        }
        rc = FN(emd_next)(st, rows + k * ld, ik);
        if (rc == EMD_DONE || rc == EMD_TRUNCATED)
            break;
        if (rc != EMD_OK) {
            *n_rows = k;
            return rc;
        }
        k++;
    }
    if (st->h.truncated)
        status = EMD_TRUNCATED;
    memcpy(rows + k * ld, CPTR(st, st->h.off_r), n * sizeof(R));
    *n_rows = k + 1;
    rc = FN(emd_regroup)(st, rows, ld, n_rows, info);
    return rc != EMD_OK ? rc : status;
}
