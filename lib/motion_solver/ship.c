/* The ship handle and the motion solver (seed Figure 1, "OSIS"): the force
 * sum X = X_H + X_R0 + X_P + X_R + X_ice + X_ext, the MMG equations of motion
 * and the time step. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "hydrodynamics/hydrodynamics.h"
#include "rudder/rudder.h"
#include "ship_internal.h"

void ihi_ship_def_init(ihi_ship_def *def)
{
    if (!def)
        return;
    memset(def, 0, sizeof *def);
    def->struct_size = (uint32_t)sizeof *def;
    def->hydro.estimate = 1;
    def->resistance.model = IHI_RESISTANCE_HOLTROP_1984;
    def->resistance.appendage_k2 = 1.5;
    def->resistance.kinematic_viscosity = 1.18831e-6;
    ihi_propeller_def *p = &def->propeller;
    p->count = 1;
    p->model = IHI_PROPELLER_BSERIES;
    p->pitch_ratio = 1.0;
    p->area_ratio = 0.7;
    p->blades = 4;
    p->x_prime = -0.48;
    p->wake_model = IHI_WAKE_HOLTROP;
    p->wake_c1 = 2.0;
    p->wake_c2_pos = 1.6;
    p->wake_c2_neg = 1.1;
    p->eta_r = 1.0;
    p->eta_s = 0.98;
    p->astern_kt_ratio = 0.7;
    ihi_rudder_def *r = &def->rudder;
    r->count = 1;
    r->x_prime = -0.5;
    r->xh_prime = -0.464;
    r->t_r = 0.387;
    r->a_h = 0.312;
    r->gamma_neg = 0.395;
    r->gamma_pos = 0.640;
    r->l_r = -0.710;
    r->epsilon = 1.09;
    r->kappa = 0.50;
    r->max_angle = ihi__deg(35.0);
    r->rate = ihi__deg(2.32);
    def->integrator = IHI_INTEGRATOR_RK4;
}

static int32_t check_table(char *m, size_t c, const char *name, const double *x, const double *y,
                           const double *y2, int32_t n, int x_positive)
{
    if (n < 1)
        return ihi__fail(m, c, IHI_ERR_TOO_FEW, "%s: table_count must be >= 1, got %d", name,
                         (int)n);
    if (!x || !y)
        return ihi__fail(m, c, IHI_ERR_NULL, "%s: table pointers must be non-NULL", name);
    for (int32_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]) || (y2 && !isfinite(y2[i])))
            return ihi__fail(m, c, IHI_ERR_NOT_FINITE, "%s: row %d is not finite", name, (int)i);
        if (x_positive && !(x[i] > 0.0))
            return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "%s: abscissa[%d] must be > 0, got %g",
                             name, (int)i, x[i]);
        if (i > 0 && !(x[i] > x[i - 1]))
            return ihi__fail(m, c, IHI_ERR_NOT_MONOTONIC,
                             "%s: abscissa must increase strictly at row %d (%g after %g)", name,
                             (int)i, x[i], x[i - 1]);
    }
    return IHI_OK;
}

static int32_t check_state(char *m, size_t c, const ihi_state *s, const ihi_ship_def *d)
{
    const double *v = &s->t;
    static const char *names[] = {"t", "x0", "y0", "psi", "u", "v", "r", "rudder", "rps"};
    for (int i = 0; i < 9; i++)
        if (!isfinite(v[i]))
            return ihi__fail(m, c, IHI_ERR_NOT_FINITE, "state.%s must be finite, got %g",
                             names[i], v[i]);
    if (d->rudder.count > 0 && fabs(s->rudder) > d->rudder.max_angle)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                         "state.rudder %g rad exceeds the rudder limit %g rad", s->rudder,
                         d->rudder.max_angle);
    if (d->propeller.count > 0 && fabs(s->rps) > d->propeller.max_rps)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "state.rps %g exceeds max_rps %g", s->rps,
                         d->propeller.max_rps);
    if (fabs(s->t) > IHI__MAX_TIME)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                         "state.t %g s is beyond the clock's range of +-%g s (about 31 years: "
                         "the clock must still resolve a step)",
                         s->t, IHI__MAX_TIME);
    if (fabs(s->x0) > IHI__MAX_POSITION || fabs(s->y0) > IHI__MAX_POSITION)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                         "state position (%g, %g) m is beyond +-%g m from the origin (in ice, "
                         "the field's grid reaches less far: see ihi_ice_field_def.cell_size)",
                         s->x0, s->y0, IHI__MAX_POSITION);
    if (fabs(s->u) > 100.0 || fabs(s->v) > 100.0 || fabs(s->r) > 10.0)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                         "state velocities (u %g, v %g m/s, r %g rad/s) are beyond any ship", s->u,
                         s->v, s->r);
    return IHI_OK;
}

/* The finiteness checks below walk runs of double fields: prove they are contiguous. */
_Static_assert(offsetof(ihi_hydro_def, nrar) - offsetof(ihi_hydro_def, u_ref) == 23 * sizeof(double),
               "ihi_hydro_def: u_ref .. nrar must be 24 contiguous doubles");
_Static_assert(offsetof(ihi_forces, ice_clearing) + 2 * sizeof(double) - offsetof(ihi_forces, hull) ==
                   51 * sizeof(double), /* 8 x 3 + 19 + 3 x 3 = 52 doubles */
               "ihi_forces: hull .. ice_clearing must be contiguous doubles");

