/* mackinaw_resistance: the seed's Figures 8-10 for the USCGC Mackinaw preset.
 * (a) straight captive runs at 0.39-2.51 m/s in 1 m ice of 650 kPa strength
 * (flexural), friction 0.05; (b) rotating-arm runs at radius 156 m in
 * 0.625 m ice. Ice resistance (and yaw moment) next to Lindqvist. Last line: JSON.
 *   usage: mackinaw_resistance
 *          mackinaw_resistance study [seeds]
 * The study takes the seed's condition at 1.75 and 2.51 m/s as validate_ice runs it (straight
 * captive runs over 2.5 L of fresh ice, seeds 1..n, default 6) and takes it apart: the mean
 * ice resistance and its breaking part with the dynamic bending factor, the pressure-area law
 * and the edge moment each switched off, both of the first two off, the law on each zone's own
 * area, the channel cell halved and quartered; at 2.51 m/s the step halved three times; and the
 * horizontal crushing force by hull slope, with what the stem zone does. Means over the seeds
 * with their 95 % half-widths; last line: JSON. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ihi/ihi.h"
#include "mean_speed.h"

#define DEG IHI_DEG

static int captive(ihi_hull *hull, int arm, double h, double V, ihi_captive_result *r)
{
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = h, fd.flexural_strength = 650e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.05, fd.seed = 1;
    if (!arm) /* straight: from the ice edge; the arm turns in ice everywhere from a dock */
        fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = 0.0;
    double dx[2] = {-p.lpp, p.lpp}, dy[2] = {0.0, 0.0};
    if (arm)
        fd.channel_x = dx, fd.channel_y = dy, fd.channel_points = 2, fd.channel_width = p.beam + 2.0;
    ihi_ice_field *f = NULL;
    if (ihi_ice_field_create(&fd, &f) != IHI_OK)
        return 1;
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, arm ? IHI_CAPTIVE_ROTATING_ARM : IHI_CAPTIVE_STRAIGHT);
    cd.speed = V;
    cd.dt = 0.02;
    if (arm) {
        cd.radius = 156.0;
        cd.duration = 0.75 * 2.0 * 3.14159265358979 * 156.0 / V; /* three quarters of the circle */
        cd.window_start = 0.25 * cd.duration;
    } else {
        cd.x0 = -p.x_fwd - 1.0;
        cd.duration = 3.0 * p.lpp / V;
        cd.window_start = (p.lpp + 10.0) / V;
    }
    r->struct_size = sizeof *r;
    int32_t st = ihi_captive_run(hull, f, &cd, r);
    ihi_ice_field_destroy(f);
    return st != IHI_OK;
}

/* ---- the study of the Fig. 8 condition ---- */

enum {
    V_DEFAULT,
    V_STATIC_BENDING,
    V_CONSTANT_PRESSURE,
    V_BOTH_OFF,
    V_NO_EDGE_MOMENT,
    V_ZONES_ALONE,
    V_HALF_CELL,
    V_QUARTER_CELL,
    NVAR
};
static const char *variant_name[NVAR] = {
    "default",        "static_bending", "constant_pressure", "static_and_constant",
    "no_edge_moment", "zones_alone",    "half_cell",         "quarter_cell"};

/* The seed's condition (1 m, 650 kPa, mu 0.05) beyond the edge x = 0, with one term switched
 * off or the cell refined as the variant says. */
static void fig8_field(int variant, uint64_t seed, ihi_ice_field_def *out)
{
    ihi_ice_field_def fd;
    level_ice_edge(&fd, 1.0, 650e3, 0.05, seed, 0.0);
    if (variant == V_STATIC_BENDING || variant == V_BOTH_OFF)
        fd.params.bending_speed_coefficient = 0.0;
    if (variant == V_CONSTANT_PRESSURE || variant == V_BOTH_OFF)
        fd.params.pressure_area_exponent = 0.0;
    if (variant == V_NO_EDGE_MOMENT)
        fd.params.crushing_eccentricity = 0.0;
    if (variant == V_ZONES_ALONE) /* the law on each zone's own area */
        fd.params.pressure_area_gap = 0.0;
    if (variant == V_HALF_CELL || variant == V_QUARTER_CELL) /* the grid: 0.25 m by default */
        fd.cell_size = variant == V_HALF_CELL ? 0.125 : 0.0625;
    *out = fd;
}

/* One seed of validate_ice's straight run in the seed's condition, as fig8_field makes it: the
 * mean total ice resistance and its breaking part, kN (> 0 against the motion). */
