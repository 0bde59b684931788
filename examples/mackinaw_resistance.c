/* mackinaw_resistance: the seed's Figures 8-10 for the USCGC Mackinaw preset.
 * (a) straight captive runs at 0.39-2.51 m/s in 1 m ice of 650 kPa strength
 * (flexural), friction 0.05; (b) rotating-arm runs at radius 156 m in
 * 0.625 m ice. Ice resistance (and yaw moment) next to Lindqvist. Last line: JSON. */
#include <math.h>
#include <stdio.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

static int captive(ihi_hull *hull, int arm, double h, double V, ihi_captive_result *r)
{
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = h, fd.flexural_strength = 650e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.05, fd.seed = 1;
    if (!arm) /* straight: from the ice edge; the arm turns in ice everywhere from a dock */
        fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = 0.0;
    double dx[2] = {-p.lpp, p.lpp}, dy[2] = {0.0, 0.0};
    if (arm)
        fd.channel_x = dx, fd.channel_y = dy, fd.channel_points = 2, fd.channel_width = p.beam + 2.0;
    ihi_ice_field *f = NULL;
    if (ihi_ice_field_create(&fd, &f) != IHI_OK)
        return 1;
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, arm ? IHI_CAPTIVE_ROTATING_ARM : IHI_CAPTIVE_STRAIGHT);
    cd.speed = V;
    cd.dt = 0.02;
    if (arm) {
        cd.radius = 156.0;
        cd.duration = 0.75 * 2.0 * 3.14159265358979 * 156.0 / V; /* three quarters of the circle */
        cd.window_start = 0.25 * cd.duration;
    } else {
        cd.x0 = -p.x_fwd - 1.0;
        cd.duration = 3.0 * p.lpp / V;
        cd.window_start = (p.lpp + 10.0) / V;
    }
    r->struct_size = sizeof *r;
    int32_t st = ihi_captive_run(hull, f, &cd, r);
    ihi_ice_field_destroy(f);
    return st != IHI_OK;
}

int main(void)
{
    ihi_hull_def hd;
    ihi_preset_hull_def("mackinaw", &hd);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    const double vs[5] = {0.39, 1.0, 1.5, 2.0, 2.51};
    double X[5], Lq[5], Xa[5], Na[5];
    printf("USCGC Mackinaw preset, straight captive runs in 1 m ice, sigma_f 650 kPa, mu 0.05\n");
    printf("| V m/s | IHI kN (breaking / buoyancy / clearing) | Lindqvist kN |\n|---|---|---|\n");
    for (int k = 0; k < 5; k++) {
        ihi_captive_result r;
        if (captive(hull, 0, 1.0, vs[k], &r))
            return 1;
        ihi_ice_resistance l = {.struct_size = sizeof l};
        ihi_lindqvist_resistance(p.lwl, p.beam, p.draft_mean, p.stem_angle, hd.bow.entrance_angle,
                                 1.0, 650e3, 5e9, 0.3, 0.05, 900.0, 1025.0, vs[k], &l);
        X[k] = -r.mean[0] / 1e3, Lq[k] = l.total / 1e3;
        printf("| %.2f | %.0f (%.0f / %.0f / %.0f) | %.0f |\n", vs[k], X[k],
               -r.mean_breaking[0] / 1e3, -r.mean_buoyancy[0] / 1e3, -r.mean_clearing[0] / 1e3,
               Lq[k]);
        fflush(stdout);
    }
    printf("Rotating arm, radius 156 m, 0.625 m ice: mean ice resistance and yaw moment\n");
    printf("| V m/s | resistance kN | yaw moment kN m |\n|---|---|---|\n");
    for (int k = 0; k < 5; k++) {
        ihi_captive_result r;
        if (captive(hull, 1, 0.625, vs[k], &r))
            return 1;
        Xa[k] = -r.mean[0] / 1e3, Na[k] = r.mean[2] / 1e3;
        printf("| %.2f | %.0f | %.0f |\n", vs[k], Xa[k], Na[k]);
        fflush(stdout);
    }
    printf("{\"speed_mps\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.2f", k ? "," : "", vs[k]);
    printf("],\"straight_ihi_kN\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", X[k]);
    printf("],\"straight_lindqvist_kN\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", Lq[k]);
    printf("],\"turning_resistance_kN\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", Xa[k]);
    printf("],\"turning_yaw_moment_kNm\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", Na[k]);
    printf("]}\n");
    ihi_hull_destroy(hull);
    return 0;
}
