/* libemd, double precision: instantiates the templates of emd_inst.h. */
#include "emd_internal.h"

#define R            double
#define FN(x)        x##_f64
#define ST           emd_f64
#define MAGIC        EMDI_MAGIC_F64
#define R_MIN        DBL_MIN
#define R_MAX        DBL_MAX
#define EST          emd_ens_f64
#define BST          emd_block_f64
#define BMAGIC       0x454d4236u /* "EMB6" */
#define EMD_R_IS_F32 0

#include "emd_inst.h"