static const ihi__field ship_fields[] = {
    IHI__FIELD_IN(ihi_ship_def, hydro.u_ref, 0.0, 50.0),
    IHI__FIELD(ihi_ship_def, hydro.mx),
    IHI__FIELD(ihi_ship_def, hydro.my),
    IHI__FIELD(ihi_ship_def, hydro.jz),
    IHI__FIELD(ihi_ship_def, hydro.xvv),
    IHI__FIELD(ihi_ship_def, hydro.xvr),
    IHI__FIELD(ihi_ship_def, hydro.xrr),
    IHI__FIELD(ihi_ship_def, hydro.xvvvv),
    IHI__FIELD(ihi_ship_def, hydro.yv),
    IHI__FIELD(ihi_ship_def, hydro.yr),
    IHI__FIELD(ihi_ship_def, hydro.yvvv),
    IHI__FIELD(ihi_ship_def, hydro.yvvr),
    IHI__FIELD(ihi_ship_def, hydro.yvrr),
    IHI__FIELD(ihi_ship_def, hydro.yrrr),
    IHI__FIELD(ihi_ship_def, hydro.yvav),
    IHI__FIELD(ihi_ship_def, hydro.yrar),
    IHI__FIELD(ihi_ship_def, hydro.nv),
    IHI__FIELD(ihi_ship_def, hydro.nr),
    IHI__FIELD(ihi_ship_def, hydro.nvvv),
    IHI__FIELD(ihi_ship_def, hydro.nvvr),
    IHI__FIELD(ihi_ship_def, hydro.nvrr),
    IHI__FIELD(ihi_ship_def, hydro.nrrr),
    IHI__FIELD(ihi_ship_def, hydro.nvav),
    IHI__FIELD(ihi_ship_def, hydro.nrar),
    IHI__FIELD_IN(ihi_ship_def, resistance.r0_prime, -1.0, 1.0),
    IHI__FIELD_IN(ihi_ship_def, resistance.appendage_area, 0.0, 1e5),
    IHI__FIELD(ihi_ship_def, resistance.appendage_k2),
    IHI__FIELD(ihi_ship_def, resistance.correlation_allowance),
    IHI__FIELD(ihi_ship_def, resistance.kinematic_viscosity),
    IHI__FIELD(ihi_ship_def, propeller.diameter),
    IHI__FIELD(ihi_ship_def, propeller.x_prime),
    IHI__FIELD_IN(ihi_ship_def, propeller.y, -1e3, 1e3),
    IHI__FIELD_IN(ihi_ship_def, propeller.kt[0], -10.0, 10.0),
    IHI__FIELD_IN(ihi_ship_def, propeller.kt[1], -10.0, 10.0),
    IHI__FIELD_IN(ihi_ship_def, propeller.kt[2], -10.0, 10.0),
    IHI__FIELD_IN(ihi_ship_def, propeller.kq[0], -10.0, 10.0),
    IHI__FIELD_IN(ihi_ship_def, propeller.kq[1], -10.0, 10.0),
    IHI__FIELD_IN(ihi_ship_def, propeller.kq[2], -10.0, 10.0),
    IHI__FIELD(ihi_ship_def, propeller.pitch_ratio),
    IHI__FIELD(ihi_ship_def, propeller.area_ratio),
    IHI__FIELD_IN(ihi_ship_def, propeller.ittc78_dcd, -0.1, 0.1),
    IHI__FIELD_IN(ihi_ship_def, propeller.ittc78_cz_d, 0.0, 10.0),
    IHI__FIELD(ihi_ship_def, propeller.wake),
    IHI__FIELD(ihi_ship_def, propeller.thrust_deduction),
    IHI__FIELD_IN(ihi_ship_def, propeller.wake_c1, 0.0, 100.0),
    IHI__FIELD_IN(ihi_ship_def, propeller.wake_c2_pos, 0.0, 10.0),
    IHI__FIELD_IN(ihi_ship_def, propeller.wake_c2_neg, 0.0, 10.0),
    IHI__FIELD(ihi_ship_def, propeller.eta_r),
    IHI__FIELD(ihi_ship_def, propeller.eta_s),
    IHI__FIELD(ihi_ship_def, propeller.astern_kt_ratio),
    IHI__FIELD_IN(ihi_ship_def, propeller.max_rps, 0.0, 1e3),
    IHI__FIELD_IN(ihi_ship_def, propeller.rps_rate, 0.0, 1e3),
    IHI__FIELD_IN(ihi_ship_def, rudder.area, 0.0, 1e4),
    IHI__FIELD_IN(ihi_ship_def, rudder.span, 0.0, 100.0),
    IHI__FIELD_IN(ihi_ship_def, rudder.aspect_ratio, 0.0, 100.0),
    IHI__FIELD_IN(ihi_ship_def, rudder.f_alpha, 0.0, 100.0),
    IHI__FIELD(ihi_ship_def, rudder.x_prime),
    IHI__FIELD_IN(ihi_ship_def, rudder.y, -1e3, 1e3),
    IHI__FIELD(ihi_ship_def, rudder.t_r),
    IHI__FIELD(ihi_ship_def, rudder.a_h),
    IHI__FIELD(ihi_ship_def, rudder.xh_prime),
    IHI__FIELD(ihi_ship_def, rudder.gamma_neg),
    IHI__FIELD(ihi_ship_def, rudder.gamma_pos),
    IHI__FIELD(ihi_ship_def, rudder.l_r),
    IHI__FIELD(ihi_ship_def, rudder.epsilon),
    IHI__FIELD(ihi_ship_def, rudder.kappa),
    IHI__FIELD(ihi_ship_def, rudder.max_angle),
    IHI__FIELD_IN(ihi_ship_def, rudder.rate, 0.0, 100.0),
    IHI__FIELD_IN(ihi_ship_def, low_speed_floor, 0.0, 10.0),
    IHI__FIELD_IN(ihi_ship_def, max_dt, 0.0, 60.0),
    IHI__FIELD_IN(ihi_ship_def, initial.t, -IHI__MAX_TIME, IHI__MAX_TIME),
    IHI__FIELD_IN(ihi_ship_def, initial.x0, -IHI__MAX_POSITION, IHI__MAX_POSITION),
    IHI__FIELD_IN(ihi_ship_def, initial.y0, -IHI__MAX_POSITION, IHI__MAX_POSITION),
    IHI__FIELD_IN(ihi_ship_def, initial.psi, -1e6, 1e6),
    IHI__FIELD(ihi_ship_def, initial.u),
    IHI__FIELD(ihi_ship_def, initial.v),
    IHI__FIELD(ihi_ship_def, initial.r),
    IHI__FIELD(ihi_ship_def, initial.rudder),
    IHI__FIELD(ihi_ship_def, initial.rps),
};

/* The hydrodynamic coefficients as primes (converted first when dimensional)
 * within +-10: MMG primes are of order 1e-3 to 1, so beyond that a value is a
 * units mistake, not a ship. */
#define IHI__PRIME_LIMIT 10.0
static int32_t check_primes(const ihi_ship_def *d, char *m, size_t c)
{
    ihi_hydro_def h = d->hydro;
    const ihi_hull_particulars *p = &d->hull->part;
    if (h.dimensional)
        ihi__hydro_to_primes(&h, d->hull->def.water_density, p->lpp, p->draft_mean);
    for (size_t k = 0; k < IHI__COUNT(ship_fields); k++) {
        const ihi__field *f = &ship_fields[k];
        if (strncmp(f->name, "hydro.", 6) != 0 || strcmp(f->name, "hydro.u_ref") == 0)
            continue;
        double v;
        memcpy(&v, (const char *)&h + (f->offset - offsetof(ihi_ship_def, hydro)), sizeof v);
        if (!(fabs(v) <= IHI__PRIME_LIMIT))
            return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                             "%s is %g as a non-dimensional prime, beyond +-%g (a units "
                             "mistake?)",
                             f->name, v, IHI__PRIME_LIMIT);
    }
    return IHI_OK;
}

