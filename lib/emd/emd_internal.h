/* libemd internals shared by emd_common.c and the real-type instantiations.
 * Not installed.  Freestanding: only <stddef.h>, <stdint.h>, <float.h>. */
#ifndef EMD_EMD_INTERNAL_H
#define EMD_EMD_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#include <float.h>
#include "emd/emd.h"

/* The four functions GCC requires of a freestanding environment; declared
 * here so that no hosted header is needed. */
void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memmove(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);

#ifdef EMD_DEBUG
#define EMD_ASSERT(c)         \
    do {                      \
        if (!(c))             \
            __builtin_trap(); \
    } while (0)
#else
#define EMD_ASSERT(c) ((void)0)
#endif

/* Keeps a large helper out of its caller so that the frames stay small on
 * a microcontroller (the firmware check allows 256 bytes per frame); the
 * arithmetic is the same either way. */
#if defined(__GNUC__)
#define EMDI_NOINLINE __attribute__((noinline))
#else
#define EMDI_NOINLINE
#endif

/* Speed-ups for 64-bit hosts that cost code size (a second spline solve
 * that runs the two envelopes' sweeps together, ...): the same arithmetic,
 * so the same bits, but left out of 32-bit targets, whose .text is budgeted
 * (the Cortex-M4F firmware).  -DEMDI_HOST_FAST=0 builds the small code on a
 * host too (the tests compare both). */
#ifndef EMDI_HOST_FAST
#if defined(__x86_64__) || defined(__aarch64__) || defined(_M_X64) || defined(_M_ARM64)
#define EMDI_HOST_FAST 1
#else
#define EMDI_HOST_FAST 0
#endif
#endif

/* Run-time CPU dispatch of the hottest loops, host code only (x86-64, GNU
 * C): each is compiled twice, for the baseline ISA and with AVX2 (the
 * `_avx2` twins, target("avx2"), everything they call inlined), and the
 * engine picks one per call from emdi_cpu_avx2() (CPUID and XGETBV, no
 * libgcc, no ifunc, no writable data: the flag lives in the call's ctx).
 * AVX2 without FMA, and libemd is compiled in ISO C mode (-ffp-contract=off):
 * both twins do the same IEEE operations in the same order on every sample,
 * so the results are the same bits (emd_fast_bits compares them with
 * -DEMDI_SIMD_OFF and -DEMDI_HOST_FAST=0).  -DEMDI_SIMD_OFF builds the baseline twins alone;
 * the firmware (EMDI_HOST_FAST = 0) has none of it.
 * A third twin of the f64 scan and spline loops, `_avx512` (EMDI_AVX512:
 * AVX-512 F, VL, BW and DQ, still without FMA: 512-bit vectors and mask
 * registers, the same operations per sample), runs where the CPU and the OS
 * support it (the f32 engine keeps its AVX2 twins there: it measured a few
 * per cent slower with 512-bit vectors); -DEMDI_AVX512_OFF leaves it out
 * (the AVX2 twins then run on such a CPU too: emd_fast_bits tests both). */
#if EMDI_HOST_FAST && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(EMDI_SIMD_OFF)
#define EMDI_SIMD 1
/* The twins the CPU and the OS support (emd_common.c): 0 the baseline, 1
 * AVX2, 2 AVX-512 (never 2 with EMDI_AVX512_OFF) */
int emdi_cpu_avx2(void);
#define EMDI_TWIN_BASE __attribute__((noinline, flatten))
#define EMDI_TWIN_AVX2 __attribute__((noinline, flatten, target("avx2")))
#ifndef EMDI_AVX512_OFF
#define EMDI_AVX512 1
#define EMDI_TWIN_AVX512 \
    __attribute__((noinline, flatten, target("avx2,avx512f,avx512vl,avx512bw,avx512dq,no-fma")))
#else
#define EMDI_AVX512 0
#endif
/* a hot function that its twins inline (the twins are out of line) */
#define EMDI_HOT
#else
#define EMDI_SIMD   0
#define EMDI_AVX512 0
#define EMDI_HOT    EMDI_NOINLINE
#endif

