/* Laws the ice model obeys, over every preset icebreaker. Each ice result is a statistic, so
 * each law is judged against the uncertainty the runs report (seeds of the cusp draws):
 * - the mean resistance rises with the thickness at a fixed speed, and with the speed at a fixed
 *   thickness;
 * - straight symmetric motion gives no mean sway force or yaw moment;
 * - level ice never does work on a ship: the power of the ice force is never positive, a ship
 *   under ahead power is not pushed astern, and one at rest against the ice does not drift;
 * - the mean forces of a captive turn change by at most 5 % (beyond their uncertainty) when
 *   the channel cell or the panel length is halved, and a straight run's resistance when the
 *   cell is quartered; so do the ice resistance and yaw damping along a free thin-ice
 *   zig-zag's own path at half the panel. */
#include "test_util.h"

#define NSHIP 6
static const char *ships[NSHIP] = {"healy", "terry_fox", "pierre_radisson", "mackinaw", "araon",
                                   "agulhas_ii"};

/* A captive run of the preset in level ice h, fresh ice from the stem at x0 = 0; kind straight
 * (radius 0) or a rotating arm; over `dist` metres of window. sigma_f and mu 0: level_ice_def's
 * 500 kPa and 0.1. */
typedef struct run_spec {
    const char *ship;
    double h, speed, radius, dist, cell, spacing;
    uint64_t seed;
    double sigma_f, mu, dt; /* dt 0: 0.01 s above 2.5 m/s, 0.02 s below */
} run_spec;

static ihi_captive_result captive(const run_spec *r)
{
    ihi_hull_def hd;
    ASSERT_OK(ihi_preset_hull_def(r->ship, &hd));
    if (r->spacing > 0.0)
        hd.node_spacing = r->spacing;
    ihi_hull *hull;
    ASSERT_OK(ihi_hull_create(&hd, &hull));
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(hull, &p));
    ihi_ice_field_def fd;
    level_ice_def(&fd, r->h);
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = 0.0, fd.seed = r->seed;
    fd.cell_size = r->cell;
    if (r->sigma_f > 0.0)
        fd.flexural_strength = r->sigma_f;
    if (r->mu > 0.0)
        fd.friction = r->mu;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, r->radius != 0.0 ? IHI_CAPTIVE_ROTATING_ARM : IHI_CAPTIVE_STRAIGHT);
    cd.speed = r->speed, cd.radius = r->radius;
    cd.x0 = -p.x_fwd - 1.0;
    cd.dt = r->dt > 0.0 ? r->dt : r->speed > 2.5 ? 0.01 : 0.02;
    /* the window starts once the whole hull is in the channel (a quarter turn on the arm) */
    double entry = r->radius != 0.0 ? 0.35 * 3.14159265358979 * fabs(r->radius) : p.lpp + 10.0;
    cd.window_start = entry / r->speed;
    cd.duration = (entry + r->dist) / r->speed;
    ihi_captive_result res = {.struct_size = sizeof res};
    ASSERT_OK(ihi_captive_run(hull, f, &cd, &res));
    ihi_ice_field_destroy(f);
    ihi_hull_destroy(hull);
    return res;
}

/* A mean and its standard error. */
typedef struct stat {
    double mean, se;
} stat;

/* Of n values (n >= 2). */
static stat mean_se(const double *x, int n)
{
    double m = 0.0, v = 0.0;
    for (int q = 0; q < n; q++)
        m += x[q] / n;
    for (int q = 0; q < n; q++)
        v += (x[q] - m) * (x[q] - m) / (n - 1);
    return (stat){m, sqrt(v / n)};
}

/* Over n seeds, of component k of the mean force. */
static stat over_seeds(run_spec r, int n, int k)
{
    double x[16];
    for (int q = 0; q < n; q++) {
        r.seed = (uint64_t)q + 1;
        ihi_captive_result res = captive(&r);
        x[q] = res.mean[k];
    }
    return mean_se(x, n);
}

