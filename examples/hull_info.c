/* hull_info: build the S.A. Agulhas II hull from its public particulars and
 * a parametric icebreaker bow, print its derived particulars, and write its
 * waterline panels as CSV.   usage: hull_info [waterline.csv] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

int main(int argc, char **argv)
{
    const char *csv = argc > 1 ? argv[1] : "hull_waterline.csv";
    ihi_hull_def d;
    ihi_hull_def_init(&d);
    d.lpp = 121.6; /* L_wl ~121.6 m; taken as L_pp here */
    d.beam = 22.0;
    d.draft_fore = d.draft_aft = 7.15;
    d.displacement_volume = 12500e3 / 1025.0; /* 12,500 t */
    d.bow.stem_angle = 20.0 * DEG;
    d.bow.entrance_angle = 33.0 * DEG;
    d.bow.parallel_midbody_length = 61.0;
    d.bow.stern_length = 121.6 - 61.0 - 32.5; /* bow length 32.5 m */
    d.node_spacing = 0.5;
    char msg[256];
    int32_t st = ihi_hull_def_check(&d, msg, sizeof msg);
    if (st != IHI_OK) {
        fprintf(stderr, "hull rejected: %s (%s)\n", msg, ihi_status_name(st));
        return 1;
    }
    ihi_hull *h = NULL;
    if (ihi_hull_create(&d, &h) != IHI_OK)
        return 1;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(h, &p);
    printf("libihi %s: S.A. Agulhas II (parametric bow)\n", ihi_version_string());
    printf("  L_pp %.1f m, B %.1f m, T %.2f m, C_b %.3f, C_M %.3f%s, C_WP %.3f%s\n", p.lpp, p.beam,
           p.draft_mean, p.cb, p.cm, p.cm_estimated ? " (est.)" : "", p.cwp,
           p.cwp_estimated ? " (est.)" : "");
    printf("  mass %.0f t, I_zz %.3g kg m^2, wetted surface %.0f m^2%s\n", p.mass / 1000.0, p.izz,
           p.wetted_surface, p.wetted_surface_estimated ? " (Holtrop estimate)" : "");
    printf("  bow %.1f m, parallel midbody %.1f m, stern %.1f m, waterplane %.0f m^2\n",
           p.bow_length, p.parallel_midbody_length, p.stern_length, p.waterline_area);
    printf("  waterline: %d panels of <= %.2f m; CSV in %s\n", (int)p.node_count, p.node_spacing,
           csv);

    int32_t n = ihi_hull_waterline_count(h);
    ihi_waterline_node *w = malloc((size_t)n * sizeof *w);
    int32_t cnt = 0;
    FILE *f = fopen(csv, "w");
    if (w && f && ihi_hull_get_waterline(h, w, n, &cnt) == IHI_OK) {
        fprintf(f, "x_m,y_m,nx,ny,length_m,slope_deg\n");
        for (int32_t i = 0; i < cnt; i++)
            fprintf(f, "%.6f,%.6f,%.6f,%.6f,%.6f,%.3f\n", w[i].x, w[i].y, w[i].nx, w[i].ny,
                    w[i].length, w[i].slope / DEG);
    }
    if (f)
        fclose(f);
    free(w);
    printf("{\"node_count\":%d,\"mass_t\":%.1f,\"wetted_surface_m2\":%.1f,\"bow_length_m\":%.2f}\n",
           (int)n, p.mass / 1000.0, p.wetted_surface, p.bow_length);
    ihi_hull_destroy(h);
    return 0;
}
