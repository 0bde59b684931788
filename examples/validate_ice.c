/* validate_ice: the geometric ice model against the closed-form regressions, for every preset
 * icebreaker. Straight captive runs at h 0.5 / 1.0 / 1.5 m x V 1 / 2 / 3 m/s (sigma_f 500 kPa,
 * sigma_c 1.28 MPa, E 5 GPa, mu 0.1), several seeds each: the mean resistance with its 95 %
 * confidence interval, and the ratios IHI / Lindqvist (1989) and IHI / Riska (1997) with their
 * spread. Then the seed's Mackinaw condition (1 m, 650 kPa, mu 0.05, 0.39-2.51 m/s) against the
 * seed's Fig. 8 range; the thickness each preset breaks at 3 knots at full power beside the
 * published rating where one is known (and the thickness Lindqvist's resistance gives against
 * the preset's own thrust, to tell the propulsion estimates from the ice model); and the
 * convergence table: a captive turn (rotating arm, R = 2.5 L, 1 m, 2 m/s) and a straight run
 * of the Healy and the Agulhas II with the default channel cell, half and a quarter of it, half
 * the panel length and half the step. Last stdout line: one JSON object.
 *   usage: validate_ice [ship|all] [seeds] [cusp_length_coefficient]
 *   (default: every preset icebreaker, 3 seeds (at most 9), the library's C_l; the convergence
 *   table with twice the seeds)
 *          validate_ice convergence [seeds]
 *   (the convergence table alone, with 1-64 seeds a line, and each line's change against the
 *   default paired seed by seed)
 *          validate_ice walls [seeds]
 *   (where a slow turn's ice yaw moment comes from, by region of the waterline, at the default
 *   cell, half and a quarter of it; 2-64 seeds, default 8)
 *          validate_ice fine [seeds]
 *   (straight runs with the cell refined 32 times: the Healy in 0.6 m at 3.7 m/s, the Terry Fox
 *   and the Agulhas II in 1 m at 2 m/s, and the seed's Mackinaw condition at 2.51 m/s; 2-64
 *   seeds, default 6)
 *          validate_ice step [seeds]
 *   (the Healy towed straight in 0.3 m at 6.6 m/s and in 1 m at 2 m/s at four steps, and at
 *   0.01 s with a commit every 0.005 s: which part of the force follows the step; 2-64 seeds,
 *   default 8)
 *          validate_ice fleet [seeds]
 *   (two Healys abreast in one fleet at full power from 6.6 m/s into 0.3 m ice at three steps,
 *   with stage commits and with one commit a step: the fleet's step error; 2-64 seeds,
 *   default 8)
 *          validate_ice panel [seeds] [steep_contact_tolerance] [steep_clear_depth]
 *   (the Healy's captive straight tow and rotating arm in 0.3, 0.6 and 1.0 m ice at the default
 *   panel length, half and a quarter of it; 2-64 seeds, default 8; the tolerance in m, default
 *   the library's, and the clearing depth in m, default the library's)
 *          validate_ice contact [seeds] [steep_contact_tolerance] [steep_clear_depth]
 *   (the 0.3 m arm of the panel study at the default panel, half and a quarter of it and a
 *   quarter of the cell: the aft body's crushing and contact area against the overlap of the
 *   hull's own segments with the ice; 2-64 seeds, default 16)
 *          validate_ice joint [seeds] [steep_contact_tolerance] [steep_clear_depth]
 *   (the panel study's 0.3 m straight tow and arm at the default resolution, half and a quarter
 *   of the panel, half and a quarter of the cell and half the step: the steep faces' two
 *   parameters studied together with the resolution; 2-64 seeds, default 16)
 *          validate_ice path [seeds] [steep_contact_tolerance] [steep_clear_depth] [h_m]
 *   (the Healy's free 20/20 zig-zag in 0.3 m ice, or h_m of 0.1-2 m, at the default resolution,
 *   its motion replayed captive at the lines of `joint`: the ice resistance and yaw damping on
 *   one path, free of the chaos that a changed path brings into a free run's paired change; 2-64
 *   seeds, default 16; a tolerance of 0 keeps the library's) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ihi/ihi.h"
#include "mean_speed.h"
#include "settled.h"

#define NS 6
#define CONV_MAX 64 /* seeds per line of the convergence table, at most */
static const char *ships[NS] = {"healy", "terry_fox", "pierre_radisson", "mackinaw", "araon",
                                "agulhas_ii"};
static const double H[3] = {0.5, 1.0, 1.5}, V[3] = {1.0, 2.0, 3.0};
static double cusp_length; /* 0: the library's default */
static double steep_touch; /* steep_contact_tolerance of the panel study's ice (0: the default) */
static double steep_clear = -1.0; /* its steep_clear_depth (negative: the default) */

/* The steep faces' parameters of the studies that take them (panel, contact, joint, path) set
 * on fd: those given on the command line, the library's otherwise. */
static void study_steep(ihi_ice_field_def *fd)
{
    if (steep_touch > 0.0)
        fd->params.steep_contact_tolerance = steep_touch;
    if (steep_clear >= 0.0)
        fd->params.steep_clear_depth = steep_clear;
}

/* Their values, as the studies' ice has them. */
static void study_steep_values(double *touch, double *clear)
{
    ihi_ice_field_def dd;
    ihi_ice_field_def_init(&dd);
    study_steep(&dd);
    *touch = dd.params.steep_contact_tolerance, *clear = dd.params.steep_clear_depth;
}

typedef struct ship_ctx {
    ihi_hull *hull;
    ihi_hull_particulars p;
    double entrance; /* waterline half-angle at the stem, rad */
} ship_ctx;

static int ship_open(const char *name, ship_ctx *c)
{
    ihi_hull_def hd;
    if (ihi_preset_hull_def(name, &hd) != IHI_OK || ihi_hull_create(&hd, &c->hull) != IHI_OK)
        return 1;
    c->p.struct_size = sizeof c->p;
    ihi_hull_get_particulars(c->hull, &c->p);
    c->entrance = hd.waterline_kind == IHI_WATERLINE_PARAMETRIC ? hd.bow.entrance_angle
                                                                 : c->p.half_entrance_angle;
    return 0;
}

/* Lindqvist's (1989) resistance of the preset's particulars in the validation's ice (E 5 GPa,
 * nu 0.3, mu 0.1, rho_i 900, rho_w 1025) of thickness h and flexural strength sf at speed v */
static int lindqvist(const ship_ctx *c, double h, double sf, double v, ihi_ice_resistance *out)
{
    out->struct_size = sizeof *out;
    return ihi_lindqvist_resistance(c->p.lwl, c->p.beam, c->p.draft_mean, c->p.stem_angle,
                                    c->entrance, h, sf, 5e9, 0.3, 0.1, 900.0, 1025.0, v,
                                    out) != IHI_OK;
}

/* Mean ice resistance (N, > 0 against the motion) of a straight captive run over 2.5 L of
 * fresh ice after the whole hull has entered it, and the 95 % half-width of that mean. */
static int resistance(const ship_ctx *c, double h, double v, double sf, double mu, uint64_t seed,
                      double *mean, double *ci)
{
    ihi_ice_field_def fd;
    level_ice_edge(&fd, h, sf, mu, seed, 0.0);
    if (cusp_length > 0.0)
        fd.params.cusp_length_coefficient = cusp_length;
    ihi_ice_field *field = NULL;
    if (ihi_ice_field_create(&fd, &field) != IHI_OK)
        return 1;
    ihi_captive_def cd;
    captive_window(&c->p, v, 0.0, 0.02, &cd);
    ihi_captive_result r = {.struct_size = sizeof r};
    int32_t st = ihi_captive_run(c->hull, field, &cd, &r);
    if (st != IHI_OK)
        fprintf(stderr, "captive run: %s (%s)\n", ihi_status_name(st),
                ihi_ice_field_last_error(field));
    ihi_ice_field_destroy(field);
    *mean = -r.mean[0], *ci = r.ci95[0];
    return st != IHI_OK;
}


/* ---- the thickness broken at 3 knots at full power ---- */

/* Bisection on h for a mean speed (over seeds) of 3 kn, h in [0.2, 3.0] m, to 0.05 m. */
static int h_at_3kn(const char *name, const ship_ctx *c, int seeds, double sf, double *h3)
{
    double lo = 0.2, hi = 3.0;
    while (hi - lo > 0.05) {
        double mid = 0.5 * (lo + hi), m = 0.0, v;
        for (int k = 0; k < seeds; k++) {
            if (mean_speed_at_full_power_sf(name, c->hull, mid, 3.0 * 0.514444, (uint64_t)k + 1,
                                            sf, &v))
                return 1;
            m += v / seeds;
        }
        if (m >= 3.0 * 0.514444)
            lo = mid;
        else
            hi = mid;
    }
    *h3 = 0.5 * (lo + hi);
    return 0;
}

/* The thickness at 3 knots that Lindqvist's (1989) resistance gives against the preset's own
 * thrust: the net surge force of the ship at 3 kn in open water at full power (its thrust less
 * its open-water resistance, the revolutions solved for the power), equal to Lindqvist's ice
 * resistance of its particulars at that speed (sigma_f sf, mu 0.1), the actuators settled
 * there first; bisection to 1 mm. This
 * separates the propulsion estimates from the ice model: a thickness above the rating here
 * says the thrust is high, whatever the ice model does. */
static int h_at_3kn_lindqvist(const char *name, const ship_ctx *c, double sf, double *h3)
{
    const double v3 = 3.0 * 0.514444;
    ihi_ship_def sd;
    double P;
    if (ihi_preset_ship_def(name, c->hull, &sd) != IHI_OK || ihi_preset_power(name, &P) != IHI_OK)
        return 1;
    ihi_forces f = IHI_OUT_INIT(ihi_forces);
    ihi_state s;
    if (settled_at_speed(&sd, P, v3, &f, &s))
        return 1;
    return lindqvist_thickness_for(&c->p, c->entrance, sf, v3, f.total[0], h3);
}

/* Published continuous-icebreaking ratings (docs/validation.md 5.3 names each source); 0 where
 * none was found. sigma_f: the flexural strength the rating is stated at, Pa (0: not stated;
 * the model's 500 kPa is used) */