static void resistance_rises_with_thickness_and_speed(void **state)
{
    (void)state;
    const double hs[4] = {0.3, 0.8, 1.5, 2.5}, vs[3] = {0.5, 2.0, 5.0};
    for (int s = 0; s < NSHIP; s++) {
        stat rh[4], rv[3];
        for (int i = 0; i < 4; i++)
            rh[i] = over_seeds((run_spec){ships[s], hs[i], 2.0, 0.0, 200.0, 0, 0, 0, 0, 0, 0},
                               3, 0);
        for (int j = 0; j < 3; j++)
            rv[j] = over_seeds((run_spec){ships[s], 1.0, vs[j], 0.0, 200.0, 0, 0, 0, 0, 0, 0},
                               3, 0);
        print_message("%-16s R (kN) at 2 m/s, h 0.3/0.8/1.5/2.5 m: %.0f %.0f %.0f %.0f; at 1 m, "
                      "V 0.5/2/5 m/s: %.0f %.0f %.0f\n", ships[s], -rh[0].mean / 1e3,
                      -rh[1].mean / 1e3, -rh[2].mean / 1e3, -rh[3].mean / 1e3, -rv[0].mean / 1e3,
                      -rv[1].mean / 1e3, -rv[2].mean / 1e3);
        /* X < 0 is resistance: each step up in h or V makes it larger, within 2 standard errors
         * of the difference, and the ends differ beyond any doubt */
        for (int i = 0; i + 1 < 4; i++)
            assert_true(-rh[i + 1].mean > -rh[i].mean - 2.0 * hypot(rh[i].se, rh[i + 1].se));
        for (int j = 0; j + 1 < 3; j++)
            assert_true(-rv[j + 1].mean > -rv[j].mean - 2.0 * hypot(rv[j].se, rv[j + 1].se));
        assert_true(-rh[3].mean > 2.0 * -rh[0].mean);
        assert_true(-rv[2].mean > 1.2 * -rv[0].mean);
    }
}

static void straight_runs_have_no_mean_sway_or_yaw(void **state)
{
    (void)state;
    for (int s = 0; s < NSHIP; s++) {
        enum { N = 10 };
        run_spec r = {ships[s], 1.0, 2.0, 0.0, 250.0, 0, 0, 0, 0, 0, 0};
        double y[N], n[N], my = 0.0, mn = 0.0, vy = 0.0, vn = 0.0, mx = 0.0;
        for (int q = 0; q < N; q++) {
            r.seed = (uint64_t)q + 1;
            ihi_captive_result res = captive(&r);
            y[q] = res.mean[1], n[q] = res.mean[2];
            my += y[q] / N, mn += n[q] / N, mx += res.mean[0] / N;
        }
        for (int q = 0; q < N; q++)
            vy += (y[q] - my) * (y[q] - my) / (N - 1), vn += (n[q] - mn) * (n[q] - mn) / (N - 1);
        /* a two-sided t test at 99 % over 10 seeds (t = 3.250) */
        print_message("%-16s X %.0f kN, Y %.0f +- %.0f kN, N %.1f +- %.1f MN m (99 %%)\n",
                      ships[s], mx / 1e3, my / 1e3, 3.250 * sqrt(vy / N) / 1e3, mn / 1e6,
                      3.250 * sqrt(vn / N) / 1e6);
        assert_true(fabs(my) <= 3.250 * sqrt(vy / N));
        assert_true(fabs(mn) <= 3.250 * sqrt(vn / N));
    }
}

/* A free run with the ice force's power checked at every step. */
static ihi_ship *power_ship(const char *name, const ihi_hull *h, double u, double power_share)
{
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def(name, h, &sd));
    sd.initial.u = u;
    ihi_ship *s;
    ASSERT_OK(ihi_ship_create(&sd, &s));
    double P;
    ASSERT_OK(ihi_preset_power(name, &P));
    ASSERT_OK(ihi_ship_set_propulsion(s, IHI_PROPULSION_POWER, power_share * P));
    return s;
}

/* Thickness that varies from 0.5 to 2.5 m over tens of metres. */
static double rough(double x, double y, void *ud)
{
    (void)ud;
    return 1.5 + 0.6 * sin(0.07 * x) * cos(0.05 * y) + 0.4 * sin(0.31 * x + 0.2 * y);
}

static void ice_never_does_work_on_the_ship(void **state)
{
    (void)state;
    for (int s = 0; s < NSHIP; s++) {
        ihi_hull *h = preset_hull(ships[s]);
        ihi_hull_particulars p = {.struct_size = sizeof p};
        ASSERT_OK(ihi_hull_get_particulars(h, &p));
        ihi_ice_field_def fd;
        level_ice_def(&fd, 1.5);
        fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5, fd.seed = 5;
        fd.thickness_fn = rough;
        ihi_ice_field *f;
        ASSERT_OK(ihi_ice_field_create(&fd, &f));
        /* full ahead, rudder hard over after a minute: the power of the ice force, at the state
         * of every step, is never positive */
        ihi_ship *ship = power_ship(ships[s], h, 3.0, 1.0);
        double umin = 1e9, worst = -INFINITY, work = 0.0;
        for (int i = 0; i < 6000; i++) {
            if (i == 3000)
                ASSERT_OK(ihi_ship_set_rudder_order(ship, deg(35)));
            ASSERT_OK(ihi_ship_step_in_ice(ship, f, 0.02));
            ihi_state st;
            ASSERT_OK(ihi_ship_get_state(ship, &st));
            ihi_forces fo = {.struct_size = sizeof fo};
            ASSERT_OK(ihi_ship_query_forces_in_ice(ship, f, NULL, &fo));
            double P = fo.ice[0] * st.u + fo.ice[1] * st.v + fo.ice[2] * st.r;
            double scale = 1e-9 * (fabs(fo.ice[0]) + fabs(fo.ice[1]) + fabs(fo.ice[2]) / p.lpp) *
                           (fabs(st.u) + fabs(st.v) + fabs(st.r) * p.lpp);
            worst = fmax(worst, P - scale);
            work += P * 0.02;
            umin = fmin(umin, st.u);
        }
        ihi_ship_destroy(ship);
        print_message("%-16s rough ice, full ahead, then hard over: ice work %.1f MJ, largest "
                      "power %.3g W, u min %.3f m/s\n", ships[s], work / 1e6, worst, umin);
        assert_true(worst <= 0.0);
        assert_true(umin > -1e-3); /* not pushed astern */
        /* at rest against that ice, unpowered: no drift */
        ihi_ship *idle = power_ship(ships[s], h, 0.0, 0.0);
        ihi_state s0, s1;
        ASSERT_OK(ihi_ship_get_state(idle, &s0));
        for (int i = 0; i < 3000; i++)
            ASSERT_OK(ihi_ship_step_in_ice(idle, f, 0.2));
        ASSERT_OK(ihi_ship_get_state(idle, &s1));
        double drift = hypot(s1.x0 - s0.x0, s1.y0 - s0.y0);
        print_message("%-16s at rest against the ice for %.0f s: drift %.2g m\n", ships[s],
                      s1.t - s0.t, drift);
        assert_true(drift < 1e-3);
        ihi_ship_destroy(idle);
        ihi_ice_field_destroy(f);
        ihi_hull_destroy(h);
    }
}

