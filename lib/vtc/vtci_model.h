/* libvtc internals: the model's data (struct vtc_model).  Every layer from
 * the rail up reads it; the functions that fill it live in rail.c,
 * assemble.c, stability.c and model.c.  Not installed. */
#ifndef VTC_VTCI_MODEL_H
#define VTC_VTCI_MODEL_H

#include <stddef.h>
#include <stdint.h>

#include "vtc/vtc.h"
#include "vtci_csc.h"
#include "vtci_flat.h"
#include "vtci_irreg.h"
#include "vtci_params.h"
#include "vtci_speed.h"

enum { VTCI_NV = 10 }; /* zc, bc, zt1, bt1, zt2, bt2, zw1..zw4 */

/* One defective support (support.c): the sleeper k of the track's grid
 * (x = sleeper_x_m + k l_s); ballast: 0 intact, 1 lost (gap < 0) or
 * unilateral behind a gap >= 0; pad: stiffness and damping scale. */
typedef struct vtci_sdef {
    int64_t k;
    int32_t ballast;
    double gap, pad_scale;
} vtci_sdef;

struct vtc_model {
    vtc_params p;
    int32_t rail;      /* VTC_RAIL_* */
    int32_t nm;        /* modal: modes */
    int32_t e;         /* element: elements per bay */
    size_t nb;         /* element: bays; modal: supports */
    size_t ns;         /* supports (sleepers) */
    size_t nj;         /* element: nodes - 1 (J) */
    size_t nr;         /* rail unknowns */
    size_t n;          /* all unknowns */
    size_t is, ib, iv; /* first sleeper, ballast, vehicle index */
    double L;          /* rail / section length */
    double h;          /* element length */
    double phi;        /* Timoshenko rail: 12 EI / (kappa G A h^2); 0 Euler */
    double origin0;    /* track position of the rail start at t = 0 */
    double margin;     /* effective margin (element: shift rule) */
    double G, P0, delta0, kH, Mb, Kb, Kf;
    double Mb_f, Kb_f, Kf_f, h0;
    double woff[4];  /* wheel positions relative to wheelset 1 */
    double *M;       /* diagonal mass (all DOFs; rail block of the element rail unused) */
    vtci_band mband; /* element rail: consistent mass, factored */
    vtc_csc K, C, Mcsc;
    double *fg;      /* gravity */
    double *minv;    /* 1 / diagonal mass (0 for the banded rail block) */
    size_t *kc_ptr;  /* CSR of K and C on their union pattern: row i is */
    int32_t *kc_col; /* kc_ptr[i] .. kc_ptr[i+1]-1 */
    double *kc_k, *kc_c;
    size_t *gen_rows; /* rows evaluated through the CSR (all of them for */
    size_t ngen;      /* the modal rail; the rail's end nodes and the vehicle otherwise) */
    size_t *gen_q0;   /* per row of gen_rows: its first entry in the CSR */
    size_t *gen_grp;  /* the runs of gen_rows of one length: (first, end, length) each */
    size_t ngrp;
    void *minv_block; /* the allocation holding minv, on a 64-byte line */
    int structured;   /* element rail: interior rail rows, sleepers, ballast by stencil */
    int simd;         /* the per-step loops' AVX2 copies (vtci_simd.h); 0: the baseline ones */
    double omega_max, zeta_max, dt_limit, dt;
    vtci_irregs irr;
    vtci_flats flats; /* wheel flats (flat.c) */
    vtci_sdef *sdef;  /* support defects (support.c), sorted by k, one per sleeper */
    size_t nsdef, capsdef;
    vtci_speed spd; /* speed table (n = 0: the constant params.speed_m_s) */
    int32_t nsims;
    char **dof_names;
    char msg[VTCI_MSG];
};

/* The message buffer is diagnostic state: writable even when the model is
 * otherwise read-only (documented in libvtc(3)). */
#define vtci_model_msg(m, ...) vtci_msg((char *)(uintptr_t)(m)->msg, __VA_ARGS__)

#endif
