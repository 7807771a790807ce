/*
 * Block processing of an endless stream (emd_block_*): successive blocks of
 * `block` samples that overlap by `overlap` samples are decomposed with the
 * workspace of one block, and the rows of consecutive blocks are stitched by
 * a raised-cosine cross-fade over the overlap.  Memory is fixed by the block
 * length: the state holds the input block, the previous block's rows over
 * the overlap and one emd workspace; the caller's output rows hold the block
 * being decomposed.
 *
 * Instantiated per real type (emd_inst.h) after the engine and emd_math_tmpl.h with
 *   R, FN(x), BST (the opaque block type), BMAGIC, EMD_R_IS_F32.
 *
 * Stitching: block j covers stream samples [jH, jH + N), H = N - M.  The
 * samples [jH, jH + M) are covered by block j - 1 (its last M) and block j
 * (its first M) and take w(t) prev + (1 - w(t)) cur, w(t) = (1 + cos(pi (t +
 * 1/2) / M)) / 2, so the weight of each block falls to 0 where its own end
 * effect is largest; w(t) + w(M - 1 - t) = 1.  Each block's rows sum to its
 * input, hence the stitched rows sum to the stream (partition of unity).
 * Rows: rows - 1 IMF rows (zero where a block has fewer IMFs) and the
 * residue last, so IMF k of one block is stitched to IMF k of the next.
 */

#define BPTR(st, off) ((R *)(void *)((unsigned char *)(st) + (size_t)(off)))

#ifndef EMDI_BLK_HDR_DEFINED
#define EMDI_BLK_HDR_DEFINED
#include "emd/emd_static.h"
enum { EMDI_BLK_ABI = 1u };
/* State header at the start of the caller's memory; offsets only. */
typedef struct emdi_blk {
    uint32_t magic, abi, elem, reserved;
    uint64_t block, overlap, rows; /* N, M, rows (IMFs + residue) */
    uint64_t bytes;                /* bytes used */
    uint64_t fill;                 /* samples in the input buffer */
    uint64_t have_tail;            /* the tail holds the previous block's rows */
    uint64_t blocks;               /* blocks decomposed in this stream */
    uint64_t off_x, off_tail, off_ws, ws_bytes;
    emd_opts o; /* validated options, max_imfs = rows - 1 */
} emdi_blk;
/* emd_static.h's number for it (C99: an array of negative size on drift) */
typedef char
    emdi_static_block_hdr[EMD_STATIC_BLOCK_HDR_BYTES ==
                                  (sizeof(emdi_blk) + (EMD_ALIGN - 1)) / EMD_ALIGN * EMD_ALIGN
                              ? 1
                              : -1];
/* The layout part of the header (kept small: frames on an MCU). */
typedef struct emdi_blk_off {
    uint64_t off_x, off_tail, off_ws, ws_bytes;
} emdi_blk_off;
#endif

struct BST {
    emdi_blk b;
};

/* Layout; 0 on invalid arguments or overflow. */
static size_t
FN(blk_layout)(size_t N, size_t M, size_t rows, const emd_opts *o, emdi_blk_off *h)
{
    if (N < EMD_MIN_SAMPLES || rows < 1 || M > N / 2u || rows > (size_t)UINT32_MAX)
        return 0;
    size_t ws = FN(emd_workspace_size)(N, o);
    if (ws == 0)
        return 0;
    size_t pos = emdi_align_up(sizeof(emdi_blk)), ox = pos;
    if (N > (SIZE_MAX - pos) / sizeof(R) / 2u)
        return 0;
    pos = emdi_align_up(pos + N * sizeof(R));
    size_t ot = pos;
    if (M != 0 && rows > (SIZE_MAX / 4u) / M / sizeof(R))
        return 0;
    size_t tb = rows * M * sizeof(R);
    if (tb > SIZE_MAX / 4u - pos)
        return 0;
    pos = emdi_align_up(pos + tb);
    size_t ow = pos;
    if (ws > SIZE_MAX - pos)
        return 0;
    pos += ws;
    if (h != NULL) {
        h->off_x = ox;
        h->off_tail = ot;
        h->off_ws = ow;
        h->ws_bytes = ws;
    }
    return pos;
}

/* Options with max_imfs = rows - 1: EMD_OK, EMD_EINVAL, EMD_ENOTBUILT. */
static int
FN(blk_opts)(emd_opts *c, const emd_opts *o, size_t rows)
{
    int rc = emdi_opts_load(c, o);
    if (rc != EMD_OK)
        return rc;
    if (rows < 2 || rows > (size_t)UINT32_MAX)
        return EMD_EINVAL;
    c->max_imfs = (uint32_t)(rows - 1u);
    if (!(emdi_dle(c->regroup, 0.0) && emdi_dle(0.0, c->regroup))) /* fixed rows */
        return EMD_EINVAL;
    return emd_opts_check(c);
}

