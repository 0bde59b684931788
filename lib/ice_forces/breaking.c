/* Breaking force (THEORY 8.2-8.3; Liu, Lau & Williams 2006 after Wang 2001,
 * the structure of Su, Riska & Moan 2010): per waterline panel in intact
 * ice, the crushed area on the sloped face, the crushing force, friction
 * split by the relative velocity, and per contact zone the bending capacity
 * of an ice wedge. */
#include <math.h>
#include <string.h>

#include "ice_internal.h"

/* samples of the circle that measures the edge opening angle */
#define IHI__THETA_SAMPLES 24

double ihi__char_length(double E, double h, double nu, double rho_w)
{
    return pow(E * h * h * h / (12.0 * (1.0 - nu * nu) * rho_w * IHI__G), 0.25);
}

static double grid_h(const ihi_ice_field *f, double x, double y)
{
    const ihi_ice_field_def *d = &f->def;
    double gx = (x - d->grid_x0) / d->grid_dx, gy = (y - d->grid_y0) / d->grid_dy;
    gx = ihi__clampd(gx, 0.0, d->grid_nx - 1.0);
    gy = ihi__clampd(gy, 0.0, d->grid_ny - 1.0);
    int32_t i = (int32_t)floor(gx), j = (int32_t)floor(gy);
    if (i >= d->grid_nx - 1)
        i = d->grid_nx - 2;
    if (j >= d->grid_ny - 1)
        j = d->grid_ny - 2;
    double ax = gx - i, ay = gy - j;
    const double *g = f->grid_copy;
    int32_t nx = d->grid_nx;
    return (g[j * nx + i] * (1 - ax) + g[j * nx + i + 1] * ax) * (1 - ay) +
           (g[(j + 1) * nx + i] * (1 - ax) + g[(j + 1) * nx + i + 1] * ax) * ay;
}

double ihi__ice_thickness(const ihi_ice_field *f, double x, double y)
{
    if (f->def.thickness_fn) {
        double h = f->def.thickness_fn(x, y, f->def.variation_user_data);
        return isfinite(h) && h > 0.0 ? h : -1.0; /* the caller reports the bad value */
    }
    if (f->grid_copy)
        return grid_h(f, x, y);
    return f->def.thickness;
}

double ihi__ice_strength_factor(const ihi_ice_field *f, double x, double y)
{
    if (!f->def.strength_fn)
        return 1.0;
    double k = f->def.strength_fn(x, y, f->def.variation_user_data);
    return isfinite(k) && k > 0.0 ? k : -1.0;
}

