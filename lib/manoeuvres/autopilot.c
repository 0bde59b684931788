/* Autopilots: PID on heading and line-of-sight track following (seed: "PID
 * ... to steer the ship on a pre-set track using auto-pilot"). */
#include <math.h>

#include "manoeuvres.h"

double ihi__wrap_pi(double a)
{
    a = fmod(a + IHI__PI, 2.0 * IHI__PI);
    if (a <= 0.0)
        a += 2.0 * IHI__PI;
    return a - IHI__PI;
}

double ihi__pid_rudder(ihi__pid *c, double e, double r, double dt)
{
    double u = c->kp * e + c->ki * c->integral - c->kd * r;
    if (fabs(u) < c->limit || (u > 0.0) != (e > 0.0))
        c->integral += e * dt; /* anti-windup: integrate only when not pushing further into the limit */
    u = c->kp * e + c->ki * c->integral - c->kd * r;
    /* the rudder machine's limit: a physical saturation of the controller output */
    return ihi__clampd(u, -c->limit, c->limit);
}

double ihi__los_heading(ihi__los *g, double x, double y, double *xte)
{
    for (;;) {
        int32_t k = g->leg;
        double ax = g->wx[k], ay = g->wy[k], bx = g->wx[k + 1], by = g->wy[k + 1];
        double dx = bx - ax, dy = by - ay, len = hypot(dx, dy);
        double chi = atan2(dy, dx);
        double along = ((x - ax) * dx + (y - ay) * dy) / len;
        double cross = (-(x - ax) * dy + (y - ay) * dx) / len;
        int reached = hypot(bx - x, by - y) <= g->accept || along >= len;
        if (reached && k + 2 < g->n) {
            g->leg++;
            continue;
        }
        if (reached)
            g->done = 1;
        *xte = cross;
        return chi - atan(cross / g->lookahead);
    }
}