static void captive_turn_converges_in_cell_and_panel(void **state)
{
    (void)state;
    const char *which[2] = {"healy", "agulhas_ii"};
    double dev[2][3][2], ref[2][3];
    for (int s = 0; s < 2; s++) {
        ihi_hull *h = preset_hull(which[s]);
        ihi_hull_particulars p = {.struct_size = sizeof p};
        ASSERT_OK(ihi_hull_get_particulars(h, &p));
        ihi_hull_destroy(h);
        double R = 2.5 * p.lpp, cell = 0.25, ns = p.node_spacing;
        run_spec base = {which[s], 1.0, 2.0, R, 0.65 * 3.14159265358979 * R, cell, ns, 0, 0, 0, 0};
        run_spec half_cell = base, half_panel = base;
        half_cell.cell = 0.5 * cell, half_panel.spacing = 0.5 * ns;
        enum { N = 8 };
        for (int k = 0; k < 3; k += 2) { /* X and N: Y is the noisiest, reported by validate_ice */
            stat a = over_seeds(base, N, k), b = over_seeds(half_cell, N, k),
                 c = over_seeds(half_panel, N, k);
            print_message("%-10s R %.0f m, %s: %.4g +- %.2g (default), %.4g +- %.2g (half cell, "
                          "%+.1f %%), %.4g +- %.2g (half panel, %+.1f %%)\n", which[s], R,
                          k ? "N (N m)" : "X (N)", a.mean, a.se, b.mean, b.se,
                          100.0 * (b.mean / a.mean - 1.0), c.mean, c.se,
                          100.0 * (c.mean / a.mean - 1.0));
            dev[s][k][0] = fabs(b.mean - a.mean) - 2.0 * hypot(a.se, b.se);
            dev[s][k][1] = fabs(c.mean - a.mean) - 2.0 * hypot(a.se, c.se);
            ref[s][k] = fabs(a.mean);
        }
    }
    /* within 5 % beyond two standard errors of the difference, for both hulls (until 0.3.0 the
     * Healy's flared sides needed 15 and 25 % with half the panels: each contact run's ends
     * counted to panel centres, docs/validation.md, convergence) */
    for (int s = 0; s < 2; s++)
        for (int k = 0; k < 3; k += 2) {
            assert_true(dev[s][k][0] <= 0.05 * ref[s][k]);
            assert_true(dev[s][k][1] <= 0.05 * ref[s][k]);
        }
}

/* The Healy's arm (R 2.5 L, 3 m/s) in 0.3 m ice with the panel length times `pf` and the cell
 * `cell`, against the defaults (panels 0.5 m, cell 0.25 m), paired seed by seed over 8 seeds: the
 * mean changes of X and N within 5 % of the default's means beyond two standard errors */
