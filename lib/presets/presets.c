/* Preset ships: public particulars as data. Every estimated value is marked
 * "est." here and in the notes (docs/presets.md repeats them). */
#include <string.h>

#include "core/core.h"
#include "ihi/presets.h"

typedef struct preset {
    const char *name;
    const char *notes;
    void (*hull)(ihi_hull_def *d);
    void (*ship)(ihi_ship_def *d);
} preset;

/* ---- KVLCC2 (Yasukawa & Yoshimura 2015, MMG standard; SIMMAN) ---- */

static void kvlcc2_common_ship(ihi_ship_def *d)
{
    ihi_hydro_def *h = &d->hydro;
    h->estimate = 0;
    h->mx = 0.022, h->my = 0.223, h->jz = 0.011;
    h->xvv = -0.040, h->xvr = 0.002, h->xrr = 0.011, h->xvvvv = 0.771;
    h->yv = -0.315, h->yr = 0.083, h->yvvv = -1.607, h->yvvr = 0.379, h->yvrr = -0.391;
    h->yrrr = 0.008;
    h->nv = -0.137, h->nr = -0.049, h->nvvv = -0.030, h->nvvr = -0.294, h->nvrr = 0.055;
    h->nrrr = -0.013;
    d->resistance.model = IHI_RESISTANCE_PRIME;
    d->resistance.r0_prime = 0.022;
    ihi_propeller_def *p = &d->propeller;
    p->count = 1;
    p->model = IHI_PROPELLER_QUADRATIC;
    p->kt[0] = 0.2931, p->kt[1] = -0.2753, p->kt[2] = -0.1385;
    p->wake_model = IHI_WAKE_MMG_DRIFT;
    p->wake = 0.40;
    p->thrust_deduction = 0.220;
    p->x_prime = -0.48;
    p->wake_c1 = 2.0, p->wake_c2_pos = 1.6, p->wake_c2_neg = 1.1;
    ihi_rudder_def *r = &d->rudder;
    r->count = 1;
    r->f_alpha = 2.747;
    r->x_prime = -0.500, r->xh_prime = -0.464;
    r->t_r = 0.387, r->a_h = 0.312;
    r->gamma_neg = 0.395, r->gamma_pos = 0.640;
    r->l_r = -0.710, r->epsilon = 1.09, r->kappa = 0.50;
    r->max_angle = ihi__deg(35.0);
}

static void kvlcc2_bow(ihi_hull_def *d)
{
    /* waterline shape est.: a full tanker bow; it matters only in ice */
    d->bow.stem_angle = ihi__deg(80.0);
    d->bow.entrance_angle = ihi__deg(40.0);
    d->bow.side_slope = ihi__deg(90.0);
    d->bow.parallel_midbody_length = 0.5 * d->lpp;
    d->bow.stern_length = 0.3 * d->lpp;
    d->bow.stern_angle = ihi__deg(30.0);
    d->bow.transom_breadth_ratio = 0.3;
}

static void kvlcc2_hull(ihi_hull_def *d)
{
    d->lpp = 320.0;
    d->beam = 58.0;
    d->draft_fore = d->draft_aft = 20.8;
    d->displacement_volume = 312600.0;
    d->xg = 11.2;
    d->kzz = 0.25 * 320.0;
    d->water_density = 1025.0;
    kvlcc2_bow(d);
}

static void kvlcc2_ship(ihi_ship_def *d)
{
    kvlcc2_common_ship(d);
    d->propeller.diameter = 9.86;
    d->propeller.max_rps = 2.0; /* est.: ~120 rpm limit */
    d->rudder.area = 112.5;
    d->rudder.span = 15.8;
    d->rudder.rate = ihi__deg(2.32);
}

static void kvlcc2_l7_hull(ihi_hull_def *d)
{
    d->lpp = 7.0;
    d->beam = 1.27;
    d->draft_fore = d->draft_aft = 0.46;
    d->displacement_volume = 3.27;
    d->xg = 0.25;
    d->kzz = 0.25 * 7.0;
    d->water_density = 1000.0; /* model basin */
    kvlcc2_bow(d);
}

static void kvlcc2_l7_ship(ihi_ship_def *d)
{
    kvlcc2_common_ship(d);
    d->propeller.diameter = 0.216;
    d->propeller.max_rps = 30.0; /* est.: model motor limit */
    d->rudder.area = 0.0539;
    d->rudder.span = 0.345;
    d->rudder.rate = ihi__deg(15.8);
    d->resistance.kinematic_viscosity = 1.14e-6; /* fresh water, 15 deg C */
}

static const preset presets[] = {
    {"kvlcc2",
     "KVLCC2 full scale, MMG standard (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20). "
     "All hydrodynamic, propeller and rudder coefficients as published. Estimated: the "
     "waterline shape (used only in ice), max_rps 2.0.",
     kvlcc2_hull, kvlcc2_ship},
    {"kvlcc2_l7",
     "KVLCC2 L7 model (L_pp 7 m) in a fresh-water basin (rho 1000), MMG standard coefficients "
     "as published; rudder rate 15.8 deg/s (SIMMAN 2020). Estimated: the waterline shape, "
     "max_rps 30. C_b from the volume is 0.800 (the paper rounds to 0.810).",
     kvlcc2_l7_hull, kvlcc2_l7_ship},
};

static const preset *find(const char *name)
{
    if (!name)
        return NULL;
    for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++)
        if (strcmp(presets[i].name, name) == 0)
            return &presets[i];
    return NULL;
}

int32_t ihi_preset_count(void) { return (int32_t)(sizeof presets / sizeof presets[0]); }

const char *ihi_preset_name(int32_t index)
{
    if (index < 0 || index >= ihi_preset_count())
        return NULL;
    return presets[index].name;
}

const char *ihi_preset_notes(const char *name)
{
    const preset *p = find(name);
    return p ? p->notes : NULL;
}

int32_t ihi_preset_hull_def(const char *name, ihi_hull_def *out)
{
    if (!name || !out)
        return IHI_ERR_NULL;
    const preset *p = find(name);
    if (!p)
        return IHI_ERR_NOT_FOUND;
    ihi_hull_def_init(out);
    p->hull(out);
    return IHI_OK;
}

int32_t ihi_preset_ship_def(const char *name, const ihi_hull *hull, ihi_ship_def *out)
{
    if (!name || !out)
        return IHI_ERR_NULL;
    const preset *p = find(name);
    if (!p)
        return IHI_ERR_NOT_FOUND;
    ihi_ship_def_init(out);
    p->ship(out);
    out->hull = hull;
    return IHI_OK;
}