static int32_t validate(const ihi_ship_def *d, char *m, size_t c)
{
    if (!d)
        return ihi__fail(m, c, IHI_ERR_NULL, "def is NULL");
    if (d->struct_size != sizeof *d)
        return ihi__fail(m, c, IHI_ERR_STRUCT_SIZE,
                         "def.struct_size is %u, expected %u: call ihi_ship_def_init()",
                         (unsigned)d->struct_size, (unsigned)sizeof *d);
    if (!d->hull)
        return ihi__fail(m, c, IHI_ERR_NULL, "def.hull is NULL");
    TRY(ihi__check_fields(m, c, d, ship_fields, IHI__COUNT(ship_fields)));
    const ihi_hydro_def *h = &d->hydro;
    if (h->dimensional != 0 && h->dimensional != 1)
        return ihi__fail(m, c, IHI_ERR_INVALID_KIND, "hydro.dimensional must be 0 or 1, got %d",
                         (int)h->dimensional);
    if (h->dimensional)
        TRY(ihi__check_positive(m, c, "hydro.u_ref", h->u_ref));
    TRY(check_primes(d, m, c));
    if (h->mx < 0.0 || h->my < 0.0 || h->jz < 0.0)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                         "hydro added masses must be >= 0 (mx %g, my %g, jz %g)", h->mx, h->my,
                         h->jz);

    const ihi_resistance_def *r = &d->resistance;
    if (r->model < IHI_RESISTANCE_HOLTROP_1984 || r->model > IHI_RESISTANCE_TABLE)
        return ihi__fail(m, c, IHI_ERR_INVALID_KIND, "resistance.model %d is not known",
                         (int)r->model);
    TRY(ihi__check_nonneg(m, c, "resistance.r0_prime", r->r0_prime));
    TRY(ihi__check_nonneg(m, c, "resistance.appendage_area", r->appendage_area));
    TRY(ihi__check_range(m, c, "resistance.appendage_k2", r->appendage_k2, 1.0, 5.0, 0, 0));
    TRY(ihi__check_range(m, c, "resistance.correlation_allowance", r->correlation_allowance,
                         -0.002, 0.002, 0, 0));
    TRY(ihi__check_range(m, c, "resistance.kinematic_viscosity", r->kinematic_viscosity, 1e-7,
                         1e-4, 0, 0));
    if (r->model == IHI_RESISTANCE_TABLE) {
        TRY(check_table(m, c, "resistance", r->table_speed, r->table_force, NULL, r->table_count,
                        1));
        for (int32_t i = 0; i < r->table_count; i++)
            if (r->table_force[i] < 0.0)
                return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                                 "resistance.table_force[%d] must be >= 0, got %g", (int)i,
                                 r->table_force[i]);
    }

    const ihi_propeller_def *p = &d->propeller;
    if (p->count < 0 || p->count > 2)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "propeller.count must be 0, 1 or 2, got %d",
                         (int)p->count);
    if (p->count > 0) {
        TRY(ihi__check_positive(m, c, "propeller.diameter", p->diameter));
        if (p->diameter > 2.0 * d->hull->part.draft_aft)
            return ihi__fail(m, c, IHI_ERR_INCONSISTENT,
                             "propeller.diameter %g exceeds twice draft_aft %g", p->diameter,
                             d->hull->part.draft_aft);
        TRY(ihi__check_range(m, c, "propeller.x_prime", p->x_prime, -0.6, 0.6, 0, 0));
        TRY(ihi__check_positive(m, c, "propeller.max_rps", p->max_rps));
        TRY(ihi__check_nonneg(m, c, "propeller.rps_rate", p->rps_rate));
        TRY(ihi__check_range(m, c, "propeller.wake", p->wake, 0.0, 1.0, 0, 1));
        TRY(ihi__check_range(m, c, "propeller.thrust_deduction", p->thrust_deduction, 0.0, 1.0, 0,
                             1));
        TRY(ihi__check_range(m, c, "propeller.eta_r", p->eta_r, 0.5, 1.5, 0, 0));
        TRY(ihi__check_range(m, c, "propeller.eta_s", p->eta_s, 0.0, 1.0, 1, 0));
        TRY(ihi__check_range(m, c, "propeller.astern_kt_ratio", p->astern_kt_ratio, 0.0, 1.0, 0,
                             0));
        TRY(ihi__check_nonneg(m, c, "propeller.ittc78_cz_d", p->ittc78_cz_d));
        if (p->wake_model < IHI_WAKE_CONSTANT || p->wake_model > IHI_WAKE_HOLTROP)
            return ihi__fail(m, c, IHI_ERR_INVALID_KIND, "propeller.wake_model %d is not known",
                             (int)p->wake_model);
        if (p->wake_model == IHI_WAKE_MMG_DRIFT) {
            TRY(ihi__check_nonneg(m, c, "propeller.wake_c1", p->wake_c1));
            TRY(ihi__check_positive(m, c, "propeller.wake_c2_pos", p->wake_c2_pos));
            TRY(ihi__check_positive(m, c, "propeller.wake_c2_neg", p->wake_c2_neg));
        }
        switch (p->model) {
        case IHI_PROPELLER_QUADRATIC: /* kt, kq: the field pass checked them */
            break;
        case IHI_PROPELLER_TABLE:
            TRY(check_table(m, c, "propeller", p->table_j, p->table_kt, p->table_kq,
                            p->table_count, 0));
            if (!p->table_kq)
                return ihi__fail(m, c, IHI_ERR_NULL, "propeller.table_kq is NULL");
            if (p->table_j[0] != 0.0)
                return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                                 "propeller: the table must start at J = 0, got %g",
                                 p->table_j[0]);
            break;
        case IHI_PROPELLER_BSERIES:
            TRY(ihi__check_range(m, c, "propeller.pitch_ratio", p->pitch_ratio, 0.5, 1.4, 0, 0));
            TRY(ihi__check_range(m, c, "propeller.area_ratio", p->area_ratio, 0.3, 1.05, 0, 0));
            if (p->blades < 2 || p->blades > 7)
                return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                                 "propeller.blades must be in [2, 7], got %d", (int)p->blades);
            break;
        default:
            return ihi__fail(m, c, IHI_ERR_INVALID_KIND, "propeller.model %d is not known",
                             (int)p->model);
        }
    }

    const ihi_rudder_def *u = &d->rudder;
    if (u->count < 0 || u->count > 2)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "rudder.count must be 0, 1 or 2, got %d",
                         (int)u->count);
    if (u->count > 0) {
        TRY(ihi__check_positive(m, c, "rudder.area", u->area));
        TRY(ihi__check_positive(m, c, "rudder.span", u->span));
        TRY(ihi__check_nonneg(m, c, "rudder.aspect_ratio", u->aspect_ratio));
        TRY(ihi__check_nonneg(m, c, "rudder.f_alpha", u->f_alpha));
        TRY(ihi__check_range(m, c, "rudder.x_prime", u->x_prime, -0.6, 0.6, 0, 0));
        TRY(ihi__check_range(m, c, "rudder.xh_prime", u->xh_prime, -0.6, 0.6, 0, 0));
        TRY(ihi__check_range(m, c, "rudder.t_r", u->t_r, 0.0, 1.0, 0, 1));
        TRY(ihi__check_range(m, c, "rudder.a_h", u->a_h, 0.0, 2.0, 0, 0));
        TRY(ihi__check_range(m, c, "rudder.gamma_neg", u->gamma_neg, 0.0, 2.0, 0, 0));
        TRY(ihi__check_range(m, c, "rudder.gamma_pos", u->gamma_pos, 0.0, 2.0, 0, 0));
        TRY(ihi__check_range(m, c, "rudder.l_r", u->l_r, -2.0, 2.0, 0, 0));
        TRY(ihi__check_range(m, c, "rudder.epsilon", u->epsilon, 0.0, 3.0, 1, 0));
        TRY(ihi__check_range(m, c, "rudder.kappa", u->kappa, 0.0, 2.0, 0, 0));
        TRY(ihi__check_range(m, c, "rudder.max_angle", u->max_angle, 0.0, 0.5 * IHI__PI, 1, 1));
        TRY(ihi__check_positive(m, c, "rudder.rate", u->rate));
    }
    if (!ihi__stepper_by_id(d->integrator))
        return ihi__fail(m, c, IHI_ERR_INVALID_KIND, "integrator %d is not known",
                         (int)d->integrator);
    TRY(ihi__check_nonneg(m, c, "low_speed_floor", d->low_speed_floor));
    TRY(ihi__check_nonneg(m, c, "max_dt", d->max_dt));
    TRY(check_state(m, c, &d->initial, d));
    return IHI_OK;
}

/* Everything create needs beyond validation: constants, estimates, Holtrop
 * checks. Writes into *s (whose tables are not yet set). */