static void thin_ice_arm_converges(double pf, double cell, const char *what)
{
    ihi_hull *h = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ihi_hull_destroy(h);
    const double R = 2.5 * p.lpp, ns = p.node_spacing;
    run_spec base = {"healy", 0.3, 3.0, R, 0.65 * 3.14159265358979 * R, 0.25, ns, 0, 0, 0, 0};
    run_spec fine = base;
    fine.spacing = pf * ns, fine.cell = cell;
    enum { N = 8 };
    double d[2][N], m[2] = {0.0, 0.0};
    for (int q = 0; q < N; q++) {
        base.seed = fine.seed = (uint64_t)q + 1;
        ihi_captive_result a = captive(&base), b = captive(&fine);
        for (int k = 0; k < 2; k++) {
            d[k][q] = b.mean[2 * k] - a.mean[2 * k];
            m[k] += a.mean[2 * k] / N;
        }
    }
    for (int k = 0; k < 2; k++) {
        const stat dc = mean_se(d[k], N);
        print_message("0.3 m ice, arm R %.0f m, %s at %s: %+.1f +- %.1f %% (1 SE, paired, %d "
                      "seeds)\n", R, k ? "N" : "X", what, 100.0 * dc.mean / fabs(m[k]),
                      100.0 * dc.se / fabs(m[k]), N);
        assert_true(fabs(dc.mean) - 2.0 * dc.se <= 0.05 * fabs(m[k]));
    }
}

/* In thin ice the cusps are small against the panels (R about 0.3 l_c: 1.8 m in 0.3 m ice, the
 * default panel 0.5 m), and the panel length shows most: at half the panel length, paired seed by
 * seed, X -2.1 +- 0.6 % and N -3.5 +- 1.3 % (95 %, 64 seeds: validate_ice panel 64,
 * docs/validation.md 5.4) */
static void thin_ice_arm_converges_in_the_panel(void **state)
{
    (void)state;
    thin_ice_arm_converges(0.5, 0.25, "half the panel");
}

/* The same arm at a quarter of the cell: N +4.0 +- 2.8 % (95 %, 16 seeds at dt 0.02 s:
 * validate_ice contact 16, docs/validation.md 5.4), the other way from the panel's change */
static void thin_ice_arm_converges_in_the_cell(void **state)
{
    (void)state;
    thin_ice_arm_converges(1.0, 0.0625, "a quarter of the cell");
}

/* The straight run's resistance with the channel cell halved twice: within 5 % beyond two
 * standard errors of the difference, for both hulls. Until 0.6.0 the distance field's band was
 * 8 cells of the grid, so a quarter cell also cut the deepest penetration the model could see
 * to 0.5 m, and X rose by 23 % (Healy) and 28 % (Agulhas II) on these runs (docs/validation.md
 * 5.4); the band is a length now (docs/theory.md 12). */
/* A preset's straight run (2.5 L of fresh ice) in h at speed v (sigma_f, mu, dt: 0 for the
 * defaults), seed by seed (1..n) at the default cell and at `cell`: the mean of the paired
 * changes of X within 5 % of the default's mean beyond two standard errors. */
static void straight_x_converges_in(const char *ship, double h, double v, double sigma_f,
                                    double mu, double dt, double cell, int n)
{
    ihi_hull *hull = preset_hull(ship);
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(hull, &p));
    ihi_hull_destroy(hull);
    run_spec base = {ship, h, v, 0.0, 2.5 * p.lpp, 0.25, 0.0, 0, sigma_f, mu, dt};
    run_spec fine = base;
    fine.cell = cell;
    double d[16], a = 0.0;
    assert_true(n >= 2 && n <= 16);
    for (int q = 0; q < n; q++) {
        base.seed = fine.seed = (uint64_t)q + 1;
        double xa = captive(&base).mean[0], xb = captive(&fine).mean[0];
        assert_true(xa < 0.0 && xb < 0.0);
        d[q] = xb - xa, a += xa / n;
    }
    const stat dc = mean_se(d, n);
    const double m = dc.mean, se = dc.se;
    print_message("%-10s straight in %.1f m at %.2f m/s, X %.4g N at the cell 0.25 m, resistance's "
                  "change at %g m %+.1f +- %.1f %% (1 SE, %d seeds)\n", ship, h, v, a, cell,
                  100.0 * m / a, 100.0 * se / fabs(a), n);
    assert_true(fabs(m) - 2.0 * se <= 0.05 * fabs(a));
}

static void straight_x_converges(const char *ship, double h, double v, double cell, int n)
{
    straight_x_converges_in(ship, h, v, 0.0, 0.0, 0.0, cell, n);
}

static void straight_run_converges_at_a_quarter_cell(void **state)
{
    (void)state;
    straight_x_converges("healy", 1.0, 2.0, 0.0625, 8);
    straight_x_converges("agulhas_ii", 1.0, 2.0, 0.0625, 8);
}

/* The Healy's straight run in 0.6 m ice at 3.7 m/s, its shoulders in contact with the horns
 * between cusps, at a sixteenth of the cell: within 5 % beyond two standard errors. Until 0.6.1
 * open water deep in the channel read -1.5 cells, -2.3 cm at this cell: a zone's end panel
 * whose neighbour lay in such water took the edge's crossing of the line between them as almost
 * at the neighbour (the crossing is linear in psi), a horn tip's one-panel zone took several
 * times its crushing force and broke early, and X fell by 16 % here (its breaking part by a
 * third); that water reads 3/16 of the band now, 0.375 m (docs/validation.md 5.4). */
