/* The ship handle and motion solver: validation, lifetime, limits,
 * symmetry, failed steps, estimates, dimensional input, convergence order
 * and determinism. */
#include "ship_fixture.h"

static void def_validation(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    struct {
        const char *name, *needle;
        int32_t status;
    } cases[] = {
        {"hull NULL", "hull", IHI_ERR_NULL},
        {"diameter", "propeller.diameter", IHI_ERR_OUT_OF_RANGE},
        {"rudder rate", "rudder.rate", IHI_ERR_OUT_OF_RANGE},
        {"integrator", "integrator", IHI_ERR_INVALID_KIND},
        {"initial u NaN", "initial.u", IHI_ERR_NOT_FINITE},
        {"initial rudder", "state.rudder", IHI_ERR_OUT_OF_RANGE},
        {"propeller count", "propeller.count", IHI_ERR_OUT_OF_RANGE},
        {"hydro NaN", "hydro", IHI_ERR_NOT_FINITE},
        {"struct size", "struct_size", IHI_ERR_STRUCT_SIZE},
        {"resistance model", "resistance.model", IHI_ERR_INVALID_KIND},
        {"table unsorted", "resistance", IHI_ERR_NOT_MONOTONIC},
        {"wake 1", "propeller.wake", IHI_ERR_OUT_OF_RANGE},
        {"max angle", "rudder.max_angle", IHI_ERR_OUT_OF_RANGE},
        /* unit slips: the message names the unit meant */
        {"rudder rate in deg/s", "rate is in rad/s", IHI_ERR_OUT_OF_RANGE},
        {"max_rps in rpm", "not rpm", IHI_ERR_OUT_OF_RANGE},
        {"twin screws on the centreline", "lateral offset y", IHI_ERR_INCONSISTENT},
        {"twin rudders on the centreline", "rudder.y is 0", IHI_ERR_INCONSISTENT},
        {"ice coupling", "ice_coupling 7", IHI_ERR_INVALID_KIND},
    };
    double tu[] = {1.0, 0.5}, tr[] = {10.0, 20.0};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        ihi_ship_def sd;
        kv_def(h, &sd);
        switch (i) {
        case 0: sd.hull = NULL; break;
        case 1: sd.propeller.diameter = -1.0; break;
        case 2: sd.rudder.rate = 0.0; break;
        case 3: sd.integrator = 9; break;
        case 4: sd.initial.u = NAN; break;
        case 5: sd.initial.rudder = 1.0; break;
        case 6: sd.propeller.count = 3; break;
        case 7: sd.hydro.nvrr = INFINITY; break;
        case 8: sd.struct_size = 1; break;
        case 9: sd.resistance.model = 42; break;
        case 10:
            sd.resistance.model = IHI_RESISTANCE_TABLE;
            sd.resistance.table_speed = tu, sd.resistance.table_force = tr;
            sd.resistance.table_count = 2;
            break;
        case 11: sd.propeller.wake = 1.0; break;
        case 12: sd.rudder.max_angle = 2.0; break;
        case 13: sd.rudder.rate = 2.32; break; /* meant deg/s */
        case 14: /* 150 rpm given as rev/s, on a 0.9 m propeller: tips at 424 m/s */
            sd.propeller.diameter = 0.9, sd.propeller.max_rps = 150.0, sd.initial.rps = 0.0;
            break;
        case 15: sd.propeller.count = 2, sd.propeller.y = 0.0; break;
        case 16: sd.rudder.count = 2, sd.rudder.y = 0.0; break;
        default: sd.ice_coupling = 7; break;
        }
        char msg[256];
        int32_t st = ihi_ship_def_check(&sd, msg, sizeof msg);
        if (st != cases[i].status || !strstr(msg, cases[i].needle))
            fail_msg("case %s: %s '%s'", cases[i].name, ihi_status_name(st), msg);
        ihi_ship *s = (ihi_ship *)&sd;
        ASSERT_STATUS(ihi_ship_create(&sd, &s), cases[i].status);
        assert_null(s);
    }
    ihi_hull_destroy(h);
}

static void hull_outlives_by_reference(void **state)
{
    (void)state;
    counting_alloc ca = {0};
    ihi_hull_def hd;
    ASSERT_OK(ihi_preset_hull_def("kvlcc2_l7", &hd));
    hd.allocator = counting_allocator(&ca);
    ihi_hull *h;
    ASSERT_OK(ihi_hull_create(&hd, &h));
    ihi_ship_def sd;
    kv_def(h, &sd);
    sd.allocator = counting_allocator(&ca);
    ihi_ship *a = kv_ship_from(&sd), *b = kv_ship_from(&sd);
    ihi_hull_destroy(h); /* the user drops the hull first */
    ASSERT_OK(ihi_ship_step(a, 0.01));
    ihi_ship_destroy(a);
    ASSERT_OK(ihi_ship_step(b, 0.01));
    assert_true(ca.live_blocks > 0);
    ihi_ship_destroy(b);
    assert_int_equal(ca.live_blocks, 0);
    assert_int_equal(ca.live_bytes, 0);
}

