/* Footprint image: calls every EMD / IEMD entry point of the f32 API (and no
 * ensemble, Hilbert or metric function), so the code the linker keeps from
 * libemd_f32.a is what a float EMD/IEMD firmware pays.  Never run. */
#include "emd/emd.h"

#define N 256
static float mem[N * 12 + 256], x[N], rows[20 * N];
volatile int sink;

int
main(void)
{
    emd_opts o;
    emd_f32 *st;
    size_t nr = 20;
    emd_imf_info info;
    int32_t p = sink; /* every preset reachable: EMD, IEMD-ENV, IEMD-EFM, ... */
    sink = emd_opts_preset(&o, p) + emd_opts_check(&o);
    sink += (int)emd_workspace_size_f32(N, &o) + (int)emd_max_rows(N, &o);
    sink += emd_init_f32(&st, mem, sizeof mem, N, &o);
    sink += emd_attach_f32(&st, mem, sizeof mem) + (int)emd_length_f32(st);
    sink += emd_decompose_f32(st, x, rows, N, &nr, 0);
    sink += emd_begin_f32(st, x);
    info.size = sizeof info;
    sink += emd_next_f32(st, rows, &info) + emd_residual_f32(st, rows);
    sink += emd_strerror(sink)[0];
    return 0;
}
