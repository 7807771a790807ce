/*
 * fuzz_emd -- the libemd API: random options through emd_opts_check and
 * emd_workspace_size, random and adversarial signals (constant, ramps,
 * plateaus, denormals, +-FLT_MAX, alternating signs, huge dynamic range,
 * NaN/inf, very short) through emd_decompose, emd_decompose_lean, the step
 * API with emd_regroup, the block API, and the EEMD / CEEMDAN ensembles
 * with tiny members; f32 and f64.  Every buffer has exactly the size the
 * library asked for, so ASan sees any access outside it.
 * Input: b[0] entry and precision, b[1] preset, b[2] signal kind, b[3]
 * length, b[4] ld extra / rows cut, b[5..6] block and ensemble knobs,
 * b[7..14] four option changes (field, value), then the signal's bytes.
 * Invariants: every status is documented for the call; the workspace size
 * is 0 exactly when the options (or n) are refused; on success every row
 * is finite and the rows add up to the input (CEEMDAN too; EEMD rows are
 * finite) within the rounding of the additions.
 */
#define _POSIX_C_SOURCE 200809L

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <emd/emd.h>

#include "fuzz_common.h"

#define STR2(a) #a
#define STR(a)  STR2(a)

enum { ENTRY_DECOMPOSE, ENTRY_LEAN, ENTRY_STEP, ENTRY_BLOCK, ENTRY_EEMD, ENTRY_CEEMDAN, NENTRY };

struct fz {
    int entry;
    size_t n, ld_extra, rows_cut, aux, aux2;
    emd_opts o;
    emd_ens_opts e;
};

static void *
xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (p == NULL)
        fuzz_fail("out of memory (%zu bytes)", n);
    return p;
}

#define REAL          float
#define SUF           f32
#define REAL_EPS      FLT_EPSILON
#define REAL_TRUE_MIN 1.40129846432481707092e-45L /* 2^-149 */
#include "fuzz_emd_body.h"
#undef REAL
#undef SUF
#undef REAL_EPS
#undef REAL_TRUE_MIN
#define REAL          double
#define SUF           f64
#define REAL_EPS      DBL_EPSILON
#define REAL_TRUE_MIN 4.94065645841246544177e-324L /* 2^-1074 */
#include "fuzz_emd_body.h"
#undef REAL
#undef SUF
#undef REAL_EPS
#undef REAL_TRUE_MIN

static const double dvals[] = {0.0,  -1.0,  0.5,      1.0,       1.5,       1.8,     2.5,
                               3.0,  1e-10, 1e-300,   1e300,     0.05,      0.2,     100.0,
                               -0.5, NAN,   INFINITY, -INFINITY, 1.0000001, 4.9e-324};

/* change field k of o to a value from byte v */
static void
mutate(emd_opts *o, unsigned k, unsigned v)
{
    uint32_t u = v % 24;
    double d = dvals[v % (sizeof dvals / sizeof dvals[0])];
    if (v >= 240)
        u = v == 255 ? UINT32_MAX : v == 254 ? 0x80000000u : (uint32_t)(v - 240) * 7u;
    switch (k % 26) {
    case 0:
        o->method = (int32_t)u;
        break;
    case 1:
        o->mean = (int32_t)u;
        break;
    case 2:
        o->ends = (int32_t)u;
        break;
    case 3:
        o->mirror_n = u;
        break;
    case 4:
        o->spline = (int32_t)u;
        break;
    case 5:
        o->plateau = (int32_t)u;
        break;
    case 6:
        o->refine = (int32_t)u;
        break;
    case 7:
        o->stop = (int32_t)u;
        break;
    case 8:
        o->s_number = v % 12;
        break; /* sift counts small: the time, not */
    case 9:
        o->fixed_sifts = v % 40;
        break; /* the checks, grows with them    */
    case 10:
        o->max_sifts = v % 60;
        break;
    case 11:
        o->max_imfs = u;
        break;
    case 12:
        o->min_seg_halfwaves = u;
        break;
    case 13:
        o->merge = u;
        break;
    case 14:
        o->flags = v < 128 ? (v & 15) : u << 3;
        break;
    case 15:
        o->rilling_t1 = d;
        break;
    case 16:
        o->rilling_t2 = d;
        break;
    case 17:
        o->rilling_alpha = d;
        break;
    case 18:
        o->sd_tol = d;
        break;
    case 19:
        o->rho = d;
        break;
    case 20:
        o->gap_factor = d;
        break;
    case 21:
        o->fixed_period = d;
        break;
    case 22:
        o->rho_merge = d;
        break;
    case 23:
        o->residue_tol = d;
        break;
    case 24:
        o->regroup = d;
        break;
    default:
        o->size = v < 128 ? (uint32_t)sizeof *o - 8 * (v % 4) : u;
        break;
    }
}