static int fig8_run(const ihi_hull *hull, const ihi_hull_particulars *p, double V, double dt,
                    int variant, uint64_t seed, double *total, double *breaking)
{
    ihi_ice_field_def fd;
    fig8_field(variant, seed, &fd);
    ihi_ice_field *f = NULL;
    if (ihi_ice_field_create(&fd, &f) != IHI_OK)
        return 1;
    ihi_captive_def cd;
    captive_window(p, V, 0.0, dt, &cd);
    ihi_captive_result r = {.struct_size = sizeof r};
    int32_t st = ihi_captive_run(hull, f, &cd, &r);
    if (st != IHI_OK)
        fprintf(stderr, "captive run: %s (%s)\n", ihi_status_name(st),
                ihi_ice_field_last_error(f));
    ihi_ice_field_destroy(f);
    *total = -r.mean[0] / 1e3, *breaking = -r.mean_breaking[0] / 1e3;
    return st != IHI_OK;
}

#define STUDY_SEEDS 64

/* Means over seeds 1..n and 95 % half-widths: m[0] +- m[1] total, m[2] +- m[3] breaking. */
static int fig8_stat(const ihi_hull *hull, const ihi_hull_particulars *p, double V, double dt,
                     int variant, int n, double m[4])
{
    double tot[STUDY_SEEDS], brk[STUDY_SEEDS];
    for (int k = 0; k < n; k++)
        if (fig8_run(hull, p, V, dt, variant, (uint64_t)k + 1, &tot[k], &brk[k]))
            return 1;
    mean_ci95(tot, n, &m[0], &m[1]);
    mean_ci95(brk, n, &m[2], &m[3]);
    return 0;
}

/* Where the breaking force acts: the same run stepped by hand (ihi_ice_field_commit, then
 * ihi_ice_field_query with the panels' detail, at each step's pose, as ihi_captive_run does), and
 * over the window, per band of hull slope, the mean horizontal crushing resistance of the panels,
 * F_cr sin(phi) n_x (friction left out), and the mean number of panels in contact; breaking is the
 * mean of the breaking part, the check that the loop is the captive run's. The stem zone of a step
 * (as loaded at the pose, queried before its commit) is the zone with the most panels sloped below
 * 45 deg: the fraction of the steps that have one; of those, the fraction in which one of its
 * panels is in contact through the whole thickness (d tan(phi) >= h, where a zone's vertical force
 * can grow only by its length), the mean of its F_V over its capacity P_f; and how often it fails,
 * per second. */
#define NSLOPE 5
static const double slope_deg[NSLOPE + 1] = {0.0, 45.0, 60.0, 70.0, 80.0, 90.01};

typedef struct slope_stats {
    double kN[NSLOPE], contacts[NSLOPE], breaking;
    double stem_present, stem_saturated, stem_fv_over_pf, stem_breaks_per_s;
} slope_stats;