/* Compile-time options: the methods and rules a build of libemd carries
 * (docs/libemd.md "Firmware (Cortex-M4F)").  1 (the default, the host
 * library and the full firmware library) = built in; 0 = left out, and the
 * options that need it are refused with EMD_ENOTBUILT by emd_opts_check,
 * emd_opts_preset, emd_workspace_size (0) and emd_init (emdi_opts_load).
 * Set with -DEMD_WITH_...=0 for every libemd source.  What always stays:
 * classic envelope-mean sifting with the mirror and mirror-trend end rules,
 * the Rilling and fixed-sift stops, the regrouping into generalized IMFs
 * (the default EMD_PRESET_IEMD), EMD_PRESET_EMD and EMD_PRESET_EEMD.
 *   EMD_WITH_EFM          the extremum-field mean (EMD_MEAN_EFM)
 *   EMD_WITH_SEGMENTS     EMD_METHOD_IEMD: the segmentation into mode
 *                         segments, the segmented sift, the IMF scale and
 *                         the scale-consistency merge
 *   EMD_WITH_COUNT_STOPS  the SD and S-number stop rules
 *   EMD_WITH_SIMPLE_ENDS  the Wu-Huang, end-point and no-knot end rules
 *   EMD_WITH_PYEMD        PyEMD's conventions: rounded plateaus
 *                         (EMD_PLATEAU_ROUND), dropped plateaus
 *                         (EMD_PLATEAU_DROP), the natural spline and the
 *                         3-knot natural spline (EMD_F_SMALL_NATURAL) */
#ifndef EMD_WITH_EFM
#define EMD_WITH_EFM 1
#endif
#ifndef EMD_WITH_SEGMENTS
#define EMD_WITH_SEGMENTS 1
#endif
#ifndef EMD_WITH_COUNT_STOPS
#define EMD_WITH_COUNT_STOPS 1
#endif
#ifndef EMD_WITH_SIMPLE_ENDS
#define EMD_WITH_SIMPLE_ENDS 1
#endif
#ifndef EMD_WITH_PYEMD
#define EMD_WITH_PYEMD 1
#endif

/* Memory-section hook for firmware (CMSIS ARM_DSP_ATTRIBUTE idea). */
#ifndef EMD_ATTR
#define EMD_ATTR
#endif

/* Copy an append-only options struct (uint32_t size first) of the caller
 * over dst, which holds the defaults: at most dst_size bytes, then dst's
 * size field = dst_size.  EMD_OK, or EMD_EINVAL (NULL, size < 4). */
int emdi_load_sized(void *dst, size_t dst_size, const void *src);

/* IEEE 754 binary64 / binary32 on the bit patterns, integer operations only
 * (emd_common.c): on a Cortex-M4F, whose FPU is single precision, a double
 * cast or comparison is a libgcc soft-float call, and the float API must
 * not need one.  Each gives exactly what the C operation gives on an IEEE
 * host (tests/emd/check_blocks.c compares them on random bit patterns).
 *   emdi_d2f(d)        (float)d: round to nearest even; subnormal results,
 *                      overflow to +-inf, signed zeros; a NaN stays a NaN
 *                      (quiet, the top payload bits kept, as x86-64/AArch64)
 *   emdi_f2d(f)        (double)f, exact (a signalling NaN is quietened)
 *   emdi_f2d_scaled(f, e)  (double)f * 2^e, exact: f finite, |e| <= 800
 *   emdi_dlt(a, b)     a < b    (false when either is a NaN; -0 == +0)
 *   emdi_dle(a, b)     a <= b   (idem)
 *   emdi_disfinite(d)  d is neither infinite nor a NaN */
float emdi_d2f(double d);
double emdi_f2d(float f);
double emdi_f2d_scaled(float f, int e);
int emdi_dlt(double a, double b);
int emdi_dle(double a, double b);
int emdi_disfinite(double d);

