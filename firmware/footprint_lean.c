/* Footprint image of the lean path: classic EMD in the lean workspace
 * (EMD_F_LEAN, emd_decompose_lean_f32) and nothing else, so the code the
 * linker keeps from libemd_f32.a is what a float logger running only that
 * pays.  Never run. */
#include "emd/emd.h"

#define N 256
static float mem[N * 3 + 256], x[N], rows[8 * N];
volatile int sink;

int
main(void)
{
    emd_opts o;
    emd_f32 *st;
    size_t nr = 8;
    int32_t p = sink; /* EMD, PYEMD or EEMD */
    sink = emd_opts_preset(&o, p);
    o.flags |= EMD_F_LEAN;
    sink += (int)emd_workspace_size_f32(N, &o);
    sink += emd_init_f32(&st, mem, sizeof mem, N, &o);
    sink += emd_decompose_lean_f32(st, x, rows, N, &nr, 0);
    sink += emd_strerror(sink)[0];
    return 0;
}
