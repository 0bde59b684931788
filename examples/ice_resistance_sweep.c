/* ice_resistance_sweep: straight captive runs of the S.A. Agulhas II hull
 * (public particulars and bow angles) at 1, 2, 3 m/s in 0.3, 0.6 and 1.0 m
 * level ice (sigma_f 500 kPa, sigma_c 1.28 MPa, E 5 GPa, nu 0.3, mu 0.15,
 * rho_i 900, rho_w 1025), the mean ice resistance of the geometric model
 * next to Lindqvist (1989) and Riska (1997). Last stdout line: JSON.
 *   usage: ice_resistance_sweep [cusp_length_coefficient]   (default: the library's, 0.375)
 * One seed per case: examples/validate_ice gives the spread over seeds for every preset. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

static ihi_hull *agulhas(void)
{
    ihi_hull_def d;
    ihi_hull_def_init(&d);
    d.lpp = 121.6;
    d.beam = 22.0;
    d.draft_fore = d.draft_aft = 7.15;
    d.displacement_volume = 12500e3 / 1025.0;
    d.bow.stem_angle = 20.0 * DEG;
    d.bow.entrance_angle = 33.0 * DEG;
    d.bow.parallel_midbody_length = 61.0;
    d.bow.stern_length = 121.6 - 61.0 - 32.5;
    d.node_spacing = 0.5;
    ihi_hull *h = NULL;
    return ihi_hull_create(&d, &h) == IHI_OK ? h : NULL;
}

int main(int argc, char **argv)
{
    double cl = argc > 1 ? atof(argv[1]) : 0.0;
    ihi_hull *hull = agulhas();
    if (!hull)
        return 1;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    const double hs[3] = {0.3, 0.6, 1.0}, vs[3] = {1.0, 2.0, 3.0};
    double res[9][5];
    ihi_ice_field_def defaults;
    ihi_ice_field_def_init(&defaults);
    printf("S.A. Agulhas II, straight captive runs in level ice (mean over the steady window), "
           "C_l = %.3f\n", cl > 0.0 ? cl : defaults.params.cusp_length_coefficient);
    printf("| h m | V m/s | IHI kN (breaking / buoyancy / clearing) | Lindqvist kN | Riska kN |\n");
    printf("|---|---|---|---|---|\n");
    int k = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++, k++) {
            ihi_ice_field_def fd;
            ihi_ice_field_def_init(&fd);
            fd.thickness = hs[i];
            fd.flexural_strength = 500e3;
            fd.crushing_strength = 1.28e6;
            fd.youngs_modulus = 5e9;
            fd.poisson_ratio = 0.3;
            fd.friction = 0.15;
            fd.extent = IHI_ICE_HALF_PLANE; /* ice from x0 = 0 northwards */
            fd.edge_x = 0.0, fd.edge_nx = 1.0, fd.edge_ny = 0.0;
            fd.seed = 1;
            if (cl > 0.0)
                fd.params.cusp_length_coefficient = cl;
            ihi_ice_field *field = NULL;
            if (ihi_ice_field_create(&fd, &field) != IHI_OK)
                return 1;
            ihi_captive_def cd;
            ihi_captive_def_init(&cd, IHI_CAPTIVE_STRAIGHT);
            cd.speed = vs[j];
            cd.x0 = -p.x_fwd - 1.0; /* the stem 1 m short of the ice edge */
            double run = 2.5 * p.lpp;
            cd.duration = run / vs[j];
            cd.window_start = (p.lpp + 10.0) / vs[j]; /* whole hull in the channel */
            cd.dt = 0.02;
            ihi_captive_result r = {.struct_size = sizeof r};
            int32_t st = ihi_captive_run(hull, field, &cd, &r);
            if (st != IHI_OK) {
                fprintf(stderr, "captive run failed: %s (%s)\n", ihi_status_name(st),
                        ihi_ice_field_last_error(field));
                return 1;
            }
            ihi_ice_resistance lq = {.struct_size = sizeof lq}, rk = {.struct_size = sizeof rk};
            ihi_lindqvist_resistance(p.lwl, p.beam, p.draft_mean, 20.0 * DEG, 33.0 * DEG, hs[i],
                                     500e3, 5e9, 0.3, 0.15, 900.0, 1025.0, vs[j], &lq);
            ihi_riska_resistance(p.lwl, p.beam, p.draft_mean, p.parallel_midbody_length,
                                 p.bow_length, 20.0 * DEG, hs[i], vs[j], &rk);
            res[k][0] = hs[i], res[k][1] = vs[j], res[k][2] = -r.mean[0] / 1e3;
            res[k][3] = lq.total / 1e3, res[k][4] = rk.total / 1e3;
            printf("| %.1f | %.0f | %.0f (%.0f / %.0f / %.0f) | %.0f | %.0f |\n", hs[i], vs[j],
                   res[k][2], -r.mean_breaking[0] / 1e3, -r.mean_buoyancy[0] / 1e3,
                   -r.mean_clearing[0] / 1e3, res[k][3], res[k][4]);
            fflush(stdout);
            ihi_ice_field_destroy(field);
        }
    printf("{\"cases\":[");
    for (k = 0; k < 9; k++)
        printf("%s{\"h\":%.1f,\"v\":%.1f,\"ihi_kN\":%.1f,\"lindqvist_kN\":%.1f,\"riska_kN\":%.1f}",
               k ? "," : "", res[k][0], res[k][1], res[k][2], res[k][3], res[k][4]);
    printf("]}\n");
    ihi_hull_destroy(hull);
    return 0;
}