typedef struct rating {
    double h, knots, sigma_f;
    const char *source;
} rating;
static const rating ratings[NS] = {
    {1.4, 3.0, 0.0, "USCG via the CIA World Factbook: 1.4 m (4.5 ft) at 3 kn continuous"},
    {1.2, 3.0, 0.0, "CCG fleet data via Wikipedia (CCGS Terry Fox): 3 kn in 4 ft (1.2 m) of ice"},
    {0.0, 0.0, 0.0, "none found"},
    {0.81, 3.0, 0.0, "USCG: 32 in at 3 kn (recalled)"},
    {1.0, 3.0, 630e3, "Kim et al. 2011 (JSNAK): designed for 1 m of 630 kPa at 3 kn"},
    {1.0, 5.0, 0.0, "operator: 1 m at 5 kn, not a 3 kn rating (recalled)"},
};

/* ---- convergence ---- */

typedef struct conv_case {
    const char *label;
    double cell_factor, panel_factor, dt_factor;
} conv_case;
#define NCONV 5
static const conv_case conv_cases[NCONV] = {
    {"default", 1.0, 1.0, 1.0},    {"half cell", 0.5, 1.0, 1.0}, {"quarter cell", 0.25, 1.0, 1.0},
    {"half panel", 1.0, 0.5, 1.0}, {"half step", 1.0, 1.0, 0.5}};

/* The preset's hull with its panel length times pf (1: the preset's own), and its particulars
 * (those of the preset's own panels, which the refined hull shares); *hull NULL on a failure */
static int preset_hull_at(const char *name, double pf, ihi_hull **hull, ihi_hull_particulars *p)
{
    ihi_hull_def hd;
    *hull = NULL;
    if (ihi_preset_hull_def(name, &hd) != IHI_OK || ihi_hull_create(&hd, hull) != IHI_OK)
        return 1;
    p->struct_size = sizeof *p;
    ihi_hull_get_particulars(*hull, p);
    if (pf != 1.0) {
        ihi_hull_destroy(*hull);
        *hull = NULL;
        hd.node_spacing = pf * p->node_spacing;
        if (ihi_hull_create(&hd, hull) != IHI_OK)
            return 1;
    }
    return 0;
}

/* fd's channel cell at cf times the default cell of its ice (1: left at the default) */
static int cell_times(ihi_ice_field_def *fd, double cf)
{
    if (cf == 1.0)
        return 0;
    ihi_ice_field *f = NULL;
    ihi_ice_field_stats fs = {.struct_size = sizeof fs};
    int rc = ihi_ice_field_create(fd, &f) != IHI_OK || ihi_ice_field_get_stats(f, &fs) != IHI_OK;
    ihi_ice_field_destroy(f);
    fd->cell_size = cf * fs.cell_size;
    return rc;
}

/* Mean X, Y, N of a captive run of the preset (radius 0: straight) in ice h at speed v. */
static int conv_run_at(const char *name, const conv_case *cc, double h, double v, double radius,
                       uint64_t seed, double out[3])
{
    ihi_hull *hull;
    ihi_hull_particulars p;
    if (preset_hull_at(name, cc->panel_factor, &hull, &p))
        return 1;
    ihi_ice_field_def fd;
    level_ice_edge(&fd, h, 500e3, 0.1, seed, 0.0);
    study_steep(&fd);
    ihi_ice_field *field = NULL;
    if (cell_times(&fd, cc->cell_factor) || ihi_ice_field_create(&fd, &field) != IHI_OK) {
        ihi_hull_destroy(hull);
        return 1;
    }
    ihi_captive_def cd;
    captive_window(&p, v, radius, 0.02 * cc->dt_factor, &cd);
    ihi_captive_result r = {.struct_size = sizeof r};
    int32_t st = ihi_captive_run(hull, field, &cd, &r);
    for (int k = 0; k < 3; k++)
        out[k] = r.mean[k];
    ihi_ice_field_destroy(field);
    ihi_hull_destroy(hull);
    return st != IHI_OK;
}

/* The convergence table's runs: 1 m ice at 2 m/s */
static int conv_run(const char *name, const conv_case *cc, double radius, uint64_t seed,
                    double out[3])
{
    return conv_run_at(name, cc, 1.0, 2.0, radius, seed, out);
}

/* ---- where a slow turn's ice yaw moment comes from, at three cells ---- */

/* A captive rotating arm stepped by hand as ihi_captive_run steps it (ihi_ice_field_commit, then
 * ihi_ice_field_query with the panels' detail, the pose advanced by the midpoint rule), on a
 * field of def fd: `at` sees every pose of the window with its forces and panels. *n_mean is the
 * window's mean ice yaw moment, checked to the last bit against ihi_captive_run's on a fresh
 * field of the same def (the caller's figures are then the captive run's). */
typedef int (*arm_pose_fn)(void *ctx, const ihi_ice_field *f, const ihi_state *s,
                           const ihi_ice_forces *fo, const ihi_ice_node *nd);

static int arm_by_hand(const ihi_hull *hull, const ihi_ice_field_def *fd,
                       const ihi_captive_def *cd, arm_pose_fn at, void *ctx, long *nwin,
                       double *n_mean, const char *who)
{
    int32_t np = ihi_hull_waterline_count(hull);
    ihi_ice_node *nd = malloc((size_t)np * sizeof *nd);
    ihi_ice_field *f = NULL;
    int rc = !nd || ihi_ice_field_create(fd, &f) != IHI_OK;
    const double U = cd->speed, r = U / cd->radius, dt = cd->dt, t0 = cd->window_start;
    const long steps = llround(cd->duration / dt);
    double sum = 0.0;
    ihi_state s = {0};
    s.x0 = cd->x0;
    *nwin = 0;
    for (long k = 0; !rc && k <= steps; k++) {
        double t = (double)k * dt;
        s.t = t, s.u = U, s.v = 0.0, s.r = r, s.psi = r * t;
        ihi_ice_forces fo = {.struct_size = sizeof fo};
        ihi_ice_commit_result cres = {.struct_size = sizeof cres};
        rc = ihi_ice_field_commit(f, hull, &s, &cres) != IHI_OK; /* as ihi_captive_run */
        rc = rc || ihi_ice_field_query(f, hull, &s, &fo, nd, np) != IHI_OK;
        if (!rc && t >= t0 - 1e-9) {
            (*nwin)++;
            sum += fo.total[2];
            rc = at(ctx, f, &s, &fo, nd);
        }
        if (k < steps) { /* in ihi_captive_run's order of operations, to the bit */
            double pm = r * (t + 0.5 * dt);
            s.x0 += dt * (U * cos(pm) - 0.0 * sin(pm));
            s.y0 += dt * (U * sin(pm) + 0.0 * cos(pm));
        }
    }
    *n_mean = *nwin ? sum / (double)*nwin : 0.0;
    if (!rc) { /* the check: ihi_captive_run's mean of the same run */
        ihi_ice_field_destroy(f);
        f = NULL;
        rc = ihi_ice_field_create(fd, &f) != IHI_OK;
        ihi_captive_result cr0 = {.struct_size = sizeof cr0};
        rc = rc || ihi_captive_run(hull, f, cd, &cr0) != IHI_OK;
        if (!rc && !(cr0.mean[2] == *n_mean)) {
            fprintf(stderr, "validate_ice %s: the hand-stepped arm gives N %.9g, "
                            "ihi_captive_run %.9g\n", who, *n_mean, cr0.mean[2]);
            rc = 1;
        }
    }
    ihi_ice_field_destroy(f);
    free(nd);
    return rc;
}

/* The captive rotating arm of a free 35 deg turn in 0.6 m ice (the Healy's radius there, about 6.6
 * L, at 3.7 m/s; 500 kPa, mu 0.1), averaged over 0.35-1.0 of a half turn as conv_run's arm, and
 * stepped by hand (arm_by_hand), so that the mean yaw moment is the captive run's to the last
 * bit. Per region of the waterline: the yaw moment of the panels' horizontal crushing force
 * (F_cr sin(phi) along the normal, friction left out) and the mean number of panels in
 * contact. */
#define NWALL 5
static const char *wall_region[NWALL] = {"bow", "mid-body port", "mid-body starboard",
                                         "stern port", "stern starboard"};

typedef struct wall_ctx {
    const ihi_waterline_node *w;
    int32_t np;
    double lpp, snr[NWALL], scr[NWALL];
} wall_ctx;

static int wall_pose(void *ctx, const ihi_ice_field *f, const ihi_state *s,
                     const ihi_ice_forces *fo, const ihi_ice_node *nd)
{
    (void)f, (void)s, (void)fo;
    wall_ctx *c = ctx;
    for (int32_t i = 0; i < c->np; i++) {
        if (!nd[i].contact)
            continue;
        const ihi_waterline_node *wi = &c->w[i];
        int g = wi->x > 0.25 * c->lpp    ? 0
                : wi->x > -0.25 * c->lpp ? (wi->y < 0.0 ? 1 : 2)
                                         : (wi->y < 0.0 ? 3 : 4);
        double fh = nd[i].crushing * sin(wi->slope);
        c->snr[g] -= fh * (wi->x * wi->ny - wi->y * wi->nx);
        c->scr[g] += 1.0;
    }
    return 0;
}

static int wall_run(const ihi_hull *hull, const ihi_hull_particulars *p, double cell,
                    uint64_t seed, double *n_total, double nr[NWALL], double cr[NWALL])
{
    int32_t np = ihi_hull_waterline_count(hull), got = 0;
    wall_ctx c = {.np = np, .lpp = p->lpp};
    ihi_waterline_node *w = malloc((size_t)np * sizeof *w);
    c.w = w;
    int rc = !w || ihi_hull_get_waterline(hull, w, np, &got) != IHI_OK;
    ihi_ice_field_def fd;
    level_ice_edge(&fd, 0.6, 500e3, 0.1, seed, 0.0);
    fd.cell_size = cell;
    ihi_captive_def cd;
    captive_window(p, 3.7, 6.6 * p->lpp, 0.02, &cd);
    long nwin = 0;
    rc = rc || arm_by_hand(hull, &fd, &cd, wall_pose, &c, &nwin, n_total, "walls");
    for (int g = 0; g < NWALL; g++)
        nr[g] = nwin ? c.snr[g] / nwin : 0.0, cr[g] = nwin ? c.scr[g] / nwin : 0.0;
    free(w);
    return rc;
}