static void steady_self_propulsion(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_ship *s = kv_ship(h);
    double n;
    ASSERT_OK(ihi_ship_self_propulsion_rps(s, KV_U0, &n));
    ihi_state st;
    ihi_ship_get_state(s, &st);
    st.rps = n;
    ASSERT_OK(ihi_ship_set_state(s, &st));
    ASSERT_OK(ihi_ship_set_propulsion(s, IHI_PROPULSION_RPS, n));
    ihi_forces f = {.struct_size = sizeof f};
    ASSERT_OK(ihi_ship_query_forces(s, NULL, &f));
    ASSERT_NEAR(f.total[0], 0.0, 1e-9);
    ASSERT_NEAR(f.total[1], 0.0, 1e-12);
    for (int i = 0; i < 2000; i++)
        ASSERT_OK(ihi_ship_step(s, 0.01));
    ihi_ship_get_state(s, &st);
    ASSERT_NEAR(st.u, KV_U0, 1e-9);
    ASSERT_NEAR(st.v, 0.0, 1e-12);
    ASSERT_NEAR(st.psi, 0.0, 1e-12);
    ASSERT_NEAR(st.x0, KV_U0 * 20.0, 1e-7);
    ASSERT_NEAR(st.t, 20.0, 1e-9);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static void rudder_to_starboard_turns_to_starboard(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_ship *s = kv_ship(h);
    ASSERT_OK(ihi_ship_set_rudder_order(s, deg(35)));
    ASSERT_STATUS(ihi_ship_set_rudder_order(s, deg(36)), IHI_ERR_OUT_OF_RANGE);
    for (int i = 0; i < 1500; i++)
        ASSERT_OK(ihi_ship_step(s, 0.01));
    ihi_state st;
    ihi_ship_get_state(s, &st);
    assert_true(st.r > 0.0 && st.psi > 0.0 && st.y0 > 0.0);
    ASSERT_NEAR(st.rudder, deg(35), 1e-12); /* reached at 15.8 deg/s within 2.3 s */
    assert_true(st.v < 0.0); /* drift outward at midship */
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static void rudder_rate_limit(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_ship *s = kv_ship(h);
    ASSERT_OK(ihi_ship_set_rudder_order(s, deg(35)));
    ASSERT_OK(ihi_ship_step(s, 0.01));
    ASSERT_OK(ihi_ship_step(s, 0.01));
    ihi_state st;
    ihi_ship_get_state(s, &st);
    ASSERT_NEAR(st.rudder, deg(15.8) * 0.02, 1e-12);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static void mirror_symmetry(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_ship_def sd;
    kv_def(h, &sd);
    /* make the model symmetric: one flow-straightening and one wake constant */
    sd.rudder.gamma_pos = sd.rudder.gamma_neg = 0.5;
    sd.propeller.wake_c2_pos = sd.propeller.wake_c2_neg = 1.3;
    ihi_ship *a = kv_ship_from(&sd), *b = kv_ship_from(&sd);
    ASSERT_OK(ihi_ship_set_rudder_order(a, deg(25)));
    ASSERT_OK(ihi_ship_set_rudder_order(b, deg(-25)));
    for (int i = 0; i < 3000; i++) {
        ASSERT_OK(ihi_ship_step(a, 0.01));
        ASSERT_OK(ihi_ship_step(b, 0.01));
    }
    ihi_state sa, sb;
    ihi_ship_get_state(a, &sa);
    ihi_ship_get_state(b, &sb);
    ASSERT_NEAR(sa.x0, sb.x0, 1e-9);
    ASSERT_NEAR(sa.y0, -sb.y0, 1e-9);
    ASSERT_NEAR(sa.psi, -sb.psi, 1e-12);
    ASSERT_NEAR(sa.u, sb.u, 1e-12);
    ASSERT_NEAR(sa.v, -sb.v, 1e-12);
    ASSERT_NEAR(sa.r, -sb.r, 1e-12);
    assert_true(fabs(sa.psi) > 1.0);
    ihi_ship_destroy(a);
    ihi_ship_destroy(b);
    ihi_hull_destroy(h);
}

static int32_t bad_force(const ihi_state *st, double *x, double *y, double *n, void *ud)
{
    int *mode = ud;
    (void)st;
    *x = *y = *n = 0.0;
    if (*mode == 1)
        return 1;
    if (*mode == 2)
        *y = NAN;
    return 0;
}

static void failed_step_leaves_state(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_ship_def sd;
    kv_def(h, &sd);
    int mode = 0;
    sd.external_force = bad_force;
    sd.external_user_data = &mode;
    ihi_ship *s = kv_ship_from(&sd);
    ASSERT_OK(ihi_ship_set_rudder_order(s, deg(20)));
    for (int i = 0; i < 50; i++)
        ASSERT_OK(ihi_ship_step(s, 0.01));
    ihi_state before, after;
    ihi_ship_get_state(s, &before);
    for (mode = 1; mode <= 2; mode++) {
        ASSERT_STATUS(ihi_ship_step(s, 0.01), IHI_ERR_CALLBACK);
        /* the message says which callback and what it gave (read before the next call, which
         * sets or clears it) */
        assert_non_null(strstr(ihi_ship_last_error(s), "external_force"));
        assert_string_equal(ihi_last_error(), ihi_ship_last_error(s));
        ihi_ship_get_state(s, &after);
        assert_memory_equal(&before, &after, sizeof before);
        assert_string_equal(ihi_ship_last_error(s), ""); /* a success clears it */
    }
    ASSERT_STATUS(ihi_ship_step(s, 0.0), IHI_ERR_OUT_OF_RANGE);
    ASSERT_STATUS(ihi_ship_step(s, -1.0), IHI_ERR_OUT_OF_RANGE);
    ASSERT_STATUS(ihi_ship_step(s, NAN), IHI_ERR_NOT_FINITE);
    ASSERT_STATUS(ihi_ship_step(s, 100.0), IHI_ERR_OUT_OF_RANGE);
    assert_non_null(strstr(ihi_ship_last_error(s), "max_dt"));
    ihi_ship_get_state(s, &after);
    assert_memory_equal(&before, &after, sizeof before);
    /* the query does not change the state either */
    ihi_forces f = {.struct_size = sizeof f};
    mode = 0;
    ASSERT_OK(ihi_ship_query_forces(s, NULL, &f));
    ihi_ship_get_state(s, &after);
    assert_memory_equal(&before, &after, sizeof before);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static void external_force_enters(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_ship *s = kv_ship(h);
    ihi_forces f0 = {.struct_size = sizeof f0}, f1 = {.struct_size = sizeof f1};
    ASSERT_OK(ihi_ship_query_forces(s, NULL, &f0));
    ASSERT_OK(ihi_ship_set_external_force(s, 10.0, -5.0, 2.0));
    ASSERT_OK(ihi_ship_query_forces(s, NULL, &f1));
    ASSERT_NEAR(f1.total[0] - f0.total[0], 10.0, 1e-12);
    ASSERT_NEAR(f1.total[1] - f0.total[1], -5.0, 1e-12);
    ASSERT_NEAR(f1.total[2] - f0.total[2], 2.0, 1e-12);
    ASSERT_NEAR(f1.ice[0], 0.0, 0.0); /* open water */
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static void estimates_and_overrides(void **state)
{
    (void)state;
    ihi_hull_def hd;
    ASSERT_OK(ihi_preset_hull_def("kvlcc2", &hd));
    hd.cb = 0.0;
    ihi_hull *h;
    ASSERT_OK(ihi_hull_create(&hd, &h));
    ihi_hydro_def e;
    ASSERT_OK(ihi_estimate_hydro(h, &e));
    /* THEORY 3.1 sanity values for KVLCC2 */
    ASSERT_NEAR(e.yv, -0.410, 0.001);
    ASSERT_NEAR(e.nv, -0.130, 0.001);
    ASSERT_NEAR(e.nr, -0.053, 0.001);
    ASSERT_NEAR(e.yr, 0.102, 0.001);
    ASSERT_NEAR(e.my, 0.223, 0.03);  /* Clarke vs measured */
    ASSERT_NEAR(e.jz, 0.011, 0.002);
    /* user values override estimates */
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def("kvlcc2", h, &sd));
    memset(&sd.hydro, 0, sizeof sd.hydro);
    sd.hydro.estimate = 1;
    sd.hydro.yv = -0.315;
    ihi_ship *s = kv_ship_from(&sd);
    ihi_hydro_def used;
    ASSERT_OK(ihi_ship_get_hydro(s, &used));
    ASSERT_NEAR(used.yv, -0.315, 0.0);
    ASSERT_NEAR(used.nv, e.nv, 0.0);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
}

static void dimensional_equals_primes(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_ship_def sd;
    kv_def(h, &sd);
    ihi_ship *a = kv_ship_from(&sd);
    /* the same coefficients, dimensional at u_ref = 1.179 m/s (seed eq. 2 form) */
    double rho = 1000.0, L = 7.0, d = 0.46, U = 1.179, q = 0.5 * rho * L * d;
    ihi_hydro_def *x = &sd.hydro;
    x->dimensional = 1;
    x->u_ref = U;
    x->mx *= q * L, x->my *= q * L, x->jz *= q * L * L * L;
    x->xvv *= q, x->xvr *= q * L, x->xrr *= q * L * L, x->xvvvv *= q / (U * U);
    x->yv *= q * U, x->yr *= q * U * L, x->yvvv *= q / U, x->yvvr *= q * L / U;
    x->yvrr *= q * L * L / U, x->yrrr *= q * L * L * L / U;
    x->nv *= q * U * L, x->nr *= q * U * L * L, x->nvvv *= q * L / U, x->nvvr *= q * L * L / U;
    x->nvrr *= q * L * L * L / U, x->nrrr *= q * L * L * L * L / U;
    ihi_ship *b = kv_ship_from(&sd);
    ihi_state st = {.u = 0.9, .v = -0.12, .r = 0.08, .rudder = 0.3, .rps = 11.0};
    ihi_forces fa = {.struct_size = sizeof fa}, fb = {.struct_size = sizeof fb};
    ASSERT_OK(ihi_ship_query_forces(a, &st, &fa));
    ASSERT_OK(ihi_ship_query_forces(b, &st, &fb));
    for (int k = 0; k < 3; k++) {
        ASSERT_REL(fb.hull[k], fa.hull[k], 1e-12);
        ASSERT_REL(fb.accel[k], fa.accel[k], 1e-12);
    }
    ihi_ship_destroy(a);
    ihi_ship_destroy(b);
    ihi_hull_destroy(h);
}

/* Final state after 40 s of turning with the rudder at 20 deg from t = 0. */
static ihi_state turn_with(ihi_hull *h, int integrator, double dt)
{
    ihi_ship_def sd;
    kv_def(h, &sd);
    sd.integrator = integrator;
    sd.initial.rudder = deg(20);
    ihi_ship *s = kv_ship_from(&sd);
    ASSERT_OK(ihi_ship_set_rudder_order(s, deg(20)));
    int n = (int)lround(40.0 / dt);
    for (int i = 0; i < n; i++)
        ASSERT_OK(ihi_ship_step(s, dt));
    ihi_state st;
    ihi_ship_get_state(s, &st);
    ihi_ship_destroy(s);
    return st;
}

static double pos_err(ihi_state a, ihi_state b) { return hypot(a.x0 - b.x0, a.y0 - b.y0); }

static void convergence_order(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_state ref = turn_with(h, IHI_INTEGRATOR_RK4, 0.005);
    double e1 = pos_err(turn_with(h, IHI_INTEGRATOR_RK4, 0.08), ref);
    double e2 = pos_err(turn_with(h, IHI_INTEGRATOR_RK4, 0.04), ref);
    double order = log2(e1 / e2);
    print_message("RK4: error %.3e m at dt 0.08, %.3e m at dt 0.04: order %.3f\n", e1, e2, order);
    ASSERT_NEAR(order, 4.0, 0.3);
    ihi_state refe = turn_with(h, IHI_INTEGRATOR_SEMI_IMPLICIT_EULER, 0.0005);
    double f1 = pos_err(turn_with(h, IHI_INTEGRATOR_SEMI_IMPLICIT_EULER, 0.02), refe);
    double f2 = pos_err(turn_with(h, IHI_INTEGRATOR_SEMI_IMPLICIT_EULER, 0.01), refe);
    double o2 = log2(f1 / f2);
    print_message("semi-implicit Euler: error %.3e m at dt 0.02, %.3e m at dt 0.01: order %.3f\n",
                  f1, f2, o2);
    ASSERT_NEAR(o2, 1.0, 0.3);
    /* both converge to the same answer */
    assert_true(pos_err(ref, refe) < 0.01);
    ihi_hull_destroy(h);
}

static void determinism(void **state)
{
    (void)state;
    ihi_hull *h = kv_hull();
    ihi_state a = turn_with(h, IHI_INTEGRATOR_RK4, 0.02);
    ihi_state b = turn_with(h, IHI_INTEGRATOR_RK4, 0.02);
    assert_memory_equal(&a, &b, sizeof a);
    ihi_hull_destroy(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(def_validation),
        cmocka_unit_test(hull_outlives_by_reference),
        cmocka_unit_test(steady_self_propulsion),
        cmocka_unit_test(rudder_to_starboard_turns_to_starboard),
        cmocka_unit_test(rudder_rate_limit),
        cmocka_unit_test(mirror_symmetry),
        cmocka_unit_test(failed_step_leaves_state),
        cmocka_unit_test(external_force_enters),
        cmocka_unit_test(estimates_and_overrides),
        cmocka_unit_test(dimensional_equals_primes),
        cmocka_unit_test(convergence_order),
        cmocka_unit_test(determinism),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
