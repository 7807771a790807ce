/* libemd ensembles (EEMD, CEEMDAN) in the real type R: included by
 * emd_f32.c / emd_f64.c through emd_inst.h, after the engine and emd_math_tmpl.h.
 *
 * Memory O(n) whatever the number of members: one workspace holds a header,
 * one inner EMD workspace (emd_init_*() with the inner options, max_imfs =
 * M - 1) and two vectors of n reals (A, B).  The noise of a member is
 * regenerated from (seed, member) when needed, never stored.  Offsets only:
 * the block may be moved with memcpy between calls.
 *
 * f32: no double arithmetic (-Wdouble-promotion); the double options are
 * converted to R once, in emd_ens_init_f32(), with integer operations. */
#ifndef FN
#error "ens_tmpl.h is included by emd_f32.c / emd_f64.c only"
#endif

/* ens_common.c: the caller's options over the defaults (honouring size),
 * validated; EMD_OK or EMD_EINVAL */
int emdi_ens_opts_load(emd_ens_opts *dst, const emd_ens_opts *src);

#if EMD_R_IS_F32
#define ENS_MAGIC 0x454e5333u /* "ENS3" */
#else
#define ENS_MAGIC 0x454e5336u /* "ENS6" */
#endif
#define ENS_BLOCK 256u /* blocked sums: partial sums of 256 samples */

struct EST {
    uint32_t magic;
    uint32_t abi;
    uint32_t elem;  /* sizeof(R) */
    uint32_t state; /* EMDI_READY */
    uint64_t n;
    uint64_t bytes;   /* bytes used, header included */
    uint64_t rows;    /* M: IMF rows + the residue */
    uint64_t off_emd; /* inner EMD workspace, bytes from the header */
    uint64_t emd_bytes;
    uint64_t off_a, off_b; /* two vectors of n reals */
    emd_opts o;            /* validated inner options, max_imfs = M - 1 */
    emd_ens_opts e;        /* validated ensemble options */
    R noise;               /* e.noise in R */
    R tol;                 /* residue tolerance of the inner EMD in R (f32: >= 1e-5,
                          as ctx_load, ctx_tmpl.h) */
};

#define EPTR(st, off) ((R *)(void *)((unsigned char *)(st) + (size_t)(off)))

static ST *
ens_inner(EST *st)
{
    return (ST *)(void *)((unsigned char *)st + (size_t)st->off_emd);
}

static int
ens_check(const EST *st)
{
    if (st == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)(const void *)st & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (st->magic != ENS_MAGIC || st->abi != EMDI_ABI || st->elem != sizeof(R) ||
        st->state != EMDI_READY || st->rows < 2 || st->n < EMD_MIN_SAMPLES)
        return EMD_ESTATE;
    return EMD_OK;
}

static int
ens_finite(const R *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!rfinite(x[i]))
            return 0;
    return 1;
}

static R
ens_maxabs(const R *x, size_t n)
{
    R mx = (R)0;
    for (size_t i = 0; i < n; i++)
        if (rabs(x[i]) > mx)
            mx = rabs(x[i]);
    return mx;
}

/* population standard deviation of x[n] (finite), computed on x / max|x| by
 * two passes of blocked sums (no overflow, float-accurate in f32) */
static R
ens_std(const R *x, size_t n)
{
    R mx = ens_maxabs(x, n);
    if (!(mx > (R)0))
        return (R)0;
    R s = (R)1 / mx, tot = (R)0;
    for (size_t i = 0; i < n; i += ENS_BLOCK) {
        size_t e = n - i < ENS_BLOCK ? n : i + ENS_BLOCK;
        R p = (R)0;
        for (size_t j = i; j < e; j++)
            p += x[j] * s;
        tot += p;
    }
    R mean = tot / (R)n;
    tot = (R)0;
    for (size_t i = 0; i < n; i += ENS_BLOCK) {
        size_t e = n - i < ENS_BLOCK ? n : i + ENS_BLOCK;
        R p = (R)0;
        for (size_t j = i; j < e; j++) {
            R d = x[j] * s - mean;
            p += d * d;
        }
        tot += p;
    }
    return mx * FN(emdi_sqrt)(tot / (R)n);
}