static int walls(int n)
{
    ship_ctx c;
    if (ship_open("healy", &c))
        return 1;
    static const double cells[3] = {0.25, 0.125, 0.0625};
    static double nt[3][CONV_MAX], nr[3][NWALL][CONV_MAX], cr[3][NWALL][CONV_MAX];
    double m[3][1 + 2 * NWALL], ci[3][1 + 2 * NWALL], dm[3], dci[3];
    for (int q = 0; q < 3; q++) {
        for (int k = 0; k < n; k++) {
            double a[NWALL], b[NWALL];
            if (wall_run(c.hull, &c.p, cells[q], (uint64_t)k + 1, &nt[q][k], a, b)) {
                ihi_hull_destroy(c.hull);
                return 1;
            }
            for (int g = 0; g < NWALL; g++)
                nr[q][g][k] = a[g], cr[q][g][k] = b[g];
        }
        mean_ci95(nt[q], n, &m[q][0], &ci[q][0]);
        for (int g = 0; g < NWALL; g++) {
            mean_ci95(nr[q][g], n, &m[q][1 + g], &ci[q][1 + g]);
            mean_ci95(cr[q][g], n, &m[q][1 + NWALL + g], &ci[q][1 + NWALL + g]);
        }
        double d[CONV_MAX];
        for (int k = 0; k < n; k++)
            d[k] = 100.0 * (nt[q][k] - nt[0][k]) / m[0][0];
        mean_ci95(d, n, &dm[q], &dci[q]);
    }
    ihi_hull_destroy(c.hull);
    printf("Healy, captive arm R 6.6 L at 3.7 m/s in 0.6 m ice (a free 35 deg turn's), %d seeds: "
           "mean +- 95 %%\n| | cell 0.25 m | 0.125 m | 0.0625 m |\n|---|---|---|---|\n", n);
    printf("| ice yaw moment N, MN m (change, paired) |");
    for (int q = 0; q < 3; q++)
        printf(" %.1f +- %.1f (%+.1f +- %.1f %%) |", m[q][0] / 1e6, ci[q][0] / 1e6, dm[q], dci[q]);
    printf("\n");
    for (int g = 0; g < NWALL; g++) {
        printf("| %s: crushing N, MN m (panels in contact) |", wall_region[g]);
        for (int q = 0; q < 3; q++)
            printf(" %.1f (%.2f +- %.2f) |", m[q][1 + g] / 1e6, m[q][1 + NWALL + g],
                   ci[q][1 + NWALL + g]);
        printf("\n");
    }
    printf("{\"walls\":{\"ship\":\"healy\",\"h_m\":0.6,\"v_mps\":3.7,\"radius_L\":6.6,"
           "\"seeds\":%d,\"cells_m\":[0.25,0.125,0.0625],\"N_MNm\":[", n);
    for (int q = 0; q < 3; q++)
        printf("%s[%.2f,%.2f]", q ? "," : "", m[q][0] / 1e6, ci[q][0] / 1e6);
    printf("],\"N_change_pct\":[");
    for (int q = 0; q < 3; q++)
        printf("%s[%.2f,%.2f]", q ? "," : "", dm[q], dci[q]);
    printf("],\"regions\":{");
    for (int g = 0; g < NWALL; g++) {
        printf("%s\"%s\":{\"crushing_N_MNm\":[", g ? "," : "", wall_region[g]);
        for (int q = 0; q < 3; q++)
            printf("%s%.2f", q ? "," : "", m[q][1 + g] / 1e6);
        printf("],\"contacts\":[");
        for (int q = 0; q < 3; q++)
            printf("%s[%.3f,%.3f]", q ? "," : "", m[q][1 + NWALL + g], ci[q][1 + NWALL + g]);
        printf("]}");
    }
    printf("}}}\n");
    return 0;
}

/* ---- straight runs on ever finer grids ---- */

/* One straight captive run's mean X and its breaking part at a cell, N */
static int fine_run(const ship_ctx *c, double h, double v, double sf, double mu, double cell,
                    uint64_t seed, double *x, double *xb)
{
    ihi_ice_field_def fd;
    level_ice_edge(&fd, h, sf, mu, seed, 0.0);
    fd.cell_size = cell;
    ihi_ice_field *f = NULL;
    ihi_captive_def cd;
    captive_window(&c->p, v, 0.0, 0.02, &cd);
    ihi_captive_result r = {.struct_size = sizeof r};
    int rc = ihi_ice_field_create(&fd, &f) != IHI_OK ||
             ihi_captive_run(c->hull, f, &cd, &r) != IHI_OK;
    if (rc)
        fprintf(stderr, "validate_ice fine: cell %g m: %s\n", cell,
                f ? ihi_ice_field_last_error(f) : ihi_last_error());
    *x = r.mean[0], *xb = r.mean_breaking[0];
    ihi_ice_field_destroy(f);
    return rc;
}

#define NFINE 6
static int fine(int n)
{
    static const struct {
        const char *ship;
        double h, v, sf, mu;
        const char *what;
    } cases[4] = {{"healy", 0.6, 3.7, 500e3, 0.1, "0.6 m, 3.7 m/s, 500 kPa"},
                  {"terry_fox", 1.0, 2.0, 500e3, 0.1, "1 m, 2 m/s, 500 kPa"},
                  {"agulhas_ii", 1.0, 2.0, 500e3, 0.1, "1 m, 2 m/s, 500 kPa"},
                  {"mackinaw", 1.0, 2.51, 650e3, 0.05,
                   "the seed's Fig. 8: 1 m, 2.51 m/s, 650 kPa, mu 0.05"}};
    static const double cells[NFINE] = {0.25, 0.125, 0.0625, 0.03125, 0.015625, 0.0078125};
    static double x[NFINE][CONV_MAX], xb[NFINE][CONV_MAX];
    double m[4][NFINE][2], ci[4][NFINE][2], dm[4][NFINE], dci[4][NFINE];
    printf("Straight captive runs (2.5 L of fresh ice, dt 0.02 s) on finer grids, %d seeds: mean "
           "X kN (breaking part) +- 95 %%, and the change of X against the default cell, paired "
           "seed by seed\n| ship | condition |", n);
    for (int q = 0; q < NFINE; q++)
        printf(" cell %g m |", cells[q]);
    printf("\n|---|---|");
    for (int q = 0; q < NFINE; q++)
        printf("---|");
    printf("\n");
    for (int k = 0; k < 4; k++) {
        ship_ctx c;
        if (ship_open(cases[k].ship, &c))
            return 1;
        for (int q = 0; q < NFINE; q++) {
            for (int s = 0; s < n; s++)
                if (fine_run(&c, cases[k].h, cases[k].v, cases[k].sf, cases[k].mu, cells[q],
                             (uint64_t)s + 1, &x[q][s], &xb[q][s])) {
                    ihi_hull_destroy(c.hull);
                    return 1;
                }
            mean_ci95(x[q], n, &m[k][q][0], &ci[k][q][0]);
            mean_ci95(xb[q], n, &m[k][q][1], &ci[k][q][1]);
            double d[CONV_MAX];
            for (int s = 0; s < n; s++)
                d[s] = 100.0 * (x[q][s] - x[0][s]) / m[k][0][0];
            mean_ci95(d, n, &dm[k][q], &dci[k][q]);
        }
        ihi_hull_destroy(c.hull);
        printf("| %s | %s |", cases[k].ship, cases[k].what);
        for (int q = 0; q < NFINE; q++)
            printf(" %.0f +- %.0f (%.0f) %+.1f +- %.1f %% |", -m[k][q][0] / 1e3,
                   ci[k][q][0] / 1e3, -m[k][q][1] / 1e3, dm[k][q], dci[k][q]);
        printf("\n");
    }
    printf("{\"fine\":{\"seeds\":%d,\"cells_m\":[", n);
    for (int q = 0; q < NFINE; q++)
        printf("%s%g", q ? "," : "", cells[q]);
    printf("],\"runs\":{");
    for (int k = 0; k < 4; k++) {
        printf("%s\"%s\":{\"h_m\":%.2f,\"v_mps\":%.2f,\"X_kN\":[", k ? "," : "", cases[k].ship,
               cases[k].h, cases[k].v);
        for (int q = 0; q < NFINE; q++)
            printf("%s[%.1f,%.1f]", q ? "," : "", -m[k][q][0] / 1e3, ci[k][q][0] / 1e3);
        printf("],\"breaking_kN\":[");
        for (int q = 0; q < NFINE; q++)
            printf("%s[%.1f,%.1f]", q ? "," : "", -m[k][q][1] / 1e3, ci[k][q][1] / 1e3);
        printf("],\"X_change_pct\":[");
        for (int q = 0; q < NFINE; q++)
            printf("%s[%.2f,%.2f]", q ? "," : "", dm[k][q], dci[k][q]);
        printf("]}");
    }
    printf("}}}\n");
    return 0;
}

/* ---- the step in thin ice at speed: which part of the model follows it ---- */

/* The Healy towed straight (fresh ice from the stem, 300 m of window once the hull is in the
 * channel), stepped by hand: a pose every dt / commits, ihi_ice_field_commit at each, and the
 * forces (ihi_ice_field_query with the panels' detail) sampled at every commits-th pose, after
 * its commit (after = 1, as ihi_captive_run and the stage commits do) or before it (0.6's
 * order). Per
 * run: mean total, breaking, buoyancy and clearing X (N), panels in contact, failures per metre,
 * and the share of the breaking X carried by the panels of zones failing at the sample. */
#define NSTEPV 7
/* Commit at pose s; its breaks counted once the window has begun (t0) */
static int step_commit(ihi_ice_field *f, const ihi_hull *hull, const ihi_state *s, double t0,
                       long *breaks)
{
    ihi_ice_commit_result cr = {.struct_size = sizeof cr};
    if (ihi_ice_field_commit(f, hull, s, &cr) != IHI_OK)
        return 1;
    if (s->t >= t0 - 1e-9)
        *breaks += cr.breaks;
    return 0;
}

