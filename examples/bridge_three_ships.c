/* bridge_three_ships: what a ship-handling simulator's loop does with libihi. Three ships in one
 * field of 1 m level ice, stepped together at dt 0.01 s, two steps a frame at 50 frames/s: the
 * Healy breaking ahead at full power, the Mackinaw following in its channel, its power set each
 * frame to keep 300 m astern, and the Terry Fox breaking its own way beside them on a slow turn (ships do not
 * collide: the example keeps them apart). Each frame takes every ship's forces of its last step (no
 * evaluation), the boxes of ice that changed since the last frame, and the channel edges in them
 * as polylines for the renderer. Prints the frame cost (mean, 99th percentile, worst) against
 * the 20 ms a frame has, and what the ships did. Last stdout line: JSON.
 *   usage: bridge_three_ships [seconds]   (default 120) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ihi/ihi.h"

#define SHIPS 3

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
    double seconds = argc > 1 ? atof(argv[1]) : 120.0;
    if (!(seconds >= 1.0 && seconds <= 36000.0))
        seconds = 120.0;
    static const char *names[SHIPS] = {"healy", "mackinaw", "terry_fox"};
    const double y0[SHIPS] = {0.0, 0.0, 150.0}, x0[SHIPS] = {0.0, -400.0, 0.0};
    const double power_share[SHIPS] = {1.0, 0.3, 1.0};
    double power_of[SHIPS];
    const double rudder[SHIPS] = {0.0, 0.0, 3.0 * IHI_DEG};
    ihi_hull *hull[SHIPS] = {NULL};
    ihi_ship *ship[SHIPS] = {NULL};
    double x_fwd_max = -1e9;
    for (int k = 0; k < SHIPS; k++) {
        ihi_hull_def hd;
        ihi_ship_def sd;
        double power;
        if (ihi_preset_hull_def(names[k], &hd) != IHI_OK ||
            ihi_hull_create(&hd, &hull[k]) != IHI_OK ||
            ihi_preset_ship_def(names[k], hull[k], &sd) != IHI_OK ||
            ihi_preset_power(names[k], &power) != IHI_OK)
            return 1;
        power_of[k] = power;
        ihi_hull_particulars p = IHI_OUT_INIT(ihi_hull_particulars);
        ihi_hull_get_particulars(hull[k], &p);
        if (x0[k] + p.x_fwd > x_fwd_max)
            x_fwd_max = x0[k] + p.x_fwd;
        sd.initial.u = 3.0, sd.initial.x0 = x0[k], sd.initial.y0 = y0[k];
        if (ihi_ship_create(&sd, &ship[k]) != IHI_OK ||
            ihi_ship_set_propulsion(ship[k], IHI_PROPULSION_POWER, power_share[k] * power) !=
                IHI_OK ||
            ihi_ship_set_rudder_order(ship[k], rudder[k]) != IHI_OK)
            return 1;
    }
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 1.0, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = x_fwd_max + 1.0, fd.edge_nx = 1.0;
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
    double boxes[4 * 64], ice_x[SHIPS] = {0.0}, max_ice_force = 0.0;
    long points = 0;
    for (int fr = 0; fr < frames; fr++) {
        double t0 = now_s();
        /* the follower keeps 300 m astern of the leader: power by the gap, as its bridge would
         * (an order drops that ship's last forces: set before the steps) */
        ihi_state lead, follow;
        ihi_ship_get_state(ship[0], &lead);
        ihi_ship_get_state(ship[1], &follow);
        double share = 0.3 + 0.004 * (lead.x0 - follow.x0 - 300.0);
        share = share < 0.0 ? 0.0 : (share > 1.0 ? 1.0 : share);
        if (ihi_ship_set_propulsion(ship[1], IHI_PROPULSION_POWER, share * power_of[1]) != IHI_OK)
            return 1;
        for (int k = 0; k < 2; k++)
            if (ihi_fleet_step(ship, SHIPS, ice, 0.01) != IHI_OK) {
                fprintf(stderr, "fleet step: %s\n", ihi_last_error());
                return 1;
            }
        for (int k = 0; k < SHIPS; k++) { /* the forces a display shows: no evaluation */
            ihi_forces f = IHI_OUT_INIT(ihi_forces);
            if (ihi_ship_get_last_forces(ship[k], &f) != IHI_OK)
                return 1;
            ice_x[k] += -f.ice[0] / frames;
            if (-f.ice[0] > max_ice_force)
                max_ice_force = -f.ice[0];
        }
        uint32_t v;
        if (ihi_ice_field_changes(ice, seen, boxes, 64, &nb, &v) == IHI_OK)
            for (int32_t b = 0; b < nb; b++) { /* the renderer's new edges */
                ihi_ice_edges *e = NULL;
                if (ihi_ice_field_get_polylines(ice, boxes[4 * b], boxes[4 * b + 1],
                                                boxes[4 * b + 2], boxes[4 * b + 3],
                                                &e) == IHI_OK) {
                    int32_t n = 0;
                    ihi_ice_edges_info(e, NULL, &n, NULL);
                    points += n;
                }
                ihi_ice_edges_destroy(e);
            }
        seen = v;
        cost[fr] = now_s() - t0;
    }
    double sum = 0.0;
    for (int fr = 0; fr < frames; fr++)
        sum += cost[fr];
    qsort(cost, (size_t)frames, sizeof *cost, cmp);
    double mean = sum / frames, p99 = cost[(int)(0.99 * (frames - 1))], worst = cost[frames - 1];
    printf("three ships in 1 m ice, %.0f s at 50 frames/s (%d frames), two fleet steps a frame\n",
           seconds, frames);
    double speed[SHIPS];
    for (int k = 0; k < SHIPS; k++) {
        ihi_state s;
        ihi_ship_get_state(ship[k], &s);
        speed[k] = s.u;
        printf("  %-10s at (%.0f, %.0f) m, heading %.1f deg, %.2f m/s, mean ice resistance %.0f kN\n",
               names[k], s.x0, s.y0, s.psi / IHI_DEG, s.u, ice_x[k] / 1e3);
    }
    printf("  frame: mean %.3f ms, 99 %% %.3f ms, worst %.3f ms (a frame has 20 ms); %ld edge "
           "points re-taken\n",
           1e3 * mean, 1e3 * p99, 1e3 * worst, points);
    printf("{\"frames\":%d,\"frame_mean_ms\":%.4f,\"frame_p99_ms\":%.4f,\"frame_worst_ms\":%.4f,"
           "\"speed_mps\":[%.3f,%.3f,%.3f],\"ice_resistance_kN\":[%.1f,%.1f,%.1f]}\n",
           frames, 1e3 * mean, 1e3 * p99, 1e3 * worst, speed[0], speed[1], speed[2],
           ice_x[0] / 1e3, ice_x[1] / 1e3, ice_x[2] / 1e3);
    free(cost);
    ihi_ice_field_destroy(ice);
    for (int k = 0; k < SHIPS; k++) {
        ihi_ship_destroy(ship[k]);
        ihi_hull_destroy(hull[k]);
    }
    return 0;
}
