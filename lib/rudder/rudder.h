/* Rudder forces (THEORY 6; MMG 2015, Fujii lift slope), seed eqs. 7-8. */
#ifndef IHI_RUDDER_H
#define IHI_RUDDER_H

#include "core/core.h"
#include "ihi/ship.h"

typedef struct ihi__rudder_in {
    double u, v_mid, r, U, beta; /* ship motion (v at midship) */
    double L, rho;
    double delta;                /* rudder angle */
    double va;                   /* propeller axial inflow u (1 - w_P) */
    double n, D, kt;             /* propeller behind which the rudder sits */
} ihi__rudder_in;

typedef struct ihi__rudder_out {
    double x, y, n;              /* X_R, Y_R, N_R of one rudder */
    double u_r, v_r, alpha, fn;
} ihi__rudder_out;

IHI__HIDDEN void ihi__rudder_force(const ihi_rudder_def *d, double f_alpha, const ihi__rudder_in *in,
                                   ihi__rudder_out *out);

#endif
