/* Closed-form ice resistance (THEORY 9): Lindqvist 1989 and Riska 1997, the
 * seed's regression R_ICE and the cross-checks of the geometric model. */
#include <math.h>
#include <string.h>

#include "ice_internal.h"

int32_t ihi_lindqvist_resistance(double L, double B, double T, double phi, double alpha,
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
    if (!(L > 0 && B > 0 && T > 0 && h > 0 && sigma_f > 0 && E > 0 && rho_i > 0 && V >= 0) ||
        !(phi > 0 && phi < 0.5 * IHI__PI) || !(alpha > 0 && alpha < 0.5 * IHI__PI) ||
        !(nu >= 0 && nu < 0.5) || !(mu >= 0 && mu < 1) || !(rho_w > rho_i))
        return IHI_ERR_OUT_OF_RANGE;
    double g = IHI__G;
    double psi = atan(tan(phi) / sin(alpha));
    double denom = 1.0 - mu * sin(phi) / cos(psi);
    if (!(denom > 0.0))
        return IHI_ERR_OUT_OF_RANGE; /* friction so high the ice would not slide */
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    out->crushing = 0.5 * sigma_f * h * h * (tan(phi) + mu * cos(phi) / cos(psi)) / denom;
    out->bending = 27.0 / 64.0 * sigma_f * B * pow(h, 1.5) /
                   sqrt(E / (12.0 * (1.0 - nu * nu) * g * rho_w)) *
                   (tan(psi) + mu * cos(phi) / (sin(alpha) * cos(psi))) * (1.0 + 1.0 / cos(psi));
    double len = 0.7 * L - T / tan(phi) - B / (4.0 * tan(alpha)) +
                 T * cos(phi) * cos(psi) * sqrt(1.0 / ihi__sq(sin(phi)) + 1.0 / ihi__sq(tan(alpha)));
    out->submersion = (rho_w - rho_i) * g * h * B * (T * (B + T) / (B + 2.0 * T) + mu * len);
    out->total = (out->crushing + out->bending) * (1.0 + 1.4 * V / sqrt(g * h)) +
                 out->submersion * (1.0 + 9.4 * V / sqrt(g * L));
    return IHI_OK;
}

int32_t ihi_riska_resistance(double L, double B, double T, double Lpar, double Lbow, double phi,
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
    if (!(L > 0 && B > 0 && T > 0 && Lpar >= 0 && Lbow > 0 && h > 0 && V >= 0) ||
        !(phi > 0 && phi <= 0.5 * IHI__PI))
        return IHI_ERR_OUT_OF_RANGE;
    /* f1..f4 in kN/m^3, g1..g3 in kN s/m^... (Riska et al. 1997); phi in degrees */
    const double f1 = 0.23, f2 = 4.58, f3 = 1.47, f4 = 0.29, g1 = 18.9, g2 = 0.67, g3 = 1.55;
    double pd = phi * 180.0 / IHI__PI;
    double C1 = f1 * B * Lpar * h / (2.0 * T / B + 1.0) +
                (1.0 + 0.021 * pd) * (f2 * B * h * h + f3 * Lbow * h * h + f4 * B * Lbow * h);
    double C2 = (1.0 + 0.063 * pd) * (g1 * pow(h, 1.5) + g2 * B * h) +
                g3 * h * (1.0 + 1.2 * T / B) * B * B / sqrt(L);
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    out->c1 = 1000.0 * C1;
    out->c2 = 1000.0 * C2;
    out->total = out->c1 + out->c2 * V;
    return IHI_OK;
}
