/* Azimuthing thrusters and pods (azimuth.c; docs/theory.md 7.4). */
#ifndef IHI_AZIMUTH_H
#define IHI_AZIMUTH_H

#include <string.h>

#include "propulsion.h"

/* One unit's open-water propeller (a one-propeller B-series model of the unit's def). */
IHI__HIDDEN void ihi__azimuth_prepare(const ihi_azimuth_def *d, double rho, ihi__prop *p);

/* The propeller's axial inflow v_A = (1 - w) V . a at azimuth angle, body velocities u, v, r. */
IHI__HIDDEN double ihi__azimuth_inflow(const ihi_azimuth_def *d, double angle, double u,
                                       double v, double r);

typedef struct ihi__az_out {
    double n, j, thrust, power; /* rev/s, J, T (N), 2 pi n Q (W) */
    double force[3];            /* X, Y (N), N (N m) on the ship */
} ihi__az_out;

/* The unit at azimuth angle and revolutions n, the ship at u, v, r. */
IHI__HIDDEN void ihi__azimuth_force(const ihi_azimuth_def *d, const ihi__prop *p, double rho,
                                    double angle, double n, double u, double v, double r,
                                    ihi__az_out *o);

#endif
