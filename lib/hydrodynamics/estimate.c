/* Derivatives from principal dimensions (THEORY 3.1):
 *   k = 2d/L, tau' = (T_A - T_F)/d,
 *   Y'v = -(pi/2 k + 1.4 C_b B/L)(1 + 0.67 tau')          Inoue 1981 [S even keel, R trim]
 *   Y'r = (pi/4) k (1 + 0.80 tau')
 *   N'v = -k (1 - 0.27 tau'/l'v),  l'v = N'v/Y'v (even keel)
 *   N'r = -(0.54 k - k^2)(1 + 0.30 tau')
 * Added masses: Clarke 1983 (MSS clarke83.m), S = pi (T/L)^2 on L^3 and L^5,
 *   Y'vdot = -S (1 + 0.16 C_b B/T - 5.1 (B/L)^2),
 *   N'rdot = -S (1/12 + 0.017 C_b B/T - 0.33 B/L),
 * converted to MMG primes: m'_y = -Y'vdot L/d, J'_z = -N'rdot L/d; m'_x = 0.05 m' [R]. */
#include <math.h>

#include "hull/hull_internal.h"
#include "hydrodynamics.h"
#include "ihi/models.h"

void ihi__hydro_estimate(const ihi_hull *hull, ihi_hydro_def *h, int only_zero)
{
    const ihi_hull_particulars *p = &hull->part;
    double L = p->lpp, B = p->beam, d = p->draft_mean, cb = p->cb;
    double k = 2.0 * d / L, tau = (p->draft_aft - p->draft_fore) / d;
    double yv = -(0.5 * IHI__PI * k + 1.4 * cb * B / L) * (1.0 + 0.67 * tau);
    double yr = 0.25 * IHI__PI * k * (1.0 + 0.80 * tau);
    double lv = -k / (-(0.5 * IHI__PI * k + 1.4 * cb * B / L));
    double nv = -k * (1.0 - 0.27 * tau / lv);
    double nr = -(0.54 * k - k * k) * (1.0 + 0.30 * tau);
    double S = IHI__PI * ihi__sq(d / L);
    double yvdot = -S * (1.0 + 0.16 * cb * B / d - 5.1 * ihi__sq(B / L));
    double nrdot = -S * (1.0 / 12.0 + 0.017 * cb * B / d - 0.33 * B / L);
    double m_prime = p->mass / (0.5 * hull->def.water_density * L * L * d);
#define SET(field, value)                   \
    do {                                    \
        if (!only_zero || h->field == 0.0) \
            h->field = (value);             \
    } while (0)
    SET(yv, yv);
    SET(yr, yr);
    SET(nv, nv);
    SET(nr, nr);
    SET(my, -yvdot * L / d);
    SET(jz, -nrdot * L / d);
    SET(mx, 0.05 * m_prime);
#undef SET
}

static int32_t estimate_hydro_impl(const ihi_hull *hull, ihi_hydro_def *out)
{
    if (!hull || !out)
        return IHI_ERR_NULL;
    *out = (ihi_hydro_def){0};
    ihi__hydro_estimate(hull, out, 0);
    return IHI_OK;
}

int32_t ihi_estimate_hydro(const ihi_hull *hull, ihi_hydro_def *out)
{
    ihi__begin();
    return ihi__end(__func__, NULL, estimate_hydro_impl(hull, out));
}