/* 1 if x[n] has >= 3 extrema with at least one maximum and one minimum,
 * counted as scan() (extrema_tmpl.h) does: an extremum lies between consecutive
 * non-zero steps of opposite sign; a flat run between them is one extremum
 * (none with EMD_PLATEAU_DROP); flat runs touching an end are none */
static int
ens_three_extrema(const R *x, size_t n, int32_t plateau)
{
    size_t nM = 0, nm = 0, i = 1;
    while (i < n && x[i] == x[i - 1])
        i++;
    if (i >= n)
        return 0;
    int up = x[i] > x[i - 1], flat = 0;
    for (i++; i < n; i++) {
        if (x[i] == x[i - 1]) {
            flat = 1;
            continue;
        }
        int up1 = x[i] > x[i - 1];
        if (up1 != up && !(flat && plateau == EMD_PLATEAU_DROP)) {
            if (up)
                nM++;
            else
                nm++;
        }
        up = up1;
        flat = 0;
    }
    return nM >= 1 && nm >= 1 && nM + nm >= 3;
}

/* ------------------------------------------------------------------------ */
/* noise                                                                    */
/* ------------------------------------------------------------------------ */

/* h(k): the splitmix64 finaliser of seed + (k + 1) * 0x9E3779B97F4A7C15, i.e.
 * output k + 1 of splitmix64 started at seed (all mod 2^64) */
