/* turning_in_ice: a 35 deg turning circle of the USCGC Healy preset at full
 * power in 1.0 m level ice all round (sigma_f 500 kPa, sigma_c 1.28 MPa, mu 0.1),
 * free running from a short pre-broken dock. Prints the IMO metrics, writes the track and the channel edges
 * after the full turn (plot: examples/plot_channel.py). Last line: JSON.
 *   usage: turning_in_ice [track.csv] [channel.csv] [seed] [cell_m] [panel_m] [h_m] [coupling]
 *          [dt_s]
 *   (seed of the cusp draws, default 1; the channel cell and the panel length, default the
 *   library's: give them to check the convergence of the metrics; 0 keeps the default; the
 *   ice thickness, default 1.0 m; the ice coupling, "stage_commits" (the library's default),
 *   "stages" (0.6's) or "linear", whose agreement docs/validation.md shows; the step, default
 *   0.02 s, 0 keeps it)
 * A result in ice is one draw of the random breaking: run several seeds for its spread. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG
#define CAP 20000

int main(int argc, char **argv)
{
    const char *ctrack = argc > 1 ? argv[1] : "turning_ice_track.csv";
    const char *cedge = argc > 2 ? argv[2] : "turning_ice_channel.csv";
    ihi_hull_def hd;
    ihi_preset_hull_def("healy", &hd);
    if (argc > 5)
        hd.node_spacing = atof(argv[5]);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    ihi_ship_def sd;
    ihi_preset_ship_def("healy", hull, &sd);
    sd.initial.u = 4.0;
    if (argc > 7) {
        static const struct {
            const char *name;
            int32_t value;
        } couplings[3] = {{"stage_commits", IHI_ICE_COUPLING_STAGE_COMMITS},
                          {"stages", IHI_ICE_COUPLING_STAGES},
                          {"linear", IHI_ICE_COUPLING_LINEAR}};
        int k = 0;
        while (k < 3 && strcmp(argv[7], couplings[k].name) != 0)
            k++;
        if (k == 3) {
            fprintf(stderr, "coupling must be stage_commits, stages or linear, not %s\n", argv[7]);
            return 2;
        }
        sd.ice_coupling = couplings[k].value;
    }
    double dt = argc > 8 && atof(argv[8]) != 0.0 ? atof(argv[8]) : 0.02;
    if (!(dt >= 0.001) || !(dt <= 0.5)) {
        fprintf(stderr, "dt_s must lie in 0.001-0.5 s (0: 0.02 s)\n");
        return 2;
    }
    ihi_ship *ship = NULL;
    double P;
    if (ihi_ship_create(&sd, &ship) != IHI_OK || ihi_preset_power("healy", &P) != IHI_OK)
        return 1;
    ihi_ship_set_propulsion(ship, IHI_PROPULSION_POWER, P);
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = argc > 6 ? atof(argv[6]) : 1.0;
    fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.1, fd.seed = argc > 3 ? strtoull(argv[3], NULL, 10) : 1;
    fd.cell_size = argc > 4 ? atof(argv[4]) : 0.0;
    /* ice all round, the ship starting in a short pre-broken dock that holds its hull */
    double dock_x[2] = {-p.lpp, p.x_fwd - 1.0}, dock_y[2] = {0.0, 0.0};
    fd.channel_x = dock_x, fd.channel_y = dock_y, fd.channel_points = 2;
    fd.channel_width = p.beam + 2.0;
    ihi_ice_field *field = NULL;
    if (ihi_ice_field_create(&fd, &field) != IHI_OK)
        return 1;
    ihi_state *buf = malloc(CAP * sizeof *buf);
    if (!buf)
        return 1;
    ihi_run_def rd;
    ihi_run_def_init(&rd, IHI_MANOEUVRE_TURNING);
    rd.dt = dt, rd.max_time = 3000.0;
    rd.approach_time = 60.0;              /* straight into the ice first */
    rd.heading_change = 2.0 * 3.14159265358979 + 20.0 * DEG; /* a full turn and a little */
    rd.ice = field;
    rd.buffer = buf, rd.capacity = CAP, rd.stride = (int32_t)(0.5 / dt + 0.5); /* 0.5 s */
    ihi_run_result r = {.struct_size = sizeof r};
    if (ihi_ship_run(ship, &rd, &r) != IHI_OK) {
        fprintf(stderr, "run failed: %s\n", ihi_ship_last_error(ship));
        return 1;
    }
    double L = p.lpp;
    printf("USCGC Healy preset, 35 deg turn at full power in %.2f m level ice\n", fd.thickness);
    printf("  advance %.0f m (%.2f L), transfer %.0f m, tactical diameter %.0f m (%.2f L), time to "
           "180 deg %.0f s, speed at the end %.2f m/s\n",
           r.advance, r.advance / L, r.transfer, r.tactical_diameter, r.tactical_diameter / L,
           r.time_to_180, r.steady_speed);
    FILE *f = fopen(ctrack, "w");
    if (f) {
        fprintf(f, "t_s,x0_m,y0_m,psi_deg,u_mps,v_mps,r_degps,rudder_deg,rps\n");
        for (int32_t i = 0; i < r.samples; i++)
            fprintf(f, "%.2f,%.3f,%.3f,%.4f,%.4f,%.4f,%.5f,%.3f,%.4f\n", buf[i].t, buf[i].x0,
                    buf[i].y0, buf[i].psi / DEG, buf[i].u, buf[i].v, buf[i].r / DEG,
                    buf[i].rudder / DEG, buf[i].rps);
        fclose(f);
    }
    double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
    for (int32_t i = 0; i < r.samples; i++) {
        x0 = buf[i].x0 < x0 ? buf[i].x0 : x0, x1 = buf[i].x0 > x1 ? buf[i].x0 : x1;
        y0 = buf[i].y0 < y0 ? buf[i].y0 : y0, y1 = buf[i].y0 > y1 ? buf[i].y0 : y1;
    }
    int32_t n = 0;
    ihi_ice_field_get_edges(field, x0 - 100, y0 - 100, x1 + 100, y1 + 100, NULL, 0, &n);
    double *xy = malloc((size_t)(n > 0 ? n : 1) * 4 * sizeof(double));
    int32_t got = 0;
    if (xy && ihi_ice_field_get_edges(field, x0 - 100, y0 - 100, x1 + 100, y1 + 100, xy, n, &got) == IHI_OK) {
        FILE *e = fopen(cedge, "w");
        if (e) {
            fprintf(e, "x1_m,y1_m,x2_m,y2_m\n");
            for (int32_t i = 0; i < got; i++)
                fprintf(e, "%.3f,%.3f,%.3f,%.3f\n", xy[4 * i], xy[4 * i + 1], xy[4 * i + 2], xy[4 * i + 3]);
            fclose(e);
        }
    }
    ihi_ice_field_stats s = {.struct_size = sizeof s};
    ihi_ice_field_get_stats(field, &s);
    printf("  %d breaks; channel: %d edge segments in %s (memory %.0f KiB); track in %s\n",
           (int)s.breaks, (int)got, cedge, s.bytes / 1024.0, ctrack);
    printf("{\"advance_L\":%.3f,\"tactical_L\":%.3f,\"transfer_m\":%.1f,\"time_to_180_s\":%.1f,"
           "\"end_speed_mps\":%.3f,\"breaks\":%d,\"valid\":%d}\n",
           r.advance / L, r.tactical_diameter / L, r.transfer, r.time_to_180, r.steady_speed,
           (int)s.breaks, (int)r.valid);
    free(xy), free(buf);
    ihi_ice_field_destroy(field);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return 0;
}
