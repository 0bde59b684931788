/* Closed-form ice resistance (THEORY 9): Lindqvist 1989 and Riska 1997, the
 * seed's regression R_ICE and the cross-checks of the geometric model. */
#include <math.h>
#include <string.h>

#include "ice_internal.h"

/* Plausibility bounds of the regressions' arguments, those of the ice-field
 * defs where they share one: outside them the formulas are meaningless (a
 * stem angle of 1e-300 rad) or overflow, and the call is an error. */
static int in_lengths(double x) { return x >= 0.01 && x <= 1e4; } /* m: basin models to ships */
static int in_thickness(double h) { return h >= IHI__ICE_MIN_THICKNESS && h <= 20.0; }
static int in_speed(double v) { return v >= 0.0 && v <= 50.0; } /* m/s */
/* an angle of at least 1 deg, below 90 deg (or up to 90 deg when vertical_ok) */
static int in_angle(double a, int vertical_ok)
{
    return a >= IHI__PI / 180.0 && (vertical_ok ? a <= 0.5 * IHI__PI : a < 0.5 * IHI__PI);
}

/* Write a result only when all of it is finite (no NaN leaves the library). */
static int32_t finish(const ihi_ice_resistance *r, ihi_ice_resistance *out)
{
    const double v[] = {r->crushing, r->bending, r->submersion, r->total, r->c1, r->c2};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return IHI_ERR_OUT_OF_RANGE;
    *out = *r;
    return IHI_OK;
}

static int32_t lindqvist_resistance_impl(double L, double B, double T, double phi, double alpha,
                                 double h, double sigma_f, double E, double nu, double mu,
                                 double rho_i, double rho_w, double V, ihi_ice_resistance *out)
{
    if (!out)
        return IHI_ERR_NULL;
    if (out->struct_size != sizeof *out)
        return IHI_ERR_STRUCT_SIZE;
    const double v[] = {L, B, T, phi, alpha, h, sigma_f, E, nu, mu, rho_i, rho_w, V};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return IHI_ERR_NOT_FINITE;
    if (!(in_lengths(L) && in_lengths(B) && in_lengths(T) && in_thickness(h) &&
          sigma_f > 0 && sigma_f <= 5e6 && E >= 1e6 && E <= 50e9 && rho_i >= 500.0 &&
          rho_i <= 1000.0 && rho_w >= 900.0 && rho_w <= 1100.0 && in_speed(V)) ||
        !in_angle(phi, 0) || !in_angle(alpha, 0) || !(nu >= 0 && nu < 0.5) ||
        !(mu >= 0 && mu < 1) || !(rho_w > rho_i))
        return IHI_ERR_OUT_OF_RANGE;
    double g = IHI__G;
    double psi = atan(tan(phi) / sin(alpha));
    double denom = 1.0 - mu * sin(phi) / cos(psi);
    if (!(denom > 0.0))
        return IHI_ERR_OUT_OF_RANGE; /* friction so high the ice would not slide */
    ihi_ice_resistance r = {.struct_size = (uint32_t)sizeof r};
    r.crushing = 0.5 * sigma_f * h * h * (tan(phi) + mu * cos(phi) / cos(psi)) / denom;
    r.bending = 27.0 / 64.0 * sigma_f * B * pow(h, 1.5) /
                   sqrt(E / (12.0 * (1.0 - nu * nu) * g * rho_w)) *
                   (tan(psi) + mu * cos(phi) / (sin(alpha) * cos(psi))) * (1.0 + 1.0 / cos(psi));
    double len = 0.7 * L - T / tan(phi) - B / (4.0 * tan(alpha)) +
                 T * cos(phi) * cos(psi) * sqrt(1.0 / ihi__sq(sin(phi)) + 1.0 / ihi__sq(tan(alpha)));
    r.submersion = (rho_w - rho_i) * g * h * B * (T * (B + T) / (B + 2.0 * T) + mu * len);
    r.total = (r.crushing + r.bending) * (1.0 + 1.4 * V / sqrt(g * h)) +
              r.submersion * (1.0 + 9.4 * V / sqrt(g * L));
    return finish(&r, out);
}

int32_t ihi_lindqvist_resistance(double L, double B, double T, double phi, double alpha,
                                 double h, double sigma_f, double E, double nu, double mu,
                                 double rho_i, double rho_w, double V, ihi_ice_resistance *out)
{
    ihi__begin();
    return ihi__end(__func__, NULL, lindqvist_resistance_impl(L, B, T, phi, alpha, h, sigma_f, E, nu, mu, rho_i, rho_w, V, out));
}

static int32_t riska_resistance_impl(double L, double B, double T, double Lpar, double Lbow, double phi,
                             double h, double V, ihi_ice_resistance *out)
{
    if (!out)
        return IHI_ERR_NULL;
    if (out->struct_size != sizeof *out)
        return IHI_ERR_STRUCT_SIZE;
    const double v[] = {L, B, T, Lpar, Lbow, phi, h, V};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return IHI_ERR_NOT_FINITE;
    if (!(in_lengths(L) && in_lengths(B) && in_lengths(T) && Lpar >= 0 && Lpar <= L &&
          in_lengths(Lbow) && in_thickness(h) && in_speed(V)) ||
        !in_angle(phi, 1))
        return IHI_ERR_OUT_OF_RANGE;
    /* f1..f4 in kN/m^3, g1..g3 in kN s/m^... (Riska et al. 1997); phi in degrees */
    const double f1 = 0.23, f2 = 4.58, f3 = 1.47, f4 = 0.29, g1 = 18.9, g2 = 0.67, g3 = 1.55;
    double pd = phi * 180.0 / IHI__PI;
    double C1 = f1 * B * Lpar * h / (2.0 * T / B + 1.0) +
                (1.0 + 0.021 * pd) * (f2 * B * h * h + f3 * Lbow * h * h + f4 * B * Lbow * h);
    double C2 = (1.0 + 0.063 * pd) * (g1 * pow(h, 1.5) + g2 * B * h) +
                g3 * h * (1.0 + 1.2 * T / B) * B * B / sqrt(L);
    ihi_ice_resistance r = {.struct_size = (uint32_t)sizeof r};
    r.c1 = 1000.0 * C1;
    r.c2 = 1000.0 * C2;
    r.total = r.c1 + r.c2 * V;
    return finish(&r, out);
}

int32_t ihi_riska_resistance(double L, double B, double T, double Lpar, double Lbow, double phi,
                             double h, double V, ihi_ice_resistance *out)
{
    ihi__begin();
    return ihi__end(__func__, NULL, riska_resistance_impl(L, B, T, Lpar, Lbow, phi, h, V, out));
}