static int fig8_slopes(const ihi_hull *hull, const ihi_hull_particulars *p, double V, int variant,
                       int n, slope_stats *o)
{
    int32_t np = ihi_hull_waterline_count(hull), got = 0;
    ihi_waterline_node *w = malloc((size_t)np * sizeof *w);
    ihi_ice_node *nd = malloc((size_t)np * sizeof *nd);
    int *band = malloc((size_t)np * sizeof *band);
    int rc = !w || !nd || !band || ihi_hull_get_waterline(hull, w, np, &got) != IHI_OK;
    for (int32_t i = 0; !rc && i < np; i++)
        for (band[i] = 0; band[i] < NSLOPE - 1 && w[i].slope / IHI_DEG >= slope_deg[band[i] + 1];)
            band[i]++;
    double sum[NSLOPE] = {0}, cnt[NSLOPE] = {0}, brk = 0.0, ratio = 0.0;
    long samples = 0, present = 0, saturated = 0, breaks = 0;
    ihi_captive_def cd; /* fig8_run's run */
    captive_window(p, V, 0.0, 0.02, &cd);
    const double dt = cd.dt, t0 = cd.window_start;
    for (int k = 0; !rc && k < n; k++) {
        ihi_ice_field_def fd;
        fig8_field(variant, (uint64_t)k + 1, &fd);
        const double h = fd.thickness;
        ihi_ice_field *f = NULL;
        if (ihi_ice_field_create(&fd, &f) != IHI_OK) {
            rc = 1;
            break;
        }
        /* the captive run's steps, as ihi_captive_run takes them: t_k = k dt for k = 0 ..
         * round(duration / dt), the stem 1 m short of the edge at t = 0 and the pose advanced
         * by dt V a step */
        const long steps = llround(cd.duration / dt);
        ihi_state s = {0};
        s.x0 = cd.x0, s.u = V;
        for (long j = 0; !rc && j <= steps; j++, s.x0 += dt * V) {
            s.t = (double)j * dt;
            const int in = s.t >= t0 - 1e-9;
            /* the stem zone as loaded at this pose, before its breaks are committed */
            ihi_ice_forces fp = {.struct_size = sizeof fp};
            rc = in && ihi_ice_field_query(f, hull, &s, &fp, nd, np) != IHI_OK;
            int stem = -1, most = 0;
            for (int32_t z = 0; in && !rc && z < fp.zones; z++) {
                int c = 0;
                for (int32_t i = 0; i < np; i++)
                    c += nd[i].zone == z && band[i] == 0;
                if (c > most)
                    most = c, stem = z;
            }
            if (stem >= 0) {
                double fv = 0.0, pf = 0.0;
                int full = 0, broken = 0;
                for (int32_t i = 0; i < np; i++)
                    if (nd[i].zone == stem) {
                        fv += nd[i].vertical, pf = nd[i].capacity, broken = nd[i].broken;
                        full |= nd[i].penetration * tan(w[i].slope) >= h;
                    }
                present++, saturated += full, breaks += broken;
                ratio += pf > 0.0 ? fv / pf : 0.0;
            }
            /* then the captive run's step: the commit, and the forces after it */
            ihi_ice_forces fo = {.struct_size = sizeof fo};
            ihi_ice_commit_result cr = {.struct_size = sizeof cr};
            rc = rc || ihi_ice_field_commit(f, hull, &s, &cr) != IHI_OK ||
                 ihi_ice_field_query(f, hull, &s, &fo, nd, np) != IHI_OK;
            if (rc || !in)
                continue;
            samples++;
            brk -= fo.breaking[0];
            for (int32_t i = 0; i < np; i++) {
                sum[band[i]] += nd[i].crushing * sin(w[i].slope) * w[i].nx;
                cnt[band[i]] += nd[i].contact;
            }
        }
        ihi_ice_field_destroy(f);
    }
    for (int b = 0; b < NSLOPE; b++) {
        o->kN[b] = samples ? sum[b] / samples / 1e3 : 0.0;
        o->contacts[b] = samples ? cnt[b] / samples : 0.0;
    }
    o->breaking = samples ? brk / samples / 1e3 : 0.0;
    o->stem_present = samples ? (double)present / samples : 0.0;
    o->stem_saturated = present ? (double)saturated / present : 0.0;
    o->stem_fv_over_pf = present ? ratio / present : 0.0;
    o->stem_breaks_per_s = samples ? breaks / (samples * dt) : 0.0;
    free(w), free(nd), free(band);
    return rc;
}

