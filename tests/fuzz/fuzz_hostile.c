/* libFuzzer harness for what the other two never generate: thickness and strength callbacks
 * (values from NaN to 1e300, and callbacks that call back into the field they belong to),
 * thickness grids, node spacing, cell size, pre-broken channels, clocks and positions at the
 * edge of their range, and manoeuvre runs whose observer queries, steps, re-points the def or
 * destroys the ship or the field. Any crash, sanitizer report, leak, or an IHI_OK with a
 * non-finite state aborts; an error status must come with a message (ihi_last_error) that
 * names the function.
 *
 * Input layout: bytes and 8-byte doubles read in turn (see fuzz_input.h).
 * Build: cmake -DCMAKE_C_COMPILER=clang -DIHI_BUILD_FUZZ=ON (docs/api.md). */
#include <stdio.h>

#include "fuzz_input.h"

typedef struct ctx {
    ihi_ice_field *field; /* NULL once destroyed */
    ihi_ship *ship;       /* NULL once destroyed */
    const ihi_hull *hull;
    ihi_run_def *run;
    ihi_ice_field *other;
    uint8_t tmode, smode, omode;
    double tval, sval;
    int calls;
} ctx;

/* Whether `cost` of ice work fits in what is left of *budget (then taken from it) */
static int afford(double *budget, double cost)
{
    if (cost > *budget)
        return 0;
    *budget -= cost;
    return 1;
}

static void expect_message(const char *fn, int32_t st)
{
    const char *m = ihi_last_error();
    if ((st < 0 && (!m[0] || strncmp(m, fn, strlen(fn)) != 0)) || (st >= 0 && m[0]))
        fprintf(stderr, "%s returned %s with the message \"%s\"\n", fn, ihi_status_name(st), m);
    if (st < 0 && (!m || !m[0]))
        abort(); /* an error without a message */
    if (st < 0 && strncmp(m, fn, strlen(fn)) != 0)
        abort(); /* a message that does not name the function */
    if (st >= 0 && m[0])
        abort(); /* a success that left a message */
}

static double callback_value(ctx *c, uint8_t mode, double v, double x, double y)
{
    c->calls++;
    switch (mode % 8) {
    case 0: return v;                 /* whatever the input says, NaN and 1e300 included */
    case 1: return 1.0 + 0.5 * sin(0.05 * x + v) * cos(0.03 * y);
    case 2: return x > v ? NAN : 1.0; /* fails somewhere along the way */
    case 3: {                         /* queries the field it belongs to */
        if (c->field) {
            ihi_state s = {0};
            s.x0 = x, s.y0 = y, s.u = 1.0;
            ihi_ice_forces o = {.struct_size = sizeof o};
            int32_t st = ihi_ice_field_query(c->field, c->hull, &s, &o, NULL, 0);
            if (st != IHI_ERR_BUSY)
                abort(); /* it is always inside a call on that field */
            double d;
            if (ihi_ice_field_distance(c->field, x, y, &d) != IHI_ERR_BUSY)
                abort();
        }
        return 1.0;
    }
    case 4: /* steps the ship (BUSY while a step or run holds it; a captive run does not) */
        if (c->ship) {
            int32_t st = ihi_ship_step(c->ship, 0.01);
            expect_message("ihi_ship_step", st);
        }
        return 1.0;
    case 5: return v > 0.0 ? 1e-9 : 1e9;
    default: return 1.0;
    }
}

static double thickness_fn(double x, double y, void *ud)
{
    ctx *c = ud;
    return callback_value(c, c->tmode, c->tval, x, y);
}

static double strength_fn(double x, double y, void *ud)
{
    ctx *c = ud;
    return callback_value(c, c->smode, c->sval, x, y);
}

