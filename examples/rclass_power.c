/* rclass_power: the seed's Figure 11. The CCGS Pierre Radisson (R-class)
 * preset free running at 30-100 % power in 0.3-0.9 m level ice; at each
 * steady state the delivered power P against V x T (speed times thrust, kW),
 * and the straight line fitted through them, to compare with the seed's fits
 * (measured P = 2.2264 VT + 1569.1 kW; OSIS P = 2.0005 VT + 1555.2 kW).
 * Last line: JSON. */
#include <stdio.h>

#include "ihi/ihi.h"

int main(void)
{
    const double frac[4] = {0.3, 0.5, 0.75, 1.0}, hs[3] = {0.3, 0.6, 0.9};
    double vt[12], pw[12];
    int n = 0;
    double P;
    if (ihi_preset_power("pierre_radisson", &P) != IHI_OK)
        return 1;
    printf("CCGS Pierre Radisson preset, steady straight runs in level ice (sigma_f 500 kPa)\n");
    printf("| h m | power | V m/s | thrust kN | V T kW | P_D kW |\n|---|---|---|---|---|---|\n");
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            ihi_hull_def hd;
            ihi_preset_hull_def("pierre_radisson", &hd);
            ihi_hull *hull = NULL;
            if (ihi_hull_create(&hd, &hull) != IHI_OK)
                return 1;
            ihi_hull_particulars p = {.struct_size = sizeof p};
            ihi_hull_get_particulars(hull, &p);
            ihi_ship_def sd;
            ihi_preset_ship_def("pierre_radisson", hull, &sd);
            sd.initial.u = 3.0;
            ihi_ship *ship = NULL;
            if (ihi_ship_create(&sd, &ship) != IHI_OK)
                return 1;
            ihi_ship_set_propulsion(ship, IHI_PROPULSION_POWER, frac[j] * P);
            ihi_ice_field_def fd;
            ihi_ice_field_def_init(&fd);
            fd.thickness = hs[i], fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
            fd.friction = 0.1, fd.seed = 1;
            fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5;
            ihi_ice_field *field = NULL;
            if (ihi_ice_field_create(&fd, &field) != IHI_OK)
                return 1;
            ihi_run_def rd;
            ihi_run_def_init(&rd, IHI_MANOEUVRE_STEADY);
            rd.dt = 0.05, rd.max_time = 1500.0, rd.steady_window = 60.0, rd.ice = field;
            ihi_run_result r = {.struct_size = sizeof r};
            if (ihi_ship_run(ship, &rd, &r) != IHI_OK)
                return 1;
            ihi_forces fo = {.struct_size = sizeof fo};
            ihi_ship_query_forces_in_ice(ship, field, NULL, &fo);
            double V = r.steady_speed, T = fo.thrust * sd.propeller.count;
            if (V > 0.0) {
                vt[n] = V * T / 1e3, pw[n] = fo.delivered_power / 1e3;
                printf("| %.1f | %.0f %% | %.2f | %.0f | %.0f | %.0f |\n", hs[i], 100 * frac[j], V,
                       T / 1e3, vt[n], pw[n]);
                n++;
            } else {
                printf("| %.1f | %.0f %% | stalled | | | |\n", hs[i], 100 * frac[j]);
            }
            fflush(stdout);
            ihi_ice_field_destroy(field);
            ihi_ship_destroy(ship);
            ihi_hull_destroy(hull);
        }
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 0; k < n; k++)
        sx += vt[k], sy += pw[k], sxx += vt[k] * vt[k], sxy += vt[k] * pw[k];
    double slope = n > 1 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : 0.0;
    double icpt = n > 0 ? (sy - slope * sx) / n : 0.0;
    printf("least-squares fit over %d points: P = %.4f VT + %.1f kW (seed: measured 2.2264 VT + "
           "1569.1, OSIS 2.0005 VT + 1555.2)\n",
           n, slope, icpt);
    printf("{\"points\":%d,\"slope\":%.4f,\"intercept_kW\":%.1f}\n", n, slope, icpt);
    return 0;
}
