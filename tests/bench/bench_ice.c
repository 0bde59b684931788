/* bench_ice: one hour of simulated time for (a) the USCGC Healy preset in
 * 1.0 m level ice at full power straight ahead and (b) a 35 deg turning
 * circle in the same ice, RK4 at dt = 0.01 s. Reports the wall time, the
 * real-time factor (on process CPU time), ns per waterline panel evaluated, the peak memory (RSS),
 * the per-step cost in the first and last tenth of each run, and the channel
 * memory per km. Each case runs `repeats` times and the figures are those of
 * the fastest run (the least disturbed by other work on the machine); every
 * run is printed. Prints figures; never fails on a slow machine. Last line:
 * JSON.
 *   usage: bench_ice [simulated_seconds [repeats]]   (default 3600 3) */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_util.h"

#define DEG (3.14159265358979323846 / 180.0)

typedef struct probe {
    double t_last, wall_last, *tenth_wall;
    int tenth, ntenth;
    double duration, dist;
    double x_prev, y_prev;
    int first;
} probe;

/* Observer: time each tenth of the run and the distance sailed. */
static int32_t observe(const ihi_ship *ship, const ihi_state *st, void *ud)
{
    (void)ship;
    probe *p = ud;
    if (p->first) {
        p->first = 0;
    } else {
        double dx = st->x0 - p->x_prev, dy = st->y0 - p->y_prev;
        p->dist += sqrt(dx * dx + dy * dy);
    }
    p->x_prev = st->x0, p->y_prev = st->y0;
    int k = (int)(st->t / p->duration * 10.0);
    if (k > p->tenth && k <= 10) {
        double w = cpu_now();
        p->tenth_wall[p->tenth] = w - p->wall_last;
        p->wall_last = w;
        p->tenth = k;
    }
    return 0;
}

typedef struct result {
    double wall, rtf, ratio, km, bytes, steps, panels;
} result;

static int run(const char *what, int turning, int coupling, double duration, result *out)
{
    ihi_hull *hull;
    ihi_ship *ship;
    ihi_ice_field *field;
    int32_t st = healy_at_the_ice_edge_coupled(&hull, &ship, &field, coupling);
    if (st != IHI_OK) {
        fprintf(stderr, "%s: setup failed: %s\n", what, ihi_status_name(st));
        return 1;
    }
    ihi_run_def rd;
    ihi_run_def_init(&rd, turning ? IHI_MANOEUVRE_TURNING : IHI_MANOEUVRE_STRAIGHT);
    rd.dt = 0.01;
    rd.max_time = duration;
    rd.heading_change = 1e9; /* keep turning for the whole hour */
    rd.ice = field;
    double tenths[11] = {0};
    probe pr = {0.0, cpu_now(), tenths, 0, 10, duration, 0.0, 0.0, 0.0, 1};
    rd.observer = observe;
    rd.user_data = &pr;
    ihi_run_result r = {.struct_size = sizeof r};
    double t0 = cpu_now();
    pr.wall_last = t0;
    st = ihi_ship_run(ship, &rd, &r);
    double wall = cpu_now() - t0;
    if (st != IHI_OK) {
        fprintf(stderr, "%s: %s\n", what, ihi_ship_last_error(ship));
        return 1;
    }
    if (pr.tenth < 10)
        tenths[pr.tenth] = cpu_now() - pr.wall_last;
    ihi_ice_field_stats s = {.struct_size = sizeof s};
    ihi_ice_field_get_stats(field, &s);
    out->wall = wall;
    out->rtf = duration / wall;
    out->ratio = tenths[0] > 0.0 ? tenths[9] / tenths[0] : 0.0;
    out->km = pr.dist / 1000.0;
    out->bytes = (double)s.bytes;
    out->steps = r.steps;
    /* evaluations of every panel per step: RK4's stages 2-4, the commit and the settle at the
     * accepted state (whose forces are stage 1's of the next step), and with stage commits the
     * commits at t + dt/2 and t + dt */
    const double evals = coupling == IHI_ICE_COUPLING_STAGE_COMMITS ? 7.0 : 5.0;
    out->panels = (double)r.steps * evals * ihi_hull_waterline_count(hull);
    printf("%s: %.0f s simulated in %.2f s of CPU: real-time factor %.0f; mean speed %.2f m/s "
           "(%.2f kn); %.2f km of channel, %d breaks, channel memory %.0f KiB (%.0f KiB/km); "
           "first/last tenth %.3f/%.3f s (ratio %.3f)\n",
           what, duration, wall, out->rtf, r.mean_speed, r.mean_speed / 0.514444, out->km,
           (int)s.breaks, out->bytes / 1024.0, out->bytes / 1024.0 / (out->km > 0 ? out->km : 1),
           tenths[0], tenths[9], out->ratio);
    ihi_ice_field_destroy(field);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return 0;
}

/* Best of `repeats` runs (the least disturbed by other work on the machine);
 * every run's real-time factor is printed. */
static int best_of(const char *what, int turning, int coupling, double duration, int repeats,
                   result *best)
{
    double rtf[16];
    for (int k = 0; k < repeats; k++) {
        result r;
        if (run(what, turning, coupling, duration, &r))
            return 1;
        rtf[k] = r.rtf;
        if (k == 0 || r.wall < best->wall)
            *best = r;
    }
    printf("%s: best of %d runs, real-time factors", what, repeats);
    for (int k = 0; k < repeats; k++)
        printf(" %.0f", rtf[k]);
    printf("\n");
    return 0;
}

int main(int argc, char **argv)
{
    double duration = argc > 1 ? atof(argv[1]) : 3600.0;
    int repeats = argc > 2 ? atoi(argv[2]) : 3;
    if (!(duration > 0.0) || repeats < 1 || repeats > 16)
        return 2;
    result a, b, c;
    printf("USCGC Healy preset, 1.0 m level ice (sigma_f 500 kPa, sigma_c 1.28 MPa), full power, "
           "RK4, dt 0.01 s, the default ice coupling (stage commits)\n");
    const int32_t S = IHI_ICE_COUPLING_STAGE_COMMITS;
    if (best_of("straight", 0, S, duration, repeats, &a) ||
        best_of("turning 35 deg", 1, S, duration, repeats, &b) ||
        best_of("straight, ice coupling linear (the option)", 0, IHI_ICE_COUPLING_LINEAR,
                duration, repeats, &c))
        return 1;
    double rss = peak_rss_mib();
    double km = a.km + b.km;
    /* per evaluation of a panel, cached or not (7 a step with stage commits) */
    double ns = 1e9 * (a.wall + b.wall) / (a.panels + b.panels);
    printf("ns per panel evaluation (7 a step: 3 RK stages, 3 commits, the settle; open-water "
           "panels cached): "
           "%.2f; peak RSS %.1f MiB\n",
           ns, rss);
    printf("{\"rtf_straight\":%.0f,\"rtf_turning\":%.0f,\"cost_ratio_straight\":%.3f,"
           "\"cost_ratio_turning\":%.3f,\"ns_per_node\":%.2f,\"peak_rss_mib\":%.1f,"
           "\"channel_km\":%.3f,\"bytes_per_channel_km\":%.0f,\"rtf_straight_linear\":%.0f}\n",
           a.rtf, b.rtf, a.ratio, b.ratio, ns, rss, km, (a.bytes + b.bytes) / (km > 0 ? km : 1),
           c.rtf);
    return 0;
}
