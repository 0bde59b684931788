/* Hull hydrodynamic forces (THEORY 3, seed eq. 2 and the MMG standard) and
 * the estimation of derivatives from principal dimensions. */
#ifndef IHI_HYDRODYNAMICS_H
#define IHI_HYDRODYNAMICS_H

#include "core/core.h"
#include "ihi/hull.h"
#include "ihi/ship.h"

/* X_H (without R_0), Y_H, N_H from primes. The terms of order p <= 2 in
 * (v', r') are written dimensionally, so they need no division by U; the
 * terms of order 3 and 4 divide by U^(p-2) with U no smaller than u_floor. */
IHI__HIDDEN void ihi__hull_forces(const ihi_hydro_def *h, double rho, double L, double d,
                                  double u_floor, double U, double v, double r, double out[3]);

/* Convert dimensional derivatives at u_ref (seed eq. 2) to primes. */
IHI__HIDDEN void ihi__hydro_to_primes(ihi_hydro_def *h, double rho, double L, double d);

/* Fill the zero linear derivatives and added masses with estimates
 * (Inoue/Kijima, Clarke 1983, m'_x = 0.05 m'). */
IHI__HIDDEN void ihi__hydro_estimate(const ihi_hull *hull, ihi_hydro_def *h, int only_zero);

#endif
