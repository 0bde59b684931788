/* Straight-ahead resistance (THEORY 4): Holtrop 1982/1984 and ITTC-1957. */
#ifndef IHI_RESISTANCE_H
#define IHI_RESISTANCE_H

#include "core/core.h"
#include "ihi/models.h"

/* Inputs of the Holtrop method, on L = L_wl as Holtrop defines them. */
typedef struct ihi__holtrop_in {
    double L, B, T, TF, TA, vol, cb, cm, cwp, cp, lcb;
    double abt, hb, at, s, sapp, k2, cstern, ie;
    double nu, rho, ca_override;
    double D, ae, pd; /* propeller, for the wake estimates */
    int32_t nprop;
    ihi_holtrop_result pre[2]; /* speed-independent coefficients, 1984 and 1982 */
} ihi__holtrop_in;

IHI__HIDDEN void ihi__holtrop_inputs(const ihi_hull *hull, const ihi_resistance_def *opts,
                                     const ihi_propeller_def *prop, ihi__holtrop_in *in);
/* IHI_OK, or IHI_ERR_UNSUPPORTED with a message when the hull lies outside
 * the regression's formulas (checked once, at ship create). */
IHI__HIDDEN int32_t ihi__holtrop_check(const ihi__holtrop_in *in, char *msg, size_t cap);
IHI__HIDDEN void ihi__holtrop(const ihi__holtrop_in *in, int32_t model, double V,
                              ihi_holtrop_result *out);
/* Below this Reynolds number C_F is held at its value there [D]. */
#define IHI__RN_MIN 1e5
IHI__HIDDEN double ihi__ittc57(double rn);
/* Precompute the speed-independent coefficients into in->pre, then evaluate
 * the total at any speed with the same operations as ihi__holtrop. */
IHI__HIDDEN void ihi__holtrop_prepare(ihi__holtrop_in *in);
IHI__HIDDEN double ihi__holtrop_total(const ihi__holtrop_in *in, int32_t model, double V);

#endif