static void straight_run_converges_at_a_sixteenth_cell(void **state)
{
    (void)state;
    straight_x_converges("healy", 0.6, 3.7, 0.015625, 4);
}

/* The Mackinaw in the seed's Fig. 8 condition at its top speed (1 m, 650 kPa, mu 0.05, 2.51
 * m/s), whose fine stem crushes without failing for metres at a time, at an eighth of the cell.
 * Until 0.6.2 a crush clearance strip ran along its panel's normal to d + one cell, across the
 * hull's centreline, and cleared ice the other side's panels were crushing: X fell by 16 % at
 * this cell (1414 -> 1191 kN, 12 seeds); the strip stops at the centreline now (docs/theory.md
 * 11.3). dt 0.02 s, as validate_ice. */
static void stem_crushing_converges_at_an_eighth_cell(void **state)
{
    (void)state;
    straight_x_converges_in("mackinaw", 1.0, 2.51, 650e3, 0.05, 0.02, 0.03125, 12);
}

/* The Healy's tactical diameter in a free 35 deg turn at full power in 0.6 m ice, from a short
 * pre-broken dock (examples/turning_in_ice), seed by seed at the default cell and at an eighth
 * of it. */
static double free_turn_tactical(double cell, uint64_t seed)
{
    ihi_hull *hull = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(hull, &p));
    ihi_ship *ship = power_ship("healy", hull, 4.0, 1.0);
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = 0.6, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.1, fd.seed = seed, fd.cell_size = cell;
    double dock_x[2] = {-p.lpp, p.x_fwd - 1.0}, dock_y[2] = {0.0, 0.0};
    fd.channel_x = dock_x, fd.channel_y = dock_y, fd.channel_points = 2;
    fd.channel_width = p.beam + 2.0;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_run_def rd;
    ihi_run_def_init(&rd, IHI_MANOEUVRE_TURNING);
    rd.dt = 0.02, rd.max_time = 3000.0, rd.approach_time = 60.0;
    rd.heading_change = 3.2; /* just past 180 deg */
    rd.ice = f;
    ihi_run_result r = {.struct_size = sizeof r};
    ASSERT_OK(ihi_ship_run(ship, &rd, &r));
    assert_true(r.valid & IHI_METRIC_TACTICAL);
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return r.tactical_diameter;
}

/* The free turn's tactical diameter at an eighth of the cell, paired seed by seed: within 5 %
 * beyond two standard errors. On 0.6.1 (open water's flag at 1.5 cells, 4.7 cm at this cell)
 * it shrank by 19.7 +- 2.5 % (32 seeds, 95 %); 0.6.3: -2.2 +- 2.3 % (docs/validation.md 7.2). */
static void free_turn_converges_at_an_eighth_cell(void **state)
{
    (void)state;
    enum { N = 12 };
    double d[N], base = 0.0;
    for (int s = 0; s < N; s++) {
        double a = free_turn_tactical(0.0, (uint64_t)s + 1);
        double b = free_turn_tactical(0.03125, (uint64_t)s + 1);
        d[s] = b - a, base += a / N;
    }
    const stat dc = mean_se(d, N);
    const double m = dc.mean, se = dc.se;
    print_message("healy free turn in 0.6 m: tactical diameter %.0f m at the default cell, "
                  "change at an eighth of it %+.1f +- %.1f %% (1 SE)\n", base, 100.0 * m / base,
                  100.0 * se / base);
    assert_true(fabs(m) - 2.0 * se <= 0.05 * base);
}

/* The Healy's free 20/20 zig-zag in 0.3 m ice at full power (dt 0.02 s, every step kept in
 * path[], at most cap states); returns the states kept. */
static int32_t thin_ice_zigzag(uint64_t seed, ihi_state *path, int32_t cap)
{
    ihi_hull *hull = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(hull, &p));
    ihi_ship *ship = power_ship("healy", hull, 4.0, 1.0);
    ihi_ice_field_def fd;
    level_ice_def(&fd, 0.3);
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5, fd.seed = seed;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_run_def rd;
    ihi_run_def_init(&rd, IHI_MANOEUVRE_ZIGZAG);
    rd.dt = 0.02, rd.max_time = 2000.0, rd.approach_time = 60.0, rd.executes = 4;
    rd.ice = f, rd.buffer = path, rd.capacity = cap, rd.stride = 1;
    ihi_run_result r = {.struct_size = sizeof r};
    ASSERT_OK(ihi_ship_run(ship, &rd, &r));
    assert_true(r.samples > 1 && r.samples < cap);
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(ship);
    ihi_hull_destroy(hull);
    return r.samples;
}

/* The path's (u, v, r) imposed on the Healy with panels `spacing` in fresh 0.3 m ice of the
 * seed: after its first 60 s, o[0] the mean ice X and o[1] the least-squares yaw damping N_r of
 * N = N_r r, N m s. */
