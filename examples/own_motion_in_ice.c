/* own_motion_in_ice: a simulator that integrates its own equations of motion and takes only the
 * ice forces from libihi, as a third-party ship-handling simulator would link it. Its ship is
 * the Healy hull in surge alone: a thrust line of its own (2.4 MN at rest, none at 9 m/s), the
 * library's Holtrop resistance in open water, a 5 % surge added mass, semi-implicit Euler at
 * dt 0.01 s. Each step breaks the ice at the ship's pose with ihi_ice_field_commit, then asks
 * ihi_ice_field_query for the ice forces there (in that order, as ihi_captive_run: forces found
 * before the commit would include ice the hull has broken since the last step, docs/theory.md
 * 9), then moves the ship.
 *
 * After 900 s in 1 m level ice it reports the mean speed and the mean ice resistance over the
 * last 600 s with a 95 % interval (10 batch means of 60 s, some 1.3 hull lengths each, Student
 * t), and checks it against libihi's own captive tow of the hull at that mean speed: the two
 * means agree when their difference lies within the two intervals combined. Also the real-time
 * factor of the loop. Last stdout line: JSON.
 *   usage: own_motion_in_ice [thickness_m]   (default 1.0) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ihi/ihi.h"

#define DT 0.01
#define DURATION 900.0
#define WINDOW 600.0
#define BATCHES 10
#define T975_9 2.262 /* Student t, 9 degrees of freedom, two-sided 95 % */

/* The simulator's own propulsion: a straight thrust line, N. */
static double thrust(double u) { return 2.4e6 * (1.0 - u / 9.0); }

static double cpu_seconds(void) { return (double)clock() / CLOCKS_PER_SEC; }

static int field_for(double h, double edge_x, ihi_ice_field **f)
{
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = h, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.1, fd.seed = 1;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = edge_x; /* ice ahead of the stem */
    return ihi_ice_field_create(&fd, f) == IHI_OK ? 0 : 1;
}