static int study(const ihi_hull *hull, int n)
{
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    static const double sv[2] = {1.75, 2.51}, sdt[4] = {0.02, 0.01, 0.005, 0.0025};
    double var[NVAR][2][4], step[4][4];
    printf("The seed's Mackinaw condition (1 m, 650 kPa, mu 0.05), %d seeds, dt 0.02 s: mean ice "
           "resistance (its breaking part), kN, +- the 95 %% half-widths\n", n);
    printf("| variant | 1.75 m/s | 2.51 m/s | ratio 2.51/1.75 (breaking) |\n|---|---|---|---|\n");
    for (int v = 0; v < NVAR; v++) {
        for (int k = 0; k < 2; k++)
            if (fig8_stat(hull, &p, sv[k], 0.02, v, n, var[v][k]))
                return 1;
        printf("| %s | %.0f +- %.0f (%.0f +- %.0f) | %.0f +- %.0f (%.0f +- %.0f) | %.2f |\n",
               variant_name[v], var[v][0][0], var[v][0][1], var[v][0][2], var[v][0][3],
               var[v][1][0], var[v][1][1], var[v][1][2], var[v][1][3],
               var[v][1][2] / var[v][0][2]);
        fflush(stdout);
    }
    printf("At 2.51 m/s, the step halved\n| dt s | total kN | breaking kN |\n|---|---|---|\n");
    for (int k = 0; k < 4; k++) {
        if (fig8_stat(hull, &p, sv[1], sdt[k], V_DEFAULT, n, step[k]))
            return 1;
        printf("| %.4f | %.0f +- %.0f | %.0f +- %.0f |\n", sdt[k], step[k][0], step[k][1],
               step[k][2], step[k][3]);
        fflush(stdout);
    }
    /* by slope, with the law and with a constant pressure */
    static const int sl_var[2] = {V_DEFAULT, V_CONSTANT_PRESSURE};
    slope_stats ss[2][2];
    for (int v = 0; v < 2; v++)
        for (int k = 0; k < 2; k++)
            if (fig8_slopes(hull, &p, sv[k], sl_var[v], n, &ss[v][k]))
                return 1;
    printf("By hull slope, dt 0.02 s: horizontal crushing resistance kN (panels in contact), "
           "means over the window and the seeds\n| slope deg | panels |");
    for (int v = 0; v < 2; v++)
        for (int k = 0; k < 2; k++)
            printf(" %s %.2f m/s |", variant_name[sl_var[v]], sv[k]);
    printf("\n|---|---|---|---|---|---|\n");
    int32_t np = ihi_hull_waterline_count(hull), got = 0, cnt[NSLOPE] = {0};
    ihi_waterline_node *w = malloc((size_t)np * sizeof *w);
    if (!w || ihi_hull_get_waterline(hull, w, np, &got) != IHI_OK) {
        free(w);
        return 1;
    }
    for (int32_t i = 0; i < np; i++) {
        int b = 0;
        while (b < NSLOPE - 1 && w[i].slope / IHI_DEG >= slope_deg[b + 1])
            b++;
        cnt[b]++;
    }
    free(w);
    for (int b = 0; b < NSLOPE; b++) {
        printf("| %.0f-%.0f | %d |", slope_deg[b], fmin(slope_deg[b + 1], 90.0), cnt[b]);
        for (int v = 0; v < 2; v++)
            for (int k = 0; k < 2; k++)
                printf(" %.0f (%.1f) |", ss[v][k].kN[b], ss[v][k].contacts[b]);
        printf("\n");
    }
    printf("| breaking part | |");
    for (int v = 0; v < 2; v++)
        for (int k = 0; k < 2; k++)
            printf(" %.0f |", ss[v][k].breaking);
    printf("\n");
    printf("| stem zone: present / in full-thickness contact / F_V over P_f / fails per s / "
           "advance in contact per failure, m | |");
    for (int v = 0; v < 2; v++)
        for (int k = 0; k < 2; k++)
            printf(" %.2f / %.2f / %.2f / %.2f / %.1f |", ss[v][k].stem_present,
                   ss[v][k].stem_saturated, ss[v][k].stem_fv_over_pf, ss[v][k].stem_breaks_per_s,
                   ss[v][k].stem_breaks_per_s > 0.0
                       ? sv[k] * ss[v][k].stem_present / ss[v][k].stem_breaks_per_s
                       : 0.0);
    printf("\n");
    /* stepped by hand through the public query and commit, the runs are ihi_captive_run's */
    for (int v = 0; v < 2; v++)
        for (int k = 0; k < 2; k++)
            if (!(fabs(ss[v][k].breaking - var[sl_var[v]][k][2]) <=
                  1e-9 * fabs(var[sl_var[v]][k][2]))) {
                fprintf(stderr, "the hand-stepped %s run at %.2f m/s gives %.6f kN, the captive "
                        "run %.6f kN\n", variant_name[sl_var[v]], sv[k], ss[v][k].breaking,
                        var[sl_var[v]][k][2]);
                return 1;
            }
    printf("{\"study\":\"mackinaw_fig8\",\"seeds\":%d,\"v_mps\":[1.75,2.51],\"variants\":{", n);
    for (int v = 0; v < NVAR; v++) {
        printf("%s\"%s\":{", v ? "," : "", variant_name[v]);
        for (int k = 0; k < 2; k++)
            printf("%s\"%.2f\":{\"total_kN\":[%.1f,%.1f],\"breaking_kN\":[%.1f,%.1f]}",
                   k ? "," : "", sv[k], var[v][k][0], var[v][k][1], var[v][k][2], var[v][k][3]);
        printf("}");
    }
    printf("},\"step_at_2.51\":{\"dt_s\":[0.02,0.01,0.005,0.0025],\"total_kN\":[");
    for (int k = 0; k < 4; k++)
        printf("%s[%.1f,%.1f]", k ? "," : "", step[k][0], step[k][1]);
    printf("],\"breaking_kN\":[");
    for (int k = 0; k < 4; k++)
        printf("%s[%.1f,%.1f]", k ? "," : "", step[k][2], step[k][3]);
    printf("]},\"by_slope\":{\"slope_deg\":[0,45,60,70,80,90]");
    for (int v = 0; v < 2; v++)
        for (int k = 0; k < 2; k++) {
            printf(",\"%s_%.2f\":{\"crushing_kN\":[", variant_name[sl_var[v]], sv[k]);
            for (int b = 0; b < NSLOPE; b++)
                printf("%s%.1f", b ? "," : "", ss[v][k].kN[b]);
            printf("],\"contacts\":[");
            for (int b = 0; b < NSLOPE; b++)
                printf("%s%.2f", b ? "," : "", ss[v][k].contacts[b]);
            printf("],\"breaking_kN\":%.1f,\"stem\":{\"present\":%.3f,\"full_thickness\":%.3f,"
                   "\"fv_over_pf\":%.3f,\"fails_per_s\":%.2f}}",
                   ss[v][k].breaking, ss[v][k].stem_present, ss[v][k].stem_saturated,
                   ss[v][k].stem_fv_over_pf, ss[v][k].stem_breaks_per_s);
        }
    printf("}}\n");
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "study") != 0) {
        fprintf(stderr, "usage: mackinaw_resistance [study [seeds]]\n");
        return 2;
    }
    int n = argc > 2 ? atoi(argv[2]) : 6;
    if (argc > 1 && (n < 2 || n > STUDY_SEEDS)) {
        fprintf(stderr, "mackinaw_resistance study: seeds must be 2-%d\n", STUDY_SEEDS);
        return 2;
    }
    ihi_hull_def hd;
    ihi_preset_hull_def("mackinaw", &hd);
    ihi_hull *hull = NULL;
    if (ihi_hull_create(&hd, &hull) != IHI_OK)
        return 1;
    if (argc > 1) {
        int rc = study(hull, n);
        ihi_hull_destroy(hull);
        return rc;
    }
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(hull, &p);
    const double vs[5] = {0.39, 1.0, 1.5, 2.0, 2.51};
    double X[5], Lq[5], Xa[5], Na[5];
    printf("USCGC Mackinaw preset, straight captive runs in 1 m ice, sigma_f 650 kPa, mu 0.05\n");
    printf("| V m/s | IHI kN (breaking / buoyancy / clearing) | Lindqvist kN |\n|---|---|---|\n");
    for (int k = 0; k < 5; k++) {
        ihi_captive_result r;
        if (captive(hull, 0, 1.0, vs[k], &r))
            return 1;
        ihi_ice_resistance l = {.struct_size = sizeof l};
        ihi_lindqvist_resistance(p.lwl, p.beam, p.draft_mean, p.stem_angle, hd.bow.entrance_angle,
                                 1.0, 650e3, 5e9, 0.3, 0.05, 900.0, 1025.0, vs[k], &l);
        X[k] = -r.mean[0] / 1e3, Lq[k] = l.total / 1e3;
        printf("| %.2f | %.0f (%.0f / %.0f / %.0f) | %.0f |\n", vs[k], X[k],
               -r.mean_breaking[0] / 1e3, -r.mean_buoyancy[0] / 1e3, -r.mean_clearing[0] / 1e3,
               Lq[k]);
        fflush(stdout);
    }
    printf("Rotating arm, radius 156 m, 0.625 m ice: mean ice resistance and yaw moment\n");
    printf("| V m/s | resistance kN | yaw moment kN m |\n|---|---|---|\n");
    for (int k = 0; k < 5; k++) {
        ihi_captive_result r;
        if (captive(hull, 1, 0.625, vs[k], &r))
            return 1;
        Xa[k] = -r.mean[0] / 1e3, Na[k] = r.mean[2] / 1e3;
        printf("| %.2f | %.0f | %.0f |\n", vs[k], Xa[k], Na[k]);
        fflush(stdout);
    }
    printf("{\"speed_mps\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.2f", k ? "," : "", vs[k]);
    printf("],\"straight_ihi_kN\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", X[k]);
    printf("],\"straight_lindqvist_kN\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", Lq[k]);
    printf("],\"turning_resistance_kN\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", Xa[k]);
    printf("],\"turning_yaw_moment_kNm\":[");
    for (int k = 0; k < 5; k++)
        printf("%s%.1f", k ? "," : "", Na[k]);
    printf("]}\n");
    ihi_hull_destroy(hull);
    return 0;
}