static int32_t prepare(ihi_ship *s, const ihi_ship_def *d, char *m, size_t c)
{
    const ihi_hull *hull = d->hull;
    const ihi_hull_particulars *hp = &hull->part;
    s->L = hp->lpp;
    s->d = hp->draft_mean;
    s->rho = hull->def.water_density;
    s->m = hp->mass;
    s->xg = hp->xg;
    s->izg = hp->izz;
    s->hydro = d->hydro;
    if (s->hydro.dimensional)
        ihi__hydro_to_primes(&s->hydro, s->rho, s->L, s->d);
    if (s->hydro.estimate)
        ihi__hydro_estimate(hull, &s->hydro, 1);
    double q2 = 0.5 * s->rho * s->L * s->L * s->d;
    s->mx = s->hydro.mx * q2;
    s->my = s->hydro.my * q2;
    s->jz = s->hydro.jz * q2 * s->L * s->L;
    double sq = sqrt(IHI__G * s->L);
    s->u_floor = d->low_speed_floor > 0.0 ? d->low_speed_floor : 0.005 * sq;
    s->max_dt = d->max_dt > 0.0 ? d->max_dt : 0.1 * sqrt(s->L / IHI__G);
    s->stepper = ihi__stepper_by_id(d->integrator);

    ihi__holtrop_inputs(hull, &d->resistance, &d->propeller, &s->hin);
    ihi__holtrop_prepare(&s->hin);
    int holtrop = d->resistance.model == IHI_RESISTANCE_HOLTROP_1982 ||
                  d->resistance.model == IHI_RESISTANCE_HOLTROP_1984;
    if (holtrop || (d->propeller.count > 0 && d->propeller.wake_model == IHI_WAKE_HOLTROP))
        TRY(ihi__holtrop_check(&s->hin, m, c));

    ihi__prop *p = &s->prop;
    p->d = d->propeller;
    p->rho = s->rho;
    p->nu = s->hin.nu;
    p->L = s->L;
    p->w0 = d->propeller.wake;
    p->t = d->propeller.thrust_deduction;
    p->eta_r = d->propeller.eta_r;
    if (d->propeller.count > 0 && d->propeller.wake_model == IHI_WAKE_HOLTROP) {
        /* evaluated at the initial speed, or Fn 0.1 for a ship starting at rest */
        double vref = fabs(d->initial.u) > 0.0 ? fabs(d->initial.u) : 0.1 * sq;
        ihi_holtrop_result hr;
        ihi__holtrop(&s->hin, IHI_RESISTANCE_HOLTROP_1984, vref, &hr);
        if (!(hr.wake >= 0.0 && hr.wake < 0.9 && hr.thrust_deduction >= 0.0 &&
              hr.thrust_deduction < 0.9 && hr.eta_r > 0.5 && hr.eta_r < 1.5))
            return ihi__fail(m, c, IHI_ERR_UNSUPPORTED,
                             "Holtrop propulsion estimates out of range (w %g, t %g, eta_R %g): "
                             "give wake, thrust_deduction and eta_r with IHI_WAKE_CONSTANT",
                             hr.wake, hr.thrust_deduction, hr.eta_r);
        p->w0 = hr.wake;
        p->t = hr.thrust_deduction;
        p->eta_r = hr.eta_r;
    }
    s->f_alpha = 0.0;
    if (d->rudder.count > 0) {
        double lam = d->rudder.aspect_ratio > 0.0 ? d->rudder.aspect_ratio
                                                  : d->rudder.span * d->rudder.span / d->rudder.area;
        s->f_alpha = d->rudder.f_alpha > 0.0 ? d->rudder.f_alpha : 6.13 * lam / (lam + 2.25);
    }
    return IHI_OK;
}

static void prop_bollard(ihi__prop *p)
{
    ihi__prop_prepare(p);
    if (p->d.count == 0) {
        p->kt0 = p->kq0 = 0.0;
        return;
    }
    ihi__prop_kt_kq(p, 0.0, 0.0, p->d.max_rps, &p->kt0, &p->kq0);
}

static int32_t ship_def_check(const ihi_ship_def *def, char *msg, size_t capacity)
{
    if (msg && capacity)
        msg[0] = '\0';
    int32_t st = validate(def, msg, capacity);
    if (st)
        return st;
    ihi_ship tmp;
    memset(&tmp, 0, sizeof tmp);
    st = prepare(&tmp, def, msg, capacity);
    if (st)
        return st;
    tmp.def = *def;
    tmp.prop.d = def->propeller;
    prop_bollard(&tmp.prop);
    if (def->propeller.count > 0 && !(tmp.prop.kt0 > 0.0))
        return ihi__fail(msg, capacity, IHI_ERR_OUT_OF_RANGE,
                         "propeller: K_T at J = 0 must be > 0, got %g", tmp.prop.kt0);
    return IHI_OK;
}

static int32_t ship_create(const ihi_ship_def *def, ihi_ship **out)
{
    if (!out)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "out is NULL");
    *out = NULL;
    int32_t st = ship_def_check(def, NULL, 0);
    if (st)
        return st;
    const ihi_allocator *a = &def->allocator;
    ihi_ship *s = ihi__alloc(a, sizeof *s);
    if (!s)
        return ihi__fail(NULL, 0, IHI_ERR_NOMEM, "out of memory for the ship");
    ihi__handle_init(&s->h);
    s->alloc = def->allocator;
    s->def = *def;
    /* copy the tables into one block */
    size_t nr = def->resistance.model == IHI_RESISTANCE_TABLE ? (size_t)def->resistance.table_count : 0;
    size_t np = def->propeller.count > 0 && def->propeller.model == IHI_PROPELLER_TABLE
                    ? (size_t)def->propeller.table_count
                    : 0;
    size_t nd = 2 * nr + 3 * np;
    if (nd) {
        s->tables = ihi__alloc(a, nd * sizeof(double));
        if (!s->tables) {
            ihi__free(a, s, sizeof *s);
            return ihi__fail(NULL, 0, IHI_ERR_NOMEM, "out of memory for the ship's tables");
        }
        s->tables_bytes = nd * sizeof(double);
        double *t = s->tables;
        if (nr) {
            memcpy(t, def->resistance.table_speed, nr * sizeof(double));
            memcpy(t + nr, def->resistance.table_force, nr * sizeof(double));
            s->def.resistance.table_speed = t;
            s->def.resistance.table_force = t + nr;
            t += 2 * nr;
        }
        if (np) {
            memcpy(t, def->propeller.table_j, np * sizeof(double));
            memcpy(t + np, def->propeller.table_kt, np * sizeof(double));
            memcpy(t + 2 * np, def->propeller.table_kq, np * sizeof(double));
            s->def.propeller.table_j = t;
            s->def.propeller.table_kt = t + np;
            s->def.propeller.table_kq = t + 2 * np;
        }
    }
    if (!nr) {
        s->def.resistance.table_speed = s->def.resistance.table_force = NULL;
    }
    if (!np) {
        s->def.propeller.table_j = s->def.propeller.table_kt = s->def.propeller.table_kq = NULL;
    }
    st = prepare(s, &s->def, s->err, sizeof s->err);
    if (st) { /* cannot happen: the same def passed the check */
        ihi__free(a, s->tables, s->tables_bytes);
        ihi__free(a, s, sizeof *s);
        return st;
    }
    s->prop.d = s->def.propeller;
    prop_bollard(&s->prop);
    if (ihi__panel_cache_init(&s->cache, a, def->hull)) {
        ihi__free(a, s->tables, s->tables_bytes);
        ihi__free(a, s, sizeof *s);
        return ihi__fail(NULL, 0, IHI_ERR_NOMEM, "out of memory for the ship's panel cache");
    }
    s->hull = ihi__hull_retain((ihi_hull *)def->hull);
    s->st = def->initial;
    s->rudder_order = def->initial.rudder;
    s->prop_mode = IHI_PROPULSION_RPS;
    s->prop_value = def->initial.rps;
    s->err[0] = '\0';
    *out = s;
    return IHI_OK;
}

