/* free_run_zigzag: a 20/20 zig-zag of the full-scale KVLCC2 at 15.5 kn,
 * free running with constant revolutions. Prints the metrics and writes the
 * time series as CSV (plot it with examples/plot_run.py).
 *   usage: free_run_zigzag [out.csv] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

int main(int argc, char **argv)
{
    const char *csv = argc > 1 ? argv[1] : "free_run_zigzag.csv";
    ihi_hull_def hd;
    ihi_preset_hull_def("kvlcc2", &hd);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_ship_def sd;
    ihi_preset_ship_def("kvlcc2", hull, &sd);
    sd.initial.u = 15.5 * 1852.0 / 3600.0;
    ihi_ship *ship = NULL;
    if (ihi_ship_create(&sd, &ship) != IHI_OK)
        return 1;
    double n;
    if (ihi_ship_self_propulsion_rps(ship, sd.initial.u, &n) != IHI_OK)
        return 1;
    ihi_state st;
    ihi_ship_get_state(ship, &st);
    st.rps = n;
    ihi_ship_set_state(ship, &st);
    ihi_ship_set_propulsion(ship, IHI_PROPULSION_RPS, n);

    enum { CAP = 4000 };
    ihi_state *buf = malloc(CAP * sizeof *buf);
    ihi_run_def rd;
    ihi_run_def_init(&rd, IHI_MANOEUVRE_ZIGZAG); /* 20/20 by default */
    rd.dt = 0.05;
    rd.max_time = 1800.0;
    rd.approach_time = 10.0;
    rd.buffer = buf;
    rd.capacity = CAP;
    rd.stride = 10; /* a sample every 0.5 s */
    ihi_run_result r = {.struct_size = sizeof r};
    int32_t status = ihi_ship_run(ship, &rd, &r);
    if (status != IHI_OK) {
        fprintf(stderr, "run failed: %s\n", ihi_ship_last_error(ship));
        return 1;
    }
    printf("KVLCC2 full scale, 20/20 zig-zag at 15.5 kn, n = %.3f rps\n", n);
    printf("  first overshoot %.2f deg after %.1f s, second %.2f deg\n", r.overshoot1 / DEG,
           r.overshoot_time1, r.overshoot2 / DEG);
    printf("  first rudder reversal %.1f s after the execute, mean speed %.2f m/s\n",
           r.time_to_first_execute, r.mean_speed);
    FILE *f = fopen(csv, "w");
    if (!f)
        return 1;
    fprintf(f, "t_s,x0_m,y0_m,psi_deg,u_mps,v_mps,r_degps,rudder_deg,rps\n");
    for (int32_t i = 0; i < r.samples; i++)
        fprintf(f, "%.3f,%.4f,%.4f,%.5f,%.5f,%.5f,%.6f,%.4f,%.4f\n", buf[i].t, buf[i].x0,
                buf[i].y0, buf[i].psi / DEG, buf[i].u, buf[i].v, buf[i].r / DEG,
                buf[i].rudder / DEG, buf[i].rps);
    fclose(f);
    printf("  %d samples written to %s%s\n", (int)r.samples, csv,
           r.samples_dropped ? " (buffer full: some dropped)" : "");
    printf("{\"overshoot1_deg\":%.3f,\"overshoot2_deg\":%.3f,\"time_to_first_execute_s\":%.2f,"
           "\"mean_speed_mps\":%.4f}\n",
           r.overshoot1 / DEG, r.overshoot2 / DEG, r.time_to_first_execute, r.mean_speed);
    free(buf);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return 0;
}