static int step_run(const ihi_hull *hull, const ihi_hull_particulars *p, double h, double v,
                    double dt, int commits, int after, uint64_t seed, double out[NSTEPV])
{
    int32_t np = ihi_hull_waterline_count(hull), got = 0;
    ihi_waterline_node *w = malloc((size_t)np * sizeof *w);
    ihi_ice_node *nd = malloc((size_t)np * sizeof *nd);
    int rc = !w || !nd || ihi_hull_get_waterline(hull, w, np, &got) != IHI_OK;
    ihi_ice_field_def fd;
    level_ice_edge(&fd, h, 500e3, 0.1, seed, 0.0);
    ihi_ice_field *f = NULL;
    rc = rc || ihi_ice_field_create(&fd, &f) != IHI_OK;
    const double hs = dt / commits, entry = p->lpp + 40.0, window = 300.0;
    const double t0 = entry / v;
    const long poses = llround((entry + window) / v / hs);
    double sum[NSTEPV] = {0}, failing = 0.0;
    long samples = 0, breaks = 0;
    ihi_state s = {0};
    s.x0 = -p->x_fwd - 1.0, s.u = v;
    for (long k = 0; !rc && k <= poses; k++) {
        s.t = (double)k * hs;
        if (after)
            rc = step_commit(f, hull, &s, t0, &breaks);
        if (!rc && k % commits == 0 && s.t >= t0 - 1e-9) {
            ihi_ice_forces fo = {.struct_size = sizeof fo};
            rc = ihi_ice_field_query(f, hull, &s, &fo, nd, np) != IHI_OK;
            samples++;
            sum[0] += fo.total[0], sum[1] += fo.breaking[0], sum[2] += fo.buoyancy[0];
            sum[3] += fo.clearing[0], sum[4] += fo.contact_nodes;
            for (int32_t i = 0; i < np; i++)
                if (nd[i].contact && nd[i].broken)
                    failing -= nd[i].crushing * sin(w[i].slope) * w[i].nx;
        }
        if (!after)
            rc = rc || step_commit(f, hull, &s, t0, &breaks);
        s.x0 += hs * v;
    }
    if (rc)
        fprintf(stderr, "validate_ice step: %s\n", f ? ihi_ice_field_last_error(f) : "no memory");
    for (int j = 0; j < 5; j++)
        out[j] = samples ? sum[j] / samples : 0.0;
    out[5] = breaks / window;
    out[6] = sum[1] != 0.0 ? 100.0 * failing / sum[1] : 0.0;
    ihi_ice_field_destroy(f);
    free(w), free(nd);
    return rc;
}

static int step_study(int n)
{
    static const struct {
        double h, v;
    } cases[2] = {{0.3, 6.6}, {1.0, 2.0}};
    enum { NLINE = 7, REF = 3 }; /* the change is against the finest step, after the commit */
    static const struct {
        double dt;
        int commits, after;
        const char *label;
    } lines[NLINE] = {{0.02, 1, 1, "dt 0.02 s"},
                      {0.01, 1, 1, "dt 0.01 s"},
                      {0.005, 1, 1, "dt 0.005 s"},
                      {0.0025, 1, 1, "dt 0.0025 s"},
                      {0.02, 1, 0, "dt 0.02 s, sampled before the commit"},
                      {0.01, 1, 0, "dt 0.01 s, sampled before the commit"},
                      {0.01, 2, 0, "dt 0.01 s, sampled before the commit, committed every "
                                   "0.005 s"}};
    static const char *what[NSTEPV] = {"X", "breaking", "buoyancy", "clearing", "contacts",
                                       "failures_per_m", "failing_share_pct"};
    static double x[NLINE][NSTEPV][CONV_MAX];
    double m[2][NLINE][NSTEPV], ci[2][NLINE][NSTEPV], dm[2][NLINE], dci[2][NLINE];
    ship_ctx c;
    if (ship_open("healy", &c))
        return 1;
    printf("Healy towed straight, stepped by hand (a commit at every pose), %d seeds: mean +- 95 "
           "%%; X and its parts in kN, the change of X against dt 0.0025 s paired seed by seed; "
           "the forces sampled after the commit at the pose unless said\n"
           "| ice | line | X | change | breaking | buoyancy | clearing | panels in contact | "
           "failures per m | breaking X on failing zones |\n|---|---|---|---|---|---|---|---|---|"
           "---|\n", n);
    for (int k = 0; k < 2; k++) {
        for (int q = 0; q < NLINE; q++) {
            for (int sd = 0; sd < n; sd++) {
                double o[NSTEPV];
                if (step_run(c.hull, &c.p, cases[k].h, cases[k].v, lines[q].dt, lines[q].commits,
                             lines[q].after, (uint64_t)sd + 1, o)) {
                    ihi_hull_destroy(c.hull);
                    return 1;
                }
                for (int j = 0; j < NSTEPV; j++)
                    x[q][j][sd] = o[j];
            }
            for (int j = 0; j < NSTEPV; j++)
                mean_ci95(x[q][j], n, &m[k][q][j], &ci[k][q][j]);
        }
        for (int q = 0; q < NLINE; q++) {
            double d[CONV_MAX];
            for (int sd = 0; sd < n; sd++)
                d[sd] = 100.0 * (x[q][0][sd] - x[REF][0][sd]) / m[k][REF][0];
            mean_ci95(d, n, &dm[k][q], &dci[k][q]);
            printf("| %.1f m, %.1f m/s | %s | %.1f +- %.1f | %+.1f +- %.1f %% | %.1f | %.1f | %.1f "
                   "| %.2f | %.2f | %.1f %% |\n", cases[k].h, cases[k].v, lines[q].label,
                   -m[k][q][0] / 1e3, ci[k][q][0] / 1e3, dm[k][q], dci[k][q], -m[k][q][1] / 1e3,
                   -m[k][q][2] / 1e3, -m[k][q][3] / 1e3, m[k][q][4], m[k][q][5], m[k][q][6]);
        }
    }
    ihi_hull_destroy(c.hull);
    printf("{\"step\":{\"ship\":\"healy\",\"seeds\":%d,\"runs\":[", n);
    for (int k = 0; k < 2; k++)
        for (int q = 0; q < NLINE; q++) {
            printf("%s{\"h_m\":%.1f,\"v_mps\":%.1f,\"dt_s\":%g,\"commits_per_sample\":%d,"
                   "\"sampled_after_commit\":%s",
                   k + q ? "," : "", cases[k].h, cases[k].v, lines[q].dt, lines[q].commits,
                   lines[q].after ? "true" : "false");
            for (int j = 0; j < NSTEPV; j++)
                printf(",\"%s\":[%.4g,%.3g]", what[j], j < 4 ? -m[k][q][j] / 1e3 : m[k][q][j],
                       j < 4 ? ci[k][q][j] / 1e3 : ci[k][q][j]);
            printf(",\"X_change_pct\":[%.2f,%.2f]}", dm[k][q], dci[k][q]);
        }
    printf("]}}\n");
    return 0;
}

/* ---- the panel length, by thickness; the joint study of the steep faces' parameters ---- */

typedef struct ice_case {
    double h, v;
} ice_case;
#define RES_CASES 3 /* ice cases of a resolution table, at most */
#define RES_LINES 6 /* resolutions of a resolution table, at most */

/* The Healy's captive straight tow and rotating arm (R = 2.5 L) in each ice case, at each
 * resolution of lines (lines[0] the reference): mean X (and the arm's N), and each one's change
 * paired seed by seed, in % of the reference's mean; the JSON object is named name, its
 * resolutions keys[]. */
static int resolution_table(const char *name, const ice_case *cases, int nc,
                            const conv_case *lines, const char *const *keys, int nl, int n)
{
    static double x[RES_LINES][2][CONV_MAX];
    double m[RES_CASES][RES_LINES][2][2], ci[RES_CASES][RES_LINES][2][2];
    double dm[RES_CASES][RES_LINES][2][2], dci[RES_CASES][RES_LINES][2][2];
    ship_ctx c;
    if (ship_open("healy", &c))
        return 1;
    const double R = 2.5 * c.p.lpp;
    ihi_hull_destroy(c.hull);
    double touch, clear;
    study_steep_values(&touch, &clear);
    printf("Healy, captive runs (dt 0.02 s, the default cell, steep_contact_tolerance %g m", touch);
    if (steep_clear >= 0.0)
        printf(", steep_clear_depth %g m", clear);
    printf("), %d seeds: X (kN) and N (MN m), mean +- 95 %%, and the change against the default "
           "%s paired seed by seed\n| ice | run | force |", n,
           strcmp(name, "panel") == 0 ? "panel length" : "resolution");
    for (int q = 0; q < nl; q++)
        printf(" %s |", lines[q].label);
    printf("\n|---|---|---|");
    for (int q = 0; q < nl; q++)
        printf("---|");
    printf("\n");
    for (int k = 0; k < nc; k++)
        for (int a = 0; a < 2; a++) {
            for (int q = 0; q < nl; q++) {
                for (int sd = 0; sd < n; sd++) {
                    double o[3];
                    if (conv_run_at("healy", &lines[q], cases[k].h, cases[k].v, a ? R : 0.0,
                                    (uint64_t)sd + 1, o))
                        return 1;
                    x[q][0][sd] = o[0], x[q][1][sd] = o[2];
                }
                for (int f = 0; f < 2; f++)
                    mean_ci95(x[q][f], n, &m[k][q][a][f], &ci[k][q][a][f]);
            }
            for (int q = 0; q < nl; q++)
                for (int f = 0; f < 2; f++) {
                    double d[CONV_MAX];
                    for (int sd = 0; sd < n; sd++)
                        d[sd] = 100.0 * (x[q][f][sd] - x[0][f][sd]) / fabs(m[k][0][a][f]);
                    mean_ci95(d, n, &dm[k][q][a][f], &dci[k][q][a][f]);
                }
            for (int f = 0; f < 1 + a; f++) { /* (a straight run's N is zero in the mean) */
                const double u = f ? 1e6 : 1e3;
                printf("| %.1f m, %.1f m/s | %s | %s | %.1f +- %.1f |", cases[k].h, cases[k].v,
                       a ? "arm R 2.5 L" : "straight", f ? "N" : "X", m[k][0][a][f] / u,
                       ci[k][0][a][f] / u);
                for (int q = 1; q < nl; q++)
                    printf(" %.1f +- %.1f (%+.1f +- %.1f %%) |", m[k][q][a][f] / u,
                           ci[k][q][a][f] / u, dm[k][q][a][f], dci[k][q][a][f]);
                printf("\n");
                fflush(stdout);
            }
        }
    printf("{\"%s\":{\"ship\":\"healy\",\"seeds\":%d,\"steep_contact_tolerance_m\":%g,", name,
           n, touch);
    if (steep_clear >= 0.0)
        printf("\"steep_clear_depth_m\":%g,", clear);
    printf("\"runs\":[");
    for (int k = 0; k < nc; k++)
        for (int a = 0; a < 2; a++) {
            printf("%s{\"h_m\":%.1f,\"v_mps\":%.1f,\"radius_L\":%s", k + a ? "," : "",
                   cases[k].h, cases[k].v, a ? "2.5" : "0");
            for (int f = 0; f < 1 + a; f++)
                for (int q = 0; q < nl; q++)
                    printf(",\"%s_%s\":[%.4g,%.3g,%.2f,%.2f]", f ? "N" : "X", keys[q],
                           m[k][q][a][f], ci[k][q][a][f], dm[k][q][a][f], dci[k][q][a][f]);
            printf("}");
        }
    printf("]}}\n");
    return 0;
}