static int32_t observer(const ihi_ship *ship, const ihi_state *st, void *ud)
{
    (void)ship;
    ctx *c = ud;
    if (st->t < 0.0 || ++c->calls % 7)
        return 0;
    switch (c->omode % 7) {
    case 0: {
        ihi_state q = *st;
        if (c->ship && ihi_ship_set_state(c->ship, &q) != IHI_ERR_BUSY)
            abort();
        return 0;
    }
    case 1:
        if (c->field) {
            double d;
            if (ihi_ice_field_distance(c->field, st->x0, st->y0, &d) == IHI_OK && !isfinite(d))
                abort();
            ihi_state q = *st;
            if (ihi_ice_field_commit(c->field, c->hull, &q, NULL) != IHI_ERR_BUSY)
                abort();
        }
        return 0;
    case 2: ihi_ship_destroy(c->ship); c->ship = NULL; return 0;
    case 3: ihi_ice_field_destroy(c->field); c->field = NULL; return 0;
    case 4: c->run->ice = c->other; return 0;
    case 5: return 1;
    default: return -3;
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    src s = {data, size, 0};
    ihi_hull_def hd;
    const char *name = take_preset_hull_def(&s, &hd);
    if (!name)
        return 0;
    uint8_t flags = take_byte(&s);
    if (flags & 1)
        hd.node_spacing = take_byte(&s) & 1 ? take_double(&s, 2.0) /* raw: the bounds */
                                             : 0.05 + fabs(take_double(&s, 1.0));
    ihi_hull *hull = NULL;
    int32_t st = ihi_hull_create(&hd, &hull);
    expect_message("ihi_hull_create", st);
    if (st)
        return 0;
    ihi_ship_def sd;
    if (ihi_preset_ship_def(name, hull, &sd) != IHI_OK)
        abort();
    sd.initial.u = take_double(&s, 6.0);
    if (flags & 2)
        sd.initial.t = take_double(&s, 2e9);
    if (flags & 4)
        sd.initial.x0 = take_double(&s, 2e8);
    ihi_ship *ship = NULL;
    st = ihi_ship_create(&sd, &ship);
    expect_message("ihi_ship_create", st);
    if (st) {
        ihi_hull_destroy(hull);
        return 0;
    }

    ctx c = {0};
    c.hull = hull, c.ship = ship;
    c.tmode = take_byte(&s), c.smode = take_byte(&s), c.omode = take_byte(&s);
    c.tval = take_double(&s, 3.0), c.sval = take_double(&s, 3.0);
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    /* (thin ice is costly per step, not without bound: the harness keeps to 5 cm and up) */
    fd.thickness = 0.05 + fabs(take_double(&s, 2.0));
    fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6, fd.friction = 0.1;
    if (flags & 8) /* (raw values probe the bounds; a scaled one keeps the work small) */
        fd.cell_size = 0.05 + fabs(take_double(&s, 1.0));
    if (flags & 16)
        fd.thickness_fn = thickness_fn;
    if (flags & 32)
        fd.strength_fn = strength_fn;
    fd.variation_user_data = &c;
    double grid[9], cx[3], cy[3];
    if ((flags & 64) && !(flags & 16)) {
        for (int k = 0; k < 9; k++)
            grid[k] = take_double(&s, 2.0);
        fd.thickness_grid = grid, fd.grid_nx = fd.grid_ny = 3;
        fd.grid_dx = fd.grid_dy = 1.0 + fabs(take_double(&s, 100.0));
        fd.grid_x0 = take_double(&s, 200.0), fd.grid_y0 = take_double(&s, 200.0);
    }
    if (flags & 128) {
        for (int k = 0; k < 3; k++)
            cx[k] = take_double(&s, 500.0), cy[k] = take_double(&s, 500.0);
        fd.channel_x = cx, fd.channel_y = cy, fd.channel_points = 2 + take_byte(&s) % 2;
        fd.channel_width = take_double(&s, 400.0);
    }
    ihi_ice_field *field = NULL, *other = NULL;
    st = ihi_ice_field_create(&fd, &field);
    expect_message("ihi_ice_field_create", st);
    if (st == IHI_OK) {
        fd.thickness_fn = NULL, fd.strength_fn = NULL, fd.thickness_grid = NULL;
        fd.channel_points = 0, fd.cell_size = 0.0;
        if (ihi_ice_field_create(&fd, &other) != IHI_OK)
            abort(); /* the plain field of a def that passed */
    }
    c.field = field, c.other = other;

    /* The ice work an input may ask for, in panel evaluations: a step costs about seven per
     * panel (RK4's stages and its commits, docs/theory.md 9), up to 1.3 us each under the
     * sanitizers in thin ice, and a hull at the raw spacing bound has some 1e5 panels (2 mm),
     * whose 600 steps of runs took 24 s. The budget, about 3 s of that, lets such a hull step
     * three times and a preset's hull (500-1000 panels) make several runs; an operation beyond
     * what is left is skipped, not the input */
    const double panels = (double)ihi_hull_waterline_count(hull);
    double budget = 2.5e6;
    for (int op = 0; op < 12 && s.i < s.n && c.ship; op++) {
        uint8_t code = take_byte(&s);
        double a = take_double(&s, 1.0);
        switch (code % 6) {
        case 0:
            if (c.field && afford(&budget, 7.0 * panels)) {
                st = ihi_ship_step_in_ice(c.ship, c.field, 0.02 * (1.0 + a));
                expect_message("ihi_ship_step_in_ice", st);
            }
            break;
        case 1: {
            ihi_run_def d;
            ihi_run_def_init(&d, code / 6 % 2 ? IHI_MANOEUVRE_TURNING : IHI_MANOEUVRE_STRAIGHT);
            d.dt = 0.02 * (1.0 + fabs(a)), d.max_time = 1.0, d.ice = c.field;
            d.observer = observer, d.user_data = &c;
            if (c.field && !afford(&budget, 7.0 * panels * (d.max_time / d.dt + 1.0)))
                break;
            c.run = &d;
            ihi_run_result r = {.struct_size = sizeof r};
            ihi_ship *held = c.ship;
            st = ihi_ship_run(held, &d, &r);
            /* (a ship the observer destroyed is gone: no message check on it) */
            if (c.ship)
                expect_message("ihi_ship_run", st);
            break;
        }
        case 2: {
            ihi_state q;
            if (ihi_ship_get_state(c.ship, &q) != IHI_OK)
                abort();
            q.t = a * 2e9, q.x0 = a * 2e8 * (code & 1);
            st = ihi_ship_set_state(c.ship, &q);
            expect_message("ihi_ship_set_state", st);
            break;
        }
        case 3:
            if (c.field) {
                int32_t n = 0;
                double b = take_double(&s, 1e4);
                st = ihi_ice_field_get_edges(c.field, -fabs(b), -fabs(a) * 1e3, fabs(b) + 1.0,
                                             fabs(a) * 1e3 + 1.0, NULL, 0, &n);
                expect_message("ihi_ice_field_get_edges", st);
            }
            break;
        case 4:
            /* (its 6 steps, two evaluations each, and a panel cache of its own: 6.7 s for 1e5
             * panels, as much as 50 evaluations of a ship's) */
            if (c.field && afford(&budget, 50.0 * panels)) {
                ihi_captive_def cd;
                ihi_captive_def_init(&cd, IHI_CAPTIVE_ROTATING_ARM);
                cd.speed = 2.0, cd.radius = 300.0 * a, cd.dt = 0.1, cd.duration = 0.5;
                ihi_captive_result r = {.struct_size = sizeof r};
                st = ihi_captive_run(hull, c.field, &cd, &r);
                expect_message("ihi_captive_run", st);
            }
            break;
        default: {
            ihi_forces f = {.struct_size = sizeof f};
            st = ihi_ship_query_forces_in_ice(c.ship, c.field, NULL, &f);
            expect_message("ihi_ship_query_forces_in_ice", st);
            if (st == IHI_OK)
                must_be_finite(f.total, 3);
            break;
        }
        }
        if (c.ship) {
            ihi_state q;
            if (ihi_ship_get_state(c.ship, &q) != IHI_OK)
                abort();
            const double v[] = {q.t, q.x0, q.y0, q.psi, q.u, q.v, q.r};
            must_be_finite(v, 7);
        }
    }
    ihi_ice_field_destroy(c.field);
    ihi_ice_field_destroy(other);
    ihi_ship_destroy(c.ship);
    ihi_hull_destroy(hull);
    return 0;
}
