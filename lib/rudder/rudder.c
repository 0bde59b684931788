/* One rudder behind one propeller (MMG standard, Yasukawa & Yoshimura 2015).
 *   u_R = eps sqrt(eta {u_P + kappa (sqrt(u_P^2 + 8 K_T n^2 D^2 / pi) - u_P)}^2 + (1 - eta) u_P^2)
 * which is MMG's eps u_P sqrt(eta {1 + kappa (sqrt(1 + 8 K_T/(pi J^2)) - 1)}^2 + 1 - eta) with
 * u_P = J n D multiplied in, so that J -> 0 (bollard) needs no division.
 *   v_R = gamma_R (U beta - l'_R L r)        (U beta_R with r' = r L / U multiplied in)
 *   F_N = 0.5 rho A_R (u_R^2 + v_R^2) f_alpha sin(delta - atan2(v_R, u_R))
 *   X_R = -(1 - t_R) F_N sin(delta), Y_R = -(1 + a_H) F_N cos(delta),
 *   N_R = -(x_R + a_H x_H) F_N cos(delta)   (a rudder off the centreline adds -y X_R in the
 *   motion solver) */
#include <math.h>

#include "rudder.h"

void ihi__rudder_force(const ihi_rudder_def *d, double f_alpha, const ihi__rudder_in *in,
                       ihi__rudder_out *o)
{
    double eta = d->span > 0.0 ? in->D / d->span : 0.0;
    if (eta > 1.0)
        eta = 1.0; /* the slipstream cannot cover more than the whole rudder span */
    double up = in->va, ur;
    if (up >= 0.0 && in->n > 0.0) {
        double disc = up * up + 8.0 * fmax(in->kt, 0.0) * ihi__sq(in->n * in->D) / IHI__PI;
        double slip = up + d->kappa * (sqrt(disc) - up);
        ur = d->epsilon * sqrt(eta * slip * slip + (1.0 - eta) * up * up);
    } else {
        /* astern motion or no slipstream: the rudder sees the wake flow only */
        ur = d->epsilon * up;
    }
    double beta_r_u = in->U * in->beta - d->l_r * in->L * in->r; /* U beta_R */
    double gamma = beta_r_u < 0.0 ? d->gamma_neg : d->gamma_pos;
    double vr = gamma * beta_r_u;
    double alpha = in->delta - atan2(vr, ur);
    double fn = 0.5 * in->rho * d->area * (ur * ur + vr * vr) * f_alpha * sin(alpha);
    double sd = sin(in->delta), cd = cos(in->delta);
    double xr = d->x_prime * in->L, xh = d->xh_prime * in->L;
    o->x = -(1.0 - d->t_r) * fn * sd;
    o->y = -(1.0 + d->a_h) * fn * cd;
    o->n = -(xr + d->a_h * xh) * fn * cd;
    o->u_r = ur;
    o->v_r = vr;
    o->alpha = alpha;
    o->fn = fn;
}
