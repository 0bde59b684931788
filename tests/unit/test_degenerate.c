/* Degenerate physics: a ship starting from rest against the ice, one that
 * stalls in ice too thick for it, one going astern in its own channel, a
 * thickness callback that returns 0, and a hull outside a thickness grid.
 * Everything stays finite; what is an error is reported as one. */
#include "test_util.h"

static ihi_ship *healy_ship(const ihi_hull *h, double u, int full_power)
{
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def("healy", h, &sd));
    sd.initial.u = u;
    ihi_ship *s;
    ASSERT_OK(ihi_ship_create(&sd, &s));
    if (full_power) {
        double P;
        ASSERT_OK(ihi_preset_power("healy", &P));
        ASSERT_OK(ihi_ship_set_propulsion(s, IHI_PROPULSION_POWER, P));
    }
    return s;
}

static void def_ice(ihi_ice_field_def *fd, double h, double edge_x)
{
    level_ice_def(fd, h);
    fd->extent = IHI_ICE_HALF_PLANE, fd->edge_x = edge_x;
}

static double x_fwd(const ihi_hull *h)
{
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    return p.x_fwd;
}

static void assert_finite_state(const ihi_state *s)
{
    const double v[] = {s->t, s->x0, s->y0, s->psi, s->u, s->v, s->r, s->rudder, s->rps};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            fail_msg("state component %zu is %g at t = %g", i, v[i], s->t);
}

/* From rest with the stem pressed 0.5 m into 1.0 m ice (U -> 0 in every
 * speed-dependent term): it gets going and breaks ice, and stays finite. */