static void zigzag_replay(uint64_t seed, const ihi_state *path, int32_t n, double spacing,
                          double o[2])
{
    ihi_hull_def hd;
    ASSERT_OK(ihi_preset_hull_def("healy", &hd));
    hd.node_spacing = spacing;
    ihi_hull *hull;
    ASSERT_OK(ihi_hull_create(&hd, &hull));
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(hull, &p));
    ihi_ice_field_def fd;
    level_ice_def(&fd, 0.3);
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5, fd.seed = seed;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    double *t = malloc(4 * (size_t)n * sizeof *t), *u = t + n, *v = t + 2 * n, *r = t + 3 * n;
    ihi_ice_forces *rec = calloc((size_t)n + 8, sizeof *rec);
    assert_non_null(t);
    assert_non_null(rec);
    for (int32_t i = 0; i < n; i++)
        t[i] = path[i].t - path[0].t, u[i] = path[i].u, v[i] = path[i].v, r[i] = path[i].r;
    ihi_captive_def cd;
    ihi_captive_def_init(&cd, IHI_CAPTIVE_VELOCITIES);
    cd.x0 = path[0].x0, cd.y0 = path[0].y0, cd.psi0 = path[0].psi;
    cd.dt = 0.02, cd.duration = t[n - 1], cd.window_start = 60.0;
    cd.series_t = t, cd.series_a = u, cd.series_b = v, cd.series_c = r, cd.series_count = n;
    cd.record = rec, cd.record_capacity = n + 8;
    ihi_captive_result res = {.struct_size = sizeof res};
    ASSERT_OK(ihi_captive_run(hull, f, &cd, &res));
    double sx = 0.0, snr = 0.0, srr = 0.0;
    long m = 0;
    for (int32_t k = 0; k < res.recorded; k++) { /* record k: the forces at t = k dt */
        int32_t i = k < n ? k : n - 1;           /* the path's sample at that time */
        if (t[i] < 60.0)
            continue;
        sx += rec[k].total[0], snr += rec[k].total[2] * r[i], srr += r[i] * r[i];
        m++;
    }
    assert_true(m > 0 && srr > 0.0);
    o[0] = sx / (double)m, o[1] = snr / srr;
    free(t);
    free(rec);
    ihi_ice_field_destroy(f);
    ihi_hull_destroy(hull);
}

/* The free thin-ice zig-zag's own motion replayed captive at half the panel length, paired seed
 * by seed over 8 seeds: the ice resistance and yaw damping within 5 % of the default's beyond two
 * standard errors. A free run's paired change carries the chaos of the ice a changed path meets
 * (its overshoots' per-seed change has a spread of 14-17 %); on one path the change is the
 * resolution's alone: X -0.4 +- 0.4 %, N_r -3.4 +- 1.5 % (95 %, 32 seeds: validate_ice path 32,
 * docs/validation.md 5.4) */
static void zigzag_path_forces_converge_in_the_panel(void **state)
{
    (void)state;
    enum { N = 8, CAP = 120000 };
    ihi_state *path = malloc(CAP * sizeof *path);
    assert_non_null(path);
    ihi_hull *h = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ihi_hull_destroy(h);
    double d[2][N], m[2] = {0.0, 0.0};
    for (int q = 0; q < N; q++) {
        const uint64_t seed = (uint64_t)q + 1;
        int32_t n = thin_ice_zigzag(seed, path, CAP);
        double a[2], b[2];
        zigzag_replay(seed, path, n, p.node_spacing, a);
        zigzag_replay(seed, path, n, 0.5 * p.node_spacing, b);
        for (int k = 0; k < 2; k++)
            d[k][q] = b[k] - a[k], m[k] += a[k] / N;
    }
    free(path);
    for (int k = 0; k < 2; k++) {
        const stat dc = mean_se(d[k], N);
        print_message("0.3 m zig-zag's path, %s at half the panel: %+.1f +- %.1f %% (1 SE, "
                      "paired, %d seeds; default %.4g)\n", k ? "yaw damping N_r" : "X",
                      100.0 * dc.mean / fabs(m[k]), 100.0 * dc.se / fabs(m[k]), N, m[k]);
        assert_true(m[k] < 0.0); /* resistance, and damping: N against r */
        assert_true(fabs(dc.mean) - 2.0 * dc.se <= 0.05 * fabs(m[k]));
    }
}

/* 1 m everywhere, counting the lookups (each evaluation of the ice forces makes some) */
static double counted_metre(double x, double y, void *ud)
{
    (void)x, (void)y;
    ++*(long *)ud;
    return 1.0;
}

static ihi_ship *coupled_healy(const ihi_hull *h, int32_t coupling, double u, double r)
{
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def("healy", h, &sd));
    sd.initial.u = u, sd.initial.r = r;
    sd.ice_coupling = coupling;
    ihi_ship *s;
    ASSERT_OK(ihi_ship_create(&sd, &s));
    double P;
    ASSERT_OK(ihi_preset_power("healy", &P));
    ASSERT_OK(ihi_ship_set_propulsion(s, IHI_PROPULSION_POWER, P));
    return s;
}

