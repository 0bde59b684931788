/* Manoeuvres, autopilots and metrics (THEORY 10). */
#ifndef IHI_MANOEUVRES_H
#define IHI_MANOEUVRES_H

#include "core/core.h"
#include "ihi/manoeuvre.h"

/* PID heading controller with derivative on the measured yaw rate and
 * anti-windup: the integral stops growing while the output saturates. */
typedef struct ihi__pid {
    double kp, ki, kd, integral, limit;
} ihi__pid;
IHI__HIDDEN double ihi__pid_rudder(ihi__pid *c, double heading_error, double yaw_rate, double dt);

/* Line-of-sight guidance over waypoints; returns the desired heading and the
 * signed cross-track error (positive to starboard of the leg). */
typedef struct ihi__los {
    const double *wx, *wy;
    int32_t n, leg;
    double lookahead, accept;
    int32_t done;
} ihi__los;
IHI__HIDDEN double ihi__los_heading(ihi__los *g, double x, double y, double *cross_track);

/* Wrap an angle to (-pi, pi]. */
IHI__HIDDEN double ihi__wrap_pi(double a);

#endif