static void ship_free(ihi_ship *s)
{
    ihi_allocator a = s->alloc;
    ihi__panel_cache_free(&s->cache, &a);
    ihi__hull_release(s->hull);
    ihi__free(&a, s->tables, s->tables_bytes);
    ihi__free(&a, s, sizeof *s);
}

/* The user's reference goes; the ship is freed now or when the last call running on it
 * returns (a run whose observer destroyed it, another thread's step). */
void ihi_ship_destroy(ihi_ship *s)
{
    if (s)
        ihi__ship_put(s);
}

void ihi__ship_put(ihi_ship *s)
{
    if (ihi__unref(&s->h))
        ship_free(s);
}

int32_t ihi__ship_enter(ihi_ship *s, int writer)
{
    ihi__retain(&s->h);
    if (ihi__acquire(&s->h, writer))
        return IHI_OK;
    ihi__ship_put(s);
    return ihi__fail(NULL, 0, IHI_ERR_BUSY,
                     "the ship is in use: by a step or run whose callback or observer made this "
                     "call, or by another thread");
}

void ihi__ship_leave(ihi_ship *s, int writer)
{
    ihi__release(&s->h, writer);
    ihi__ship_put(s);
}

const char *ihi_ship_last_error(const ihi_ship *s) { return s ? s->err : "ship is NULL"; }

static int32_t ship_get_hydro(const ihi_ship *s, ihi_hydro_def *out)
{
    if (!out)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "out is NULL");
    *out = s->hydro;
    return IHI_OK;
}

static int32_t ship_get_state(const ihi_ship *s, ihi_state *out)
{
    if (!out)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "out is NULL");
    *out = s->st;
    return IHI_OK;
}

static int32_t ship_set_state(ihi_ship *s, const ihi_state *state)
{
    if (!state)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "state is NULL");
    TRY(check_state(s->err, sizeof s->err, state, &s->def));
    s->st = *state;
    return IHI_OK;
}

static int32_t ship_set_rudder_order(ihi_ship *s, double order)
{
    TRY(ihi__check_finite(s->err, sizeof s->err, "rudder order", order));
    if (s->def.rudder.count == 0)
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_UNSUPPORTED, "the ship has no rudder");
    if (fabs(order) > s->def.rudder.max_angle)
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_OUT_OF_RANGE,
                         "rudder order %g rad exceeds the rudder's limit %g rad", order,
                         s->def.rudder.max_angle);
    s->rudder_order = order;
    return IHI_OK;
}

static int32_t ship_set_propulsion(ihi_ship *s, int32_t mode, double value)
{
    TRY(ihi__check_finite(s->err, sizeof s->err, "propulsion value", value));
    if (s->def.propeller.count == 0)
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_UNSUPPORTED, "the ship has no propeller");
    switch (mode) {
    case IHI_PROPULSION_RPS:
        if (fabs(value) > s->def.propeller.max_rps)
            return ihi__fail(s->err, sizeof s->err, IHI_ERR_OUT_OF_RANGE,
                             "rps order %g exceeds max_rps %g", value, s->def.propeller.max_rps);
        break;
    case IHI_PROPULSION_POWER:
        if (value < 0.0)
            return ihi__fail(s->err, sizeof s->err, IHI_ERR_OUT_OF_RANGE,
                             "power order must be >= 0 W, got %g (go astern with rps or thrust)",
                             value);
        if (!(s->prop.kq0 > 0.0))
            return ihi__fail(s->err, sizeof s->err, IHI_ERR_UNSUPPORTED,
                             "power mode needs a torque model: K_Q at J = 0 is %g", s->prop.kq0);
        break;
    case IHI_PROPULSION_THRUST:
        break;
    default:
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_INVALID_KIND,
                         "propulsion mode %d is not known", (int)mode);
    }
    s->prop_mode = mode;
    s->prop_value = value;
    return IHI_OK;
}

static int32_t ship_set_external_force(ihi_ship *s, double x, double y, double n)
{
    TRY(ihi__check_finite(s->err, sizeof s->err, "external X", x));
    TRY(ihi__check_finite(s->err, sizeof s->err, "external Y", y));
    TRY(ihi__check_finite(s->err, sizeof s->err, "external N", n));
    s->ext[0] = x, s->ext[1] = y, s->ext[2] = n;
    return IHI_OK;
}