int32_t ihi__ice_evaluate(const ihi_ice_field *f, const ihi_hull *hull, const ihi_state *s,
                          ihi_ice_forces *out, int32_t *nzones)
{
    const ihi_ice_field_def *d = &f->def;
    const ihi_ice_params *pr = &d->params;
    int32_t n = hull->n_nodes;
    const ihi_waterline_node *w = hull->nodes;
    ihi__node_tmp *T = f->tmp;
    ihi__zone *Z = f->zones;
    double c = cos(s->psi), sn = sin(s->psi);
    int64_t work = 0;
    uint32_t size = out->struct_size;
    memset(out, 0, sizeof *out);
    out->struct_size = size;
    out->node_count = n;

    /* 1. panels in intact ice and their penetration */
    int32_t ncontact = 0, first_free = -1;
    for (int32_t i = 0; i < n; i++) {
        ihi__node_tmp *t = &T[i];
        t->px = s->x0 + w[i].x * c - w[i].y * sn;
        t->py = s->y0 + w[i].x * sn + w[i].y * c;
        double psi = ihi__channel_psi(&f->ch, t->px, t->py, &work);
        t->d = psi > 0.0 ? psi : 0.0;
        t->contact = psi > 0.0;
        t->zone = -1;
        t->area = t->fcr = t->fv = t->vn = 0.0;
        t->h = 0.0;
        if (t->contact)
            ncontact++;
        else if (first_free < 0)
            first_free = i;
    }
    /* 2. contact zones: cyclic runs of panels in ice */
    int32_t nz = 0;
    if (ncontact == n) {
        Z[0] = (ihi__zone){.first = 0, .count = n};
        nz = 1;
    } else if (ncontact > 0) {
        for (int32_t k = 1; k <= n; k++) {
            int32_t i = (first_free + k) % n;
            if (!T[i].contact)
                continue;
            int32_t prev = (i + n - 1) % n;
            if (!T[prev].contact)
                Z[nz++] = (ihi__zone){.first = i, .count = 0};
            Z[nz - 1].count++;
        }
    }
    /* 3. crushing, friction and bending per zone */
    double vfloor2 = pr->friction_speed_floor * pr->friction_speed_floor;
    double mu = d->friction;
    double F[3] = {0.0, 0.0, 0.0};
    for (int32_t z = 0; z < nz; z++) {
        ihi__zone *zn = &Z[z];
        double hsum = 0.0, area = 0.0;
        for (int32_t k = 0; k < zn->count; k++) {
            int32_t i = (zn->first + k) % n;
            ihi__node_tmp *t = &T[i];
            double h = ihi__ice_thickness(f, t->px, t->py);
            if (!(h > 0.0))
                return IHI_ERR_CALLBACK;
            t->h = h;
            t->zone = z;
            double phi = w[i].slope, tp = tan(phi);
            /* crushed length on the sloped face: d / cos(phi) until the full thickness is in
             * contact (d tan(phi) >= h), then h / sin(phi) */
            double lc = t->d * tp < h ? t->d / cos(phi) : h / sin(phi);
            t->area = lc * w[i].length;
            area += t->area;
            hsum += h * w[i].length;
        }
        double zlen = 0.0;
        for (int32_t k = 0; k < zn->count; k++)
            zlen += w[(zn->first + k) % n].length;
        zn->h = hsum / zlen;
        zn->area = area;
        double cx = 0.0, cy = 0.0, vn = 0.0, fv = 0.0, sf_sum = 0.0;
        for (int32_t k = 0; k < zn->count; k++) {
            int32_t i = (zn->first + k) % n;
            ihi__node_tmp *t = &T[i];
            double sf = ihi__ice_strength_factor(f, t->px, t->py);
            if (!(sf > 0.0))
                return IHI_ERR_CALLBACK;
            sf_sum += sf * t->area;
            double p = d->crushing_strength * sf;
            if (pr->pressure_area_exponent != 0.0 && area > 0.0)
                p *= pow(area / pr->pressure_area_reference, pr->pressure_area_exponent);
            double fcr = p * t->area;
            /* relative velocity of the hull point against the (still) ice */
            double vx = s->u - s->r * w[i].y, vy = s->v + s->r * w[i].x;
            double vnorm = vx * w[i].nx + vy * w[i].ny, vt = vx * w[i].tx + vy * w[i].ty;
            double phi = w[i].slope, vn1 = vnorm * cos(phi);
            double den = sqrt(vt * vt + vn1 * vn1 + vfloor2);
            double fh = mu * fcr * vt / den;          /* signed: opposes v_t */
            double fvf = mu * fcr * fabs(vn1) / den;
            double FH = fcr * sin(phi) + fvf * cos(phi); /* horizontal, normal to the waterline */
            double FV = fcr * cos(phi) - fvf * sin(phi); /* vertical */
            double fx = -FH * w[i].nx - fh * w[i].tx, fy = -FH * w[i].ny - fh * w[i].ty;
            F[0] += fx;
            F[1] += fy;
            F[2] += w[i].x * fy - w[i].y * fx;
            t->fcr = fcr;
            t->fv = FV;
            t->vn = vnorm;
            fv += FV;
            cx += t->px * t->area;
            cy += t->py * t->area;
            vn += vnorm * t->area;
            out->contact_area += t->area;
            if (t->d > out->max_penetration)
                out->max_penetration = t->d;
        }
        zn->fv = fv;
        if (area > 0.0) {
            zn->cx = cx / area, zn->cy = cy / area, zn->vn = vn / area;
        } else {
            int32_t i = zn->first;
            zn->cx = T[i].px, zn->cy = T[i].py, zn->vn = 0.0;
        }
        /* opening angle of the ice edge at the contact: step from the contact centre to the
         * nearest edge point, then theta = 2 pi x the fraction of a small circle around it that
         * lies in ice (pi for a straight edge, the wedge angle at a horn between two cusps) */
        double theta = IHI__PI;
        {
            double gx, gy;
            double pc = ihi__channel_psi_grad(&f->ch, zn->cx, zn->cy, &gx, &gy, &work);
            double gl = hypot(gx, gy);
            double ex = zn->cx, ey = zn->cy;
            if (gl > 0.0 && pc > 0.0)
                ex -= pc * gx / gl, ey -= pc * gy / gl;
            /* at the scale of the zone itself: half its chord, and at least 3 cells */
            int32_t ia = zn->first, ib = (zn->first + zn->count - 1) % n;
            double rho = fmax(3.0 * f->ch.c, 0.5 * hypot(T[ib].px - T[ia].px, T[ib].py - T[ia].py));
            int in = 0;
            for (int k = 0; k < IHI__THETA_SAMPLES; k++) {
                double a = 2.0 * IHI__PI * (k + 0.5) / IHI__THETA_SAMPLES;
                if (ihi__channel_psi(&f->ch, ex + rho * cos(a), ey + rho * sin(a), &work) > 0.0)
                    in++;
            }
            theta = 2.0 * IHI__PI * in / IHI__THETA_SAMPLES;
            if (theta > IHI__PI)
                theta = IHI__PI; /* a concave (re-entrant) edge fails like a straight one */
        }
        if (theta < pr->min_opening_angle)
            theta = pr->min_opening_angle;
        zn->theta = theta;
        double sfz = area > 0.0 ? sf_sum / area : 1.0;
        zn->pf = pr->bending_coefficient * ihi__sq(theta / IHI__PI) * d->flexural_strength * sfz *
                 zn->h * zn->h;
        zn->failing = zn->fv >= zn->pf && zn->fv > 0.0;
        out->vertical_force += fv;
        if (zn->failing)
            out->failing_zones++;
    }
    out->breaking[0] = F[0], out->breaking[1] = F[1], out->breaking[2] = F[2];
    out->contact_nodes = ncontact;
    out->zones = nz;

    /* 4. ice around the hull: coverage of the forward- and side-facing panels */
    double Dc = pr->coverage_distance > 0.0 ? pr->coverage_distance : 0.25 * hull->part.beam;
    int32_t looked = 0, covered = 0;
    if (pr->buoyancy || pr->clearing) {
        for (int32_t i = 0; i < n; i += 2) {
            if (w[i].nx < -0.5)
                continue; /* aft-facing: behind the ship is its own open channel */
            double enx = w[i].nx * c - w[i].ny * sn, eny = w[i].nx * sn + w[i].ny * c;
            looked++;
            if (ihi__channel_psi(&f->ch, T[i].px + Dc * enx, T[i].py + Dc * eny, &work) > 0.0 ||
                T[i].contact)
                covered++;
        }
    }
    out->coverage = looked ? (double)covered / looked : 0.0;
    double hb = 0.0;
    if (out->coverage > 0.0) {
        double bx = s->x0 + hull->part.x_fwd * c, by = s->y0 + hull->part.x_fwd * sn;
        hb = ihi__ice_thickness(f, bx, by);
        if (!(hb > 0.0))
            return IHI_ERR_CALLBACK;
        if (pr->buoyancy)
            ihi__ice_buoyancy(f, hull, s, hb, out->coverage, out->buoyancy);
        if (pr->clearing)
            ihi__ice_clearing(f, hull, s, hb, out->coverage, out->clearing);
    }
    for (int k = 0; k < 3; k++)
        out->total[k] = out->breaking[k] + out->buoyancy[k] + out->clearing[k];
    out->cells_visited = work;
    *nzones = nz;
    for (int k = 0; k < 3; k++)
        if (!isfinite(out->total[k]) || !isfinite(out->breaking[k]))
            return IHI_ERR_STEP_FAILED;
    return IHI_OK;
}