static void from_rest_against_the_ice(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy_ship(h, 0.0, 1);
    ihi_ice_field_def fd;
    def_ice(&fd, 1.0, x_fwd(h) - 0.5);
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_forces fo = {.struct_size = sizeof fo};
    ASSERT_OK(ihi_ship_query_forces_in_ice(s, f, NULL, &fo));
    /* crushing is plastic: at rest the pressed-in stem takes no force (the ice does not push a
     * ship away from it); moving ahead it does */
    assert_true(fo.ice[0] == 0.0 && fo.ice[1] == 0.0 && fo.ice[2] == 0.0);
    assert_int_equal(fo.ice_contact_nodes, 0);
    ihi_state ahead = {.u = 0.5};
    ASSERT_OK(ihi_ship_get_state(s, &ahead));
    ahead.u = 0.5;
    ASSERT_OK(ihi_ship_query_forces_in_ice(s, f, &ahead, &fo));
    assert_true(isfinite(fo.ice[0]) && fo.ice[0] < 0.0 && fo.ice_contact_nodes > 0);
    ihi_state st;
    for (int i = 0; i < 3000; i++) {
        ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
        ASSERT_OK(ihi_ship_get_state(s, &st));
        assert_finite_state(&st);
    }
    ihi_ice_field_stats fs = {.struct_size = sizeof fs};
    ASSERT_OK(ihi_ice_field_get_stats(f, &fs));
    print_message("from rest: after 60 s u = %.3f m/s, x0 = %.1f m, %d breaks\n", st.u, st.x0,
                  (int)fs.breaks);
    assert_true(st.u > 0.5 && st.x0 > 10.0 && fs.breaks > 0);
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

/* 4 m of ice is far beyond the Healy's 1.5 m at 3 kn: it decelerates to a
 * stall, does not reverse on its own, and every step stays finite. */
static void stalls_in_ice_too_thick(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy_ship(h, 2.0, 1);
    ihi_ice_field_def fd;
    def_ice(&fd, 4.0, x_fwd(h) + 0.5);
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_state st;
    double umin = 1e9, x60 = 0.0; /* x0 at 90 s */
    for (int i = 0; i < 6000; i++) {
        ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
        ASSERT_OK(ihi_ship_get_state(s, &st));
        assert_finite_state(&st);
        umin = fmin(umin, st.u);
        if (i == 4499)
            x60 = st.x0; /* at 90 s */
    }
    print_message("4 m ice: after 120 s u = %.4f m/s (min %.4f), x0 = %.2f m (%.2f m at 90 s)\n",
                  st.u, umin, st.x0, x60);
    assert_true(fabs(st.u) < 0.1);       /* stalled */
    assert_true(umin > -0.1);            /* crushing is plastic: the ice does not push it back */
    assert_true(st.x0 - x60 < 5.0);      /* the last 30 s get it nowhere (first, while it has way
                                          * on, it may break a few cusps of 0.375 l_c = 15 m) */
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

/* Ahead into 1.0 m ice for 40 s, then 60 % of max_rps astern: the ship
 * stops and goes astern in its own channel (J through 0 and negative), all
 * finite. The astern model (0.7 K_T(0), not power-limited in RPS mode) is
 * approximate [D]: the speed astern is checked for sign, not value. */
static void astern_in_its_own_channel(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy_ship(h, 2.0, 1);
    ihi_ice_field_def fd;
    def_ice(&fd, 1.0, x_fwd(h) + 0.5);
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_state st;
    for (int i = 0; i < 2000; i++)
        ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
    ASSERT_OK(ihi_ship_get_state(s, &st));
    double x_ahead = st.x0;
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def("healy", h, &sd));
    ASSERT_OK(ihi_ship_set_propulsion(s, IHI_PROPULSION_RPS, -0.6 * sd.propeller.max_rps));
    double umin = 0.0;
    for (int i = 0; i < 6000; i++) {
        ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
        ASSERT_OK(ihi_ship_get_state(s, &st));
        assert_finite_state(&st);
        umin = fmin(umin, st.u);
    }
    print_message("astern: ahead to x0 %.1f m, then u min %.3f m/s, x0 %.1f m\n", x_ahead, umin,
                  st.x0);
    assert_true(umin < -0.5 && st.x0 < x_ahead - 10.0);
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static double thin_beyond_200(double x, double y, void *ud)
{
    (void)y, (void)ud;
    return x < 200.0 ? 1.0 : 0.0;
}

/* A thickness callback that returns 0 is an error at the step that meets
 * it (no division by a zero thickness), and that step changes nothing. */
static void zero_thickness_from_a_callback(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy_ship(h, 3.0, 1);
    ihi_ice_field_def fd;
    def_ice(&fd, 1.0, x_fwd(h) + 0.5);
    fd.thickness_fn = thin_beyond_200;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    int32_t st = IHI_OK;
    ihi_state before, after;
    int i;
    for (i = 0; i < 5000 && st == IHI_OK; i++) {
        ASSERT_OK(ihi_ship_get_state(s, &before));
        st = ihi_ship_step_in_ice(s, f, 0.02);
    }
    print_message("thickness_fn -> 0: step %d returned %s: %s\n", i, ihi_status_name(st),
                  ihi_ship_last_error(s));
    ASSERT_STATUS(st, IHI_ERR_CALLBACK);
    /* which callback, the value and where */
    assert_non_null(strstr(ihi_ship_last_error(s), "thickness_fn returned 0 m at ("));
    ASSERT_OK(ihi_ship_get_state(s, &after));
    assert_memory_equal(&before, &after, sizeof before);
    assert_true(i > 100 && after.x0 + x_fwd(h) > 150.0); /* it sailed up to the thin ice */
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

/* Outside a thickness grid the nearest edge value holds (constant
 * extension, documented): the forces there equal those of a uniform sheet
 * of that thickness. */
static void outside_the_thickness_grid(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy_ship(h, 2.0, 0);
    static const double grid[4] = {0.6, 0.6, 0.6, 0.6};
    ihi_ice_field_def fg, fu;
    def_ice(&fg, 1.0, -1e4);
    fg.thickness_grid = grid, fg.grid_nx = 2, fg.grid_ny = 2;
    fg.grid_x0 = -500.0, fg.grid_y0 = -500.0, fg.grid_dx = 10.0, fg.grid_dy = 10.0;
    def_ice(&fu, 0.6, -1e4);
    ihi_ice_field *a, *b;
    ASSERT_OK(ihi_ice_field_create(&fg, &a));
    ASSERT_OK(ihi_ice_field_create(&fu, &b));
    ihi_state q;
    ASSERT_OK(ihi_ship_get_state(s, &q)); /* at the origin, 500 m from the grid */
    ihi_forces fa = {.struct_size = sizeof fa}, fb = {.struct_size = sizeof fb};
    ASSERT_OK(ihi_ship_query_forces_in_ice(s, a, &q, &fa));
    ASSERT_OK(ihi_ship_query_forces_in_ice(s, b, &q, &fb));
    assert_true(fb.ice[0] < 0.0);
    ASSERT_NEAR(fa.ice[0], fb.ice[0], 1e-9 * fabs(fb.ice[0]));
    ASSERT_NEAR(fa.ice[2], fb.ice[2], 1e-9 * fabs(fb.ice[2]) + 1e-6);
    ihi_ice_field_destroy(a);
    ihi_ice_field_destroy(b);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(from_rest_against_the_ice),
        cmocka_unit_test(stalls_in_ice_too_thick),
        cmocka_unit_test(astern_in_its_own_channel),
        cmocka_unit_test(zero_thickness_from_a_callback),
        cmocka_unit_test(outside_the_thickness_grid),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