/* Straight-ahead resistance R_0(U) >= 0. */
static double resistance(const ihi_ship *s, double U)
{
    const ihi_resistance_def *r = &s->def.resistance;
    switch (r->model) {
    case IHI_RESISTANCE_PRIME:
        return r->r0_prime * 0.5 * s->rho * s->L * s->d * U * U;
    case IHI_RESISTANCE_TABLE: {
        const double *x = r->table_speed, *y = r->table_force;
        int32_t n = r->table_count;
        if (U <= x[0])
            return y[0] * (U / x[0]) * (U / x[0]); /* R ~ V^2 below the first row */
        for (int32_t i = 1; i < n; i++)
            if (U <= x[i])
                return y[i - 1] + (U - x[i - 1]) * (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
        return y[n - 1] * (U / x[n - 1]) * (U / x[n - 1]); /* R ~ V^2 above the last row */
    }
    default:
        return ihi__holtrop_total(&s->hin, r->model, U);
    }
}

/* Speed, drift, the drift seen by the wake and rudder, and r'. */
typedef struct kinematics {
    double U, beta, beta_fwd, r_prime;
} kinematics;

static kinematics kinematics_of(const ihi_ship *s, const ihi_state *st)
{
    kinematics k;
    double u = st->u, v = st->v;
    k.U = hypot(u, v);
    k.beta = k.U > 0.0 ? atan2(-v, u) : 0.0;
    /* for wake and rudder astern (ahead it is beta) */
    k.beta_fwd = k.U > 0.0 ? (u > 0.0 ? k.beta : atan2(-v, fabs(u))) : 0.0;
    k.r_prime = st->r * s->L / (k.U > s->u_floor ? k.U : s->u_floor);
    return k;
}

/* The propeller's rps (solved for in the power and thrust modes), wake
 * fraction and advance speed at a state. */
static double prop_rps(const ihi_ship *s, const ihi_state *st, const kinematics *k, double *w,
                       double *va, ihi__rps_memo *memo)
{
    *w = ihi__prop_wake(&s->prop, k->beta_fwd, k->r_prime);
    *va = st->u * (1.0 - *w);
    if (s->prop_mode != IHI_PROPULSION_POWER && s->prop_mode != IHI_PROPULSION_THRUST)
        return st->rps;
    if (memo && memo->ok && memo->mode == s->prop_mode && memcmp(&memo->va, va, sizeof *va) == 0 &&
        memcmp(&memo->value, &s->prop_value, sizeof s->prop_value) == 0)
        return memo->n; /* the same solve, bit for bit */
    double n = s->prop_mode == IHI_PROPULSION_POWER
                   ? ihi__prop_rps_for_power(&s->prop, *va, s->prop_value) /* per propeller */
                   : ihi__prop_rps_for_thrust(&s->prop, *va, s->prop_value);
    if (memo)
        *memo = (ihi__rps_memo){1, s->prop_mode, *va, s->prop_value, n};
    return n;
}

int32_t ihi__ship_eval(const ihi_ship *s, const ihi_ice_field *ice, ihi__panel_cache *cache,
                       ihi__rps_memo *memo, const ihi_state *st, ihi_forces *f)
{
    uint32_t size = f->struct_size;
    memset(f, 0, sizeof *f);
    f->struct_size = size;
    double u = st->u, v = st->v, r = st->r, L = s->L;
    kinematics km = kinematics_of(s, st);
    double U = km.U, beta = km.beta, beta_fwd = km.beta_fwd;

    ihi__hull_forces(&s->hydro, s->rho, L, s->d, s->u_floor, U, v, r, f->hull);

    double R0 = resistance(s, U);
    double sgn = U > 0.0 ? ihi__clampd(u / (0.05 * U), -1.0, 1.0) : 0.0;
    f->resistance[0] = -R0 * sgn;
    f->resistance_total = R0;

    const ihi_propeller_def *pd = &s->def.propeller;
    ihi__prop_out po = {0};
    double n = 0.0, w = 0.0, va = u;
    if (pd->count > 0) {
        n = prop_rps(s, st, &km, &w, &va, memo);
        ihi__prop_eval(&s->prop, n, va, &po);
        f->propeller[0] = pd->count * (1.0 - s->prop.t) * po.thrust;
    }

    const ihi_rudder_def *rd = &s->def.rudder;
    if (rd->count > 0) {
        ihi__rudder_in in = {.u = u, .v_mid = v, .r = r, .U = U, .beta = beta_fwd, .L = L,
                             .rho = s->rho, .delta = st->rudder, .va = va, .n = n,
                             .D = pd->count > 0 ? pd->diameter : 0.0, .kt = po.kt};
        ihi__rudder_out ro;
        ihi__rudder_force(rd, s->f_alpha, &in, &ro);
        for (int32_t i = 0; i < rd->count; i++) {
            double yi = rd->count == 2 ? (i == 0 ? rd->y : -rd->y) : 0.0;
            f->rudder[0] += ro.x;
            f->rudder[1] += ro.y;
            f->rudder[2] += ro.n - yi * ro.x;
        }
        f->rudder_inflow_u = ro.u_r;
        f->rudder_inflow_v = ro.v_r;
        f->rudder_attack_angle = ro.alpha;
        f->rudder_normal_force = ro.fn;
    }

    f->external[0] = s->ext[0], f->external[1] = s->ext[1], f->external[2] = s->ext[2];
    if (s->def.external_force) {
        double ex = 0.0, ey = 0.0, en = 0.0;
        /* (the caller holds the ship: what the hook tries to change is IHI_ERR_BUSY) */
        int32_t cb = s->def.external_force(st, &ex, &ey, &en, s->def.external_user_data);
        if (cb != 0)
            return ihi__fail(NULL, 0, IHI_ERR_CALLBACK,
                             "external_force returned %d at t = %g s, (%g, %g) m", (int)cb,
                             st->t, st->x0, st->y0);
        if (!isfinite(ex) || !isfinite(ey) || !isfinite(en))
            return ihi__fail(NULL, 0, IHI_ERR_CALLBACK,
                             "external_force gave X %g N, Y %g N, N %g N m at t = %g s: each "
                             "must be finite",
                             ex, ey, en, st->t);
        f->external[0] += ex, f->external[1] += ey, f->external[2] += en;
    }

    if (ice) {
        ihi_ice_forces fi = {.struct_size = sizeof fi};
        /* forces only: which zones would fail matters at the commit, not here */
        int32_t rc = ihi__ice_query(ice, s->hull, st, cache, 0, &fi);
        if (rc)
            return rc;
        for (int k = 0; k < 3; k++) {
            f->ice[k] = fi.total[k];
            f->ice_breaking[k] = fi.breaking[k];
            f->ice_buoyancy[k] = fi.buoyancy[k];
            f->ice_clearing[k] = fi.clearing[k];
        }
        f->ice_contact_nodes = fi.contact_nodes;
        f->ice_failing_zones = fi.failing_zones;
    }
    for (int k = 0; k < 3; k++)
        f->total[k] = f->hull[k] + f->resistance[k] + f->propeller[k] + f->rudder[k] +
                      f->external[k] + f->ice[k];

    /* MMG equations of motion */
    double m = s->m, xg = s->xg;
    f->accel[0] = (f->total[0] + (m + s->my) * v * r + xg * m * r * r) / (m + s->mx);
    double a11 = m + s->my, a12 = xg * m, a22 = s->izg + xg * xg * m + s->jz;
    double b1 = f->total[1] - (m + s->mx) * u * r, b2 = f->total[2] - xg * m * u * r;
    double det = a11 * a22 - a12 * a12;
    f->accel[1] = (b1 * a22 - a12 * b2) / det;
    f->accel[2] = (a11 * b2 - a12 * b1) / det;

    f->speed = U;
    f->drift = beta;
    f->advance_ratio = po.j;
    f->kt = po.kt;
    f->kq = po.kq;
    f->rps = n;
    f->wake = w;
    f->thrust = po.thrust;
    f->torque = pd->count > 0 ? po.torque / s->prop.eta_r : 0.0;
    f->effective_power = R0 * U;
    f->delivered_power = pd->count * 2.0 * IHI__PI * n * f->torque;
    f->shaft_power = pd->count > 0 ? f->delivered_power / pd->eta_s : 0.0;
    if (pd->count > 0 && po.j > 0.0 && po.kq > 0.0 && po.kt > 0.0) {
        double eta0 = po.j * po.kt / (2.0 * IHI__PI * po.kq);
        f->shaft_power_eq6 =
            f->effective_power * (1.0 - w) / ((1.0 - s->prop.t) * eta0 * s->prop.eta_r * pd->eta_s);
    }
    f->rudder_angle = st->rudder;
    /* every double from hull[0] to ice_clearing[2] */
    enum { NVALS = (offsetof(ihi_forces, ice_clearing) - offsetof(ihi_forces, hull)) /
                       sizeof(double) + 3 };
    _Static_assert(NVALS % 4 == 0, "the check takes the values four at a time");
    return ihi__all_finite4(f->hull, NVALS) ? IHI_OK : IHI_ERR_STEP_FAILED;
}

static int32_t ship_query_forces_in_ice(const ihi_ship *s, const ihi_ice_field *ice,
                                        const ihi_state *state, ihi_forces *out)
{
    if (!out)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "out is NULL");
    if (out->struct_size != sizeof *out)
        return ihi__fail(NULL, 0, IHI_ERR_STRUCT_SIZE,
                         "out->struct_size is %u, expected sizeof(ihi_forces) = %u",
                         (unsigned)out->struct_size, (unsigned)sizeof *out);
    ihi_state at = state ? *state : s->st; /* a copy: a callback cannot move it */
    if (state)
        TRY(check_state(NULL, 0, &at, &s->def));
    if (!ice)
        return ihi__ship_eval(s, NULL, NULL, NULL, &at, out);
    TRY(ihi__field_enter(ice, IHI__FIELD_QUERY, NULL));
    int32_t st = ihi__ship_eval(s, ice, NULL, NULL, &at, out);
    ihi__field_leave(ice, IHI__FIELD_QUERY);
    return st;
}

