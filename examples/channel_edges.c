/* channel_edges: the channel broken by an icebreaker hull in 0.5 m ice,
 * after a straight captive run and after a full captive turning circle
 * (radius 200 m), written as edge segments for examples/plot_channel.py.
 *   usage: channel_edges [straight.csv] [turning.csv] */
#include <stdio.h>
#include <stdlib.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

static int write_edges(const ihi_ice_field *f, const char *path, double x0, double y0, double x1,
                       double y1)
{
    int32_t n = 0;
    ihi_ice_field_get_edges(f, x0, y0, x1, y1, NULL, 0, &n); /* count first */
    double *xy = malloc((size_t)(n > 0 ? n : 1) * 4 * sizeof(double));
    int32_t got = 0;
    if (!xy || ihi_ice_field_get_edges(f, x0, y0, x1, y1, xy, n, &got) != IHI_OK)
        return 1;
    FILE *o = fopen(path, "w");
    if (!o)
        return 1;
    fprintf(o, "x1_m,y1_m,x2_m,y2_m\n");
    for (int32_t i = 0; i < got; i++)
        fprintf(o, "%.3f,%.3f,%.3f,%.3f\n", xy[4 * i], xy[4 * i + 1], xy[4 * i + 2], xy[4 * i + 3]);
    fclose(o);
    free(xy);
    printf("  %d edge segments in %s\n", (int)got, path);
    return 0;
}

int main(int argc, char **argv)
{
    const char *p1 = argc > 1 ? argv[1] : "channel_straight.csv";
    const char *p2 = argc > 2 ? argv[2] : "channel_turning.csv";
    ihi_hull_def hd;
    ihi_hull_def_init(&hd);
    hd.lpp = 121.6, hd.beam = 22.0, hd.draft_fore = hd.draft_aft = 7.15;
    hd.displacement_volume = 12195.0;
    hd.bow.stem_angle = 20.0 * DEG, hd.bow.entrance_angle = 33.0 * DEG;
    hd.bow.parallel_midbody_length = 61.0, hd.bow.stern_length = 28.1;
    hd.node_spacing = 1.0;
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 0.5, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.15;
    fd.extent = IHI_ICE_HALF_PLANE;
    ihi_ice_field *f = NULL;
    ihi_captive_result r = {.struct_size = sizeof r};

    /* straight: 400 m from the ice edge */
    if (ihi_ice_field_create(&fd, &f) != IHI_OK)
        return 1;
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, IHI_CAPTIVE_STRAIGHT);
    cd.speed = 2.0, cd.x0 = -61.8, cd.duration = 200.0, cd.dt = 0.05;
    if (ihi_captive_run(hull, f, &cd, &r) != IHI_OK)
        return 1;
    printf("straight run: %d breaks\n", r.breaks);
    if (write_edges(f, p1, -20.0, -40.0, 420.0, 40.0))
        return 1;
    ihi_ice_field_destroy(f);

    /* turning circle of radius 200 m, a full turn and a quarter more, in ice everywhere,
     * starting from a short pre-broken channel (a dock) that holds the hull */
    fd.extent = IHI_ICE_EVERYWHERE;
    double dock_x[2] = {-75.0, 70.0}, dock_y[2] = {0.0, 0.0};
    fd.channel_x = dock_x, fd.channel_y = dock_y, fd.channel_points = 2, fd.channel_width = 24.0;
    if (ihi_ice_field_create(&fd, &f) != IHI_OK)
        return 1;
    ihi_captive_def_init(&cd, IHI_CAPTIVE_ROTATING_ARM);
    cd.speed = 2.0, cd.radius = 200.0, cd.dt = 0.05;
    cd.duration = 1.25 * 2.0 * 3.14159265358979 * 200.0 / 2.0;
    if (ihi_captive_run(hull, f, &cd, &r) != IHI_OK)
        return 1;
    printf("turning circle: %d breaks\n", r.breaks);
    ihi_ice_field_stats s = {.struct_size = sizeof s};
    ihi_ice_field_get_stats(f, &s);
    printf("  channel geometry: %d tiles stored, %d collapsed, %lld bytes\n", (int)s.tiles,
           (int)s.broken_tiles, (long long)s.bytes);
    if (write_edges(f, p2, -260.0, -60.0, 260.0, 460.0))
        return 1;
    printf("{\"turning_breaks\":%d,\"channel_bytes\":%lld}\n", r.breaks, (long long)s.bytes);
    ihi_ice_field_destroy(f);
    ihi_hull_destroy(hull);
    return 0;
}
