/* Buoyancy of the broken ice pushed under the hull (THEORY 8.4; seed Fig. 3,
 * Liu et al. 2006). The hull is a flat plate model: a bow plate at the stem
 * angle phi with entrance alpha, a bottom and sides. Submerged ice presses
 * with p_b = (rho_w - rho_i) g h per unit covered area; integrated over the
 * plates it is Lindqvist's submersion term:
 *   pressure: p_b B T (B + T) / (B + 2 T)          (surge, on the bow plate)
 *   friction: mu p_b B [0.7 L - T/tan(phi) - B/(4 tan(alpha))
 *                       + T cos(phi) cos(psi) sqrt(1/sin^2(phi) + 1/tan^2(alpha))]
 * The friction is spread over the covered length (the fore 0.7 L) and opposes
 * the local velocity there, so that it gives sway force and yaw moment in a
 * turn. Both are scaled by the coverage (fraction of the hull with ice
 * around) and vanish smoothly at rest. */
#include <math.h>

#include "ice_internal.h"

#define STATIONS 8

double ihi__ice_buoyancy_length(const ihi_hull *h)
{
    const ihi_hull_particulars *p = &h->part;
    double L = p->lwl, B = p->beam, T = p->draft_mean;
    double phi = p->stem_angle, alpha = h->def.waterline_kind == IHI_WATERLINE_PARAMETRIC
                                            ? h->def.bow.entrance_angle
                                            : p->half_entrance_angle;
    double psi = atan(tan(phi) / sin(alpha));
    double len = 0.7 * L - T / tan(phi) - B / (4.0 * tan(alpha)) +
                 T * cos(phi) * cos(psi) * sqrt(1.0 / ihi__sq(sin(phi)) + 1.0 / ihi__sq(tan(alpha)));
    return len < 0.0 ? 0.0 : len;
}

void ihi__ice_buoyancy(const ihi_ice_field *f, const ihi_hull *h, const ihi_state *s,
                       double thickness, double coverage, double len, double out[3])
{
    const ihi_hull_particulars *p = &h->part;
    const ihi_ice_field_def *d = &f->def;
    double L = p->lwl, B = p->beam, T = p->draft_mean;
    double pb = (d->water_density - d->ice_density) * IHI__G * thickness;
    double pressure = pb * B * T * (B + T) / (B + 2.0 * T);
    double friction = d->friction * pb * B * len;
    double vf = f->def.params.friction_speed_floor;
    double su = s->u / sqrt(s->u * s->u + vf * vf);
    out[0] = -coverage * pressure * su;
    out[1] = 0.0;
    out[2] = 0.0;
    for (int k = 0; k < STATIONS; k++) {
        double x = p->x_fwd - 0.7 * L * (k + 0.5) / STATIONS;
        double vx = s->u, vy = s->v + s->r * x;
        double den = sqrt(vx * vx + vy * vy + vf * vf);
        double fk = coverage * friction / STATIONS;
        double fx = -fk * vx / den, fy = -fk * vy / den;
        out[0] += fx;
        out[1] += fy;
        out[2] += x * fy;
    }
}