/* Actuator motion toward an order at a limited rate, over time tau. */
static double move_toward(double x, double target, double rate, double tau)
{
    if (rate <= 0.0)
        return target;
    double dx = target - x, lim = rate * tau;
    return fabs(dx) <= lim ? target : x + (dx > 0.0 ? lim : -lim);
}

typedef struct step_ctx {
    ihi_ship *s;
    const ihi_ice_field *ice;
    ihi_state base;
} step_ctx;

static void stage_state(const step_ctx *c, double t, const double *y, ihi_state *st)
{
    const ihi_ship *s = c->s;
    double tau = t - c->base.t;
    *st = c->base;
    st->t = t;
    st->x0 = y[0], st->y0 = y[1], st->psi = y[2], st->u = y[3], st->v = y[4], st->r = y[5];
    if (s->def.rudder.count > 0)
        st->rudder = move_toward(c->base.rudder, s->rudder_order, s->def.rudder.rate, tau);
    if (s->def.propeller.count > 0 && s->prop_mode == IHI_PROPULSION_RPS)
        st->rps = move_toward(c->base.rps, s->prop_value, s->def.propeller.rps_rate, tau);
}

static int32_t deriv(double t, const double *y, double *dy, void *ctx)
{
    step_ctx *c = ctx;
    ihi_state st;
    stage_state(c, t, y, &st);
    ihi_forces f = {.struct_size = sizeof f};
    int32_t rc =
        ihi__ship_eval(c->s, c->ice, c->ice ? &c->s->cache : NULL, &c->s->rps_memo, &st, &f);
    if (rc)
        return rc;
    double cp, sp;
    ihi__cache_sincos(&c->s->cache, st.psi, &cp, &sp); /* shared with the ice forces' */
    dy[0] = st.u * cp - st.v * sp;
    dy[1] = st.u * sp + st.v * cp;
    dy[2] = st.r;
    dy[3] = f.accel[0];
    dy[4] = f.accel[1];
    dy[5] = f.accel[2];
    return 0;
}

static int32_t check_dt(ihi_ship *s, double dt)
{
    TRY(ihi__check_positive(s->err, sizeof s->err, "dt", dt));
    if (dt > s->max_dt)
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_OUT_OF_RANGE,
                         "dt %g s exceeds max_dt %g s (the integrator's stated stability "
                         "limit for this ship; raise ihi_ship_def.max_dt to override)",
                         dt, s->max_dt);
    /* the clock must carry the step: t + dt rounds to t once dt is below half an ulp of t, and
     * loses digits of dt well before */
    double t = s->st.t, adv = (t + dt) - t;
    if (!(fabs(adv - dt) <= 1e-3 * dt))
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_OUT_OF_RANGE,
                         "dt %g s is too small for the clock at t = %g s (t + dt advances it by "
                         "%g s): use a larger dt, or restart the clock nearer 0 with "
                         "ihi_ship_set_state",
                         dt, t, adv);
    return IHI_OK;
}

/* Integrate one step into *nst without changing the ship or the field. */
static int32_t advance(ihi_ship *s, const ihi_ice_field *ice, double dt, ihi_state *nst)
{
    step_ctx c = {s, ice, s->st};
    double y0[6] = {s->st.x0, s->st.y0, s->st.psi, s->st.u, s->st.v, s->st.r}, y1[6];
    int32_t rc = s->stepper->step(deriv, &c, s->st.t, dt, 6, 3, y0, y1);
    if (rc == IHI_OK)
        for (int i = 0; i < 6; i++)
            if (!isfinite(y1[i]))
                rc = IHI_ERR_STEP_FAILED;
    if (rc) {
        char why[IHI__MSG_CAP];
        (void)snprintf(why, sizeof why, "%s", ihi__thread_msg());
        if (rc == IHI_ERR_CALLBACK || (rc != IHI_ERR_STEP_FAILED && why[0]))
            return ihi__fail(s->err, sizeof s->err, rc,
                             "the step from t = %g s failed, the state is unchanged: %s", s->st.t,
                             why[0] ? why : ihi_status_string(rc));
        return ihi__fail(s->err, sizeof s->err, rc,
                         "the step from t = %g s gave a non-finite state; the state is "
                         "unchanged",
                         s->st.t);
    }
    stage_state(&c, s->st.t + dt, y1, nst);
    if (s->def.propeller.count > 0 && s->prop_mode != IHI_PROPULSION_RPS) {
        kinematics km = kinematics_of(s, nst); /* n depends on the inflow only */
        double w, va;
        nst->rps = prop_rps(s, nst, &km, &w, &va, &s->rps_memo);
    }
    return IHI_OK;
}

/* (the caller holds the ship as its writer; the field is taken here, for this step) */
int32_t ihi__ship_step(ihi_ship *s, ihi_ice_field *ice, double dt)
{
    TRY(check_dt(s, dt));
    if (!ice) {
        ihi_state nst;
        TRY(advance(s, NULL, dt, &nst));
        s->st = nst;
        return IHI_OK;
    }
    TRY(ihi__field_enter(ice, IHI__FIELD_CHANGE, s->err));
    ihi__panel_cache_bind(&s->cache, ice);
    ihi_state nst;
    int32_t rc = advance(s, ice, dt, &nst);
    if (rc == IHI_OK) {
        /* the breaks found at the accepted state, committed once */
        ihi_ice_commit_result res = {.struct_size = sizeof res};
        ice->nshapes = 0;
        rc = ihi__ice_collect(ice, s->hull, &nst, &s->cache, &res);
        if (rc == IHI_OK)
            rc = ihi__ice_apply(ice);
        if (rc) {
            ice->nshapes = 0;
            (void)ihi__fail(s->err, sizeof s->err, rc, "the ice commit failed: %s",
                            ice->err);
        } else {
            ice->breaks += res.breaks;
        }
    }
    ihi__field_leave(ice, IHI__FIELD_CHANGE);
    if (rc)
        return rc;
    s->st = nst;
    return IHI_OK;
}

#define IHI__FLEET_MAX 64

static int32_t fleet_step(ihi_ship *const *ships, int32_t count, ihi_ice_field *ice, double dt)
{
    for (int32_t i = 0; i < count; i++) {
        ihi_ship *s = ships[i];
        int32_t st = check_dt(s, dt);
        if (st)
            return ihi__fail(NULL, 0, st, "ships[%d]: %s", (int)i, s->err);
    }
    ihi_state nst[IHI__FLEET_MAX];
    int32_t rc = IHI_OK;
    for (int32_t i = 0; i < count && rc == IHI_OK; i++) {
        if (ice)
            ihi__panel_cache_bind(&ships[i]->cache, ice);
        rc = advance(ships[i], ice, dt, &nst[i]);
        if (rc)
            (void)ihi__fail(NULL, 0, rc, "ships[%d]: %s", (int)i, ships[i]->err);
    }
    if (rc == IHI_OK && ice) {
        /* every ship's breaks against the same field, then all applied together */
        int32_t breaks = 0;
        ice->nshapes = 0;
        for (int32_t i = 0; i < count && rc == IHI_OK; i++) {
            ihi_ice_commit_result res = {.struct_size = sizeof res};
            rc = ihi__ice_collect(ice, ships[i]->hull, &nst[i], &ships[i]->cache, &res);
            breaks += res.breaks;
        }
        if (rc == IHI_OK)
            rc = ihi__ice_apply(ice);
        if (rc) {
            ice->nshapes = 0;
            (void)ihi__fail(NULL, 0, rc, "the ice commit failed: %s", ice->err);
        } else {
            ice->breaks += breaks;
        }
    }
    if (rc)
        return rc;
    for (int32_t i = 0; i < count; i++)
        ships[i]->st = nst[i];
    return IHI_OK;
}

