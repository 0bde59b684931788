/* captive_pmm: a pure-yaw captive run (planar motion mechanism) of an
 * icebreaker hull in 0.5 m level ice: the motion is imposed, the ice forces
 * are measured, the channel grows. Prints the mean X, Y, N over the steady
 * window. Last stdout line: JSON. */
#include <stdio.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

int main(void)
{
    ihi_hull_def hd;
    ihi_hull_def_init(&hd);
    hd.lpp = 121.6, hd.beam = 22.0, hd.draft_fore = hd.draft_aft = 7.15;
    hd.displacement_volume = 12195.0;
    hd.bow.stem_angle = 20.0 * DEG, hd.bow.entrance_angle = 33.0 * DEG;
    hd.bow.parallel_midbody_length = 61.0, hd.bow.stern_length = 28.1;
    hd.node_spacing = 0.5;
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;

    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 0.5, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.15;
    fd.extent = IHI_ICE_HALF_PLANE; /* ice ahead of x0 = 0 */
    ihi_ice_field *field = NULL;
    if (ihi_ice_field_create(&fd, &field) != IHI_OK)
        return 1;

    ihi_captive_def cd;
    ihi_captive_def_init(&cd, IHI_CAPTIVE_PURE_YAW);
    cd.speed = 1.5;                /* m/s */
    cd.amplitude = 10.0 * DEG;     /* yaw amplitude */
    cd.period = 80.0;              /* s */
    cd.x0 = -61.8;                 /* the stem at the ice edge */
    cd.duration = 240.0;
    cd.window_start = 80.0;        /* two whole periods with the hull in ice */
    ihi_captive_result r = {.struct_size = sizeof r};
    int32_t st = ihi_captive_run(hull, field, &cd, &r);
    if (st != IHI_OK) {
        fprintf(stderr, "captive run failed: %s\n", ihi_ice_field_last_error(field));
        return 1;
    }
    printf("pure yaw, amplitude 10 deg, period 80 s, 1.5 m/s in 0.5 m ice: %d breaks\n", r.breaks);
    printf("  mean X %.1f kN, Y %.1f kN, N %.1f kN m (std %.0f / %.0f kN / %.0f kN m)\n",
           r.mean[0] / 1e3, r.mean[1] / 1e3, r.mean[2] / 1e3, r.std[0] / 1e3, r.std[1] / 1e3,
           r.std[2] / 1e3);
    printf("  peak X %.1f kN, Y %.1f kN, N %.1f kN m\n", r.peak[0] / 1e3, r.peak[1] / 1e3,
           r.peak[2] / 1e3);
    printf("{\"mean_x_kN\":%.2f,\"mean_y_kN\":%.2f,\"mean_n_kNm\":%.1f,\"breaks\":%d}\n",
           r.mean[0] / 1e3, r.mean[1] / 1e3, r.mean[2] / 1e3, r.breaks);
    ihi_ice_field_destroy(field);
    ihi_hull_destroy(hull);
    return 0;
}
