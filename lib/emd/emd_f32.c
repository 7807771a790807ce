/* libemd, single precision: instantiates the templates of emd_inst.h.  Compiled with
 * -Wdouble-promotion: no double arithmetic may appear in the inner loops. */
#include "emd_internal.h"

#define R            float
#define FN(x)        x##_f32
#define ST           emd_f32
#define MAGIC        EMDI_MAGIC_F32
#define R_MIN        FLT_MIN
#define R_MAX        FLT_MAX
#define EST          emd_ens_f32
#define BST          emd_block_f32
#define BMAGIC       0x454d4233u /* "EMB3" */
#define EMD_R_IS_F32 1

#include "emd_inst.h"
