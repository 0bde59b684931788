/* Buoyancy of the broken ice pushed under the hull (THEORY 8.4; seed Fig. 3,
 * Liu et al. 2006), two ways (docs/theory.md 11.4).
 *
 * By panel (the default): the broken ice that a panel with ice around it
 * pushes down covers its face from the waterline to the keel, pressing with
 * p_b = (rho_w - rho_i) g h (the local h) normal to it, while the panel
 * advances into the ice; it then slides under the flat bottom, as wide as
 * the advancing covered panels' breadth. Each pressure opposes the panel's
 * advance and each friction the local velocity, so that the term never does
 * work on the hull and follows the channel, the drift and the hull's shape.
 *
 * Lindqvist's regression: the hull is a flat plate model: a bow plate at the stem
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

double ihi__ice_bottom_length(const ihi_hull *h)
{
    const ihi_hull_particulars *p = &h->part;
    double phi = p->stem_angle, alpha = h->def.waterline_kind == IHI_WATERLINE_PARAMETRIC
                                            ? h->def.bow.entrance_angle
                                            : p->half_entrance_angle;
    double len = 0.7 * p->lwl - p->draft_mean / tan(phi) - p->beam / (4.0 * tan(alpha));
    return len < 0.0 ? 0.0 : len;
}

/* the slope below which a face's wetted length T / sin(phi) is taken at this slope: a flat
 * face under the ice is the bottom, counted there [D] */
#define MIN_FACE_SLOPE_SIN 0.17364817766693033 /* sin 10 deg */

int32_t ihi__ice_buoyancy_panels(const ihi_ice_field *f, const ihi_hull *h, const ihi_state *s,
                                 const uint8_t *flag, double bottom, double out[3])
{
    const ihi_ice_field_def *d = &f->def;
    const ihi_ice_params *pr = &d->params;
    const ihi_waterline_node *w = h->nodes;
    const int32_t n = h->n_nodes;
    const double T = h->part.draft_mean, mu = d->friction, vf = pr->friction_speed_floor;
    const double vg = pr->crushing_gate_speed, dg = (d->water_density - d->ice_density) * IHI__G;
    const int local = d->thickness_fn || f->grid_copy;
    double c = cos(s->psi), sn = sin(s->psi);
    double F[3] = {0.0, 0.0, 0.0}, breadth = 0.0, hbreadth = 0.0;
    for (int32_t i = 0; i < n; i++) {
        if (!(flag[i] & IHI__FL_COVERED))
            continue;
        const ihi_waterline_node *wi = &w[i];
        /* the ice pushed down only while the panel advances (as crushing, 11.2) */
        double vx = s->u - s->r * wi->y, vy = s->v + s->r * wi->x;
        double vn = vx * wi->nx + vy * wi->ny;
        double gate = vg > 0.0 ? ihi__clampd(vn / vg, 0.0, 1.0) : (double)(vn > 0.0);
        if (!(gate > 0.0))
            continue;
        double hi = d->thickness;
        if (local) {
            hi = ihi__ice_thickness(f, s->x0 + wi->x * c - wi->y * sn,
                                    s->y0 + wi->x * sn + wi->y * c);
            if (!(hi > 0.0))
                return IHI_ERR_CALLBACK;
        }
        double len = ihi__sample_length(w, n, i); /* a sample stands for two panels */
        double pl = dg * hi * len * T * gate; /* p_b on the face, projected on the vertical */
        double sphi = fmax(h->trig[3 * i + 1], MIN_FACE_SLOPE_SIN);
        double fr = mu * pl / sphi; /* on the face's wetted area len T / sin(phi) */
        double den = sqrt(vx * vx + vy * vy + vf * vf);
        double fx = -pl * wi->nx - fr * vx / den, fy = -pl * wi->ny - fr * vy / den;
        F[0] += fx, F[1] += fy, F[2] += wi->x * fy - wi->y * fx;
        if (wi->nx > 0.0) { /* the breadth it sends under the bottom */
            double b = len * wi->nx * gate;
            breadth += b, hbreadth += b * hi;
        }
    }
    /* under the flat bottom: friction on the ice that the advancing bow sent there, spread
     * over the bottom length (Lindqvist's 0.7 L less the bow), against the local velocity */
    double B = fmin(breadth, h->part.beam);
    if (B > 0.0 && bottom > 0.0) {
        double hm = hbreadth / breadth;
        double fk = mu * dg * hm * B * bottom / STATIONS;
        double x1 = h->part.x_fwd - (0.7 * h->part.lwl - bottom); /* the bow's foot */
        for (int k = 0; k < STATIONS; k++) {
            double x = x1 - bottom * (k + 0.5) / STATIONS;
            double vx = s->u, vy = s->v + s->r * x;
            double den = sqrt(vx * vx + vy * vy + vf * vf);
            double fx = -fk * vx / den, fy = -fk * vy / den;
            F[0] += fx, F[1] += fy, F[2] += x * fy;
        }
    }
    out[0] = F[0], out[1] = F[1], out[2] = F[2];
    return IHI_OK;
}