/* The panel length by thickness: 0.3, 0.6 and 1.0 m ice at 3.0, 2.5 and 2.0 m/s, at the default
 * panel length, half and a quarter of it. */
static int panel_study(int n)
{
    static const ice_case cases[3] = {{0.3, 3.0}, {0.6, 2.5}, {1.0, 2.0}};
    static const conv_case pc[3] = {{"default", 1.0, 1.0, 1.0},
                                    {"half panel", 1.0, 0.5, 1.0},
                                    {"quarter panel", 1.0, 0.25, 1.0}};
    static const char *const keys[3] = {"default", "half", "quarter"};
    return resolution_table("panel", cases, 3, pc, keys, 3, n);
}

/* The joint study of steep_contact_tolerance and steep_clear_depth (the third and fourth
 * arguments) in thin ice: 0.3 m at 3 m/s, at the default resolution, half and a quarter of the
 * panel, half and a quarter of the cell, and half the step. */
static int joint_study(int n)
{
    static const ice_case cases[1] = {{0.3, 3.0}};
    static const conv_case jc[6] = {{"default", 1.0, 1.0, 1.0},      {"half panel", 1.0, 0.5, 1.0},
                                    {"quarter panel", 1.0, 0.25, 1.0}, {"half cell", 0.5, 1.0, 1.0},
                                    {"quarter cell", 0.25, 1.0, 1.0}, {"half step", 1.0, 1.0, 0.5}};
    static const char *const keys[6] = {"default",   "half_panel",   "quarter_panel",
                                        "half_cell", "quarter_cell", "half_step"};
    return resolution_table("joint", cases, 1, jc, keys, 6, n);
}

/* ---- the free zig-zag's own path, replayed captive ---- */

#define PATH_CAP 120000 /* states of a zig-zag at dt 0.02 s: 2400 s */
static double path_h = 0.3; /* the ice of the path study, m (its fifth argument) */
#define PATH_SETTLE 60.0 /* s at full power before the first rudder order, out of every mean */

/* The Healy's free 20/20 zig-zag in path_h ice at full power (free_run_zigzag_ice's run, every
 * step kept) into path[]; its overshoots into os[2], deg. Returns the states kept, 0 on a
 * failure. */
static int32_t zigzag_path(uint64_t seed, ihi_state *path, double os[2])
{
    ihi_hull *hull;
    ihi_hull_particulars p;
    if (preset_hull_at("healy", 1.0, &hull, &p))
        return 0;
    ihi_ship_def sd;
    ihi_preset_ship_def("healy", hull, &sd);
    sd.initial.u = 4.0;
    ihi_ship *ship = NULL;
    ihi_ice_field *field = NULL;
    ihi_ice_field_def fd;
    level_ice_edge(&fd, path_h, 500e3, 0.1, seed, p.x_fwd + 0.5);
    study_steep(&fd);
    double P;
    ihi_run_result rr = {.struct_size = sizeof rr};
    int ok = ihi_ship_create(&sd, &ship) == IHI_OK && ihi_preset_power("healy", &P) == IHI_OK &&
             ihi_ship_set_propulsion(ship, IHI_PROPULSION_POWER, P) == IHI_OK &&
             ihi_ice_field_create(&fd, &field) == IHI_OK;
    if (ok) {
        ihi_run_def rd;
        ihi_run_def_init(&rd, IHI_MANOEUVRE_ZIGZAG); /* 20/20 */
        rd.dt = 0.02, rd.max_time = 2000.0, rd.approach_time = PATH_SETTLE, rd.executes = 4;
        rd.ice = field, rd.buffer = path, rd.capacity = PATH_CAP, rd.stride = 1;
        const int32_t both = IHI_METRIC_OVERSHOOT1 | IHI_METRIC_OVERSHOOT2;
        ok = ihi_ship_run(ship, &rd, &rr) == IHI_OK && (rr.valid & both) == both &&
             rr.samples < PATH_CAP; /* (a full buffer would have lost the run's end) */
    }
    os[0] = rr.overshoot1 / IHI_DEG, os[1] = rr.overshoot2 / IHI_DEG;
    ihi_ice_field_destroy(field);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return ok ? rr.samples : 0;
}

/* The path's (u, v, r) imposed on the hull at resolution cc in a fresh field of the same ice:
 * over the path after PATH_SETTLE, o[0] the mean ice X and o[1] the ice's yaw damping, the
 * least-squares N_r of N = N_r r (sum N r / sum r^2, N m s). */
static int path_replay(const conv_case *cc, uint64_t seed, const ihi_state *path, int32_t n,
                       double *buf, ihi_ice_forces *rec, double o[2])
{
    ihi_hull *hull;
    ihi_hull_particulars p;
    if (preset_hull_at("healy", cc->panel_factor, &hull, &p))
        return 1;
    double *t = buf, *u = buf + n, *v = buf + 2 * n, *r = buf + 3 * n;
    for (int32_t i = 0; i < n; i++)
        t[i] = path[i].t - path[0].t, u[i] = path[i].u, v[i] = path[i].v, r[i] = path[i].r;
    ihi_ice_field_def fd;
    level_ice_edge(&fd, path_h, 500e3, 0.1, seed, p.x_fwd + 0.5);
    study_steep(&fd);
    ihi_ice_field *field = NULL;
    int rc = cell_times(&fd, cc->cell_factor) || ihi_ice_field_create(&fd, &field) != IHI_OK;
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, IHI_CAPTIVE_VELOCITIES);
    cd.x0 = path[0].x0, cd.y0 = path[0].y0, cd.psi0 = path[0].psi;
    cd.dt = 0.02 * cc->dt_factor, cd.duration = t[n - 1], cd.window_start = PATH_SETTLE;
    cd.series_t = t, cd.series_a = u, cd.series_b = v, cd.series_c = r, cd.series_count = n;
    cd.record = rec, cd.record_capacity = 2 * PATH_CAP + 8; /* (written whole by the run) */
    ihi_captive_result cr = {.struct_size = sizeof cr};
    rc = rc || ihi_captive_run(hull, field, &cd, &cr) != IHI_OK;
    double sx = 0.0, snr = 0.0, srr = 0.0;
    long m = 0;
    for (int32_t k = 0; !rc && k < cr.recorded; k++) {
        double tk = k * cd.dt; /* record k: the forces at t = k dt, after that pose's commit */
        if (tk < PATH_SETTLE)
            continue;
        /* the path's r at tk, linear between its samples (every 0.02 s) */
        double fi = tk / 0.02;
        int32_t i = (int32_t)fi;
        double rk = i + 1 < n ? r[i] + (fi - i) * (r[i + 1] - r[i]) : r[n - 1];
        sx += rec[k].total[0];
        snr += rec[k].total[2] * rk, srr += rk * rk;
        m++;
    }
    rc = rc || m == 0 || !(srr > 0.0);
    o[0] = rc ? 0.0 : sx / (double)m, o[1] = rc ? 0.0 : snr / srr;
    ihi_ice_field_destroy(field);
    ihi_hull_destroy(hull);
    return rc;
}

/* The zig-zag's ice forces on its own path (in path_h ice): each seed's free run at the default
 * resolution, its motion replayed captive at the default, half and a quarter of the panel and
 * of the cell and at half the step. A free run's paired change with the resolution carries the
 * chaos of the ice it meets on a changed path; on one path the force's change is the
 * resolution's alone. */