/* emd_hht_opts: validated copy honouring the caller's size (hht_common.c). */
int emdi_hht_opts_load(emd_hht_opts *dst, const emd_hht_opts *src);
/* (float)o->dx by emdi_d2f, outside the f32 object: the f32 engine does no
 * double arithmetic (hht_common.c). */
float emdi_hht_dx_f32(const emd_hht_opts *o);

#define EMDI_MAGIC_F32  0x454d4433u /* "EMD3" */
#define EMDI_MAGIC_F64  0x454d4436u /* "EMD6" */
#define EMDI_ABI        1u
#define EMDI_MAX_MIRROR 16u

/* Run state of a workspace. */
enum { EMDI_READY = 1, EMDI_RUNNING = 2, EMDI_FINISHED = 3 };

/* Workspace header: the first bytes of the caller's memory.  Offsets only
 * (relative to the header), so the block is relocatable. */
typedef struct emdi_hdr {
    uint32_t magic;
    uint32_t abi;
    uint32_t elem; /* sizeof(real) */
    uint32_t state;
    uint64_t n;
    uint64_t bytes; /* bytes actually used */
    emd_opts o;     /* validated copy of the options */
    /* run state */
    uint32_t n_imfs;    /* IMFs returned by emd_next */
    uint32_t n_extract; /* candidates extracted (merged ones included) */
    uint32_t pending;   /* h holds the next IMF candidate (not yet subtracted) */
    uint32_t pend_sifts, pend_segments, pend_maxhit;
    uint32_t truncated; /* stopped by max_imfs while more IMFs were possible */
    uint32_t exhausted; /* a look-ahead found no further candidate */
    double pend_scale;
    double prev_scale; /* scale of the last IMF returned (merge rule), <= 0: none */
    double xmax;       /* max |x| of the input */
    /* array offsets in bytes from the header, and capacities in elements */
    uint64_t off_r, off_h, off_m, off_a, off_k[5], off_seg;
    uint64_t cap_k, cap_seg;
    /* The double options rounded to float once, by emd_init (emdi_hdr_round
     * in emd_common.c), and the run state of the f32 engine in float: the
     * f32 engine does no double arithmetic (on a Cortex-M4F that would be
     * soft-float).  The f64 engine uses o and the doubles above. */
    float f_residue_tol, f_rilling_t1, f_rilling_t2, f_rilling_alpha, f_sd_tol;
    float f_rho, f_gap_factor, f_fixed_period, f_rho_merge, f_regroup;
    float f_xmax, f_pend_scale, f_prev_scale;
#if EMDI_SIMD
    /* emdi_cpu_avx2() (0, 1 or 2: the twins to run), by emd_init, emd_attach
     * and emd_begin (CPUID is slow in a virtual machine: not once per
     * emd_next); in the tail padding, sizeof(emdi_hdr) is unchanged */
    uint32_t avx2;
#endif
} emdi_hdr;

size_t emdi_align_up(size_t v);
/* Layout computation shared by both real types: fills the offsets of *h
 * (may be NULL) and returns total bytes, 0 on invalid arguments/overflow. */
size_t emdi_layout(size_t n, const emd_opts *o, size_t elem, emdi_hdr *h);
/* The layout of h's n, o and elem: its bytes if every offset and capacity of
 * *h agrees with it (a workspace being re-attached), else 0. */
size_t emdi_layout_check(const emdi_hdr *h);
/* Fill the f_* option fields of *h from h->o (float rounding of each). */
void emdi_hdr_round(emdi_hdr *h);
/* Copy user options over the defaults honouring o->size; validate.
 * EMD_OK, EMD_EINVAL, or EMD_ENOTBUILT (emdi_opts_built). */
int emdi_opts_load(emd_opts *dst, const emd_opts *src);
/* EMD_OK, or EMD_ENOTBUILT when valid options o need a method or rule that
 * this build left out (EMD_WITH_* = 0) */
int emdi_opts_built(const emd_opts *o);

#endif
