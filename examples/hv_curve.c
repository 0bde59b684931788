/* hv_curve: for each preset icebreaker at full power, the steady speed in
 * level ice from 0.2 m up to the thickness where it stalls (sigma_f 500 kPa,
 * sigma_c 1.28 MPa, E 5 GPa, mu 0.1), and the thickness at 3 knots
 * interpolated from that curve. Last stdout line: JSON.
 *   usage: hv_curve [ship]   (default: every preset icebreaker) */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ihi/ihi.h"

#define KNOT 0.514444
#define MAXH 16

static const char *ships[] = {"healy", "terry_fox", "pierre_radisson", "mackinaw", "araon",
                              "agulhas_ii"};

/* Steady speed at full power in level ice of thickness h (0 if it stalls). */
static int steady(const char *name, double h, double u0, double *speed)
{
    ihi_hull_def hd;
    ihi_preset_hull_def(name, &hd);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    ihi_ship_def sd;
    ihi_preset_ship_def(name, hull, &sd);
    sd.initial.u = u0;
    ihi_ship *ship = NULL;
    double P;
    if (ihi_ship_create(&sd, &ship) != IHI_OK || ihi_preset_power(name, &P) != IHI_OK)
        return 1;
    ihi_ship_set_propulsion(ship, IHI_PROPULSION_POWER, P);
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = h, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.1, fd.seed = 1;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5;
    ihi_ice_field *field = NULL;
    if (ihi_ice_field_create(&fd, &field) != IHI_OK)
        return 1;
    ihi_run_def rd;
    ihi_run_def_init(&rd, IHI_MANOEUVRE_STEADY);
    rd.dt = 0.05;
    rd.max_time = 1500.0;
    rd.steady_window = 60.0;
    rd.ice = field;
    ihi_run_result r = {.struct_size = sizeof r};
    int32_t st = ihi_ship_run(ship, &rd, &r);
    *speed = (r.valid & IHI_METRIC_STEADY_SPEED) ? r.steady_speed : r.mean_speed;
    ihi_ice_field_destroy(field);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return st != IHI_OK;
}

int main(int argc, char **argv)
{
    int n = (int)(sizeof ships / sizeof ships[0]);
    const char *only = argc > 1 ? argv[1] : NULL;
    double H[6][MAXH], V[6][MAXH], h3[6];
    int cnt[6] = {0};
    printf("Steady speed at full power in level ice (sigma_f 500 kPa, sigma_c 1.28 MPa, mu 0.1)\n");
    for (int s = 0; s < n; s++) {
        if (only && strcmp(only, ships[s]) != 0)
            continue;
        double P;
        ihi_preset_power(ships[s], &P);
        printf("%s (2 x %.2f MW):", ships[s], P / 1e6);
        double u0 = 3.0;
        h3[s] = NAN;
        for (int k = 0; k < MAXH; k++) {
            double h = 0.2 * (k + 1), v;
            if (steady(ships[s], h, u0, &v))
                return 1;
            H[s][k] = h, V[s][k] = v;
            cnt[s] = k + 1;
            printf(" %.1f m: %.2f kn;", h, v / KNOT);
            fflush(stdout);
            if (k > 0 && isnan(h3[s]) && V[s][k - 1] >= 3.0 * KNOT && v < 3.0 * KNOT)
                h3[s] = H[s][k - 1] + (3.0 * KNOT - V[s][k - 1]) * (h - H[s][k - 1]) / (v - V[s][k - 1]);
            if (v <= 0.0)
                break; /* stalled */
            u0 = v > 0.5 ? v : 0.5;
        }
        printf("\n  thickness at 3 kn: %.2f m\n", h3[s]);
    }
    printf("{\"curves\":{");
    int first = 1;
    for (int s = 0; s < n; s++) {
        if (!cnt[s])
            continue;
        printf("%s\"%s\":{\"h_m\":[", first ? "" : ",", ships[s]);
        for (int k = 0; k < cnt[s]; k++)
            printf("%s%.1f", k ? "," : "", H[s][k]);
        printf("],\"v_mps\":[");
        for (int k = 0; k < cnt[s]; k++)
            printf("%s%.3f", k ? "," : "", V[s][k]);
        printf("]}");
        first = 0;
    }
    printf("},\"h_at_3kn_m\":{");
    first = 1;
    for (int s = 0; s < n; s++) {
        if (!cnt[s])
            continue;
        if (isnan(h3[s]))
            printf("%s\"%s\":null", first ? "" : ",", ships[s]);
        else
            printf("%s\"%s\":%.3f", first ? "" : ",", ships[s], h3[s]);
        first = 0;
    }
    printf("}}\n");
    return 0;
}
