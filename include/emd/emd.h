/*
 * libemd -- empirical mode decomposition (EMD) and improved EMD with
 * generalized intrinsic mode functions (IEMD), allocation-free.
 *
 * Freestanding C99: no malloc, no stdio, no globals.  The caller owns all
 * memory: ask emd_workspace_size_*() for the bytes, hand an EMD_ALIGN-aligned
 * buffer to emd_init_*(), then either call emd_decompose_*() once or drive
 * the decomposition one IMF at a time with emd_begin_*() / emd_next_*().
 *
 * The workspace holds offsets, never pointers: it may be copied with memcpy
 * (or moved) at any time between calls; re-attach with emd_attach_*().
 * Distinct workspaces may be used from distinct threads.
 *
 * Status codes: 0 = OK, > 0 information, < 0 error (see enum emd_status).
 * The reference is libemd(3); this header is the summary.
 */
#ifndef EMD_EMD_H
#define EMD_EMD_H

#ifndef EMD_FFI_CDEF
#include <stddef.h>
#include <stdint.h>
#include "emd/emd_version.h"
#endif

#if defined(EMD_FFI_CDEF)
#define EMD_API
#elif defined(EMD_BUILDING) && (defined(__GNUC__) || defined(__clang__))
#define EMD_API __attribute__((visibility("default")))
#else
#define EMD_API
#endif

