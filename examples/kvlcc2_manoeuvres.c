/* kvlcc2_manoeuvres: the MMG-standard benchmark. The KVLCC2 L7 model at
 * U0 = 1.179 m/s with the propeller revolutions solved for self-propulsion,
 * rudder rate 15.8 deg/s, RK4 at dt = 0.01 s: 35 deg turning to starboard and
 * to port, 10/10 and 20/20 zig-zag to starboard. The last stdout line is one
 * JSON object (docs/validation.md compares it with published results). */
#include <math.h>
#include <stdio.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG
#define U0 1.179

static ihi_ship *make_ship(ihi_hull *hull, double n)
{
    ihi_ship_def sd;
    ihi_preset_ship_def("kvlcc2_l7", hull, &sd);
    sd.initial.u = U0;
    sd.initial.rps = n;
    ihi_ship *ship = NULL;
    if (ihi_ship_create(&sd, &ship) != IHI_OK)
        return NULL;
    return ship;
}

static int run(ihi_hull *hull, double n, int kind, double delta, double psi, ihi_run_result *res)
{
    ihi_ship *ship = make_ship(hull, n);
    if (!ship)
        return 1;
    ihi_run_def rd;
    ihi_run_def_init(&rd, kind);
    rd.dt = 0.01;
    rd.max_time = 600.0;
    rd.rudder_angle = delta;
    if (kind == IHI_MANOEUVRE_ZIGZAG)
        rd.heading_change = psi;
    res->struct_size = sizeof *res;
    int32_t st = ihi_ship_run(ship, &rd, res);
    if (st != IHI_OK)
        fprintf(stderr, "run failed: %s: %s\n", ihi_status_name(st), ihi_ship_last_error(ship));
    ihi_ship_destroy(ship);
    return st != IHI_OK;
}

int main(void)
{
    ihi_hull_def hd;
    ihi_preset_hull_def("kvlcc2_l7", &hd);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    ihi_ship *probe = make_ship(hull, 10.0);
    double n = 0.0;
    if (!probe || ihi_ship_self_propulsion_rps(probe, U0, &n) != IHI_OK)
        return 1;
    ihi_ship_destroy(probe);
    printf("KVLCC2 L7 (L_pp %.2f m), U0 %.3f m/s, self-propulsion n = %.3f rps\n", p.lpp, U0, n);

    ihi_run_result ts, tp, z10, z20;
    if (run(hull, n, IHI_MANOEUVRE_TURNING, 35.0 * DEG, 0, &ts) ||
        run(hull, n, IHI_MANOEUVRE_TURNING, -35.0 * DEG, 0, &tp) ||
        run(hull, n, IHI_MANOEUVRE_ZIGZAG, 10.0 * DEG, 10.0 * DEG, &z10) ||
        run(hull, n, IHI_MANOEUVRE_ZIGZAG, 20.0 * DEG, 20.0 * DEG, &z20))
        return 1;
    double L = p.lpp;
    printf("35 deg turn to starboard: advance %.2f L, transfer %.2f L, tactical %.2f L, steady "
           "diameter %.2f L, steady speed %.3f m/s\n",
           ts.advance / L, ts.transfer / L, ts.tactical_diameter / L, ts.steady_diameter / L,
           ts.steady_speed);
    printf("35 deg turn to port:      advance %.2f L, transfer %.2f L, tactical %.2f L, steady "
           "diameter %.2f L\n",
           tp.advance / L, tp.transfer / L, tp.tactical_diameter / L, tp.steady_diameter / L);
    printf("10/10 zig-zag: overshoots %.2f / %.2f deg, first reversal after %.1f s\n",
           z10.overshoot1 / DEG, z10.overshoot2 / DEG, z10.time_to_first_execute);
    printf("20/20 zig-zag: overshoots %.2f / %.2f deg, first reversal after %.1f s\n",
           z20.overshoot1 / DEG, z20.overshoot2 / DEG, z20.time_to_first_execute);
    printf("{\"n_rps\":%.4f,\"advance_L_stbd\":%.4f,\"tactical_L_stbd\":%.4f,\"advance_L_port\":%.4f,"
           "\"tactical_L_port\":%.4f,\"zz10_overshoot1_deg\":%.3f,\"zz10_overshoot2_deg\":%.3f,"
           "\"zz20_overshoot1_deg\":%.3f,\"zz20_overshoot2_deg\":%.3f}\n",
           n, ts.advance / L, ts.tactical_diameter / L, tp.advance / L, tp.tactical_diameter / L,
           z10.overshoot1 / DEG, z10.overshoot2 / DEG, z20.overshoot1 / DEG, z20.overshoot2 / DEG);
    ihi_hull_destroy(hull);
    return 0;
}