int main(int argc, char **argv)
{
    double h = argc > 1 ? atof(argv[1]) : 1.0;
    if (!(h >= 0.2 && h <= 2.0)) {
        fprintf(stderr, "thickness %g m: give 0.2-2.0 m\n", h);
        return 2;
    }
    ihi_hull_def hd;
    ihi_hull *hull = NULL;
    if (ihi_preset_hull_def("healy", &hd) != IHI_OK || ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_hull_particulars p = IHI_OUT_INIT(ihi_hull_particulars);
    ihi_hull_get_particulars(hull, &p);
    ihi_ice_field *field = NULL;
    if (field_for(h, p.x_fwd + 0.5, &field))
        return 1;

    const double m = 1.05 * p.mass; /* the simulator's surge mass, added mass included */
    ihi_state s = {0};
    s.u = 2.0; /* arriving at the ice edge */
    const int steps = (int)(DURATION / DT), w0 = (int)((DURATION - WINDOW) / DT);
    const int per = (steps - w0) / BATCHES;
    double sum_u = 0.0, sum_x = 0.0, batch[BATCHES] = {0};
    int32_t breaks = 0;
    double t0 = cpu_seconds();
    for (int k = 0; k < steps; k++) {
        s.t = k * DT;
        ihi_ice_forces ice = IHI_OUT_INIT(ihi_ice_forces);
        ihi_ice_commit_result cr = IHI_OUT_INIT(ihi_ice_commit_result);
        ihi_holtrop_result ow = IHI_OUT_INIT(ihi_holtrop_result);
        if (ihi_ice_field_commit(field, hull, &s, &cr) != IHI_OK ||
            ihi_ice_field_query(field, hull, &s, &ice, NULL, 0) != IHI_OK ||
            ihi_holtrop_resistance(hull, IHI_RESISTANCE_HOLTROP_1984, NULL, NULL, s.u, &ow) !=
                IHI_OK) {
            fprintf(stderr, "step %d: %s\n", k, ihi_ice_field_last_error(field));
            return 1;
        }
        breaks += cr.breaks;
        if (k >= w0) {
            sum_u += s.u, sum_x += ice.total[0];
            int b = (k - w0) / per;
            batch[b < BATCHES ? b : BATCHES - 1] += ice.total[0];
        }
        /* the simulator's own step: surge only (the ice's sway force and yaw moment are the
         * next thing a full simulator would take) */
        double a = (thrust(s.u) - ow.total + ice.total[0]) / m;
        s.u += a * DT;
        if (s.u < 0.0)
            s.u = 0.0; /* stopped by the ice: it does not push the ship back (no thrust astern) */
        s.x0 += s.u * DT;
    }
    double cpu = cpu_seconds() - t0;
    const int nw = steps - w0;
    double mean_u = sum_u / nw, mean_r = -sum_x / nw;
    /* the batch means' spread: the interval of the window's mean */
    double bm[BATCHES], bmean = 0.0, var = 0.0;
    for (int b = 0; b < BATCHES; b++) {
        int n = b < BATCHES - 1 ? per : nw - (BATCHES - 1) * per;
        bm[b] = -batch[b] / n, bmean += bm[b] / BATCHES;
    }
    for (int b = 0; b < BATCHES; b++)
        var += (bm[b] - bmean) * (bm[b] - bmean) / (BATCHES - 1);
    double ci_free = T975_9 * sqrt(var / BATCHES);

    /* libihi's own captive tow at the mean speed, in a field of the same ice */
    ihi_ice_field *f2 = NULL;
    if (field_for(h, p.x_fwd + 0.5, &f2))
        return 1;
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, IHI_CAPTIVE_STRAIGHT);
    cd.speed = mean_u, cd.dt = DT;
    cd.window_start = 1.5 * p.lwl / mean_u; /* the hull well into the ice */
    cd.duration = cd.window_start + WINDOW;
    ihi_captive_result cr = IHI_OUT_INIT(ihi_captive_result);
    if (ihi_captive_run(hull, f2, &cd, &cr) != IHI_OK) {
        fprintf(stderr, "captive run: %s\n", ihi_ice_field_last_error(f2));
        return 1;
    }
    double capt_r = -cr.mean[0], ci_capt = cr.ci95[0];
    double diff = mean_r - capt_r, ci_diff = sqrt(ci_free * ci_free + ci_capt * ci_capt);
    int agree = fabs(diff) <= ci_diff;

    printf("Healy hull in %.2f m level ice, surge integrated by the caller, dt %.2f s: %d breaks\n",
           h, DT, breaks);
    printf("  last %.0f s: mean speed %.3f m/s (%.2f kn), mean ice resistance %.1f +- %.1f kN\n",
           WINDOW, mean_u, mean_u / 0.514444, mean_r / 1e3, ci_free / 1e3);
    printf("  captive tow at %.3f m/s: %.1f +- %.1f kN; difference %.1f kN, within %.1f: %s\n",
           mean_u, capt_r / 1e3, ci_capt / 1e3, diff / 1e3, ci_diff / 1e3, agree ? "yes" : "no");
    printf("  the caller's loop (query, commit, Holtrop, step): %.0f s simulated in %.3f s of CPU, "
           "real-time factor %.0f\n",
           DURATION, cpu, cpu > 0.0 ? DURATION / cpu : 0.0);
    printf("{\"thickness_m\":%.2f,\"mean_speed_mps\":%.3f,\"ice_resistance_kN\":[%.1f,%.1f],"
           "\"captive_kN\":[%.1f,%.1f],\"agree\":%s,\"breaks\":%d,\"rtf\":%.0f}\n",
           h, mean_u, mean_r / 1e3, ci_free / 1e3, capt_r / 1e3, ci_capt / 1e3,
           agree ? "true" : "false", breaks, cpu > 0.0 ? DURATION / cpu : 0.0);
    ihi_ice_field_destroy(f2);
    ihi_ice_field_destroy(field);
    ihi_hull_destroy(hull);
    return agree ? 0 : 3;
}