static int path_study(int n)
{
    static const conv_case lines[6] = {{"default", 1.0, 1.0, 1.0},
                                       {"half panel", 1.0, 0.5, 1.0},
                                       {"quarter panel", 1.0, 0.25, 1.0},
                                       {"half cell", 0.5, 1.0, 1.0},
                                       {"quarter cell", 0.25, 1.0, 1.0},
                                       {"half step", 1.0, 1.0, 0.5}};
    static const char *const keys[6] = {"default",   "half_panel",   "quarter_panel",
                                        "half_cell", "quarter_cell", "half_step"};
    static double x[6][2][CONV_MAX], os[2][CONV_MAX];
    ihi_state *path = malloc(PATH_CAP * sizeof *path);
    double *buf = malloc(4 * (size_t)PATH_CAP * sizeof *buf);
    ihi_ice_forces *rec = malloc((2 * (size_t)PATH_CAP + 8) * sizeof *rec);
    int rc = !path || !buf || !rec;
    for (int sd = 0; !rc && sd < n; sd++) {
        double o2[2] = {0.0, 0.0};
        int32_t np = zigzag_path((uint64_t)sd + 1, path, o2);
        rc = np < 2;
        os[0][sd] = o2[0], os[1][sd] = o2[1];
        for (int q = 0; !rc && q < 6; q++) {
            double o[2] = {0.0, 0.0};
            rc = path_replay(&lines[q], (uint64_t)sd + 1, path, np, buf, rec, o);
            x[q][0][sd] = o[0], x[q][1][sd] = o[1];
        }
    }
    free(path);
    free(buf);
    free(rec);
    if (rc) {
        fprintf(stderr, "validate_ice path: a run failed\n");
        return 1;
    }
    double mo[2], co[2], m[6][2], ci[6][2], dm[6][2], dci[6][2];
    for (int j = 0; j < 2; j++)
        mean_ci95(os[j], n, &mo[j], &co[j]);
    for (int q = 0; q < 6; q++)
        for (int j = 0; j < 2; j++) {
            double d[CONV_MAX];
            mean_ci95(x[q][j], n, &m[q][j], &ci[q][j]);
            for (int sd = 0; sd < n; sd++)
                d[sd] = 100.0 * (x[q][j][sd] - x[0][j][sd]) / fabs(m[0][j]);
            mean_ci95(d, n, &dm[q][j], &dci[q][j]);
        }
    double touch, clear;
    study_steep_values(&touch, &clear);
    printf("Healy, free 20/20 zig-zag in %g m ice at full power (dt 0.02 s, "
           "steep_contact_tolerance %g m, steep_clear_depth %g m), %d seeds: overshoots %.3f +- "
           "%.3f and %.3f +- %.3f deg; its (u, v, r) replayed captive after the first %.0f s, "
           "mean +- 95 %%, and the change against the default paired seed by seed (negative: more "
           "resistance, more damping)\n| resolution | ice resistance, kN | ice yaw damping -N_r, "
           "GN m s |\n|---|---|---|\n", path_h, touch, clear, n, mo[0], co[0], mo[1], co[1],
           PATH_SETTLE);
    for (int q = 0; q < 6; q++)
        printf("| %s | %.1f +- %.1f (%+.1f +- %.1f %%) | %.3f +- %.3f (%+.1f +- %.1f %%) |\n",
               lines[q].label, -m[q][0] / 1e3, ci[q][0] / 1e3, dm[q][0], dci[q][0],
               -m[q][1] / 1e9, ci[q][1] / 1e9, dm[q][1], dci[q][1]);
    printf("{\"path\":{\"ship\":\"healy\",\"h_m\":%g,\"seeds\":%d,"
           "\"steep_contact_tolerance_m\":%g,\"steep_clear_depth_m\":%g,"
           "\"overshoot1_deg\":[%.4f,%.4f],\"overshoot2_deg\":[%.4f,%.4f]",
           path_h, n, touch, clear, mo[0], co[0], mo[1], co[1]);
    static const char *const what[2] = {"X", "N_r"};
    for (int q = 0; q < 6; q++)
        for (int j = 0; j < 2; j++)
            printf(",\"%s_%s\":[%.5g,%.3g,%.2f,%.2f]", what[j], keys[q], m[q][j], ci[q][j],
                   dm[q][j], dci[q][j]);
    printf("}}\n");
    return 0;
}

/* ---- where the thin-ice arm's panel change lies: the aft body's contact ---- */

/* The Healy's captive arm of R 2.5 L in 0.3 m ice at 3 m/s (the panel study's), stepped by hand
 * as ihi_captive_run steps it (commit, then query with the panels' detail, the pose advanced by
 * the midpoint rule; the mean N is checked against ihi_captive_run's), at the hull's panel length
 * times pf and the field's cell times cf. Over the window, per pose: o[0] the ice yaw moment;
 * on the aft body's sides (x < 0, slope above 60 deg), o[1] the yaw moment of the panels'
 * horizontal crushing force, o[2] their crushed area (the model's contact), o[3] the panels in
 * contact; and the same sides' overlap with the ice as the hull's own waterline segments have
 * it, sampled at 16 points a panel where the hull advances into the ice: o[4] its area (the
 * sampled length in intact ice times h / sin(slope)), o[5] the same within the steep contact
 * tolerance of the edge. */
#define CONTACT_SUB 16
typedef struct contact_ctx {
    const ihi_waterline_node *w;
    int32_t np;
    double h, touch, steep, sum[6];
} contact_ctx;

static int contact_pose(void *ctx, const ihi_ice_field *f, const ihi_state *s,
                        const ihi_ice_forces *fo, const ihi_ice_node *nd)
{
    (void)fo;
    contact_ctx *c = ctx;
    const double cs = cos(s->psi), sn = sin(s->psi);
    for (int32_t i = 0; i < c->np; i++) {
        const ihi_waterline_node *wi = &c->w[i];
        if (!(wi->x < 0.0 && wi->slope > c->steep))
            continue;
        double lc = c->h / sin(wi->slope), ds = wi->length / CONTACT_SUB;
        if (nd[i].contact) {
            double fh = nd[i].crushing * sin(wi->slope);
            c->sum[1] -= fh * (wi->x * wi->ny - wi->y * wi->nx);
            c->sum[2] += nd[i].area;
            c->sum[3] += 1.0;
        }
        for (int q = 0; q < CONTACT_SUB; q++) {
            double tau = ((q + 0.5) / CONTACT_SUB - 0.5) * wi->length, psi;
            double bx = wi->x + tau * wi->tx, by = wi->y + tau * wi->ty;
            if (!((s->u - s->r * by) * wi->nx + s->r * bx * wi->ny > 0.0))
                continue; /* not advancing into the ice */
            if (ihi_ice_field_distance(f, s->x0 + bx * cs - by * sn, s->y0 + bx * sn + by * cs,
                                       &psi) != IHI_OK)
                return 1;
            c->sum[4] += psi > 0.0 ? ds * lc : 0.0;
            c->sum[5] += psi > -c->touch ? ds * lc : 0.0;
        }
    }
    return 0;
}

static int contact_run(double pf, double cf, double touch, uint64_t seed, double o[6])
{
    ihi_hull *hull;
    ihi_hull_particulars p;
    if (preset_hull_at("healy", pf, &hull, &p))
        return 1; /* (no hull is left on a failure) */
    int32_t np = ihi_hull_waterline_count(hull), got = 0;
    ihi_waterline_node *w = malloc((size_t)np * sizeof *w);
    contact_ctx c = {.w = w, .np = np, .h = 0.3, .touch = touch,
                     .steep = 60.0 * 3.14159265358979 / 180.0};
    int rc = !w || ihi_hull_get_waterline(hull, w, np, &got) != IHI_OK;
    ihi_ice_field_def fd;
    level_ice_edge(&fd, c.h, 500e3, 0.1, seed, 0.0);
    study_steep(&fd); /* (its tolerance is touch) */
    rc = rc || cell_times(&fd, cf);
    ihi_captive_def cd;
    captive_window(&p, 3.0, 2.5 * p.lpp, 0.02, &cd);
    long nwin = 0;
    rc = rc || arm_by_hand(hull, &fd, &cd, contact_pose, &c, &nwin, &o[0], "contact");
    for (int j = 1; j < 6; j++)
        o[j] = nwin ? c.sum[j] / (double)nwin : 0.0;
    ihi_hull_destroy(hull);
    free(w);
    return rc;
}

static int contact_study(int n)
{
    static const struct {
        const char *label;
        double pf, cf;
    } rs[4] = {{"default", 1.0, 1.0},
               {"half panel", 0.5, 1.0},
               {"quarter panel", 0.25, 1.0},
               {"quarter cell", 1.0, 0.25}};
    static double x[4][6][CONV_MAX];
    double m[4][6], ci[4][6], dm[4] = {0}, dci[4] = {0};
    double touch, clear;
    study_steep_values(&touch, &clear);
    printf("Healy, captive arm R 2.5 L in 0.3 m ice at 3 m/s (dt 0.02 s, steep_contact_tolerance "
           "%g m", touch);
    if (steep_clear >= 0.0)
        printf(", steep_clear_depth %g m", clear);
    printf("), %d seeds, mean per pose +- 95 %%; the aft body's sides (x < 0, slope above 60 "
           "deg): the model's crushing N and contact, and the overlap of the hull's own segments "
           "with the ice where they advance (16 samples a panel)\n"
           "| resolution | ice N, MN m (change, paired) | aft sides' crushing N, MN m | model's "
           "contact area, m^2 | panels in contact | overlap area, m^2 | overlap within the "
           "tolerance, m^2 |\n|---|---|---|---|---|---|---|\n", n);
    for (int q = 0; q < 4; q++) {
        for (int sd = 0; sd < n; sd++) {
            double o[6];
            if (contact_run(rs[q].pf, rs[q].cf, touch, (uint64_t)sd + 1, o))
                return 1;
            for (int j = 0; j < 6; j++)
                x[q][j][sd] = o[j];
        }
        for (int j = 0; j < 6; j++)
            mean_ci95(x[q][j], n, &m[q][j], &ci[q][j]);
        double d[CONV_MAX]; /* N's change against the default, seed by seed, in % of its mean */
        for (int sd = 0; sd < n; sd++)
            d[sd] = 100.0 * (x[q][0][sd] - x[0][0][sd]) / fabs(m[0][0]);
        if (q > 0)
            mean_ci95(d, n, &dm[q], &dci[q]);
        printf("| %s | %.2f +- %.2f (%+.1f +- %.1f %%) | %.2f +- %.2f | %.3f +- %.3f | %.1f | "
               "%.3f +- %.3f | %.3f +- %.3f |\n", rs[q].label, m[q][0] / 1e6, ci[q][0] / 1e6,
               dm[q], dci[q], m[q][1] / 1e6, ci[q][1] / 1e6, m[q][2], ci[q][2], m[q][3], m[q][4],
               ci[q][4], m[q][5], ci[q][5]);
        fflush(stdout);
    }
    printf("{\"contact\":{\"ship\":\"healy\",\"h_m\":0.3,\"v_mps\":3.0,\"radius_L\":2.5,"
           "\"seeds\":%d,\"steep_contact_tolerance_m\":%g,", n, touch);
    if (steep_clear >= 0.0)
        printf("\"steep_clear_depth_m\":%g,", clear);
    printf("\"runs\":[");
    for (int q = 0; q < 4; q++)
        printf("%s{\"resolution\":\"%s\",\"N_MNm\":[%.3f,%.3f],\"N_change_pct\":[%.2f,%.2f],"
               "\"aft_crushing_N_MNm\":[%.3f,%.3f],"
               "\"model_area_m2\":[%.4f,%.4f],\"overlap_area_m2\":[%.4f,%.4f],"
               "\"overlap_within_tolerance_m2\":[%.4f,%.4f]}", q ? "," : "", rs[q].label,
               m[q][0] / 1e6, ci[q][0] / 1e6, dm[q], dci[q], m[q][1] / 1e6, ci[q][1] / 1e6,
               m[q][2], ci[q][2], m[q][4], ci[q][4], m[q][5], ci[q][5]);
    printf("]}}\n");
    return 0;
}