/* the signal of kind k from the bytes p[len] */
static void
make_signal(double *x, size_t n, int kind, const uint8_t *p, size_t len, int f32)
{
    double big = f32 ? FLT_MAX : DBL_MAX;
    double tiny = f32 ? ldexp(1.0, -149) : ldexp(1.0, -1074); /* the smallest subnormal */
    size_t i;
#define B(i) (len > 0 ? p[(i) % len] : (uint8_t)(i * 37u))
#define S(i) ((double)(int16_t)(B(2 * (i)) | (B(2 * (i) + 1) << 8)))
    for (i = 0; i < n; i++) {
        switch (kind) {
        case 0:
            x[i] = S(i) * ldexp(1.0, (int)(B(0) % 64) - 32);
            break;
        case 1:
            x[i] = (double)(int8_t)B(0) * 0.25;
            break;
        case 2:
            x[i] = (double)i * ((double)(int8_t)B(0) + 0.5) + (double)(int8_t)B(1);
            break;
        case 3:
            x[i] = (double)(int8_t)B(i / (1 + B(0) % 8));
            break;
        case 4:
            x[i] = (double)(int8_t)B(i) * tiny;
            break;
        case 5: {
            static const double m[] = {1.0, -1.0, 0.0, 0.5, -0.5, 1.0, -1.0, 0.25};
            x[i] = m[B(i) % 8] * big;
            break;
        }
        case 6:
            x[i] = (i % 2 ? -1.0 : 1.0) * (1.0 + (double)B(i) / 8.0);
            break;
        case 7:
            x[i] = sin(0.3 * (double)i * (1.0 + B(0) / 64.0)) + (double)(int8_t)B(i) / 512.0;
            break;
        case 8:
            x[i] = B(i) == 255 ? NAN : B(i) == 254 ? INFINITY : S(i);
            break;
        default:
            x[i] = S(i) * (B(i) & 1 ? 1e30 : 1e-30) * (f32 ? 1e-8 : 1.0);
            break;
        }
    }
#undef B
#undef S
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct fz z;
    double *xd;
    int f32, kind, k;
    uint8_t h[15];

    fuzz_setup("fuzz_emd");
    memset(h, 0, sizeof h);
    memcpy(h, data, size < sizeof h ? size : sizeof h);
    data += size < sizeof h ? size : sizeof h;
    size -= size < sizeof h ? size : sizeof h;

    memset(&z, 0, sizeof z);
    f32 = h[0] & 1;
    z.entry = (h[0] >> 1) % NENTRY;
    if (emd_opts_preset(&z.o, (int32_t)(h[1] % 7)) != EMD_OK) /* 6: refused */
        emd_opts_init(&z.o);
    kind = h[2] % 10;
    z.ld_extra = h[4] % 4;
    z.rows_cut = (h[4] >> 2) % 6;
    z.aux = h[5];
    z.aux2 = h[6];
    if (z.entry == ENTRY_EEMD || z.entry == ENTRY_CEEMDAN) {
        static const double noise[] = {0.2, 0.0, 1.0, 1e-12, 1e6, -0.1, NAN};
        z.n = (size_t)h[3] % 48;
        emd_ens_opts_init(&z.e);
        z.e.method = z.entry == ENTRY_EEMD ? EMD_ENS_EEMD : EMD_ENS_CEEMDAN;
        z.e.members = h[5] % 4;
        z.e.rows = h[6] % 8;
        z.e.seed = h[5] * 977u + h[6];
        z.e.noise = noise[(h[5] >> 4) % 7];
        if (emd_opts_preset(&z.o, EMD_PRESET_EEMD) != EMD_OK)
            fuzz_fail("preset EEMD refused");
        z.o.max_sifts = 50;
    } else {
        z.n = (size_t)h[3] % 200;
    }
    for (k = 0; k < 4; k++)
        if (h[7 + 2 * k] != 0)
            mutate(&z.o, h[7 + 2 * k], h[8 + 2 * k]);
    xd = xmalloc(z.n * sizeof *xd);
    make_signal(xd, z.n, kind, data, size, f32);
    if (f32)
        run_f32(&z, xd);
    else
        run_f64(&z, xd);
    free(xd);
    fuzz_quiet_end();
    return 0;
}
