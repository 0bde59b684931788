/* What a hostile user does with valid handles: callbacks that call back into the library or
 * destroy what is running, clocks and positions at the edge of their range, defs whose cost
 * grows without bound, two threads in one field, callbacks that return nonsense, and a captive
 * run that fails half way. Each case failed (a use-after-free, a hang, minutes of work, a
 * silent race, or an error without a message) before the fix it tests; under ASan (CI) a
 * use-after-free is a failure, not luck. */
#include <pthread.h>

#include "test_util.h"

typedef struct fixture {
    ihi_hull *hull;
    ihi_ship *ship;
    ihi_ice_field *field;
} fixture;

/* a Healy at 2 m/s in level ice whose edge lies just ahead of the stem */
static void ice_def_ahead(ihi_ice_field_def *fd, const ihi_hull *h)
{
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    level_ice_def(fd, 1.0);
    fd->extent = IHI_ICE_HALF_PLANE;
    fd->edge_x = p.x_fwd + 0.5, fd->edge_nx = 1.0;
}

static ihi_ship *healy(const ihi_hull *h, double u)
{
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def("healy", h, &sd));
    sd.initial.u = u;
    ihi_ship *s = NULL;
    ASSERT_OK(ihi_ship_create(&sd, &s));
    return s;
}

/* ---- 1. re-entrant callbacks ---- */

typedef struct reentry {
    ihi_ice_field *field;
    const ihi_hull *hull;
    int calls, busy, destroy;
} reentry;

/* a thickness_fn that queries (or destroys) the very field being stepped */
static double thickness_reenters(double x, double y, void *ud)
{
    reentry *r = ud;
    r->calls++;
    if (r->destroy && r->field) {
        ihi_ice_field_destroy(r->field); /* takes effect when the step returns */
        r->field = NULL;
    } else if (r->field) {
        ihi_state s = {0};
        s.x0 = x, s.y0 = y, s.u = 1.0;
        ihi_ice_forces o = {.struct_size = sizeof o};
        if (ihi_ice_field_query(r->field, r->hull, &s, &o, NULL, 0) == IHI_ERR_BUSY)
            r->busy++;
        double d;
        if (ihi_ice_field_distance(r->field, x, y, &d) == IHI_ERR_BUSY)
            r->busy++;
    }
    return 1.0;
}

