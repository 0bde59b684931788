/* bench_edges: what channel edges cost a renderer. The Healy preset sails at full power into
 * 1 m level ice for `seconds` (default 300) at dt 0.01 s; every frame (two steps, 50 Hz) the
 * renderer asks what changed since its last version and re-takes the polylines in those boxes
 * only. Prints the per-frame cost (mean, 99th percentile, worst) and, at the end, the cost of the
 * whole 1.4 x 1 km view as polylines and as segments. Last stdout line: JSON.
 *   usage: bench_edges [seconds] */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ihi/ihi.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    double seconds = argc > 1 ? atof(argv[1]) : 300.0;
    if (!(seconds >= 1.0 && seconds <= 36000.0))
        seconds = 300.0;
    ihi_hull_def hd;
    ihi_hull *hull = NULL;
    if (ihi_preset_hull_def("healy", &hd) != IHI_OK || ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_ship_def sd;
    double power;
    ihi_preset_ship_def("healy", hull, &sd);
    sd.initial.u = 3.0;
    ihi_ship *ship = NULL;
    if (ihi_ship_create(&sd, &ship) != IHI_OK || ihi_preset_power("healy", &power) != IHI_OK)
        return 1;
    ihi_ship_set_propulsion(ship, IHI_PROPULSION_POWER, power);
    ihi_ship_set_rudder_order(ship, 10.0 * IHI_DEG); /* a wide turn: fresh ice all the way */
    ihi_hull_particulars p = IHI_OUT_INIT(ihi_hull_particulars);
    ihi_hull_get_particulars(hull, &p);
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 1.0, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 1.0, fd.edge_nx = 1.0;
    ihi_ice_field *ice = NULL;
    if (ihi_ice_field_create(&fd, &ice) != IHI_OK)
        return 1;

    int frames = (int)(seconds * 50.0);
    double *cost = malloc((size_t)frames * sizeof *cost);
    if (!cost)
        return 1;
    uint32_t seen = 0;
    int32_t nb = 0;
    ihi_ice_field_changes(ice, 0, NULL, 0, &nb, &seen);
    double boxes[4 * 64];
    long retaken = 0, points = 0;
    for (int fr = 0; fr < frames; fr++) {
        for (int k = 0; k < 2; k++)
            if (ihi_ship_step_in_ice(ship, ice, 0.01) != IHI_OK) {
                fprintf(stderr, "step: %s\n", ihi_ship_last_error(ship));
                return 1;
            }
        double t0 = now_s();
        uint32_t v;
        int32_t st = ihi_ice_field_changes(ice, seen, boxes, 64, &nb, &v);
        if (st == IHI_OK) {
            for (int32_t b = 0; b < nb; b++) {
                ihi_ice_edges *e = NULL;
                if (ihi_ice_field_get_polylines(ice, boxes[4 * b], boxes[4 * b + 1],
                                                boxes[4 * b + 2], boxes[4 * b + 3],
                                                &e) == IHI_OK) {
                    int32_t n = 0;
                    ihi_ice_edges_info(e, NULL, &n, NULL);
                    points += n, retaken++;
                }
                ihi_ice_edges_destroy(e);
            }
        }
        seen = v;
        cost[fr] = now_s() - t0;
    }
    double sum = 0.0;
    for (int fr = 0; fr < frames; fr++)
        sum += cost[fr];
    qsort(cost, (size_t)frames, sizeof *cost, cmp);
    double mean = sum / frames, p99 = cost[(int)(0.99 * (frames - 1))], worst = cost[frames - 1];

    /* the whole view round the ship: 1.4 x 1 km */
    ihi_state s;
    ihi_ship_get_state(ship, &s);
    double x0 = s.x0 - 700.0, x1 = s.x0 + 700.0, y0 = s.y0 - 500.0, y1 = s.y0 + 500.0;
    double t0 = now_s();
    ihi_ice_edges *e = NULL;
    int32_t np = 0, npts = 0, nseg = 0;
    if (ihi_ice_field_get_polylines(ice, x0, y0, x1, y1, &e) == IHI_OK)
        ihi_ice_edges_info(e, &np, &npts, NULL);
    double t_poly = now_s() - t0;
    ihi_ice_edges_destroy(e);
    t0 = now_s();
    ihi_ice_field_get_edges(ice, x0, y0, x1, y1, NULL, 0, &nseg); /* the size query alone */
    double t_seg = now_s() - t0;

    printf("Healy, 1 m ice, full power, 10 deg rudder, %.0f s at 50 frames/s (%d frames)\n",
           seconds, frames);
    printf("  per frame (changes since the last frame, polylines re-taken in their boxes): mean "
           "%.4f ms, 99 %% %.4f ms, worst %.4f ms; %ld boxes re-taken, %ld points\n",
           1e3 * mean, 1e3 * p99, 1e3 * worst, retaken, points);
    printf("  whole 1.4 x 1 km view: polylines %.3f ms (%d polylines, %d points), segments' size "
           "query %.3f ms (%d segments)\n",
           1e3 * t_poly, (int)np, (int)npts, 1e3 * t_seg, (int)nseg);
    printf("{\"frames\":%d,\"frame_mean_ms\":%.4f,\"frame_p99_ms\":%.4f,\"frame_worst_ms\":%.4f,"
           "\"view_polylines_ms\":%.3f,\"view_points\":%d,\"view_segments_query_ms\":%.3f}\n",
           frames, 1e3 * mean, 1e3 * p99, 1e3 * worst, 1e3 * t_poly, (int)npts, 1e3 * t_seg);
    free(cost);
    ihi_ice_field_destroy(ice);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return 0;
}