/* IHI_ICE_COUPLING_LINEAR: the ice forces found at a step's start and middle, linear in time
 * through them at RK4's other stages, second order. Its error shows where the ice force is
 * smooth: a Healy crushing 2 m of ice too strong to break (5 MPa), yawing, 8 s in (the bow
 * alone in contact, no steep face touching at once, no breaks). From that state one step of h
 * by each coupling: their difference is the linear coupling's local error, O(h^3), so it
 * falls 8 times when h halves (measured 8.00, 8.00, 8.00 from h = 0.04 s). Where the force is
 * discontinuous (a steep face touching at once, a break) either coupling is first order
 * there; docs/validation.md 8 compares them as statistics. The coupling also makes fewer ice
 * evaluations (counted through a thickness callback) and is not the default path. */
static void ice_coupling_linear_converges_to_stages(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ihi_ice_field_def fd;
    level_ice_def(&fd, 2.0);
    fd.flexural_strength = 5e6, fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_ship *a = coupled_healy(h, IHI_ICE_COUPLING_STAGES, 2.0, 0.002);
    for (int i = 0; i < 800; i++)
        ASSERT_OK(ihi_ship_step_in_ice(a, f, 0.01));
    ihi_state s0;
    ASSERT_OK(ihi_ship_get_state(a, &s0));
    ihi_ice_field_stats fs = {.struct_size = sizeof fs};
    ASSERT_OK(ihi_ice_field_get_stats(f, &fs));
    assert_int_equal(fs.breaks, 0);
    assert_true(s0.x0 > 3.0); /* it crushed its way in */
    const double hs[4] = {0.04, 0.02, 0.01, 0.005};
    double e[4];
    for (int k = 0; k < 4; k++) {
        double u[2];
        for (int c = 0; c < 2; c++) {
            ihi_ship *b = coupled_healy(h, c ? IHI_ICE_COUPLING_LINEAR : IHI_ICE_COUPLING_STAGES,
                                        2.0, 0.0);
            ASSERT_OK(ihi_ship_set_state(b, &s0));
            ihi_ice_field *g;
            ASSERT_OK(ihi_ice_field_clone(f, &g));
            ASSERT_OK(ihi_ship_step_in_ice(b, g, hs[k]));
            ihi_state st;
            ASSERT_OK(ihi_ship_get_state(b, &st));
            u[c] = st.u;
            ihi_ice_field_destroy(g);
            ihi_ship_destroy(b);
        }
        e[k] = fabs(u[1] - u[0]);
    }
    print_message("linear - stages after one step: du %.3g, %.3g, %.3g, %.3g m/s at h = 0.04, "
                  "0.02, 0.01, 0.005 s (ratios %.2f, %.2f, %.2f)\n",
                  e[0], e[1], e[2], e[3], e[0] / e[1], e[1] / e[2], e[2] / e[3]);
    assert_true(e[0] > 0.0 && e[0] < 1e-8); /* another path, and a small difference */
    for (int k = 0; k + 1 < 4; k++)
        assert_true(e[k + 1] <= e[k] / 6.0); /* third order locally (8x), with margin */
    ihi_ship_destroy(a);
    ihi_ice_field_destroy(f);

    /* fewer evaluations: 4 s of the same run from the edge, by each coupling. Later the two
     * paths part (a ship crushing ice it cannot break is at a threshold: one stalls, the other
     * not), and the count would compare different runs, so the speeds are checked alike */
    long lookups[2] = {0, 0};
    double uend[2];
    for (int c = 0; c < 2; c++) {
        level_ice_def(&fd, 1.0);
        fd.flexural_strength = 5e6, fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = p.x_fwd + 0.5;
        fd.thickness_fn = counted_metre, fd.variation_user_data = &lookups[c];
        ASSERT_OK(ihi_ice_field_create(&fd, &f));
        ihi_ship *b = coupled_healy(h, c ? IHI_ICE_COUPLING_LINEAR : IHI_ICE_COUPLING_STAGES,
                                    2.0, 0.002);
        for (int i = 0; i < 400; i++)
            ASSERT_OK(ihi_ship_step_in_ice(b, f, 0.01));
        ihi_state st;
        ASSERT_OK(ihi_ship_get_state(b, &st));
        uend[c] = st.u;
        ihi_ship_destroy(b);
        ihi_ice_field_destroy(f);
    }
    print_message("thickness lookups in 4 s: %ld (linear) against %ld (stages); u %.4f, %.4f m/s\n",
                  lookups[1], lookups[0], uend[1], uend[0]);
    assert_true(fabs(uend[1] - uend[0]) < 0.01 * fabs(uend[0])); /* the same run */
    assert_true(lookups[1] < 0.7 * lookups[0]);
    ihi_hull_destroy(h);
}