static void thickness_fn_querying_its_field_is_busy(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy(h, 2.0);
    ihi_ice_field_def fd;
    ice_def_ahead(&fd, h);
    reentry r = {.hull = h};
    fd.thickness_fn = thickness_reenters, fd.variation_user_data = &r;
    ASSERT_OK(ihi_ice_field_create(&fd, &r.field));
    for (int i = 0; i < 200; i++)
        ASSERT_OK(ihi_ship_step_in_ice(s, r.field, 0.02));
    assert_true(r.calls > 0);
    assert_int_equal(r.busy, 2 * r.calls); /* every call into the stepping field refused */
    /* and the field still works afterwards */
    double d;
    ASSERT_OK(ihi_ice_field_distance(r.field, 0.0, 0.0, &d));
    ihi_ice_field_destroy(r.field);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static void thickness_fn_destroying_its_field_is_deferred(void **state)
{
    (void)state;
    counting_alloc ca = {0};
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy(h, 2.0);
    ihi_ice_field_def fd;
    ice_def_ahead(&fd, h);
    fd.allocator = counting_allocator(&ca);
    reentry r = {.hull = h, .destroy = 1};
    fd.thickness_fn = thickness_reenters, fd.variation_user_data = &r;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    r.field = f;
    int32_t st = IHI_OK;
    for (int i = 0; i < 400 && r.field; i++)
        st = ihi_ship_step_in_ice(s, f, 0.02);
    assert_null(r.field); /* the callback ran and destroyed it */
    ASSERT_OK(st);        /* the step it ran in finished */
    assert_int_equal(ca.live_blocks, 0); /* and then the field was freed */
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

typedef struct observer_ctx {
    int mode, calls;
    ihi_ship *ship;
    ihi_ice_field *field, *other;
    ihi_run_def *def;
} observer_ctx;

static int32_t hostile_observer(const ihi_ship *ship, const ihi_state *st, void *ud)
{
    (void)ship;
    observer_ctx *c = ud;
    if (++c->calls < 10 || st->t < 0.2)
        return 0;
    switch (c->mode) {
    case 0: ihi_ship_destroy(c->ship); c->ship = NULL; return 0;
    case 1: ihi_ice_field_destroy(c->field); c->field = NULL; return 0;
    default: c->def->ice = c->other; return 1; /* re-point the caller's def, then stop */
    }
}

static void observer_destroying_ship_or_field_stops_the_run(void **state)
{
    (void)state;
    for (int mode = 0; mode < 3; mode++) {
        counting_alloc ca = {0};
        ihi_hull *h = preset_hull("healy");
        ihi_ship_def sd;
        ASSERT_OK(ihi_preset_ship_def("healy", h, &sd));
        sd.initial.u = 2.0, sd.allocator = counting_allocator(&ca);
        ihi_ship *s;
        ASSERT_OK(ihi_ship_create(&sd, &s));
        ihi_ice_field_def fd;
        ice_def_ahead(&fd, h);
        fd.allocator = counting_allocator(&ca);
        ihi_ice_field *f, *g;
        ASSERT_OK(ihi_ice_field_create(&fd, &f));
        ASSERT_OK(ihi_ice_field_create(&fd, &g));
        ihi_run_def d;
        ihi_run_def_init(&d, IHI_MANOEUVRE_STRAIGHT);
        d.dt = 0.02, d.max_time = 5.0, d.ice = f;
        observer_ctx c = {mode, 0, s, f, g, &d};
        d.observer = hostile_observer, d.user_data = &c;
        ihi_run_result res = {.struct_size = sizeof res};
        int32_t st = ihi_ship_run(s, &d, &res);
        print_message("mode %d: %s: %s\n", mode, ihi_status_name(st), ihi_last_error());
        if (mode < 2) {
            ASSERT_STATUS(st, IHI_ERR_CALLBACK);
            assert_non_null(strstr(ihi_last_error(), mode == 0 ? "destroyed the run's ship"
                                                               : "destroyed the run's ice field"));
        } else {
            ASSERT_OK(st);
            assert_int_equal(res.stopped, 1);
            /* the run used its own copy: the field it ran in is free again */
            ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
            ASSERT_OK(ihi_ship_step_in_ice(s, g, 0.02));
        }
        if (c.ship)
            ihi_ship_destroy(c.ship);
        if (c.field)
            ihi_ice_field_destroy(c.field);
        ihi_ice_field_destroy(g);
        ihi_hull_destroy(h);
        assert_int_equal(ca.live_blocks, 0);
    }
}

/* ---- 2. clocks that stop ---- */

static void a_clock_that_cannot_advance_is_an_error(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def("healy", h, &sd));
    sd.initial.t = 1e12; /* was accepted, and then t + dt == t */
    ihi_ship *s = NULL;
    ASSERT_STATUS(ihi_ship_create(&sd, &s), IHI_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(ihi_last_error(), "initial.t"));
    sd.initial.t = 5e8;
    ASSERT_OK(ihi_ship_create(&sd, &s));
    ASSERT_STATUS(ihi_ship_step(s, 1e-9), IHI_ERR_OUT_OF_RANGE); /* below the clock's ulp */
    assert_non_null(strstr(ihi_ship_last_error(s), "too small for the clock"));
    ASSERT_OK(ihi_ship_step(s, 0.01)); /* 0.01 s is still carried at 5e8 s */
    ihi_run_def d;
    ihi_run_def_init(&d, IHI_MANOEUVRE_STRAIGHT);
    d.dt = 1e-8, d.max_time = 1.0;
    ihi_run_result res = {.struct_size = sizeof res};
    ASSERT_STATUS(ihi_ship_run(s, &d, &res), IHI_ERR_OUT_OF_RANGE); /* returns, at once */
    assert_int_equal(res.steps, 0);
    ihi_state st;
    ASSERT_OK(ihi_ship_get_state(s, &st));
    st.t = 1e15;
    ASSERT_STATUS(ihi_ship_set_state(s, &st), IHI_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(ihi_ship_last_error(s), "state.t"));
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

/* ---- 3. work bounded before it starts ---- */

static void node_spacing_is_bounded_before_the_polygon(void **state)
{
    (void)state;
    const double spacings[] = {1e-6, 1e-9, 1e-30};
    for (int k = 0; k < 3; k++) {
        ihi_hull_def hd;
        ASSERT_OK(ihi_preset_hull_def("healy", &hd));
        hd.node_spacing = spacings[k];
        ihi_hull *h = (ihi_hull *)&hd;
        int32_t st = ihi_hull_create(&hd, &h);
        /* 1e-30 is below the field's own bound; the others reach the panel budget */
        assert_true(st == IHI_ERR_OUT_OF_RANGE);
        assert_null(h);
        assert_true(strlen(ihi_last_error()) > 0);
        if (k < 2)
            assert_non_null(strstr(ihi_last_error(), "panels"));
    }
}

static void channel_and_edges_are_bounded(void **state)
{
    (void)state;
    ihi_ice_field_def fd;
    level_ice_def(&fd, 1.0);
    double cx[2] = {0.0, 1000.0}, cy[2] = {0.0, 0.0};
    fd.channel_x = cx, fd.channel_y = cy, fd.channel_points = 2;
    fd.channel_width = 10000.0; /* 10 km wide: hundreds of MB */
    ihi_ice_field *f = NULL;
    ASSERT_STATUS(ihi_ice_field_create(&fd, &f), IHI_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(ihi_last_error(), "budget"));
    level_ice_def(&fd, 0.005); /* 5 mm ice: a cell of l_c / 20, and a 300 m x 1 km channel */
    fd.channel_x = cx, fd.channel_y = cy, fd.channel_points = 2, fd.channel_width = 300.0;
    ASSERT_STATUS(ihi_ice_field_create(&fd, &f), IHI_ERR_OUT_OF_RANGE);
    fd.channel_width = 30.0; /* a working channel passes */
    cx[1] = 200.0;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_ice_field_destroy(f);

    level_ice_def(&fd, 1.0);
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    int32_t n = 0;
    /* thin and long: few cells, millions of tiles */
    ASSERT_STATUS(ihi_ice_field_get_edges(f, -1e8, 0.0, 1e8, 0.1, NULL, 0, &n),
                  IHI_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(ihi_last_error(), "budget"));
    ASSERT_STATUS(ihi_ice_field_get_edges(f, -1e300, 0.0, 1e300, 1.0, NULL, 0, &n),
                  IHI_ERR_OUT_OF_RANGE); /* was undefined behaviour */
    ASSERT_OK(ihi_ice_field_get_edges(f, -500.0, -500.0, 500.0, 500.0, NULL, 0, &n));
    ihi_ice_field_destroy(f);

    /* a hull embedded in intact ice on a millimetre grid: one commit would update billions of
     * cells; refused before any work, and the field is unchanged */
    level_ice_def(&fd, 1.0);
    fd.cell_size = 1e-3;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy(h, 2.0);
    ASSERT_STATUS(ihi_ship_step_in_ice(s, f, 0.02), IHI_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(ihi_ship_last_error(s), "budget"));
    ihi_ice_field_stats fs = {.struct_size = sizeof fs};
    ASSERT_OK(ihi_ice_field_get_stats(f, &fs));
    assert_int_equal(fs.breaks, 0);
    assert_int_equal(fs.tiles, 0);
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

/* ---- 4. two threads in one field ---- */

typedef struct two_threads {
    pthread_mutex_t m;
    pthread_cond_t cv;
    int inside, released;
    ihi_ship *other;
    ihi_ice_field *field;
    int32_t other_status;
} two_threads;

/* thread A's thickness_fn: the first call waits until thread B has tried the field */
static double thickness_waits(double x, double y, void *ud)
{
    (void)x, (void)y;
    two_threads *t = ud;
    pthread_mutex_lock(&t->m);
    if (!t->inside) {
        t->inside = 1;
        pthread_cond_broadcast(&t->cv);
        while (!t->released)
            pthread_cond_wait(&t->cv, &t->m);
    }
    pthread_mutex_unlock(&t->m);
    return 1.0;
}

static void *thread_b(void *arg)
{
    two_threads *t = arg;
    pthread_mutex_lock(&t->m);
    while (!t->inside)
        pthread_cond_wait(&t->cv, &t->m);
    pthread_mutex_unlock(&t->m);
    /* A is inside a step in the field: B's step, query and commit are refused */
    t->other_status = ihi_ship_step_in_ice(t->other, t->field, 0.02);
    pthread_mutex_lock(&t->m);
    t->released = 1;
    pthread_cond_broadcast(&t->cv);
    pthread_mutex_unlock(&t->m);
    return NULL;
}

static void a_second_thread_in_a_field_gets_busy(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ship *a = healy(h, 2.0), *b = healy(h, 2.0);
    ihi_state sb;
    ASSERT_OK(ihi_ship_get_state(b, &sb));
    sb.y0 = 200.0;
    ASSERT_OK(ihi_ship_set_state(b, &sb));
    two_threads t = {PTHREAD_MUTEX_INITIALIZER, PTHREAD_COND_INITIALIZER, 0, 0, b, NULL, 0};
    ihi_ice_field_def fd;
    ice_def_ahead(&fd, h);
    fd.thickness_fn = thickness_waits, fd.variation_user_data = &t;
    ASSERT_OK(ihi_ice_field_create(&fd, &t.field));
    pthread_t tb;
    assert_int_equal(pthread_create(&tb, NULL, thread_b, &t), 0);
    int32_t st = IHI_OK;
    for (int i = 0; i < 400 && st == IHI_OK && !t.released; i++)
        st = ihi_ship_step_in_ice(a, t.field, 0.02);
    ASSERT_OK(st);
    pthread_join(tb, NULL);
    ASSERT_STATUS(t.other_status, IHI_ERR_BUSY);
    ihi_state after;
    ASSERT_OK(ihi_ship_get_state(b, &after));
    assert_memory_equal(&after, &sb, sizeof sb); /* B's ship did not move */
    ASSERT_OK(ihi_ship_step_in_ice(b, t.field, 0.02)); /* and can, once A is out */
    ihi_ice_field_destroy(t.field);
    ihi_ship_destroy(a);
    ihi_ship_destroy(b);
    ihi_hull_destroy(h);
}

/* ---- 5. values a callback or a grid may not give ---- */

static double strength_huge(double x, double y, void *ud)
{
    (void)x, (void)y, (void)ud;
    return 1e9;
}

static void out_of_range_variations_are_errors_with_a_message(void **state)
{
    (void)state;
    ihi_ice_field_def fd;
    double g[4] = {1.0, 1.0, 1.0, 1.0};
    const double bad[] = {1e9, 1e300, 1e-9, 0.0};
    for (int k = 0; k < 4; k++) {
        level_ice_def(&fd, 1.0);
        g[2] = bad[k];
        fd.thickness_grid = g, fd.grid_nx = 2, fd.grid_ny = 2, fd.grid_dx = fd.grid_dy = 10.0;
        ihi_ice_field *f = NULL;
        ASSERT_STATUS(ihi_ice_field_create(&fd, &f), IHI_ERR_OUT_OF_RANGE);
        assert_non_null(strstr(ihi_last_error(), "thickness_grid[2] (row 1, column 0)"));
    }
    ihi_hull *h = preset_hull("healy");
    ihi_ship *s = healy(h, 2.0);
    ice_def_ahead(&fd, h);
    fd.strength_fn = strength_huge;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    int32_t st = IHI_OK;
    for (int i = 0; i < 400 && st == IHI_OK; i++)
        st = ihi_ship_step_in_ice(s, f, 0.02);
    ASSERT_STATUS(st, IHI_ERR_CALLBACK); /* was: "a break lies outside the grid" */
    assert_non_null(strstr(ihi_ship_last_error(s), "strength_fn returned 1e+09 at ("));
    ihi_ice_field_destroy(f);

    /* positions: the clock's range and the grid's reach */
    ihi_state st0;
    ASSERT_OK(ihi_ship_get_state(s, &st0));
    ihi_state far = st0;
    far.x0 = 1e12;
    ASSERT_STATUS(ihi_ship_set_state(s, &far), IHI_ERR_OUT_OF_RANGE);
    level_ice_def(&fd, 1.0);
    fd.cell_size = 1e-3; /* a reach of 9e5 m */
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    far.x0 = 2e6;
    ASSERT_OK(ihi_ship_set_state(s, &far)); /* in range for the ship ... */
    ASSERT_STATUS(ihi_ship_step_in_ice(s, f, 0.02), IHI_ERR_OUT_OF_RANGE); /* ... not the grid */
    assert_non_null(strstr(ihi_ship_last_error(s), "reach"));
    double d;
    ASSERT_STATUS(ihi_ice_field_distance(f, 2e6, 0.0, &d), IHI_ERR_OUT_OF_RANGE);
    ihi_ice_field_destroy(f);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

/* ---- 6. a captive run that fails half way ---- */

static double strength_fails_beyond_120(double x, double y, void *ud)
{
    (void)y, (void)ud;
    return x < 120.0 ? 1.0 : NAN;
}

static void a_failed_captive_run_keeps_the_steps_before(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_ice_field_def fd;
    ice_def_ahead(&fd, h);
    fd.strength_fn = strength_fails_beyond_120;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    ihi_captive_def d;
    ihi_captive_def_init(&d, IHI_CAPTIVE_STRAIGHT);
    d.speed = 2.0, d.dt = 0.05, d.duration = 60.0;
    ihi_captive_result r = {.struct_size = sizeof r};
    ASSERT_STATUS(ihi_captive_run(h, f, &d, &r), IHI_ERR_CALLBACK);
    assert_non_null(strstr(ihi_last_error(), "strength_fn returned nan"));
    assert_non_null(strstr(ihi_ice_field_last_error(f), "step "));
    ihi_ice_field_stats fs = {.struct_size = sizeof fs};
    ASSERT_OK(ihi_ice_field_get_stats(f, &fs));
    /* documented: the steps before the failing one stay committed, and *out counts them */
    print_message("failed at step %d with %d breaks\n", (int)r.steps, (int)r.breaks);
    assert_true(r.steps > 100 && r.steps < 1200);
    assert_int_equal(fs.breaks, r.breaks);
    assert_true(r.breaks > 0);
    ihi_ice_field_destroy(f);
    ihi_hull_destroy(h);
}

/* ---- 7. the allocator hook's alignment ---- */

static void *misaligned_realloc(void *ptr, size_t old_size, size_t new_size, void *ud)
{
    (void)old_size;
    int *mode = ud;
    if (new_size == 0) {
        if (ptr)
            free((char *)ptr - 1);
        return NULL;
    }
    char *p = malloc(new_size + 1);
    if (!p)
        return NULL;
    if (*mode == 0 && ptr) /* never asked to resize */
        abort();
    return p + 1; /* byte-aligned */
}

static void a_misaligned_hook_is_an_allocation_failure(void **state)
{
    (void)state;
    ihi_ice_field_def fd;
    level_ice_def(&fd, 1.0);
    int mode = 0;
    fd.allocator.realloc_fn = misaligned_realloc, fd.allocator.user_data = &mode;
    ihi_ice_field *f = NULL;
    ASSERT_STATUS(ihi_ice_field_create(&fd, &f), IHI_ERR_NOMEM);
    assert_null(f);
    assert_true(strlen(ihi_last_error()) > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(thickness_fn_querying_its_field_is_busy),
        cmocka_unit_test(thickness_fn_destroying_its_field_is_deferred),
        cmocka_unit_test(observer_destroying_ship_or_field_stops_the_run),
        cmocka_unit_test(a_clock_that_cannot_advance_is_an_error),
        cmocka_unit_test(node_spacing_is_bounded_before_the_polygon),
        cmocka_unit_test(channel_and_edges_are_bounded),
        cmocka_unit_test(a_second_thread_in_a_field_gets_busy),
        cmocka_unit_test(out_of_range_variations_are_errors_with_a_message),
        cmocka_unit_test(a_failed_captive_run_keeps_the_steps_before),
        cmocka_unit_test(a_misaligned_hook_is_an_allocation_failure),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
