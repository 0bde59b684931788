/* soak_ice: a long run in level ice. The USCGC Healy preset at full power in
 * 1.0 m ice (sigma_f 500 kPa, sigma_c 1.28 MPa) steers +10 deg and -10 deg
 * for ten minutes each, so that it meanders, crosses its own channel and
 * keeps breaking new ice; RK4 at dt = 0.01 s through ihi_ship_step_in_ice.
 * Prints 24 rows (one per 1/24 of the run): the CPU time and cost per step
 * of that block, the real-time factor, the distance sailed, the channel's
 * memory and tiles, the breaks and the peak RSS. Every state component is
 * checked for NaN/Inf after every step.
 *
 * A figure-printing program, not a timed test: it exits non-zero only if a
 * step fails or a non-finite value appears.
 *   usage: soak_ice [hours]   (default 24; CI runs a shortened 0.25) */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"

#define DEG (3.14159265358979323846 / 180.0)

static int state_finite(const ihi_state *s)
{
    const double v[] = {s->t, s->x0, s->y0, s->psi, s->u, s->v, s->r, s->rudder, s->rps};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

static int fail(const char *what, int32_t st, const char *msg)
{
    fprintf(stderr, "soak_ice: %s: %s (%s)\n", what, ihi_status_name(st), msg ? msg : "");
    return 1;
}

int main(int argc, char **argv)
{
    double hours = argc > 1 ? atof(argv[1]) : 24.0;
    if (!(hours > 0.0 && hours <= 1000.0)) {
        fprintf(stderr, "usage: soak_ice [hours in (0, 1000]]\n");
        return 2;
    }
    const double dt = 0.01, leg = 600.0;
    const long steps = lround(hours * 3600.0 / dt), block = steps / 24 > 0 ? steps / 24 : 1;

    ihi_hull *hull;
    ihi_ship *ship;
    ihi_ice_field *field;
    int32_t st = healy_at_the_ice_edge(&hull, &ship, &field);
    if (st)
        return fail("setup", st, ship ? ihi_ship_last_error(ship) : NULL);

    printf("USCGC Healy preset, 1.0 m level ice, full power, rudder +/-10 deg every %.0f s, RK4 dt "
           "%.2f s, %.2f h simulated\n",
           leg, dt, hours);
    printf("%8s %9s %9s %8s %9s %10s %8s %8s %9s %8s\n", "t_h", "cpu_s", "us/step", "rtf", "km",
           "field_MiB", "tiles", "breaks", "rss_MiB", "u_m/s");
    double dist = 0.0, first_cost = 0.0, last_cost = 0.0, t_cpu = 0.0;
    ihi_state prev, now;
    ihi_ship_get_state(ship, &prev);
    double c0 = cpu_now();
    for (long i = 0; i < steps; i++) {
        if (i % lround(leg / dt) == 0) {
            double order = ((i / lround(leg / dt)) % 2 ? -10.0 : 10.0) * DEG;
            if ((st = ihi_ship_set_rudder_order(ship, order)))
                return fail("rudder", st, ihi_ship_last_error(ship));
        }
        if ((st = ihi_ship_step_in_ice(ship, field, dt)))
            return fail("step", st, ihi_ship_last_error(ship));
        ihi_ship_get_state(ship, &now);
        if (!state_finite(&now)) {
            fprintf(stderr, "soak_ice: non-finite state at t = %.2f s\n", now.t);
            return 1;
        }
        dist += hypot(now.x0 - prev.x0, now.y0 - prev.y0);
        prev = now;
        if ((i + 1) % block == 0 || i + 1 == steps) {
            double c1 = cpu_now(), cost = (c1 - c0) / (double)block;
            t_cpu += c1 - c0;
            if (first_cost == 0.0)
                first_cost = cost;
            last_cost = cost;
            ihi_ice_field_stats fs = {.struct_size = sizeof fs};
            ihi_ice_field_get_stats(field, &fs);
            printf("%8.3f %9.2f %9.2f %8.0f %9.2f %10.2f %8d %8d %9.1f %8.3f\n", now.t / 3600.0,
                   c1 - c0, 1e6 * cost, dt / cost, dist / 1000.0, fs.bytes / 1048576.0, fs.tiles,
                   fs.breaks, peak_rss_mib(), now.u);
            c0 = cpu_now();
        }
    }
    ihi_ice_field_stats fs = {.struct_size = sizeof fs};
    ihi_ice_field_get_stats(field, &fs);
    printf("{\"hours\":%.3f,\"steps\":%ld,\"cpu_s\":%.1f,\"rtf\":%.0f,\"km\":%.2f,"
           "\"field_mib\":%.2f,\"peak_rss_mib\":%.1f,\"cost_last_over_first\":%.3f,"
           "\"non_finite\":0}\n",
           hours, steps, t_cpu, hours * 3600.0 / t_cpu, dist / 1000.0, fs.bytes / 1048576.0,
           peak_rss_mib(), first_cost > 0.0 ? last_cost / first_cost : 0.0);
    ihi_ice_field_destroy(field);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return 0;
}
