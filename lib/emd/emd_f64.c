/* libemd, double precision: instantiates emd_tmpl.h. */
#include "emd_internal.h"

#define R double
#define FN(x) x##_f64
#define ST emd_f64
#define MAGIC EMDI_MAGIC_F64
#define R_MIN DBL_MIN
#define R_MAX DBL_MAX
#define EST emd_ens_f64
#define EMD_R_IS_F32 0

#include "emd_tmpl.h"
#include "emd_math_tmpl.h"
#include "ens_tmpl.h"
#include "hht_tmpl.h"
