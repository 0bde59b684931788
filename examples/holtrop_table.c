/* holtrop_table: the Holtrop & Mennen (1982) worked example, every component
 * next to the published value (and the 1984 variant beside it). */
#include <math.h>
#include <stdio.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

int main(void)
{
    ihi_hull_def d;
    ihi_hull_def_init(&d);
    d.lpp = 200.0, d.lwl = 205.0, d.beam = 32.0, d.draft_fore = d.draft_aft = 10.0;
    d.displacement_volume = 37500.0, d.lcb = -0.75, d.cm = 0.98, d.cwp = 0.75;
    d.bulb_area = 20.0, d.bulb_centre_height = 4.0, d.transom_area = 16.0;
    d.wetted_surface = 7381.45, d.stern_coefficient = 10.0, d.half_entrance_angle = 12.08 * DEG;
    d.bow.stem_angle = 80.0 * DEG;
    ihi_hull *h = NULL;
    if (ihi_hull_create(&d, &h) != IHI_OK)
        return 1;
    ihi_resistance_def o = {0};
    o.appendage_area = 50.0, o.appendage_k2 = 1.5, o.kinematic_viscosity = 1.18831e-6;
    double V = 25.0 * 1852.0 / 3600.0;
    ihi_holtrop_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    if (ihi_holtrop_resistance(h, IHI_RESISTANCE_HOLTROP_1982, &o, NULL, V, &a) ||
        ihi_holtrop_resistance(h, IHI_RESISTANCE_HOLTROP_1984, &o, NULL, V, &b))
        return 1;
    struct {
        const char *name;
        double pub, v82, v84;
    } rows[] = {
        {"Fn", 0.2868, a.froude, b.froude},      {"L_R m", 81.385, a.lr, b.lr},
        {"c12", 0.5102, a.c12, b.c12},           {"c13", 1.03, a.c13, b.c13},
        {"C_F", 0.00139, a.cf, b.cf},            {"1+k1", 1.156, a.form_factor, b.form_factor},
        {"R_F N", 869630, a.rf, b.rf},           {"R_APP N", 8830, a.rapp, b.rapp},
        {"c7", 0.1561, a.c7, b.c7},              {"c1", 1.398, a.c1, b.c1},
        {"c3", 0.02119, a.c3, b.c3},             {"c2", 0.7595, a.c2, b.c2},
        {"c5", 0.9592, a.c5, b.c5},              {"m1", -2.1274, a.m1, b.m1},
        {"c15", -1.69385, a.c15, b.c15},         {"m2 (1982)", -0.17087, a.m2, b.m4},
        {"lambda", 0.6513, a.lambda, b.lambda},  {"R_W N", 557110, a.rw, b.rw},
        {"P_B", 0.6261, a.pb, b.pb},             {"Fn_i", 1.5084, a.fni, b.fni},
        {"R_B N", 49, a.rb, b.rb},               {"Fn_T", 5.433, a.fnt, b.fnt},
        {"R_TR N", 0, a.rtr, b.rtr},             {"c4", 0.04, a.c4, b.c4},
        {"C_A", 0.000352, a.ca, b.ca},           {"R_A N", 221980, a.ra, b.ra},
        {"R_total N", 1793000, a.total, b.total},
    };
    printf("Holtrop & Mennen 1982 worked example at 25 kn (V = %.4f m/s)\n", V);
    printf("| quantity | published | libihi 1982 | difference | libihi 1984 |\n|---|---|---|---|---|\n");
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        double diff = rows[i].pub != 0.0 ? 100.0 * (rows[i].v82 - rows[i].pub) / fabs(rows[i].pub) : 0.0;
        printf("| %s | %.6g | %.6g | %+.3f %% | %.6g |\n", rows[i].name, rows[i].pub, rows[i].v82,
               diff, rows[i].v84);
    }
    printf("{\"rf\":%.1f,\"rw\":%.1f,\"ra\":%.1f,\"total_1982\":%.1f,\"total_1984\":%.1f}\n", a.rf,
           a.rw, a.ra, a.total, b.total);
    ihi_hull_destroy(h);
    return 0;
}