/* ---- a fleet's step in thin ice at speed ---- */

/* Two Healys abreast, 40 m apart (their channels' edges meeting), at full power from 6.6 m/s
 * into 0.3 m ice, stepped together by ihi_fleet_step at dt with both ships' coupling: the mean
 * speed of the two over the 60 s after the hulls are in (20 s). */
static int fleet_run(const ihi_hull *hull, const ihi_hull_particulars *p, int32_t coupling,
                     double dt, uint64_t seed, double *speed)
{
    ihi_ship *s[2] = {NULL, NULL};
    ihi_ice_field *f = NULL;
    ihi_ice_field_def fd;
    level_ice_edge(&fd, 0.3, 500e3, 0.1, seed, p->x_fwd + 0.5);
    double P;
    int rc = ihi_preset_power("healy", &P) != IHI_OK || ihi_ice_field_create(&fd, &f) != IHI_OK;
    for (int k = 0; k < 2 && !rc; k++) {
        ihi_ship_def sd;
        rc = ihi_preset_ship_def("healy", hull, &sd) != IHI_OK;
        sd.initial.u = 6.6, sd.initial.y0 = 40.0 * k, sd.ice_coupling = coupling;
        rc = rc || ihi_ship_create(&sd, &s[k]) != IHI_OK ||
             ihi_ship_set_propulsion(s[k], IHI_PROPULSION_POWER, P) != IHI_OK;
    }
    const long entry = llround(20.0 / dt), steps = llround(80.0 / dt);
    double sum = 0.0;
    for (long i = 1; i <= steps && !rc; i++) {
        rc = ihi_fleet_step(s, 2, f, dt) != IHI_OK;
        for (int k = 0; k < 2 && !rc && i > entry; k++) {
            ihi_state st;
            ihi_ship_get_state(s[k], &st);
            sum += st.u;
        }
    }
    if (rc)
        fprintf(stderr, "validate_ice fleet: %s\n", ihi_last_error());
    *speed = sum / (2.0 * (double)(steps - entry));
    for (int k = 0; k < 2; k++)
        ihi_ship_destroy(s[k]);
    ihi_ice_field_destroy(f);
    return rc;
}

static int fleet_study(int n)
{
    static const struct {
        int32_t coupling;
        const char *name;
    } cp[2] = {{IHI_ICE_COUPLING_STAGE_COMMITS, "stage_commits"},
               {IHI_ICE_COUPLING_STAGES, "stages"}};
    static const double dts[3] = {0.02, 0.01, 0.005}; /* the change is against the last */
    static double u[2][3][CONV_MAX];
    double m[2][3], ci[2][3], dm[2][3], dci[2][3];
    ship_ctx c;
    if (ship_open("healy", &c))
        return 1;
    printf("Two Healys abreast 40 m apart, one fleet, full power from 6.6 m/s into 0.3 m ice, "
           "%d seeds: mean speed over 60 s (+- 95 %%), its change against dt 0.005 s paired "
           "seed by seed\n| ships' coupling | dt | mean speed | change |\n|---|---|---|---|\n",
           n);
    for (int k = 0; k < 2; k++) {
        for (int q = 0; q < 3; q++) {
            for (int sd = 0; sd < n; sd++)
                if (fleet_run(c.hull, &c.p, cp[k].coupling, dts[q], (uint64_t)sd + 1,
                              &u[k][q][sd])) {
                    ihi_hull_destroy(c.hull);
                    return 1;
                }
            mean_ci95(u[k][q], n, &m[k][q], &ci[k][q]);
        }
        for (int q = 0; q < 3; q++) {
            double d[CONV_MAX];
            for (int sd = 0; sd < n; sd++)
                d[sd] = 100.0 * (u[k][q][sd] - u[k][2][sd]) / m[k][2];
            mean_ci95(d, n, &dm[k][q], &dci[k][q]);
            printf("| %s | %g s | %.4f +- %.4f m/s | %+.2f +- %.2f %% |\n", cp[k].name, dts[q],
                   m[k][q], ci[k][q], dm[k][q], dci[k][q]);
        }
    }
    ihi_hull_destroy(c.hull);
    printf("{\"fleet\":{\"ships\":2,\"h_m\":0.3,\"u0_mps\":6.6,\"seeds\":%d", n);
    for (int k = 0; k < 2; k++) {
        printf(",\"%s\":[", cp[k].name);
        for (int q = 0; q < 3; q++)
            printf("%s{\"dt_s\":%g,\"speed_mps\":[%.4f,%.4f],\"change_pct\":[%.2f,%.2f]}",
                   q ? "," : "", dts[q], m[k][q], ci[k][q], dm[k][q], dci[k][q]);
        printf("]");
    }
    printf("}}\n");
    return 0;
}

