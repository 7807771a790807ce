/* libemd engine, the working context: the opaque handle ST, the layout
 * macros PTR/CPTR (workspace offsets to arrays) and ROPT/RRUN (real options and
 * run state), and ctx, the pointers derived from the offsets for one call.
 * Uses emd_internal.h (emdi_hdr) only; emd_inst.h undefines the macros after
 * lean_tmpl.h, their last user. */

struct ST {
    emdi_hdr h;
};

#define PTR(st, off)  ((R *)(void *)((unsigned char *)(st) + (size_t)(off)))
#define CPTR(st, off) ((const R *)(const void *)((const unsigned char *)(st) + (size_t)(off)))

/* The real-typed options and run state: ROPT(c, name) is option `name` as R
 * (f32: the float copy made by emd_init; f64: the double option itself),
 * RRUN(h, name) a real of the run state in the header. */
#if EMD_R_IS_F32
#define ROPT(c, name) ((c)->hd->f_##name)
#define RRUN(h, name) ((h)->f_##name)
#else
#define ROPT(c, name) ((c)->hd->o.name)
#define RRUN(h, name) ((h)->name)
#endif

typedef struct ctx {
    size_t n;
    const emd_opts *o;
    const emdi_hdr *hd;
    R *r, *h, *m, *a, *k[5];
    uint32_t *seg;
    uint32_t seg1[2]; /* the single segment when there is no segment array */
    size_t nseg, cap_k, cap_seg, half;
    R knot_tol;
    R tiny; /* residue_tol * max|x|: smaller residues and candidates are negligible */
#if EMDI_SIMD
    int avx2; /* the twins of the hot loops: 0 _base, 1 _avx2, 2 _avx512 (emd_internal.h) */
#endif
} ctx;

static void
ctx_load(ctx *c, ST *st)
{
    emdi_hdr *h = &st->h;
    c->n = (size_t)h->n;
    c->o = &h->o;
    c->hd = h;
    c->r = PTR(st, h->off_r);
    c->h = PTR(st, h->off_h);
    c->m = h->off_m ? PTR(st, h->off_m) : NULL;
    c->a = h->off_a ? PTR(st, h->off_a) : NULL;
    for (int i = 0; i < 5; i++)
        c->k[i] = h->off_k[i] ? PTR(st, h->off_k[i]) : NULL;
    c->seg = h->off_seg ? (uint32_t *)(void *)((unsigned char *)st + (size_t)h->off_seg) : c->seg1;
    c->cap_k = (size_t)h->cap_k;
    c->cap_seg = (size_t)h->cap_seg;
    c->half = c->cap_k / 2;
    c->nseg = 1;
#if EMDI_SIMD
    c->avx2 = (int)h->avx2;
#endif
    R tol = ROPT(c, residue_tol);
#if EMD_R_IS_F32
    if (tol < (R)1e-5)
        tol = (R)1e-5;
#endif
    c->tiny = tol * RRUN(h, xmax);
    /* knots closer than this are merged (docs/emd-algorithms.md §3.4) */
#if EMD_R_IS_F32
    c->knot_tol = (R)1e-4 + (R)c->n * (R)4 * FLT_EPSILON;
#else
    c->knot_tol = (R)1e-9 * (R)c->n;
#endif
}
