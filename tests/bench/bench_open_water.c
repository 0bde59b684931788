/* bench_open_water: wall time to simulate one hour of the full-scale KVLCC2
 * at dt = 0.05 s with RK4 (a continuous 20/20 zig-zag, so that every force
 * term is active), and the real-time factor. A variant with Holtrop
 * resistance and a B-series propeller (heavier per evaluation) is also
 * timed. Prints figures; never fails on a slow machine. Last line: JSON. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <time.h>

#include "ihi/ihi.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double hour(ihi_hull *hull, int heavy, int *steps)
{
    ihi_ship_def sd;
    ihi_preset_ship_def("kvlcc2", hull, &sd);
    sd.initial.u = 15.5 * 1852.0 / 3600.0;
    sd.initial.rps = 1.75;
    if (heavy) {
        sd.resistance.model = IHI_RESISTANCE_HOLTROP_1984;
        sd.propeller.model = IHI_PROPELLER_BSERIES;
        sd.propeller.reynolds_correction = 1;
    }
    ihi_ship *ship = NULL;
    if (ihi_ship_create(&sd, &ship) != IHI_OK)
        return -1.0;
    ihi_run_def rd;
    ihi_run_def_init(&rd, IHI_MANOEUVRE_ZIGZAG);
    rd.dt = 0.05;
    rd.max_time = 3600.0;
    rd.executes = 1000000;
    ihi_run_result r = {.struct_size = sizeof r};
    double t0 = now();
    int32_t st = ihi_ship_run(ship, &rd, &r);
    double wall = now() - t0;
    *steps = r.steps;
    ihi_ship_destroy(ship);
    return st == IHI_OK ? wall : -1.0;
}

int main(void)
{
    ihi_hull_def hd;
    ihi_preset_hull_def("kvlcc2", &hd);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    int steps_mmg = 0, steps_heavy = 0;
    double best_mmg = 1e30, best_heavy = 1e30;
    for (int rep = 0; rep < 3; rep++) { /* best of three */
        double a = hour(hull, 0, &steps_mmg), b = hour(hull, 1, &steps_heavy);
        if (a < 0 || b < 0)
            return 1;
        best_mmg = a < best_mmg ? a : best_mmg;
        best_heavy = b < best_heavy ? b : best_heavy;
    }
    printf("KVLCC2 full scale, 1 h simulated, dt 0.05 s, RK4, continuous 20/20 zig-zag\n");
    printf("  MMG model:               %d steps, %.4f s wall, real-time factor %.0f, %.2f us/step\n",
           steps_mmg, best_mmg, 3600.0 / best_mmg, 1e6 * best_mmg / steps_mmg);
    printf("  Holtrop 1984 + B-series: %d steps, %.4f s wall, real-time factor %.0f, %.2f us/step\n",
           steps_heavy, best_heavy, 3600.0 / best_heavy, 1e6 * best_heavy / steps_heavy);
    printf("{\"wall_s_mmg\":%.5f,\"rtf_mmg\":%.0f,\"wall_s_holtrop_bseries\":%.5f,"
           "\"rtf_holtrop_bseries\":%.0f}\n",
           best_mmg, 3600.0 / best_mmg, best_heavy, 3600.0 / best_heavy);
    ihi_hull_destroy(hull);
    return 0;
}