int main(int argc, char **argv)
{
    const char *only = argc > 1 && strcmp(argv[1], "all") != 0 ? argv[1] : NULL;
    /* `validate_ice walls|step|fine|fleet|panel|contact|joint [seeds]`: one study alone,
     * 2..CONV_MAX seeds; panel, contact and joint take the steep faces' tolerance and clearing
     * depth after it */
    static const struct {
        const char *name;
        int seeds, steep;
        int (*run)(int);
    } studies[] = {{"walls", 8, 0, walls},          {"step", 8, 0, step_study},
                   {"fine", 6, 0, fine},            {"fleet", 8, 0, fleet_study},
                   {"panel", 8, 1, panel_study},    {"contact", 16, 1, contact_study},
                   {"joint", 16, 1, joint_study},   {"path", 16, 1, path_study}};
    for (size_t k = 0; only && k < sizeof studies / sizeof studies[0]; k++) {
        if (strcmp(only, studies[k].name) != 0)
            continue;
        int n = argc > 2 ? atoi(argv[2]) : studies[k].seeds;
        if (studies[k].steep && argc > 3) {
            steep_touch = atof(argv[3]); /* (0: the library's) */
            if (!(steep_touch >= 0.0 && steep_touch <= 1.0)) {
                fprintf(stderr, "validate_ice %s: the tolerance must be in (0, 1] m, or 0 for "
                                "the library's\n", studies[k].name);
                return 2;
            }
        }
        if (studies[k].steep && argc > 4) {
            steep_clear = atof(argv[4]);
            if (!(steep_clear >= 0.0 && steep_clear <= 1.0)) {
                fprintf(stderr, "validate_ice %s: the clearing depth must be in [0, 1] m\n",
                        studies[k].name);
                return 2;
            }
        }
        if (studies[k].run == path_study && argc > 5) {
            path_h = atof(argv[5]);
            if (!(path_h >= 0.1 && path_h <= 2.0)) {
                fprintf(stderr, "validate_ice path: the ice must be 0.1-2 m thick\n");
                return 2;
            }
        }
        if (n < 2 || n > CONV_MAX) {
            fprintf(stderr, "validate_ice %s: seeds must be 2..%d\n", studies[k].name, CONV_MAX);
            return 2;
        }
        return studies[k].run(n);
    }
    /* `validate_ice convergence [seeds]`: the convergence table alone, with up to CONV_MAX seeds */
    const int conv_only = only && strcmp(only, "convergence") == 0;
    int seeds = argc > 2 ? atoi(argv[2]) : 3;
    if (seeds < 1 || seeds > (conv_only ? CONV_MAX : 9)) {
        fprintf(stderr, "validate_ice: seeds must be 1..%d\n", conv_only ? CONV_MAX : 9);
        return 2;
    }
    cusp_length = argc > 3 ? atof(argv[3]) : 0.0;
    double ratio_l[NS][9], ratio_r[NS][9], mean_kn[NS][9], ci_kn[NS][9];
    int have[NS] = {0};
    if (!conv_only) {
        printf("Straight captive runs in level ice: sigma_f 500 kPa, sigma_c 1.28 MPa, E 5 GPa, "
               "mu 0.1, %d seeds each\n", seeds);
        printf("| ship | h m | V m/s | IHI kN (95 %% CI) | Lindqvist kN | Riska kN | IHI/L "
               "| IHI/R |\n");
        printf("|---|---|---|---|---|---|---|---|\n");
    }
    for (int s = 0; s < NS; s++) {
        if (conv_only || (only && strcmp(only, ships[s]) != 0))
            continue;
        ship_ctx c;
        if (ship_open(ships[s], &c))
            return 1;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double x[9], ci;
                for (int k = 0; k < seeds; k++)
                    if (resistance(&c, H[i], V[j], 500e3, 0.1, (uint64_t)k + 1, &x[k], &ci))
                        return 1;
                int q = 3 * i + j;
                mean_ci95(x, seeds, &mean_kn[s][q], &ci_kn[s][q]);
                mean_kn[s][q] /= 1e3, ci_kn[s][q] /= 1e3;
                ihi_ice_resistance lq, rk = {.struct_size = sizeof rk};
                if (lindqvist(&c, H[i], 500e3, V[j], &lq) ||
                    ihi_riska_resistance(c.p.lwl, c.p.beam, c.p.draft_mean,
                                         c.p.parallel_midbody_length, c.p.bow_length,
                                         c.p.stem_angle, H[i], V[j], &rk) != IHI_OK)
                    return 1;
                ratio_l[s][q] = mean_kn[s][q] / (lq.total / 1e3);
                ratio_r[s][q] = mean_kn[s][q] / (rk.total / 1e3);
                printf("| %s | %.1f | %.0f | %.0f (+-%.0f) | %.0f | %.0f | %.2f | %.2f |\n",
                       ships[s], H[i], V[j], mean_kn[s][q], ci_kn[s][q], lq.total / 1e3,
                       rk.total / 1e3, ratio_l[s][q], ratio_r[s][q]);
                fflush(stdout);
            }
        have[s] = 1;
        ihi_hull_destroy(c.hull);
    }
    /* the seed's Mackinaw condition (Fig. 8: OSIS-IHI below 1 MN over 0.39-2.51 m/s) */
    static const double mv[4] = {0.39, 1.0, 1.75, 2.51};
    double mk[4], mkci[4];
    int do_mack = !conv_only && (!only || strcmp(only, "mackinaw") == 0);
    if (do_mack) {
        ship_ctx c;
        if (ship_open("mackinaw", &c))
            return 1;
        printf("Mackinaw, 1 m ice, sigma_f 650 kPa, mu 0.05 (seed Fig. 8: OSIS-IHI below 1 MN):\n");
        for (int j = 0; j < 4; j++) {
            double x[9], ci;
            for (int k = 0; k < seeds; k++)
                if (resistance(&c, 1.0, mv[j], 650e3, 0.05, (uint64_t)k + 1, &x[k], &ci))
                    return 1;
            mean_ci95(x, seeds, &mk[j], &mkci[j]);
            printf("  V %.2f m/s: %.0f +- %.0f kN\n", mv[j], mk[j] / 1e3, mkci[j] / 1e3);
        }
        ihi_hull_destroy(c.hull);
    }
    /* the thickness at 3 knots */
    double h3[NS], h3r[NS]; /* at 500 kPa, and at the rating's strength where it is stated */
    double h3l[NS];         /* Lindqvist's against the preset's thrust, at 500 kPa */
    int do_h3 = !conv_only;
    if (do_h3)
        printf("Thickness broken at 3 kn at full power (mean speed over the last 250 s of 400 s, %d "
           "seeds, bisection to 0.05 m):\n", seeds);
    for (int s = 0; s < NS; s++) {
        h3[s] = NAN;
        if (conv_only || (only && strcmp(only, ships[s]) != 0))
            continue;
        ship_ctx c;
        h3r[s] = NAN;
        if (ship_open(ships[s], &c) || h_at_3kn(ships[s], &c, seeds, 500e3, &h3[s]) ||
            h_at_3kn_lindqvist(ships[s], &c, 500e3, &h3l[s]) ||
            (ratings[s].sigma_f > 0.0 &&
             h_at_3kn(ships[s], &c, seeds, ratings[s].sigma_f, &h3r[s])))
            return 1;
        ihi_hull_destroy(c.hull);
        printf("  %-16s Lindqvist against the preset's thrust: %.2f m;", ships[s], h3l[s]);
        if (ratings[s].h > 0.0 && ratings[s].sigma_f > 0.0)
            printf(" IHI %.2f m (%.2f m at the rating's %.0f kPa); published %.2f m at %.0f kn "
                   "(%s)\n",
                   h3[s], h3r[s], ratings[s].sigma_f / 1e3, ratings[s].h, ratings[s].knots,
                   ratings[s].source);
        else if (ratings[s].h > 0.0)
            printf(" IHI %.2f m; published %.2f m at %.0f kn (%s)\n", h3[s], ratings[s].h,
                   ratings[s].knots, ratings[s].source);
        else
            printf(" IHI %.2f m; no published rating found\n", h3[s]);
    }
    /* convergence: two hulls, four resolutions, `cseeds` seeds each */
    const char *conv_ships[2] = {"healy", "agulhas_ii"};
    int cseeds = conv_only ? seeds : 2 * seeds;
    double cm[2][2][NCONV][3], cci[2][2][NCONV][3]; /* ship, straight/arm, case, X Y N */
    /* every seed's value, for the change against the default paired seed by seed (the same
     * seeds on every line), and that change in % of the default's mean with its 95 % CI */
    static double xs[2][2][NCONV][3][CONV_MAX];
    double dm[2][2][NCONV][3] = {{{{0}}}}, dci[2][2][NCONV][3] = {{{{0}}}};
    int do_conv = !only || conv_only;
    if (do_conv) {
        printf("Convergence: 1 m ice, 2 m/s, %d seeds; mean +- 95 %% over seeds (kN, MN m)\n",
               cseeds);
        printf("| ship | run | resolution | X | Y | N |\n|---|---|---|---|---|---|\n");
        for (int s = 0; s < 2; s++) {
            ship_ctx c;
            if (ship_open(conv_ships[s], &c))
                return 1;
            double R = 2.5 * c.p.lpp;
            ihi_hull_destroy(c.hull);
            for (int a = 0; a < 2; a++)
                for (int q = 0; q < NCONV; q++) {
                    double(*x)[CONV_MAX] = xs[s][a][q];
                    for (int k = 0; k < cseeds; k++) {
                        double f[3];
                        if (conv_run(conv_ships[s], &conv_cases[q], a ? R : 0.0, (uint64_t)k + 1,
                                     f))
                            return 1;
                        for (int j = 0; j < 3; j++)
                            x[j][k] = f[j];
                    }
                    for (int j = 0; j < 3; j++) {
                        mean_ci95(x[j], cseeds, &cm[s][a][q][j], &cci[s][a][q][j]);
                        double d[CONV_MAX], ref = cm[s][a][0][j];
                        for (int k = 0; k < cseeds; k++)
                            d[k] = 100.0 * (x[j][k] - xs[s][a][0][j][k]) / ref;
                        if (q > 0 && ref != 0.0)
                            mean_ci95(d, cseeds, &dm[s][a][q][j], &dci[s][a][q][j]);
                    }
                    printf("| %s | %s | %s | %.0f +- %.0f | %.0f +- %.0f | %.1f +- %.1f |\n",
                           conv_ships[s], a ? "arm R 2.5 L" : "straight", conv_cases[q].label,
                           cm[s][a][q][0] / 1e3, cci[s][a][q][0] / 1e3, cm[s][a][q][1] / 1e3,
                           cci[s][a][q][1] / 1e3, cm[s][a][q][2] / 1e6, cci[s][a][q][2] / 1e6);
                    fflush(stdout);
                }
        }
    }
    if (do_conv) {
        printf("Change against the default, paired seed by seed (%% of the default's mean, 95 %% "
               "CI)\n| ship | run | resolution | X | Y | N |\n|---|---|---|---|---|---|\n");
        for (int s = 0; s < 2; s++)
            for (int a = 0; a < 2; a++)
                for (int q = 1; q < NCONV; q++)
                    printf("| %s | %s | %s | %+.1f +- %.1f | %+.1f +- %.1f | %+.1f +- %.1f |\n",
                           conv_ships[s], a ? "arm R 2.5 L" : "straight", conv_cases[q].label,
                           dm[s][a][q][0], dci[s][a][q][0], dm[s][a][q][1], dci[s][a][q][1],
                           dm[s][a][q][2], dci[s][a][q][2]);
    }
    printf("{\"seeds\":%d,\"presets\":{", seeds);
    int first = 1;
    for (int s = 0; s < NS; s++) {
        if (!have[s])
            continue;
        double lo_l = INFINITY, hi_l = -INFINITY, lo_r = INFINITY, hi_r = -INFINITY, ml = 0, mr = 0;
        for (int q = 0; q < 9; q++) {
            lo_l = fmin(lo_l, ratio_l[s][q]), hi_l = fmax(hi_l, ratio_l[s][q]);
            lo_r = fmin(lo_r, ratio_r[s][q]), hi_r = fmax(hi_r, ratio_r[s][q]);
            ml += ratio_l[s][q] / 9, mr += ratio_r[s][q] / 9;
        }
        printf("%s\"%s\":{\"ihi_lindqvist\":{\"mean\":%.3f,\"min\":%.3f,\"max\":%.3f},"
               "\"ihi_riska\":{\"mean\":%.3f,\"min\":%.3f,\"max\":%.3f},\"ihi_kN\":[",
               first ? "" : ",", ships[s], ml, lo_l, hi_l, mr, lo_r, hi_r);
        for (int q = 0; q < 9; q++)
            printf("%s[%.1f,%.1f]", q ? "," : "", mean_kn[s][q], ci_kn[s][q]);
        printf("]}");
        first = 0;
    }
    printf("}");
    if (do_mack) {
        printf(",\"mackinaw_fig8\":{\"v_mps\":[0.39,1.0,1.75,2.51],\"ihi_kN\":[");
        for (int j = 0; j < 4; j++)
            printf("%s[%.1f,%.1f]", j ? "," : "", mk[j] / 1e3, mkci[j] / 1e3);
        printf("],\"seed_range_kN\":[0,1000]}");
    }
    if (do_h3) {
        printf(",\"h_at_3kn_m\":{");
        first = 1;
        for (int s = 0; s < NS; s++) {
            if (isnan(h3[s]))
                continue;
            printf("%s\"%s\":{\"ihi\":%.3f,\"lindqvist_own_thrust\":%.3f,\"published\":",
                   first ? "" : ",", ships[s], h3[s], h3l[s]);
            if (ratings[s].h > 0.0 && ratings[s].sigma_f > 0.0)
                printf("{\"h_m\":%.2f,\"knots\":%.0f,\"sigma_f_kPa\":%.0f,\"source\":\"%s\"},"
                       "\"ihi_at_rated_strength\":%.3f}",
                       ratings[s].h, ratings[s].knots, ratings[s].sigma_f / 1e3, ratings[s].source,
                       h3r[s]);
            else if (ratings[s].h > 0.0)
                printf("{\"h_m\":%.2f,\"knots\":%.0f,\"source\":\"%s\"}}", ratings[s].h,
                       ratings[s].knots, ratings[s].source);
            else
                printf("null}");
            first = 0;
        }
        printf("}");
    }
    if (do_conv) {
        printf(",\"convergence\":{\"h_m\":1.0,\"v_mps\":2.0,\"seeds\":%d", cseeds);
        for (int s = 0; s < 2; s++)
            for (int a = 0; a < 2; a++) {
                printf(",\"%s_%s\":{", conv_ships[s], a ? "arm" : "straight");
                for (int q = 0; q < NCONV; q++) {
                    printf("%s\"%s\":{", q ? "," : "", conv_cases[q].label);
                    static const char *comp[3] = {"X", "Y", "N"};
                    for (int j = 0; j < 3; j++) {
                        double ref = cm[s][a][0][j];
                        printf("%s\"%s\":[%.4g,%.3g,%.2f,%.2f]", j ? "," : "", comp[j],
                               cm[s][a][q][j], cci[s][a][q][j], 100.0 * (cm[s][a][q][j] / ref - 1.0),
                               dci[s][a][q][j]);
                    }
                    printf("}");
                }
                printf("}");
            }
        printf("}");
    }
    printf("}\n");
    return 0;
}