#if defined(__cplusplus) && !defined(EMD_FFI_CDEF)
extern "C" {
#endif

/** Required alignment (bytes) of the workspace memory. */
enum { EMD_ALIGN = 8 };

/** Smallest signal length accepted by emd_init_*(). */
enum { EMD_MIN_SAMPLES = 4 };

/** Status codes returned by every fallible function. Values never change. */
enum emd_status {
    EMD_OK = 0,          /* success */
    EMD_DONE = 1,        /* emd_next_*: no further IMF; the residue is final */
    EMD_TRUNCATED = 2,   /* stopped at max_imfs, the row capacity or emd_max_rows() while
                            the residue could still give IMFs (it holds the rest) */
    EMD_EINVAL = -1,     /* NULL pointer, bad option value, ld < n, ... */
    EMD_ESPACE = -2,     /* workspace or output buffer too small */
    EMD_EALIGN = -3,     /* workspace not EMD_ALIGN-aligned */
    EMD_ENONFINITE = -4, /* NaN or infinity in the input, or a row overflowed */
    EMD_EMAXSIFT = -5,   /* EMD_F_STRICT: an IMF reached max_sifts */
    EMD_ESTATE = -6,     /* workspace not initialised, corrupt, or call out of order */
    EMD_ESHORT = -7,     /* fewer than EMD_MIN_SAMPLES samples */
    EMD_ENOTBUILT = -8   /* valid options that need a method or rule left out of this
                            build of libemd (compile-time EMD_WITH_*: firmware) */
};

/** opts.method */
enum emd_method {
    EMD_METHOD_EMD = 0, /* classic EMD: one segment, no merge */
    EMD_METHOD_IEMD = 1 /* generalized IMFs: segmentation + scale-consistency merge */
};

/** opts.mean: the local-mean operator */
enum emd_mean {
    EMD_MEAN_ENV = 0, /* mean of the upper and lower cubic-spline envelopes (Huang 1998) */
    EMD_MEAN_EFM = 1  /* extremum-field mean: spline through half-wave area means */
};

/** opts.ends: end condition at the two ends of the signal */
enum emd_ends {
    EMD_ENDS_MIRROR = 0,      /* mirror opts.mirror_n extrema (Rilling et al. 2003, emd.m) */
    EMD_ENDS_WU_HUANG = 1,    /* end points as knots, replaced by the line through the two
                                 nearest extrema when more extreme (Wu & Huang 2009) */
    EMD_ENDS_ENDPOINTS = 2,   /* end samples are knots of both envelopes (naive) */
    EMD_ENDS_NONE = 3,        /* no end knots: the splines extrapolate (diverges easily) */
    EMD_ENDS_MIRROR_TREND = 4 /* as MIRROR on the signal less the local mean's line at the
                                 end, the line added back at the virtual knots */
};

/** opts.spline: end condition of the cubic spline itself */
enum emd_spline {
    EMD_SPLINE_NOT_A_KNOT = 0, /* MATLAB spline / SciPy CubicSpline default */
    EMD_SPLINE_NATURAL = 1     /* zero second derivative at the outer knots */
};

/** opts.plateau: where a flat extremum x[a] = ... = x[b] is placed */
enum emd_plateau {
    EMD_PLATEAU_CENTER = 0, /* (a+b)/2, may be a half-integer (libeemd) */
    EMD_PLATEAU_ROUND = 1,  /* (a+b)/2 rounded half to even (PyEMD) */
    EMD_PLATEAU_DROP = 2    /* plateaus are not extrema (strict neighbours only) */
};

/** opts.stop: the rule that ends the sifting of one IMF */
enum emd_stop {
    EMD_STOP_RILLING = 0, /* sigma = |m|/a: mean(sigma > t1) <= alpha and sigma <= t2
                             (see EMD_F_CLASSIC), and |N_ext - N_zc| <= 1 (idem) */
    EMD_STOP_SD = 1,      /* sum (h_old - h)^2 / sum h_old^2 < sd_tol */
    EMD_STOP_SNUMBER = 2, /* extrema and zero-crossing counts stable for s_number sifts */
    EMD_STOP_FIXED = 3    /* exactly fixed_sifts sifts */
};

/** emd_opts_preset() profiles */
enum emd_preset {
    EMD_PRESET_IEMD_EFM = 0, /* IEMD, extremum-field mean, mirror ends, Rilling (the seed's
                                low-passed records; the default before 0.2) */
    EMD_PRESET_IEMD_ENV = 1, /* IEMD with the envelope mean (identical to EMD when no gap) */
    EMD_PRESET_EMD = 2,      /* classic EMD: envelope mean, mirror ends, Rilling (emd.m) */
    EMD_PRESET_PYEMD = 3,    /* PyEMD 1.10 conventions: mirror 2, not-a-knot, rounded
                                plateaus, no refinement, fixed 10 sifts, 3-knot natural */
    EMD_PRESET_EEMD = 4,     /* the ensembles' inner EMD (Wu & Huang 2009): EMD preset
                                with exactly 10 sifts per IMF */
    EMD_PRESET_IEMD = 5      /* default: classic sifting (as EMD_PRESET_EMD, but ends
                                MIRROR_TREND), then the half-waves of one scale grouped
                                into one generalized IMF (regroup 1.8) */
};

/** opts.flags bits */
enum emd_flags {
    EMD_F_STRICT = 1,        /* an IMF that hits max_sifts fails with EMD_EMAXSIFT */
    EMD_F_SMALL_NATURAL = 2, /* splines through exactly 3 knots are natural (PyEMD), not
                                the parabola of not-a-knot */
    EMD_F_CLASSIC = 4,       /* emd.m's exact stop conditions: |N_ext - N_zc| <= 1 and
                                (Rilling) sigma <= theta2 at every sample.  Default: both
                                may fail at 1 in 1000 extrema / samples, which keeps the
                                sifts per IMF independent of the record length */
    EMD_F_LEAN = 8           /* lean workspace (classic EMD, envelope mean only): about
                                2 reals per sample, decomposed by emd_decompose_lean_*()
                                only (identical rows); the step API and emd_decompose
                                return EMD_ESTATE on it, the ensembles EMD_EINVAL */
};

/**
 * Options.  Always fill with emd_opts_init() or emd_opts_preset() first, then
 * change fields.  Append-only: fields beyond the caller's `size` take defaults.
 * All thresholds are dimensionless (scale- and length-invariant).
 */
typedef struct emd_opts {
    uint32_t size;              /* sizeof(emd_opts), set by emd_opts_init() */
    int32_t method;             /* enum emd_method             (EMD)             */
    int32_t mean;               /* enum emd_mean               (ENV)             */
    int32_t ends;               /* enum emd_ends               (MIRROR_TREND)    */
    uint32_t mirror_n;          /* extrema mirrored per end, 1..16 (2)           */
    int32_t spline;             /* enum emd_spline             (NOT_A_KNOT)      */
    int32_t plateau;            /* enum emd_plateau            (CENTER)          */
    int32_t refine;             /* 1 = parabolic sub-sample extrema (1)          */
    int32_t stop;               /* enum emd_stop               (RILLING)         */
    uint32_t s_number;          /* SNUMBER: S (4)                                */
    uint32_t fixed_sifts;       /* FIXED: sifts per IMF (10)                     */
    uint32_t max_sifts;         /* hard cap of sifts per IMF, >= 1 (1000)        */
    uint32_t max_imfs;          /* 0 = until the residue has < 3 extrema (0)     */
    uint32_t min_seg_halfwaves; /* IEMD: half-waves of a mode segment, >= 2 (3)  */
    uint32_t merge;             /* IEMD: 1 = scale-consistency merge (0; 1 in the
                                   IEMD-ENV and IEMD-EFM presets)               */
    uint32_t flags;             /* enum emd_flags bits (0)                       */
    double rilling_t1;          /* RILLING theta1 (0.05)                         */
    double rilling_t2;          /* RILLING theta2 (0.5)                          */
    double rilling_alpha;       /* RILLING alpha (0.05)                          */
    double sd_tol;              /* SD threshold (0.2)                            */
    double rho;                 /* IEMD scale-jump factor (2.5)                  */
    double gap_factor;          /* IEMD gap length in units of T (3)             */
    double fixed_period;        /* IEMD: > 0 = Huang's intermittency test, half-wave
                                   threshold in samples, first IMF only (0)      */
    double rho_merge;           /* IEMD merge factor (1.5)                       */
    double residue_tol;         /* stop when max|r| <= tol * max|x| (1e-10)      */
    double regroup;             /* > 1: generalized IMFs from the half-waves of
                                   one scale, scales within this factor merged
                                   (emd_regroup_*); 0 = off (1.8)               */
} emd_opts;

/** Per-IMF diagnostics written by emd_next_*() (may be NULL there). */
typedef struct emd_imf_info {
    uint32_t size;         /* sizeof(emd_imf_info): set by the caller before the call */
    uint32_t sifts;        /* sifts used (summed over merged candidates) */
    uint32_t n_segments;   /* segments of the generalized IMF (1 = classic IMF) */
    uint32_t n_merged;     /* candidates merged into this IMF */
    uint32_t max_sift_hit; /* 1 if a candidate stopped at max_sifts */
    uint32_t reserved;
    double scale; /* median half-wave length on the support, samples (0 = n/a) */
} emd_imf_info;

typedef struct emd_f32 emd_f32; /* opaque; lives at the start of the caller's memory */
typedef struct emd_f64 emd_f64;

/** Defaults (EMD_PRESET_IEMD).  Never fails. */
EMD_API void emd_opts_init(emd_opts *o);
/** Fill *o with a profile (enum emd_preset).  EMD_OK, EMD_EINVAL, or
 *  EMD_ENOTBUILT (*o filled all the same) for a preset that this build left
 *  out (a firmware build with EMD_WITH_* = 0; libemd(3)). */
EMD_API int emd_opts_preset(emd_opts *o, int32_t preset);
/** Validate options.  EMD_OK, EMD_EINVAL or EMD_ENOTBUILT (valid options
 *  that need a method or rule this build left out). */
EMD_API int emd_opts_check(const emd_opts *o);

/** Workspace bytes for n samples: 0 = invalid options, n < EMD_MIN_SAMPLES,
 *  or n > 2^24 for the f32 API (sample positions must stay exact in float). */
EMD_API size_t emd_workspace_size_f32(size_t n, const emd_opts *o);
EMD_API size_t emd_workspace_size_f64(size_t n, const emd_opts *o);

/** Suggested row capacity for emd_decompose_*: IMFs + residue.  Equals
 *  max_imfs + 1 when max_imfs > 0, otherwise a bound that real signals do not
 *  reach (2 floor(log2 n) + 8); decompose reports EMD_TRUNCATED if it is hit. */
EMD_API size_t emd_max_rows(size_t n, const emd_opts *o);

/** Set up a workspace in mem[bytes] for signals of n samples; *st = handle.
 *  EMD_OK, EMD_EINVAL, EMD_ENOTBUILT, EMD_ESHORT, EMD_ESPACE, EMD_EALIGN.  Nothing is written
 *  to mem unless the call succeeds. */
EMD_API int emd_init_f32(emd_f32 **st, void *mem, size_t bytes, size_t n, const emd_opts *o);
EMD_API int emd_init_f64(emd_f64 **st, void *mem, size_t bytes, size_t n, const emd_opts *o);

/** Re-attach a workspace that was copied or moved to mem[bytes].
 *  EMD_OK, EMD_EINVAL, EMD_EALIGN, EMD_ESTATE (not a workspace), EMD_ESPACE. */
EMD_API int emd_attach_f32(emd_f32 **st, void *mem, size_t bytes);
EMD_API int emd_attach_f64(emd_f64 **st, void *mem, size_t bytes);

/** Number of samples the workspace was initialised for (0 on a bad handle). */
EMD_API size_t emd_length_f32(const emd_f32 *st);
EMD_API size_t emd_length_f64(const emd_f64 *st);

/** Start a decomposition of x[n] (copied in).  EMD_OK, EMD_EINVAL,
 *  EMD_ENONFINITE, EMD_ESTATE. */
EMD_API int emd_begin_f32(emd_f32 *st, const float *x);
EMD_API int emd_begin_f64(emd_f64 *st, const double *x);

/** Extract the next IMF into imf[n].  EMD_OK (imf written), EMD_DONE (nothing
 *  written: the residue has < 3 extrema or is negligible), EMD_TRUNCATED
 *  (nothing written: max_imfs or emd_max_rows() - 1 IMFs were returned and the
 *  residue still oscillates), EMD_EMAXSIFT (EMD_F_STRICT), EMD_ENONFINITE
 *  (the IMF or the residue overflowed: samples near the largest value of the
 *  type; the decomposition is finished), EMD_ESTATE, EMD_EINVAL.  info may be NULL; else info->size must be set (>= 8, a
 *  multiple of 4) and bounds what is written. */
EMD_API int emd_next_f32(emd_f32 *st, float *imf, emd_imf_info *info);
EMD_API int emd_next_f64(emd_f64 *st, double *imf, emd_imf_info *info);

/** Copy the current residue (input minus the IMFs returned so far) to res[n]. */
EMD_API int emd_residual_f32(const emd_f32 *st, float *res);
EMD_API int emd_residual_f64(const emd_f64 *st, double *res);

/** One-shot decomposition of x[n] into rows (row-major, leading dimension
 *  ld >= n): IMF 1, IMF 2, ..., residue last.  On entry *n_rows is the row
 *  capacity (>= 1), on return the rows written (IMFs + 1).  EMD_OK,
 *  EMD_TRUNCATED (capacity or max_imfs reached before the residue had fewer
 *  than 3 extrema; the rows still sum to x), or an error of begin/next.
 *  info, if not NULL, receives one emd_imf_info per IMF (capacity *n_rows);
 *  the caller sets info[0].size = sizeof(emd_imf_info), which is the stride. */
EMD_API int emd_decompose_f32(emd_f32 *st, const float *x, float *rows, size_t ld, size_t *n_rows,
                              emd_imf_info *info);
EMD_API int emd_decompose_f64(emd_f64 *st, const double *x, double *rows, size_t ld, size_t *n_rows,
                              emd_imf_info *info);
/** Generalized IMFs from a finished decomposition (rows as emd_decompose
 * writes them: IMFs, the residue last; info: one entry per IMF or NULL) when
 * opts.regroup > 1, else nothing: every IMF is cut at its zero crossings and
 * each half-wave goes to the component of its scale; then each component but
 * the last that is not a train of short bursts hands its slow part to the
 * next (docs/emd-algorithms.md §3.13).  In place; *n_rows may shrink; the residue and the sum of the rows
 * are unchanged.  emd_decompose does it itself; callers of the step API call
 * it after emd_residual.  EMD_OK or an error (EINVAL, ESTATE, EALIGN;
 * ENONFINITE: a sum of rows overflowed, the rows are then not usable). */
EMD_API int emd_regroup_f32(emd_f32 *st, float *rows, size_t ld, size_t *n_rows,
                            emd_imf_info *info);
EMD_API int emd_regroup_f64(emd_f64 *st, double *rows, size_t ld, size_t *n_rows,
                            emd_imf_info *info);

/** emd_decompose_*() for a workspace initialised with EMD_F_LEAN (the
 *  others: EMD_ESTATE): the same rows, statuses and infos, bit for bit, with
 *  the workspace at about 2 reals per sample (f32: <= 8 n + 456 bytes for
 *  mirror_n 2) because the IMF is sifted in its own row and the next row
 *  (free until it takes the residue) holds the upper envelope; the rows
 *  after those returned are scratch (the host code keeps the running
 *  residue in the last row and uses row k + 2).  x must not overlap the
 *  rows (EMD_EINVAL); the code is separate from emd_decompose_*, so an
 *  image that calls only one of them links only its engine. */
EMD_API int emd_decompose_lean_f32(emd_f32 *st, const float *x, float *rows, size_t ld,
                                   size_t *n_rows, emd_imf_info *info);
EMD_API int emd_decompose_lean_f64(emd_f64 *st, const double *x, double *rows, size_t ld,
                                   size_t *n_rows, emd_imf_info *info);

/* ==================================================================== */
/* Ensembles: EEMD (Wu & Huang 2009) and CEEMDAN (improved, Colominas,    */
/* Schlotthauer & Torres 2014).  Allocation-free, memory O(n) whatever    */
/* the number of members: the noise of member i is regenerated from       */
/* (seed, i) by the counter-based generator of emd_noise_*().  Members    */
/* are independent; results depend only on the order in which member      */
/* results are ADDED (emd_ens_decompose_* adds them in member order; a    */
/* threaded host driver must do the same to get identical bits).          */
/* ==================================================================== */

/** emd_ens_opts.method */
enum emd_ens_method {
    EMD_ENS_EEMD = 0,   /* mean over members of the EMD of x + noise * std(x) * w_i */
    EMD_ENS_CEEMDAN = 1 /* improved CEEMDAN: per stage k, d_k = mean_i [IMF1(r + b_k E_k(w_i))
                           - b_k E_k(w_i)], b_k = noise * std(r), E_k(w_i) the k-th EMD mode
                           of w_i scaled to unit std; exact reconstruction */
};

/** Ensemble options; fill with emd_ens_opts_init() first.  Append-only. */
typedef struct emd_ens_opts {
    uint32_t size;    /* sizeof(emd_ens_opts), set by emd_ens_opts_init() */
    int32_t method;   /* enum emd_ens_method (EEMD) */
    uint32_t members; /* ensemble size, >= 1 (100) */
    uint32_t rows;    /* output rows including the residue, >= 2; 0 = floor(log2 n) (0) */
    uint64_t seed;    /* noise seed (0) */
    double noise;     /* noise amplitude relative to the standard deviation, >= 0 (0.2) */
} emd_ens_opts;

typedef struct emd_ens_f32 emd_ens_f32; /* opaque, at the start of the caller's memory */
typedef struct emd_ens_f64 emd_ens_f64;

EMD_API void emd_ens_opts_init(emd_ens_opts *e);
EMD_API int emd_ens_opts_check(const emd_ens_opts *e);
/** Output rows M for n samples (IMF rows + the residue): e->rows, or
 *  floor(log2 n) when 0; 0 if the options are invalid or n < EMD_MIN_SAMPLES. */
EMD_API size_t emd_ens_rows(size_t n, const emd_ens_opts *e);
/** Workspace bytes (0 = invalid).  o: the inner EMD (EMD_PRESET_EEMD is the
 *  usual choice); its max_imfs is ignored (the ensemble sets it). */
EMD_API size_t emd_ens_workspace_size_f32(size_t n, const emd_opts *o, const emd_ens_opts *e);
EMD_API size_t emd_ens_workspace_size_f64(size_t n, const emd_opts *o, const emd_ens_opts *e);
EMD_API int emd_ens_init_f32(emd_ens_f32 **st, void *mem, size_t bytes, size_t n, const emd_opts *o,
                             const emd_ens_opts *e);
EMD_API int emd_ens_init_f64(emd_ens_f64 **st, void *mem, size_t bytes, size_t n, const emd_opts *o,
                             const emd_ens_opts *e);
/** The whole ensemble decomposition of x[n] into rows[M][ld] (IMF 1 ... IMF
 *  M-1, residue last; IMF rows that a decomposition did not reach are 0),
 *  members added in member order.  *n_rows: in the capacity (>= M), out M.
 *  EMD_OK, EMD_EINVAL, EMD_ENONFINITE (NaN or infinity in x, or a row that
 *  overflowed: |x| near the largest value of the type), EMD_ESPACE,
 *  EMD_ESTATE. */
EMD_API int emd_ens_decompose_f32(emd_ens_f32 *st, const float *x, float *rows, size_t ld,
                                  size_t *n_rows);
EMD_API int emd_ens_decompose_f64(emd_ens_f64 *st, const double *x, double *rows, size_t ld,
                                  size_t *n_rows);
/** EEMD building block: the M rows of member i (EMD of x + noise std(x) w_i,
 *  max M-1 IMFs, zero rows, residue last) into rows[M][ld]; the ensemble is
 *  the member-order sum of these divided by members. */
EMD_API int emd_eemd_member_f32(emd_ens_f32 *st, const float *x, uint32_t member, float *rows,
                                size_t ld);
EMD_API int emd_eemd_member_f64(emd_ens_f64 *st, const double *x, uint32_t member, double *rows,
                                size_t ld);
/** CEEMDAN building block, stage k >= 0 (mode k + 1) of member i:
 *  d[n] = IMF1(r + b E) - b E with E = E_{k+1}(w_i) / std(E_{k+1}(w_i)) and
 *  b = noise * std(r) (E = 0 when w_i has fewer than k + 1 modes).  The
 *  stage's mode is the member-order sum of d over members divided by
 *  members; the next residue is r minus that mode. */
EMD_API int emd_ceemdan_member_f32(emd_ens_f32 *st, const float *r, uint32_t stage, uint32_t member,
                                   float *d);
EMD_API int emd_ceemdan_member_f64(emd_ens_f64 *st, const double *r, uint32_t stage,
                                   uint32_t member, double *d);
/** 1 if r (the residue after some stages, x the input) still yields a mode
 *  (>= 3 extrema and max|r| > residue_tol max|x|), else 0; < 0 on error. */
EMD_API int emd_ceemdan_more_f32(const emd_ens_f32 *st, const float *x, const float *r);
EMD_API int emd_ceemdan_more_f64(const emd_ens_f64 *st, const double *x, const double *r);
/** The noise w_i of member i: n standard Gaussian samples (Box-Muller on
 *  the specified counter-based generator, libemd(3)); a function of
 *  (seed, member, index) only. */
EMD_API void emd_noise_f32(uint64_t seed, uint32_t member, float *w, size_t n);
EMD_API void emd_noise_f64(uint64_t seed, uint32_t member, double *w, size_t n);

/* ---- CEEMDAN noise-mode cache ------------------------------------------ */
/* Without a cache, stage k of CEEMDAN sifts every member's noise again from */
/* its start (k + 1 modes) to keep memory O(n).  A cache of the caller's     */
/* memory keeps each cached member's noise residue between stages, so that  */
/* a stage sifts one noise mode per cached member: the bytes are the        */
/* caller's choice (any budget, 0 = none), the results are the same bits    */
/* for every budget.  Used when noise > 0 and the inner options have no     */
/* IEMD merge (otherwise the uncached path runs, same bits).                */

/** Cache bytes that hold the noise residues of `members` members for n
 *  samples (one slot each: a header and n reals, about 8 n bytes in f64,
 *  4 n in f32); e.members members give the whole speed-up.  0 when n <
 *  EMD_MIN_SAMPLES or on overflow. */
EMD_API size_t emd_ceemdan_cache_size_f32(size_t n, uint32_t members);
EMD_API size_t emd_ceemdan_cache_size_f64(size_t n, uint32_t members);
/** emd_ens_decompose_* with cache[cache_bytes] (EMD_ALIGN-aligned; NULL
 *  with 0 = none): CEEMDAN caches the first cache_bytes /
 *  emd_ceemdan_cache_size_*(n, 1) members, the others are computed as
 *  without a cache.  EEMD does not use it.  Rows identical to
 *  emd_ens_decompose_*() bit for bit; the cache's contents on entry do not
 *  matter.  Errors as emd_ens_decompose_*(), and EMD_EALIGN. */
EMD_API int emd_ens_decompose_cached_f32(emd_ens_f32 *st, const float *x, float *rows, size_t ld,
                                         size_t *n_rows, void *cache, size_t cache_bytes);
EMD_API int emd_ens_decompose_cached_f64(emd_ens_f64 *st, const double *x, double *rows, size_t ld,
                                         size_t *n_rows, void *cache, size_t cache_bytes);
/** emd_ceemdan_member_* with the member's own slot (slot_bytes >=
 *  emd_ceemdan_cache_size_*(n, 1), EMD_ALIGN-aligned), for threaded hosts:
 *  calls for one member at stages 0, 1, 2, ... with the same slot sift one
 *  noise mode each; a slot that does not continue the member's previous
 *  stage is rebuilt (stage + 1 modes).  d identical to
 *  emd_ceemdan_member_*() bit for bit.  EMD_EALIGN, EMD_ESPACE (slot too
 *  small), else as emd_ceemdan_member_*(). */
EMD_API int emd_ceemdan_member_cached_f32(emd_ens_f32 *st, const float *r, uint32_t stage,
                                          uint32_t member, float *d, void *slot, size_t slot_bytes);
EMD_API int emd_ceemdan_member_cached_f64(emd_ens_f64 *st, const double *r, uint32_t stage,
                                          uint32_t member, double *d, void *slot,
                                          size_t slot_bytes);

/* ==================================================================== */
/* Hilbert spectral analysis in the core (allocation-free, for firmware): */
/* normalised Hilbert transform + direct quadrature (Huang et al. 2009).  */
/* The host tools also have an FFT analytic signal (GSL).                  */
/* ==================================================================== */

/** emd_hht_opts.method */
enum emd_hht_method {
    EMD_HHT_NHT_DQ = 0 /* normalise by spline envelopes of |c|, then phase = direct quadrature */
};

typedef struct emd_hht_opts {
    uint32_t size;     /* sizeof(emd_hht_opts), set by emd_hht_opts_init() */
    int32_t method;    /* enum emd_hht_method (NHT_DQ) */
    uint32_t max_norm; /* normalisation passes, >= 1 (10) */
    uint32_t reserved;
    double dx; /* sample spacing of the axis, > 0 (1): frequency in 1/axis unit */
} emd_hht_opts;

EMD_API void emd_hht_opts_init(emd_hht_opts *h);
EMD_API int emd_hht_opts_check(const emd_hht_opts *h);
/** Workspace bytes for emd_hht_*() on n samples (0 if n < EMD_MIN_SAMPLES). */
EMD_API size_t emd_hht_workspace_size_f32(size_t n);
EMD_API size_t emd_hht_workspace_size_f64(size_t n);
/** Instantaneous amplitude, frequency (cycles per axis unit, >= 0) and
 *  unwrapped phase (rad) of one IMF c[n]; any output may be NULL.
 *  EMD_OK, EMD_EINVAL, EMD_ESPACE, EMD_EALIGN, EMD_ENONFINITE, EMD_ESHORT. */
EMD_API int emd_hht_f32(const emd_hht_opts *h, void *mem, size_t bytes, const float *c, size_t n,
                        float *amp, float *freq, float *phase);
EMD_API int emd_hht_f64(const emd_hht_opts *h, void *mem, size_t bytes, const double *c, size_t n,
                        double *amp, double *freq, double *phase);

/* ==================================================================== */
/* Block processing of an endless stream (loggers): successive blocks of  */
/* `block` samples overlapping by `overlap` samples, each decomposed with  */
/* the same workspace; the rows of consecutive blocks are cross-faded over */
/* the overlap with w(t) = (1 + cos(pi (t + 1/2) / overlap)) / 2 for the   */
/* earlier block.  Memory is fixed by the block length.  Rows: rows - 1    */
/* IMFs (zero where a block has fewer) and the residue last; they sum to   */
/* the stream.  A stream of at most `block` samples gives exactly          */
/* emd_decompose_*() of the whole stream.                                  */
/* ==================================================================== */

typedef struct emd_block_f32 emd_block_f32; /* opaque, at the start of the caller's memory */
typedef struct emd_block_f64 emd_block_f64;

/** State bytes for blocks of `block` samples (>= EMD_MIN_SAMPLES), overlap
 *  0 <= overlap <= block / 2, `rows` >= 2 output rows (IMFs + residue; o's
 *  max_imfs is replaced by rows - 1).  0 = invalid. */
EMD_API size_t emd_block_size_f32(size_t block, size_t overlap, size_t rows, const emd_opts *o);
EMD_API size_t emd_block_size_f64(size_t block, size_t overlap, size_t rows, const emd_opts *o);
/** Set up the state in mem[bytes] (EMD_ALIGN-aligned) for a new stream.
 *  EMD_OK, EMD_EINVAL, EMD_ESHORT, EMD_ESPACE, EMD_EALIGN. */
EMD_API int emd_block_init_f32(emd_block_f32 **st, void *mem, size_t bytes, size_t block,
                               size_t overlap, size_t rows, const emd_opts *o);
EMD_API int emd_block_init_f64(emd_block_f64 **st, void *mem, size_t bytes, size_t block,
                               size_t overlap, size_t rows, const emd_opts *o);
/** Re-attach a state that was copied or moved (offsets only inside).
 *  EMD_OK, EMD_EINVAL, EMD_EALIGN, EMD_ESTATE, EMD_ESPACE. */
EMD_API int emd_block_attach_f32(emd_block_f32 **st, void *mem, size_t bytes);
EMD_API int emd_block_attach_f64(emd_block_f64 **st, void *mem, size_t bytes);
/** Append up to n samples of the stream; *used = samples taken (it stops
 *  when the block is full).  When the block is full it is decomposed into
 *  out[rows][ld] (ld >= block) and *n_out = block - overlap: columns
 *  0 .. *n_out - 1 of every row are final (the stream's next samples); the
 *  rest of out is scratch.  Otherwise *n_out = 0.  EMD_OK, EMD_TRUNCATED
 *  (information: the block's residue still oscillated after rows - 1 IMFs),
 *  EMD_ENONFINITE (x[*used] is not finite; the samples before it are
 *  kept), EMD_EINVAL, EMD_ESTATE, or an error of the decomposition. */
EMD_API int emd_block_push_f32(emd_block_f32 *st, const float *x, size_t n, size_t *used,
                               float *out, size_t ld, size_t *n_out);
EMD_API int emd_block_push_f64(emd_block_f64 *st, const double *x, size_t n, size_t *used,
                               double *out, size_t ld, size_t *n_out);
/** End of the stream: decompose what is buffered and write the remaining
 *  samples to out[rows][ld] (ld >= block), *n_out of them (<= block).  The
 *  state is then ready for a new stream.  Codes as emd_block_push_*. */
EMD_API int emd_block_flush_f32(emd_block_f32 *st, float *out, size_t ld, size_t *n_out);
EMD_API int emd_block_flush_f64(emd_block_f64 *st, double *out, size_t ld, size_t *n_out);
/** Blocks decomposed since the stream started (0 on a bad handle). */
EMD_API size_t emd_block_count_f32(const emd_block_f32 *st);
EMD_API size_t emd_block_count_f64(const emd_block_f64 *st);

/* ---- IMF metrics (rows as returned by the decompositions: IMFs, residue last) ---- */
/** Energy percentage of each row: 100 E_k / sum_j E_j, E_k = sum_t rows[k][t]^2
 *  (the residue counted as the last component).  pct[n_rows].  EMD_OK, or
 *  EMD_DONE with all shares 0 when every row is 0. */
EMD_API int emd_energy_f32(const float *rows, size_t n_rows, size_t n, size_t ld, double *pct);
EMD_API int emd_energy_f64(const double *rows, size_t n_rows, size_t n, size_t ld, double *pct);
/** Orthogonality index of the rows (emd.m): 0.5 sum_{i != j} |<c_i, c_j>| / <x, x>,
 *  x = the sum of the rows (pass the residue row too to include it, as emd.m
 *  does); into *io.  EMD_OK, or EMD_DONE with 0 when x = 0. */
EMD_API int emd_orthogonality_f32(const float *rows, size_t n_rows, size_t n, size_t ld,
                                  double *io);
EMD_API int emd_orthogonality_f64(const double *rows, size_t n_rows, size_t n, size_t ld,
                                  double *io);
/** End effect of one IMF: ratio[0] = |first extremum| / |second extremum| at
 *  the start, ratio[1] the same at the end (the seed's measure; 1 = none).
 *  EMD_OK, or EMD_DONE when an end has fewer than 2 extrema (ratio 0). */
EMD_API int emd_end_effect_f32(const float *c, size_t n, double ratio[2]);
EMD_API int emd_end_effect_f64(const double *c, size_t n, double ratio[2]);

/** Static text for a status code ("unknown status" for others). */
EMD_API const char *emd_strerror(int status);
/** MAJOR*10000 + MINOR*100 + PATCH of the library actually loaded. */
EMD_API uint32_t emd_version_number(void);
EMD_API const char *emd_version_string(void);

#if defined(__cplusplus) && !defined(EMD_FFI_CDEF)
}
#endif

#endif /* EMD_EMD_H */
