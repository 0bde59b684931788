/* contact_by_slope: where on the hull the ice is in contact, by hull slope,
 * using the per-panel detail of ihi_ice_field_query (ihi_ice_node). The
 * Agulhas II hull in a straight run; the averages are taken once the whole
 * hull is in the channel.   usage: contact_by_slope [h_m] [V_mps] [cusp_length_coefficient] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ihi/ihi.h"

#define DEG IHI_DEG

int main(int argc, char **argv)
{
    double h = argc > 1 ? atof(argv[1]) : 0.6, V = argc > 2 ? atof(argv[2]) : 3.0;
    double cl = argc > 3 ? atof(argv[3]) : 0.0;
    ihi_hull_def d;
    ihi_hull_def_init(&d);
    d.lpp = 121.6, d.beam = 22.0, d.draft_fore = d.draft_aft = 7.15;
    d.displacement_volume = 12500e3 / 1025.0;
    d.bow.stem_angle = 20.0 * DEG, d.bow.entrance_angle = 33.0 * DEG;
    d.bow.parallel_midbody_length = 61.0, d.bow.stern_length = 121.6 - 61.0 - 32.5;
    d.node_spacing = 0.5;
    ihi_hull *hull = NULL;
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = h, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.15, fd.extent = IHI_ICE_HALF_PLANE;
    if (cl > 0.0)
        fd.params.cusp_length_coefficient = cl;
    ihi_ice_field *f = NULL;
    if (!(h > 0.0 && V > 0.0) || ihi_hull_create(&d, &hull) || ihi_ice_field_create(&fd, &f))
        return 1;
    int32_t n = ihi_hull_waterline_count(hull);
    ihi_waterline_node *w = malloc((size_t)n * sizeof *w);
    ihi_ice_node *nodes = malloc((size_t)n * sizeof *nodes);
    int32_t cnt;
    if (!w || !nodes || ihi_hull_get_waterline(hull, w, n, &cnt))
        return 1;
    double panels[8] = {0}, force[8] = {0}, dt = 0.02;
    long steps = 0, zones = 0, contact = 0;
    ihi_state s = {.x0 = -61.8, .u = V};
    for (long k = 0; k < (long)(300.0 / V / dt); k++) {
        ihi_ice_forces fr = {.struct_size = sizeof fr};
        if (ihi_ice_field_commit(f, hull, &s, NULL) || /* at the pose, then the forces there */
            ihi_ice_field_query(f, hull, &s, &fr, nodes, n))
            return 1;
        if (s.x0 > 70.0) { /* the whole hull in the channel */
            steps++, zones += fr.zones, contact += fr.contact_nodes;
            for (int32_t i = 0; i < n; i++)
                if (nodes[i].contact) {
                    int b = (int)(w[i].slope / DEG / 12.0);
                    b = b > 7 ? 7 : b;
                    panels[b] += 1.0, force[b] += nodes[i].crushing;
                }
        }
        s.x0 += V * dt, s.t += dt;
    }
    printf("h %.2f m, V %.2f m/s: mean %.1f zones, %.1f panels in contact\n", h, V,
           (double)zones / steps, (double)contact / steps);
    printf("| hull slope deg | panels in contact | crushing force kN |\n|---|---|---|\n");
    for (int b = 0; b < 8; b++)
        printf("| %d-%d | %.2f | %.0f |\n", 12 * b, 12 * b + 12, panels[b] / steps,
               force[b] / steps / 1e3);
    printf("{\"steep_panels\":%.2f,\"steep_crushing_kN\":%.0f,\"panels\":%.2f}\n",
           (panels[6] + panels[7]) / steps, (force[6] + force[7]) / steps / 1e3,
           (double)contact / steps);
    free(w), free(nodes);
    ihi_ice_field_destroy(f);
    ihi_hull_destroy(hull);
    return 0;
}