int32_t ihi_fleet_step(ihi_ship *const *ships, int32_t count, ihi_ice_field *ice, double dt)
{
    ihi__begin();
    if (!ships)
        return ihi__end(__func__, NULL, ihi__fail(NULL, 0, IHI_ERR_NULL, "ships is NULL"));
    if (count < 1 || count > IHI__FLEET_MAX)
        return ihi__end(__func__, NULL,
                        ihi__fail(NULL, 0, IHI_ERR_OUT_OF_RANGE,
                                  "count %d: a fleet has 1 to %d ships", (int)count,
                                  IHI__FLEET_MAX));
    for (int32_t i = 0; i < count; i++)
        if (!ships[i])
            return ihi__end(__func__, NULL,
                            ihi__fail(NULL, 0, IHI_ERR_NULL, "ships[%d] is NULL", (int)i));
    int32_t held = 0, st = IHI_OK;
    for (int32_t i = 0; i < count && st == IHI_OK; i++) {
        for (int32_t j = 0; j < i && st == IHI_OK; j++)
            if (ships[j] == ships[i])
                st = ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                               "ships[%d] and ships[%d] are the same ship", (int)j, (int)i);
        if (st == IHI_OK) {
            st = ihi__ship_enter(ships[i], 1);
            if (st == IHI_OK)
                held = i + 1;
            else
                st = ihi__fail(NULL, 0, st, "ships[%d]: %s", (int)i, ihi__thread_msg());
        }
    }
    if (st == IHI_OK && ice)
        st = ihi__field_enter(ice, IHI__FIELD_CHANGE, NULL);
    if (st == IHI_OK) {
        st = fleet_step(ships, count, ice, dt);
        if (ice)
            ihi__field_leave(ice, IHI__FIELD_CHANGE);
    }
    st = ihi__end(__func__, NULL, st);
    for (int32_t i = 0; i < held; i++) {
        if (st)
            memcpy(ships[i]->err, ihi__thread_msg(), IHI__MSG_CAP);
        else
            ships[i]->err[0] = '\0';
        ihi__ship_leave(ships[i], 1);
    }
    return st;
}

static int32_t ship_self_propulsion_rps(const ihi_ship *s, double u, double *rps)
{
    if (!rps)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "rps is NULL");
    TRY(ihi__check_positive(NULL, 0, "u", u));
    if (s->def.propeller.count == 0)
        return ihi__fail(NULL, 0, IHI_ERR_UNSUPPORTED, "the ship has no propeller");
    ihi_ship tmp = *s; /* evaluate with rps control and no external hook */
    tmp.prop_mode = IHI_PROPULSION_RPS;
    tmp.def.external_force = NULL;
    tmp.ext[0] = tmp.ext[1] = tmp.ext[2] = 0.0;
    ihi_state st = {0};
    st.u = u;
    double lo = 0.0, hi = s->def.propeller.max_rps;
    ihi_forces f = {.struct_size = sizeof f};
    st.rps = hi;
    if (ihi__ship_eval(&tmp, NULL, NULL, NULL, &st, &f) != IHI_OK || f.total[0] < 0.0)
        return ihi__fail(NULL, 0, IHI_ERR_NO_CONVERGENCE,
                         "the thrust at max_rps %g does not overcome the resistance at u = %g "
                         "m/s",
                         s->def.propeller.max_rps, u);
    for (int it = 0; it < 200 && hi - lo > 1e-13 * s->def.propeller.max_rps; it++) {
        st.rps = 0.5 * (lo + hi);
        if (ihi__ship_eval(&tmp, NULL, NULL, NULL, &st, &f) != IHI_OK)
            return ihi__fail(NULL, 0, IHI_ERR_NO_CONVERGENCE,
                             "the forces at rps %g, u = %g m/s are not finite", st.rps, u);
        if (f.total[0] < 0.0)
            lo = st.rps;
        else
            hi = st.rps;
    }
    *rps = 0.5 * (lo + hi);
    return IHI_OK;
}

/* ---- the public entry points: the ship held (as its writer where it changes), the message
 * of the calling thread and the ship's set or cleared ---- */

#define SHIP_CALL(s, writer, expr)                                                            \
    do {                                                                                      \
        ihi__begin();                                                                         \
        if (!(s))                                                                             \
            return ihi__end(__func__, NULL, ihi__fail(NULL, 0, IHI_ERR_NULL, "ship is NULL")); \
        ihi_ship *h_ = (ihi_ship *)(s);                                                       \
        int32_t st_ = ihi__ship_enter(h_, writer);                                            \
        if (st_)                                                                              \
            return ihi__end(__func__, NULL, st_);                                             \
        st_ = ihi__end(__func__, ihi__own_msg(&h_->h, h_->err), (expr));                      \
        ihi__ship_leave(h_, writer);                                                          \
        return st_;                                                                           \
    } while (0)

int32_t ihi_ship_def_check(const ihi_ship_def *def, char *msg, size_t capacity)
{
    ihi__begin();
    return ihi__end(__func__, NULL, ship_def_check(def, msg, capacity));
}

int32_t ihi_ship_create(const ihi_ship_def *def, ihi_ship **out)
{
    ihi__begin();
    return ihi__end(__func__, NULL, ship_create(def, out));
}

int32_t ihi_ship_get_hydro(const ihi_ship *s, ihi_hydro_def *out)
{
    SHIP_CALL(s, 0, ship_get_hydro(s, out));
}

int32_t ihi_ship_get_state(const ihi_ship *s, ihi_state *out)
{
    SHIP_CALL(s, 0, ship_get_state(s, out));
}

int32_t ihi_ship_set_state(ihi_ship *s, const ihi_state *state)
{
    SHIP_CALL(s, 1, ship_set_state(s, state));
}

int32_t ihi_ship_set_rudder_order(ihi_ship *s, double order)
{
    SHIP_CALL(s, 1, ship_set_rudder_order(s, order));
}

int32_t ihi_ship_set_propulsion(ihi_ship *s, int32_t mode, double value)
{
    SHIP_CALL(s, 1, ship_set_propulsion(s, mode, value));
}

int32_t ihi_ship_set_external_force(ihi_ship *s, double x, double y, double n)
{
    SHIP_CALL(s, 1, ship_set_external_force(s, x, y, n));
}

int32_t ihi_ship_query_forces_in_ice(const ihi_ship *s, const ihi_ice_field *ice,
                                     const ihi_state *state, ihi_forces *out)
{
    SHIP_CALL(s, 0, ship_query_forces_in_ice(s, ice, state, out));
}

int32_t ihi_ship_query_forces(const ihi_ship *s, const ihi_state *state, ihi_forces *out)
{
    SHIP_CALL(s, 0, ship_query_forces_in_ice(s, NULL, state, out));
}

int32_t ihi_ship_step_in_ice(ihi_ship *s, ihi_ice_field *ice, double dt)
{
    SHIP_CALL(s, 1, ihi__ship_step(s, ice, dt));
}

int32_t ihi_ship_step(ihi_ship *s, double dt) { SHIP_CALL(s, 1, ihi__ship_step(s, NULL, dt)); }

int32_t ihi_ship_self_propulsion_rps(const ihi_ship *s, double u, double *rps)
{
    SHIP_CALL(s, 0, ship_self_propulsion_rps(s, u, rps));
}