EMD_API size_t
FN(emd_block_size)(size_t block, size_t overlap, size_t rows, const emd_opts *o)
{
    emd_opts c;
    if (FN(blk_opts)(&c, o, rows) != EMD_OK)
        return 0;
    return FN(blk_layout)(block, overlap, rows, &c, NULL);
}

static int
FN(blk_check)(const BST *st)
{
    if (st == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)(const void *)st & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    const emdi_blk *b = &st->b;
    if (b->magic != BMAGIC || b->abi != EMDI_BLK_ABI || b->elem != sizeof(R))
        return EMD_ESTATE;
    if (b->fill > b->block || b->have_tail > 1u)
        return EMD_ESTATE;
    return EMD_OK;
}

EMD_API int
FN(emd_block_init)(BST **out, void *mem, size_t bytes, size_t block, size_t overlap, size_t rows,
                   const emd_opts *o)
{
    if (out == NULL || mem == NULL || o == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    emd_opts c;
    int rc = FN(blk_opts)(&c, o, rows);
    if (rc != EMD_OK)
        return rc; /* EMD_EINVAL or EMD_ENOTBUILT */
    if (block < EMD_MIN_SAMPLES)
        return EMD_ESHORT;
    size_t need = FN(blk_layout)(block, overlap, rows, &c, NULL);
    if (need == 0)
        return EMD_EINVAL;
    if (bytes < need)
        return EMD_ESPACE;
    BST *st = (BST *)mem;
    emdi_blk_off off;
    (void)FN(blk_layout)(block, overlap, rows, &c, &off);
    memset(&st->b, 0, sizeof(st->b));
    st->b.off_x = off.off_x;
    st->b.off_tail = off.off_tail;
    st->b.off_ws = off.off_ws;
    st->b.ws_bytes = off.ws_bytes;
    st->b.magic = BMAGIC;
    st->b.abi = EMDI_BLK_ABI;
    st->b.elem = (uint32_t)sizeof(R);
    st->b.block = (uint64_t)block;
    st->b.overlap = (uint64_t)overlap;
    st->b.rows = (uint64_t)rows;
    st->b.bytes = (uint64_t)need;
    st->b.o = c;
    *out = st;
    return EMD_OK;
}

EMD_API int
FN(emd_block_attach)(BST **out, void *mem, size_t bytes)
{
    if (out == NULL || mem == NULL)
        return EMD_EINVAL;
    if (((uintptr_t)mem & (uintptr_t)(EMD_ALIGN - 1)) != 0)
        return EMD_EALIGN;
    if (bytes < sizeof(emdi_blk))
        return EMD_ESPACE;
    BST *st = (BST *)mem;
    int rc = FN(blk_check)(st);
    if (rc != EMD_OK)
        return rc;
    emdi_blk_off chk;
    const emd_opts *c = &st->b.o;
    if (c->size != sizeof(emd_opts) || emd_opts_check(c) != EMD_OK ||
        (uint64_t)c->max_imfs + 1u != st->b.rows)
        return EMD_ESTATE;
    size_t need =
        FN(blk_layout)((size_t)st->b.block, (size_t)st->b.overlap, (size_t)st->b.rows, c, &chk);
    if (need == 0 || need != st->b.bytes || chk.off_x != st->b.off_x ||
        chk.off_tail != st->b.off_tail || chk.off_ws != st->b.off_ws ||
        chk.ws_bytes != st->b.ws_bytes)
        return EMD_ESTATE;
    if (bytes < need)
        return EMD_ESPACE;
    *out = st;
    return EMD_OK;
}

/* Decompose the L buffered samples into out (rows x ld): IMF rows that the
 * block did not reach are zero, the residue is the last row.  Blocks shorter
 * than EMD_MIN_SAMPLES (only the last one, when overlap < 4) are all residue. */
static EMDI_NOINLINE int
FN(blk_decompose)(BST *st, size_t L, R *out, size_t ld)
{
    emdi_blk *b = &st->b;
    size_t rows = (size_t)b->rows;
    const R *x = BPTR(st, b->off_x);
    size_t got = 1; /* rows written, the residue last */
    int rc = EMD_OK;
    if (L < EMD_MIN_SAMPLES) {
        memcpy(out, x, L * sizeof(R));
    } else {
        ST *ws;
        rc = FN(emd_init)(&ws, BPTR(st, b->off_ws), (size_t)b->ws_bytes, L, &b->o);
        if (rc != EMD_OK)
            return rc;
        got = rows;
        rc = (b->o.flags & EMD_F_LEAN) ? FN(emd_decompose_lean)(ws, x, out, ld, &got, NULL)
                                       : FN(emd_decompose)(ws, x, out, ld, &got, NULL);
        if (rc < 0)
            return rc;
        b->blocks++;
    }
    if (got < rows) { /* the residue to the last row, zeros between */
        memcpy(out + (rows - 1u) * ld, out + (got - 1u) * ld, L * sizeof(R));
        for (size_t k = got - 1u; k + 1u < rows; k++)
            memset(out + k * ld, 0, L * sizeof(R));
    }
    return rc;
}

/* Cross-fade the first M columns of out with the tail of the previous block. */
static void
FN(blk_blend)(BST *st, R *out, size_t ld)
{
    emdi_blk *b = &st->b;
    size_t M = (size_t)b->overlap, rows = (size_t)b->rows;
    const R *tail = BPTR(st, b->off_tail);
    R pi_m = (R)3.14159265358979323846 / (R)M;
    for (size_t t = 0; t < M; t++) {
        R s, c;
        FN(emdi_sincos)(pi_m * ((R)t + (R)0.5), &s, &c);
        R w = (R)0.5 * ((R)1 + c);
        for (size_t k = 0; k < rows; k++) {
            R *o = out + k * ld + t;
            *o = w * tail[k * M + t] + ((R)1 - w) * *o;
        }
    }
}

/* Keep columns [from, from + M) of out as the tail; the last M input samples
 * move to the front of the buffer. */
static void
FN(blk_keep)(BST *st, const R *out, size_t ld, size_t from)
{
    emdi_blk *b = &st->b;
    size_t M = (size_t)b->overlap, rows = (size_t)b->rows;
    R *tail = BPTR(st, b->off_tail), *x = BPTR(st, b->off_x);
    for (size_t k = 0; k < rows; k++)
        memcpy(tail + k * M, out + k * ld + from, M * sizeof(R));
    memmove(x, x + from, M * sizeof(R));
    b->fill = (uint64_t)M;
    b->have_tail = 1u;
}

EMD_API int
FN(emd_block_push)(BST *st, const R *x, size_t n, size_t *used, R *out, size_t ld, size_t *n_out)
{
    int rc = FN(blk_check)(st);
    if (rc != EMD_OK)
        return rc;
    if ((x == NULL && n != 0) || used == NULL || out == NULL || n_out == NULL)
        return EMD_EINVAL;
    emdi_blk *b = &st->b;
    size_t N = (size_t)b->block, M = (size_t)b->overlap;
    if (ld < N || (b->rows > 1 && ld > SIZE_MAX / (size_t)b->rows))
        return EMD_EINVAL;
    *used = 0;
    *n_out = 0;
    size_t fill = (size_t)b->fill, take = N - fill;
    if (take > n)
        take = n;
    R *buf = BPTR(st, b->off_x);
    for (size_t i = 0; i < take; i++) {
        if (!rfinite(x[i])) { /* the samples before it are kept */
            b->fill = (uint64_t)(fill + i);
            *used = i;
            return EMD_ENONFINITE;
        }
        buf[fill + i] = x[i];
    }
    fill += take;
    b->fill = (uint64_t)fill;
    *used = take;
    if (fill < N)
        return EMD_OK;
    rc = FN(blk_decompose)(st, N, out, ld);
    if (rc < 0)
        return rc;
    if (b->have_tail)
        FN(blk_blend)(st, out, ld);
    FN(blk_keep)(st, out, ld, N - M);
    *n_out = N - M;
    return rc;
}

EMD_API int
FN(emd_block_flush)(BST *st, R *out, size_t ld, size_t *n_out)
{
    int rc = FN(blk_check)(st);
    if (rc != EMD_OK)
        return rc;
    if (out == NULL || n_out == NULL)
        return EMD_EINVAL;
    emdi_blk *b = &st->b;
    size_t N = (size_t)b->block, M = (size_t)b->overlap, rows = (size_t)b->rows;
    size_t L = (size_t)b->fill;
    if (ld < N || (rows > 1 && ld > SIZE_MAX / rows))
        return EMD_EINVAL;
    *n_out = 0;
    rc = EMD_OK;
    if (b->have_tail && L == M) { /* no new sample: the tail is final */
        const R *tail = BPTR(st, b->off_tail);
        for (size_t k = 0; k < rows; k++)
            memcpy(out + k * ld, tail + k * M, M * sizeof(R));
    } else if (L > 0) {
        rc = FN(blk_decompose)(st, L, out, ld);
        if (rc < 0)
            return rc;
        if (b->have_tail)
            FN(blk_blend)(st, out, ld);
    }
    *n_out = L;
    b->fill = 0;
    b->have_tail = 0;
    b->blocks = 0;
    return rc;
}

EMD_API size_t
FN(emd_block_count)(const BST *st)
{
    return FN(blk_check)(st) == EMD_OK ? (size_t)st->b.blocks : 0;
}

#undef BPTR
