/* Clearing of the broken ice (THEORY 8.5; seed Fig. 4; Kotras, Baird &
 * Naegle 1983). Per metre of advance the bow turns ice of mass rho_i h B and
 * accelerates it from rest to V / cos(phi); by the energy method the mean
 * force is that kinetic energy per metre:
 *   F_inertia = 0.5 (1 + C_a) rho_i h B V^2 / cos^2(phi)
 * plus the viscous drag of floes sliding along the hull, and the bow-wave
 * pressure and ventilation through added-water-mass coefficients:
 *   F_drag = 0.5 rho_w (C_d + C_wave + C_vent) B h V^2.
 * V is the speed of the bow point; the force opposes its velocity. Scaled by
 * the coverage. */
#include <math.h>

#include "ice_internal.h"

double ihi__ice_clearing_cos2(const ihi_ice_field *f, const ihi_hull *h)
{
    /* a vertical stem would make V / cos(phi) infinite: the angle is bounded [D] */
    return ihi__sq(cos(fmin(h->part.stem_angle, f->def.params.clearing_max_stem_angle)));
}

void ihi__ice_clearing(const ihi_ice_field *f, const ihi_hull *h, const ihi_state *s,
                       double thickness, double coverage, double cos2, double out[3])
{
    const ihi_hull_particulars *p = &h->part;
    const ihi_ice_params *pr = &f->def.params;
    double B = p->beam, xb = p->x_fwd;
    double vx = s->u, vy = s->v + s->r * xb;
    double V2 = vx * vx + vy * vy;
    double vf = pr->friction_speed_floor;
    double inertia = 0.5 * (1.0 + pr->clearing_added_mass) * f->def.ice_density * thickness * B /
                     cos2;
    double drag = 0.5 * f->def.water_density *
                  (pr->clearing_drag + pr->clearing_wave + pr->clearing_ventilation) * B * thickness;
    double mag = coverage * (inertia + drag) * V2;
    double den = sqrt(V2 + vf * vf);
    out[0] = -mag * vx / den;
    out[1] = -mag * vy / den;
    out[2] = xb * out[1];
}