/* The Healy's mean speed at full power over 60 s of 0.3 m ice from 6.6 m/s, in a field of
 * seed `seed`, stepped at dt with `coupling`. */
static double thin_ice_speed(const ihi_hull *h, double x_fwd, int32_t coupling, double dt,
                             uint64_t seed)
{
    ihi_ice_field_def fd;
    level_ice_def(&fd, 0.3);
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = x_fwd + 0.5, fd.seed = seed;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_ship *s = coupled_healy(h, coupling, 6.6, 0.0);
    const long entry = llround(20.0 / dt), steps = llround(80.0 / dt); /* the hull in at 20 s */
    double sum = 0.0;
    for (long i = 1; i <= steps; i++) {
        ASSERT_OK(ihi_ship_step_in_ice(s, f, dt));
        ihi_state st;
        ASSERT_OK(ihi_ship_get_state(s, &st));
        if (i > entry)
            sum += st.u;
    }
    ihi_ship_destroy(s);
    ihi_ice_field_destroy(f);
    return sum / (double)(steps - entry);
}

/* Thin ice at speed, where the hull advances far in a step. Until 0.7 the forces at RK4's
 * stages (and a captive run's) were found on the field of the last commit, which kept what the
 * hull had crushed or broken since, and both converged in dt at first order: the Healy's mean
 * speed at full power in 0.3 m ice 1.6 % low at dt 0.02 s against 0.005 s, a captive tow's X at
 * 6.6 m/s 11 % high. Now every stage is evaluated on a field committed at a state of its time
 * (IHI_ICE_COUPLING_STAGE_COMMITS, the default) and a captive run commits at its pose before the
 * forces there: the free run's speed within 0.6 % and the tow's X within 5 % between the two
 * steps, beyond two standard errors of the paired differences (docs/validation.md 7.2). */
static void thin_ice_at_speed_converges_in_the_step(void **state)
{
    (void)state;
    enum { N = 8 };
    ihi_hull *h = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    static const int32_t coupling[2] = {IHI_ICE_COUPLING_STAGE_COMMITS, IHI_ICE_COUPLING_STAGES};
    double rel[2];
    for (int c = 0; c < 2; c++) {
        double d[N], u = 0.0;
        for (int q = 0; q < N; q++) {
            double a = thin_ice_speed(h, p.x_fwd, coupling[c], 0.02, (uint64_t)q + 1);
            double b = thin_ice_speed(h, p.x_fwd, coupling[c], 0.005, (uint64_t)q + 1);
            d[q] = a - b, u += b / N;
        }
        const stat dc = mean_se(d, N);
        rel[c] = (fabs(dc.mean) - 2.0 * dc.se) / u;
        print_message("%s: mean speed %.4f m/s at dt 0.005 s, at 0.02 s %+.2f +- %.2f %% (1 SE, "
                      "%d seeds)\n", c ? "stages (0.6)" : "stage commits (default)", u,
                      100.0 * dc.mean / u, 100.0 * dc.se / u, N);
    }
    assert_true(rel[0] <= 0.006);
    ihi_hull_destroy(h);
    /* the captive tow: X at dt 0.02 s against 0.005 s */
    run_spec a = {"healy", 0.3, 6.6, 0.0, 300.0, 0.25, 0.0, 0, 0.0, 0.0, 0.02}, b = a;
    b.dt = 0.005;
    double d[N], x = 0.0;
    for (int q = 0; q < N; q++) {
        a.seed = b.seed = (uint64_t)q + 1;
        double xa = captive(&a).mean[0], xb = captive(&b).mean[0];
        d[q] = xa - xb, x += xb / N;
    }
    const stat dc = mean_se(d, N);
    print_message("captive tow: X %.4g N at dt 0.005 s, at 0.02 s %+.1f +- %.1f %% (1 SE)\n", x,
                  100.0 * dc.mean / x, 100.0 * dc.se / fabs(x));
    assert_true(fabs(dc.mean) - 2.0 * dc.se <= 0.05 * fabs(x));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(resistance_rises_with_thickness_and_speed),
        cmocka_unit_test(straight_runs_have_no_mean_sway_or_yaw),
        cmocka_unit_test(ice_never_does_work_on_the_ship),
        cmocka_unit_test(ice_coupling_linear_converges_to_stages),
        cmocka_unit_test(thin_ice_at_speed_converges_in_the_step),
        cmocka_unit_test(captive_turn_converges_in_cell_and_panel),
        cmocka_unit_test(thin_ice_arm_converges_in_the_panel),
        cmocka_unit_test(thin_ice_arm_converges_in_the_cell),
        cmocka_unit_test(zigzag_path_forces_converge_in_the_panel),
        cmocka_unit_test(straight_run_converges_at_a_quarter_cell),
        cmocka_unit_test(straight_run_converges_at_a_sixteenth_cell),
        cmocka_unit_test(stem_crushing_converges_at_an_eighth_cell),
        cmocka_unit_test(free_turn_converges_at_an_eighth_cell),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