static uint64_t
ens_hash(uint64_t seed, uint64_t k)
{
    uint64_t z = seed + (k + 1u) * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* v 2^-bits for an integer 0 <= v < 2^53 (bits = 51 or 53): exact in
 * double; in float from two exact parts (24 + up to 29 bits), float only */
static R
ens_unit(uint64_t v, int bits)
{
#if EMD_R_IS_F32
    R hi = (R)(uint32_t)(v >> 29);
    R lo = (R)(uint32_t)(v & 0x1FFFFFFFu);
    return (hi + lo * 0x1p-29f) * (bits == 53 ? 0x1p-24f : 0x1p-22f);
#else
    return (R)v * (bits == 53 ? 0x1p-53 : 0x1p-51);
#endif
}

/* ln u1, u1 = v1 2^-53 (v1 odd, < 2^53).  f32: for u1 >= 1/2 from the exact
 * complement d = 1 - u1 as -2 atanh(d / (2 - d)) (u1 rounded to float would
 * lose the radius of small samples); below, emdi_log of u1 in float */
static R
ens_log_u1(uint64_t v1)
{
#if EMD_R_IS_F32
    if ((v1 >> 52) != 0) {
        R d = ens_unit(((uint64_t)1 << 53) - v1, 53);
        R s = d / ((R)2 - d), s2 = s * s, t = s, sum = (R)0; /* s <= 1/3 */
        for (int k = 1; k <= 15; k += 2) {
            sum += t / (R)k;
            t *= s2;
        }
        return (R)-2 * sum;
    }
#endif
    return FN(emdi_log)(ens_unit(v1, 53));
}

/*
 * The noise w[0..n-1] of member m (libemd(3), docs/libemd.md "Ensembles"):
 *   pair p = floor(i / 2) mod 2^32, counter c = (m << 32 | p), mod 2^64:
 *   h0 = h(2c), h1 = h(2c + 1)                 (h above; m < 2^31 injective)
 *   u1 = ((h0 >> 11) | 1) 2^-53                in (0, 1), odd multiples of 2^-53
 *   u2 = (h1 >> 11) 2^-53                      in [0, 1)
 *   w[2p] = sqrt(-2 ln u1) cos(2 pi u2),  w[2p + 1] = sqrt(-2 ln u1) sin(2 pi u2)
 * (an odd n drops the last sine).  Member m reads splitmix64(seed) outputs
 * m 2^33 + 1 ... m 2^33 + 2^33.  Evaluation: the quadrant q = floor(4 u2)
 * is taken from the two top bits, sincos of (pi/2) frac(4 u2) rotated by q;
 * f64 in double with emdi_log / emdi_sqrt / emdi_sincos; f32 the same in
 * float (ln u1 near 1 from 1 - u1, ens_log_u1).
 */
EMD_API void
FN(emd_noise)(uint64_t seed, uint32_t member, R *w, size_t n)
{
    if (w == NULL)
        return;
    const uint64_t base = (uint64_t)member << 33;
    for (size_t i = 0; i < n; i += 2) {
        uint64_t k = base | ((uint64_t)(uint32_t)(i >> 1) << 1);
        uint64_t h0 = ens_hash(seed, k), h1 = ens_hash(seed, k | 1u);
        R rad = FN(emdi_sqrt)((R)-2 * ens_log_u1((h0 >> 11) | 1u));
        uint64_t v2 = h1 >> 11;
        R f = ens_unit(v2 & (((uint64_t)1 << 51) - 1u), 51), sn, cs;
        FN(emdi_sincos)((R)1.57079632679489661923 * f, &sn, &cs);
        R c, s;
        switch ((unsigned)(v2 >> 51)) { /* + q pi/2 */
        case 0:
            c = cs;
            s = sn;
            break;
        case 1:
            c = -sn;
            s = cs;
            break;
        case 2:
            c = -cs;
            s = -sn;
            break;
        default:
            c = sn;
            s = -cs;
            break;
        }
        w[i] = rad * c;
        if (i + 1 < n)
            w[i + 1] = rad * s;
    }
}

/* ------------------------------------------------------------------------ */
/* workspace                                                                */
/* ------------------------------------------------------------------------ */

/* An option (double, finite, >= 0 or its negation) in R.  f32: (float)d
 * by emdi_d2f (round to nearest even in integer operations, so that the f32
 * object needs no soft-double routine), then results below FLT_MIN flush to
 * 0 and an overflow gives FLT_MAX: the noise amplitude stays finite. */
static R
ens_opt_r(double d)
{
#if EMD_R_IS_F32
    R f = emdi_d2f(d), a = rabs(f);
    if (a < FLT_MIN)
        return (R)0;
    if (a > FLT_MAX)
        return f < (R)0 ? -FLT_MAX : FLT_MAX;
    return f;
#else
    return d;
#endif
}

/* loads and validates both option sets; *io = inner options with max_imfs
 * M - 1; returns M (0 = invalid) */
static size_t
ens_load(size_t n, const emd_opts *o, const emd_ens_opts *e, emd_opts *io, emd_ens_opts *eo)
{
    if (emdi_ens_opts_load(eo, e) != EMD_OK || emdi_opts_load(io, o) != EMD_OK)
        return 0;
    if ((io->flags & EMD_F_LEAN) ||
        !(emdi_dle(io->regroup, 0.0) && emdi_dle(0.0, io->regroup))) /* members use the step API */
        return 0;
    size_t M = emd_ens_rows(n, eo);
    if (M < 2)
        return 0;
    io->max_imfs = (uint32_t)(M - 1u);
    return M;
}

/* bytes of the layout for n samples and the inner options io; fills the
 * offsets of *h (may be NULL); 0 on overflow or an invalid n */
static size_t
ens_layout(size_t n, const emd_opts *io, EST *h)
{
    size_t eb = FN(emd_workspace_size)(n, io); /* also bounds n (<= SIZE_MAX / 64) */
    if (eb == 0)
        return 0;
    size_t vec = emdi_align_up(n * sizeof(R));
    size_t pos = emdi_align_up(sizeof(EST));
    if (eb > SIZE_MAX - pos || 2u * vec > SIZE_MAX - pos - eb)
        return 0;
    if (h != NULL) {
        h->off_emd = (uint64_t)pos;
        h->emd_bytes = (uint64_t)eb;
        h->off_a = (uint64_t)(pos + eb);
        h->off_b = (uint64_t)(pos + eb + vec);
    }
    return pos + eb + 2u * vec;
}

EMD_API size_t
FN(emd_ens_workspace_size)(size_t n, const emd_opts *o, const emd_ens_opts *e)
{
    emd_opts io;
    emd_ens_opts eo;
    if (ens_load(n, o, e, &io, &eo) == 0)
        return 0;
    return ens_layout(n, &io, NULL);
}

EMD_API int
FN(emd_ens_init)(EST **out, void *mem, size_t bytes, size_t n, const emd_opts *o,
                 const emd_ens_opts *e)
{
    if (out == NULL || mem == NULL || o == NULL || e == NULL)
        return EMD_EINVAL;
    emd_opts io;
    emd_ens_opts eo;
    if (emdi_ens_opts_load(&eo, e) != EMD_OK || emdi_opts_load(&io, o) != EMD_OK ||
        (io.flags & EMD_F_LEAN) || !(emdi_dle(io.regroup, 0.0) && emdi_dle(0.0, io.regroup)))
        return emd_opts_check(o) == EMD_ENOTBUILT ? EMD_ENOTBUILT : EMD_EINVAL;
    if (n < EMD_MIN_SAMPLES)
        return EMD_ESHORT;
    size_t M = emd_ens_rows(n, &eo); /* >= 2 */
    io.max_imfs = (uint32_t)(M - 1u);
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    /* the header is built in place after the inner workspace (behind it)
     * was set up, not in a local copy: small frames on an MCU */
    size_t need = ens_layout(n, &io, NULL);
    if (need == 0)
        return EMD_EINVAL;
    if (bytes < need)
        return EMD_ESPACE;
    size_t off = emdi_align_up(sizeof(EST));
    ST *inner = NULL;
    int rc =
        FN(emd_init)(&inner, (unsigned char *)mem + off, FN(emd_workspace_size)(n, &io), n, &io);
    if (rc != EMD_OK)
        return rc;
    EST *st = (EST *)mem;
    memset(st, 0, sizeof *st);
    (void)ens_layout(n, &io, st);
    st->magic = ENS_MAGIC;
    st->abi = EMDI_ABI;
    st->elem = (uint32_t)sizeof(R);
    st->state = EMDI_READY;
    st->n = (uint64_t)n;
    st->bytes = (uint64_t)need;
    st->rows = (uint64_t)M;
    st->o = io;
    st->e = eo;
    /* the only double -> R conversions of the ensembles */
    st->noise = ens_opt_r(eo.noise);
    st->tol = ens_opt_r(io.residue_tol);
#if EMD_R_IS_F32
    if (st->tol < (R)1e-5)
        st->tol = (R)1e-5;
#endif
    *out = st;
    return EMD_OK;
}

/* ------------------------------------------------------------------------ */
/* EEMD                                                                     */
/* ------------------------------------------------------------------------ */

/* The M rows of member i: stored into rows (add = 0; unreached IMF rows are
 * 0) or added to them (add = 1, through the vector A; unreached rows get
 * + 0, exactly what adding the stored rows does).  x finite. */
static int
ens_eemd_run(EST *st, const R *x, uint32_t member, R *rows, size_t ld, int add)
{
    size_t n = (size_t)st->n, M = (size_t)st->rows;
    ST *in = ens_inner(st);
    R *A = EPTR(st, st->off_a);
    R a = st->noise * ens_std(x, n);
    int rc;
    if (a != (R)0) {
        FN(emd_noise)(st->e.seed, member, A, n);
        for (size_t i = 0; i < n; i++)
            A[i] = x[i] + a * A[i];
        rc = FN(emd_begin)(in, A);
    } else {
        rc = FN(emd_begin)(in, x); /* y = x exactly: EMD bit for bit */
    }
    if (rc != EMD_OK)
        return rc;
    size_t k = 0;
    for (; k + 1 < M; k++) {
        R *row = rows + k * ld;
        rc = FN(emd_next)(in, add ? A : row, NULL);
        if (rc == EMD_DONE || rc == EMD_TRUNCATED)
            break;
        if (rc != EMD_OK)
            return rc;
        if (add)
            for (size_t i = 0; i < n; i++)
                row[i] += A[i];
    }
    for (; k + 1 < M; k++) {
        R *row = rows + k * ld;
        if (add)
            for (size_t i = 0; i < n; i++)
                row[i] += (R)0;
        else
            memset(row, 0, n * sizeof(R));
    }
    R *res = rows + (M - 1u) * ld;
    rc = FN(emd_residual)(in, add ? A : res);
    if (rc != EMD_OK)
        return rc;
    if (add)
        for (size_t i = 0; i < n; i++)
            res[i] += A[i];
    return EMD_OK;
}

/* common argument checks of the row-writing calls */
static int
ens_rows_ok(const EST *st, size_t ld)
{
    size_t n = (size_t)st->n, M = (size_t)st->rows;
    if (ld < n || ld > SIZE_MAX / sizeof(R) / M)
        return 0;
    return 1;
}

EMD_API int
FN(emd_eemd_member)(EST *st, const R *x, uint32_t member, R *rows, size_t ld)
{
    int rc = ens_check(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL || rows == NULL || member >= st->e.members || !ens_rows_ok(st, ld))
        return EMD_EINVAL;
    if (!ens_finite(x, (size_t)st->n))
        return EMD_ENONFINITE;
    return ens_eemd_run(st, x, member, rows, ld, 0);
}

/* ------------------------------------------------------------------------ */
/* CEEMDAN                                                                  */
/* ------------------------------------------------------------------------ */

/* The end of a CEEMDAN member: d = IMF1(r + B) - B with B = b E / std(E)
 * when mode = 1 (B holds E, the member's noise mode of this stage, not yet
 * scaled) and std(E) > 0; else d = IMF1(r) exactly.  IMF1 of a signal
 * without one is 0.  d may be the vector A; r finite. */
static int
ens_ceemdan_finish(EST *st, const R *r, R b, int mode, R *d)
{
    size_t n = (size_t)st->n;
    ST *in = ens_inner(st);
    R *A = EPTR(st, st->off_a), *B = EPTR(st, st->off_b);
    int have = 0, rc;
    if (mode) {
        R s = ens_std(B, n);
        if (s > (R)0) {
            R beta = b / s;
            for (size_t i = 0; i < n; i++)
                B[i] *= beta;
            have = 1;
        }
    }
    if (have) {
        for (size_t i = 0; i < n; i++)
            A[i] = r[i] + B[i];
        rc = FN(emd_begin)(in, A);
    } else {
        rc = FN(emd_begin)(in, r);
    }
    if (rc != EMD_OK)
        return rc;
    rc = FN(emd_next)(in, d, NULL); /* d may be A: emd_begin copied it */
    if (rc == EMD_DONE || rc == EMD_TRUNCATED)
        memset(d, 0, n * sizeof(R));
    else if (rc != EMD_OK)
        return rc;
    if (have)
        for (size_t i = 0; i < n; i++)
            d[i] -= B[i];
    return EMD_OK;
}

/* d = IMF1(r + B) - B, B = b E / std(E), E the (stage+1)-th EMD mode of the
 * member's noise, b = noise std(r); B = 0 when b = 0 or the noise has fewer
 * modes (then d = IMF1(r) exactly).  The noise is sifted from its start:
 * stage + 1 modes.  d may be the vector A; r finite, 0 <= stage <= M - 2. */
static int
ens_ceemdan_run(EST *st, const R *r, uint32_t stage, uint32_t member, R *d)
{
    size_t n = (size_t)st->n;
    ST *in = ens_inner(st);
    R *A = EPTR(st, st->off_a), *B = EPTR(st, st->off_b);
    R b = st->noise * ens_std(r, n);
    int mode = 0, rc;
    if (b != (R)0) {
        FN(emd_noise)(st->e.seed, member, A, n);
        rc = FN(emd_begin)(in, A);
        if (rc != EMD_OK)
            return rc;
        for (uint32_t j = 0; j <= stage; j++) {
            rc = FN(emd_next)(in, B, NULL);
            if (rc != EMD_OK)
                break;
        }
        if (rc < 0)
            return rc;
        mode = rc == EMD_OK;
    }
    return ens_ceemdan_finish(st, r, b, mode, d);
}

/* ---- the noise-mode cache ----------------------------------------------
 * A slot holds one member's noise residue after the modes already taken,
 * so that the next stage sifts one noise mode instead of stage + 1: a
 * header (below), then n reals.  The inner engine resumes from it in the
 * state emd_next() left (ens_resume), which gives the same bits as sifting
 * the noise again from its start.  Without a merge of IEMD modes that
 * state is the residue, max|w|, and the counts of IMFs and candidates. */
#if EMD_R_IS_F32
#define ENS_SLOT_MAGIC 0x45435333u /* "ECS3" */
#else
#define ENS_SLOT_MAGIC 0x45435336u /* "ECS6" */
#endif

typedef struct ens_slot {
    uint32_t magic;
    uint32_t member;
    uint32_t next;  /* the stage this slot serves next */
    int32_t status; /* 1: residue held; 0: the noise has no further mode; < 0: error */
    uint64_t seed;
    uint64_t n;
    R xmax; /* max |w| of the member's noise (the engine's xmax) */
} ens_slot;

static size_t
ens_slot_off(void)
{
    return emdi_align_up(sizeof(ens_slot));
}

/* bytes of one slot for n samples; 0 on overflow */
static size_t
ens_slot_bytes(size_t n)
{
    if (n > (SIZE_MAX - 64u) / sizeof(R))
        return 0;
    return ens_slot_off() + emdi_align_up(n * sizeof(R));
}

/* the cache helps (and is used) when the inner run carries no state
 * between IMFs beyond ens_resume's: no IEMD merge; and with noise */
static int
ens_cacheable(const EST *st)
{
    return st->noise != (R)0 && !(st->o.method == EMD_METHOD_IEMD && st->o.merge);
}

/* the inner engine as emd_next() leaves it after k IMFs of the noise whose
 * residue is res and max |w| xmax */
static void
ens_resume(ST *in, const R *res, R xmax, uint32_t k)
{
    emdi_hdr *h = &in->h;
    memcpy((unsigned char *)in + (size_t)h->off_r, res, (size_t)h->n * sizeof(R));
#if EMD_R_IS_F32
    h->f_xmax = xmax;
    h->f_pend_scale = (R)0;
    h->f_prev_scale = (R)0;
#else
    h->xmax = xmax;
    h->pend_scale = (R)0;
    h->prev_scale = (R)0;
#endif
    h->n_imfs = k;
    h->n_extract = k;
    h->pending = 0;
    h->truncated = 0;
    h->exhausted = 0;
#if EMDI_SIMD
    /* as emd_begin: the workspace may have been copied to another machine
     * since (emd_attach's contract does not reach the inner workspace) */
    h->avx2 = (uint32_t)emdi_cpu_avx2();
#endif
    h->state = EMDI_RUNNING;
}

static R
ens_inner_xmax(const ST *in)
{
#if EMD_R_IS_F32
    return in->h.f_xmax;
#else
    return in->h.xmax;
#endif
}

/* ens_ceemdan_run with the slot sl (ens_slot_bytes(n) bytes, aligned) of
 * member `member`: the same d bit for bit.  A slot that does not continue
 * this member's previous stage (and every slot at stage 0) is rebuilt by
 * sifting the noise from its start; the slot then serves stage + 1. */
static int
ens_ceemdan_slot(EST *st, const R *r, uint32_t stage, uint32_t member, void *sl, R *d)
{
    if (!ens_cacheable(st))
        return ens_ceemdan_run(st, r, stage, member, d);
    size_t n = (size_t)st->n;
    ST *in = ens_inner(st);
    R *A = EPTR(st, st->off_a), *B = EPTR(st, st->off_b);
    ens_slot *hd = (ens_slot *)sl;
    R *W = (R *)(void *)((unsigned char *)sl + ens_slot_off());
    R b = st->noise * ens_std(r, n);
    int rc, live = 0;
    if (stage == 0 || hd->magic != ENS_SLOT_MAGIC || hd->member != member || hd->next != stage ||
        hd->seed != st->e.seed || hd->n != (uint64_t)n) {
        FN(emd_noise)(st->e.seed, member, A, n);
        rc = FN(emd_begin)(in, A);
        if (rc != EMD_OK)
            return rc;
        hd->magic = ENS_SLOT_MAGIC;
        hd->member = member;
        hd->seed = st->e.seed;
        hd->n = (uint64_t)n;
        hd->xmax = ens_inner_xmax(in);
        hd->status = 1;
        for (uint32_t j = 0; j < stage; j++) {
            rc = FN(emd_next)(in, B, NULL);
            if (rc != EMD_OK) {
                hd->status = rc < 0 ? rc : 0;
                break;
            }
        }
        live = 1;
    }
    int mode = 0;
    if (hd->status == 1) {
        if (!live)
            ens_resume(in, W, hd->xmax, stage);
        rc = FN(emd_next)(in, B, NULL);
        if (rc == EMD_OK) {
            rc = FN(emd_residual)(in, W);
            if (rc != EMD_OK)
                return rc;
            mode = 1;
        } else {
            hd->status = rc < 0 ? rc : 0;
        }
    }
    hd->next = stage + 1u;
    if (b == (R)0)
        return ens_ceemdan_finish(st, r, b, 0, d);
    if (hd->status < 0)
        return hd->status;
    return ens_ceemdan_finish(st, r, b, mode, d);
}

EMD_API size_t
FN(emd_ceemdan_cache_size)(size_t n, uint32_t members)
{
    size_t s = ens_slot_bytes(n);
    if (n < EMD_MIN_SAMPLES || s == 0 || (members != 0 && s > SIZE_MAX / members))
        return 0;
    return s * (size_t)members;
}

EMD_API int
FN(emd_ceemdan_member)(EST *st, const R *r, uint32_t stage, uint32_t member, R *d)
{
    int rc = ens_check(st);
    if (rc != EMD_OK)
        return rc;
    if (r == NULL || d == NULL || member >= st->e.members || (uint64_t)stage + 2u > st->rows)
        return EMD_EINVAL;
    if (!ens_finite(r, (size_t)st->n))
        return EMD_ENONFINITE;
    return ens_ceemdan_run(st, r, stage, member, d);
}

EMD_API int
FN(emd_ceemdan_member_cached)(EST *st, const R *r, uint32_t stage, uint32_t member, R *d,
                              void *slot, size_t slot_bytes)
{
    int rc = ens_check(st);
    if (rc != EMD_OK)
        return rc;
    if (r == NULL || d == NULL || slot == NULL || member >= st->e.members ||
        (uint64_t)stage + 2u > st->rows)
        return EMD_EINVAL;
    if (((uintptr_t)slot & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (slot_bytes < ens_slot_bytes((size_t)st->n))
        return EMD_ESPACE;
    if (!ens_finite(r, (size_t)st->n))
        return EMD_ENONFINITE;
    return ens_ceemdan_slot(st, r, stage, member, slot, d);
}

static int
ens_more(const EST *st, R xmax, const R *r)
{
    size_t n = (size_t)st->n;
    if (!(ens_maxabs(r, n) > st->tol * xmax))
        return 0;
    return ens_three_extrema(r, n, st->o.plateau);
}

EMD_API int
FN(emd_ceemdan_more)(const EST *st, const R *x, const R *r)
{
    int rc = ens_check(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL || r == NULL)
        return EMD_EINVAL;
    size_t n = (size_t)st->n;
    if (!ens_finite(x, n) || !ens_finite(r, n))
        return EMD_ENONFINITE;
    return ens_more(st, ens_maxabs(x, n), r);
}

/* ------------------------------------------------------------------------ */
/* the whole ensemble                                                       */
/* ------------------------------------------------------------------------ */

/* the whole decomposition; CEEMDAN keeps the noise residues of the first
 * `slots` members in cache[slots][slot bytes] (0: none) */
static int
ens_decompose(EST *st, const R *x, R *rows, size_t ld, size_t *n_rows, unsigned char *cache,
              size_t slots)
{
    int rc;
    size_t n = (size_t)st->n, M = (size_t)st->rows;
    uint32_t members = st->e.members;
    if (*n_rows < M)
        return EMD_ESPACE;
    if (!ens_finite(x, n))
        return EMD_ENONFINITE;
    const R div = (R)members;
    if (st->e.method == EMD_ENS_EEMD) {
        /* sum_i rows(i) in member order (member 0 stored, the others added),
         * then / members */
        for (uint32_t i = 0; i < members; i++) {
            rc = ens_eemd_run(st, x, i, rows, ld, i > 0);
            if (rc != EMD_OK)
                return rc;
        }
        for (size_t k = 0; k < M; k++) {
            R *row = rows + k * ld;
            for (size_t t = 0; t < n; t++)
                row[t] /= div;
        }
    } else {
        R *res = rows + (M - 1u) * ld;
        R *A = EPTR(st, st->off_a);
        R xmax = ens_maxabs(x, n);
        size_t sb = ens_slot_bytes(n);
        memmove(res, x, n * sizeof(R));
        size_t k = 0;
        for (; k + 1 < M; k++) {
            if (!ens_more(st, xmax, res))
                break;
            R *row = rows + k * ld;
            for (uint32_t i = 0; i < members; i++) {
                R *di = i > 0 ? A : row;
                if (i < slots)
                    rc = ens_ceemdan_slot(st, res, (uint32_t)k, i, cache + i * sb, di);
                else
                    rc = ens_ceemdan_run(st, res, (uint32_t)k, i, di);
                if (rc != EMD_OK)
                    return rc;
                if (i > 0)
                    for (size_t t = 0; t < n; t++)
                        row[t] += A[t];
            }
            for (size_t t = 0; t < n; t++) {
                row[t] /= div;
                res[t] -= row[t];
            }
        }
        for (; k + 1 < M; k++)
            memset(rows + k * ld, 0, n * sizeof(R));
    }
    /* the sum of the members overflows when |x| is near the largest R
     * (members times it): refused, never returned as rows */
    for (size_t k = 0; k < M; k++)
        if (!ens_finite(rows + k * ld, n))
            return EMD_ENONFINITE;
    *n_rows = M;
    return EMD_OK;
}

EMD_API int
FN(emd_ens_decompose)(EST *st, const R *x, R *rows, size_t ld, size_t *n_rows)
{
    int rc = ens_check(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL || rows == NULL || n_rows == NULL || !ens_rows_ok(st, ld))
        return EMD_EINVAL;
    return ens_decompose(st, x, rows, ld, n_rows, NULL, 0);
}

EMD_API int
FN(emd_ens_decompose_cached)(EST *st, const R *x, R *rows, size_t ld, size_t *n_rows, void *cache,
                             size_t cache_bytes)
{
    int rc = ens_check(st);
    if (rc != EMD_OK)
        return rc;
    if (x == NULL || rows == NULL || n_rows == NULL || !ens_rows_ok(st, ld) ||
        (cache == NULL && cache_bytes != 0))
        return EMD_EINVAL;
    if (((uintptr_t)cache & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    size_t slots = cache_bytes / ens_slot_bytes((size_t)st->n);
    if (slots > st->e.members)
        slots = st->e.members;
    return ens_decompose(st, x, rows, ld, n_rows, (unsigned char *)cache, slots);
}

#undef EPTR
#undef ENS_SLOT_MAGIC
#undef ENS_MAGIC
#undef ENS_BLOCK
