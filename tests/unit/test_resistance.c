/* Holtrop resistance against the published worked example (Holtrop & Mennen
 * 1982), the 1984 variant, ITTC-1957 and the low-speed limit. */
#include "test_util.h"

static ihi_hull *holtrop_example_hull(void)
{
    ihi_hull_def d;
    ihi_hull_def_init(&d);
    d.lpp = 200.0;
    d.lwl = 205.0;
    d.beam = 32.0;
    d.draft_fore = d.draft_aft = 10.0;
    d.displacement_volume = 37500.0;
    d.lcb = -0.75;
    d.bulb_area = 20.0;
    d.bulb_centre_height = 4.0;
    d.cm = 0.98;
    d.cwp = 0.75;
    d.transom_area = 16.0;
    d.wetted_surface = 7381.45;
    d.stern_coefficient = 10.0;
    d.half_entrance_angle = deg(12.08); /* the example's i_E */
    d.bow.stem_angle = deg(80.0);
    ihi_hull *h = NULL;
    char msg[256];
    if (ihi_hull_def_check(&d, msg, sizeof msg))
        fail_msg("%s", msg);
    ASSERT_OK(ihi_hull_create(&d, &h));
    return h;
}

static void example_opts(ihi_resistance_def *o)
{
    memset(o, 0, sizeof *o);
    o->appendage_area = 50.0;
    o->appendage_k2 = 1.5;
    o->kinematic_viscosity = 1.18831e-6;
}

static void holtrop_1982_worked_example(void **state)
{
    (void)state;
    ihi_hull *h = holtrop_example_hull();
    ihi_resistance_def o;
    example_opts(&o);
    ihi_holtrop_result r = {.struct_size = sizeof r};
    double V = 25.0 * 1852.0 / 3600.0;
    ASSERT_OK(ihi_holtrop_resistance(h, IHI_RESISTANCE_HOLTROP_1982, &o, NULL, V, &r));
    /* published values (holtrop_example.md); 0.5 % unless stated */
    ASSERT_REL(r.froude, 0.2868, 0.0005);
    ASSERT_REL(r.lr, 81.385, 0.005);
    ASSERT_REL(r.c12, 0.5102, 0.005);
    ASSERT_REL(r.c13, 1.03, 0.005);
    ASSERT_REL(r.cf, 0.00139, 0.005);
    ASSERT_REL(r.form_factor, 1.156, 0.005);
    ASSERT_REL(r.rf, 869630.0, 0.005);
    ASSERT_REL(r.rapp, 8830.0, 0.005);
    ASSERT_REL(r.c7, 0.1561, 0.005);
    ASSERT_REL(r.c1, 1.398, 0.005);
    ASSERT_REL(r.c3, 0.02119, 0.005);
    ASSERT_REL(r.c2, 0.7595, 0.005);
    ASSERT_REL(r.c5, 0.9592, 0.005);
    ASSERT_REL(r.m1, -2.1274, 0.005);
    ASSERT_REL(r.c15, -1.69385, 0.005);
    ASSERT_REL(r.m2, -0.17087, 0.005);
    ASSERT_REL(r.lambda, 0.6513, 0.005);
    ASSERT_REL(r.rw, 557110.0, 0.001); /* R_W to 0.1 % */
    ASSERT_REL(r.pb, 0.6261, 0.005);
    ASSERT_REL(r.fni, 1.5084, 0.005);
    ASSERT_REL(r.rb, 49.0, 0.02);      /* printed to 2 digits */
    ASSERT_REL(r.fnt, 5.433, 0.005);
    ASSERT_NEAR(r.rtr, 0.0, 1e-9);
    ASSERT_REL(r.c4, 0.04, 1e-12);
    ASSERT_REL(r.ca, 0.000352, 0.005);
    /* the paper prints R_A = 221,980 N; its own formula gives 220,570 N (see
     * docs/validation.md: the printed value matches S + S_APP) */
    ASSERT_REL(r.ra, 220570.0, 0.005);
    ASSERT_REL(r.total, 1793000.0, 0.005);
    ASSERT_NEAR(r.total, r.rf * r.form_factor + r.rapp + r.rw + r.rb + r.rtr + r.ra, 1e-6);
    ihi_hull_destroy(h);
}

static void holtrop_1984_differs_where_it_should(void **state)
{
    (void)state;
    ihi_hull *h = holtrop_example_hull();
    ihi_resistance_def o;
    example_opts(&o);
    ihi_holtrop_result a = {.struct_size = sizeof a}, b = {.struct_size = sizeof b};
    double V = 25.0 * 1852.0 / 3600.0;
    ASSERT_OK(ihi_holtrop_resistance(h, IHI_RESISTANCE_HOLTROP_1982, &o, NULL, V, &a));
    ASSERT_OK(ihi_holtrop_resistance(h, IHI_RESISTANCE_HOLTROP_1984, &o, NULL, V, &b));
    /* 1984 revised the form factor (THEORY: ~1.185 here) and the wave term */
    ASSERT_NEAR(b.form_factor, 1.185, 0.01);
    assert_true(fabs(b.rw - a.rw) > 1000.0);
    /* friction, appendage, bulb, transom and correlation are the same formulas */
    ASSERT_NEAR(b.rf, a.rf, 1e-6);
    ASSERT_NEAR(b.rapp, a.rapp, 1e-6);
    ASSERT_NEAR(b.ra, a.ra, 1e-6);
    ASSERT_NEAR(b.rb, a.rb, 1e-9);
    /* 1984 wave branches join continuously at Fn 0.40 and 0.55 */
    double g = 9.81, L = 205.0;
    for (int k = 0; k < 2; k++) {
        double fn = k == 0 ? 0.40 : 0.55;
        ihi_holtrop_result lo = {.struct_size = sizeof lo}, hi = {.struct_size = sizeof hi};
        ASSERT_OK(ihi_holtrop_resistance(h, IHI_RESISTANCE_HOLTROP_1984, &o, NULL,
                                         (fn - 1e-7) * sqrt(g * L), &lo));
        ASSERT_OK(ihi_holtrop_resistance(h, IHI_RESISTANCE_HOLTROP_1984, &o, NULL,
                                         (fn + 1e-7) * sqrt(g * L), &hi));
        ASSERT_REL(hi.rw, lo.rw, 1e-4);
    }
    ihi_hull_destroy(h);
}

static void low_speed_limit(void **state)
{
    (void)state;
    ihi_hull *h = holtrop_example_hull();
    ihi_resistance_def o;
    example_opts(&o);
    for (int model = 0; model < 2; model++) {
        ihi_holtrop_result r = {.struct_size = sizeof r};
        ASSERT_OK(ihi_holtrop_resistance(h, model, &o, NULL, 0.0, &r));
        ASSERT_NEAR(r.total, 0.0, 0.0);
        double prev = 0.0;
        for (double V = 1e-6; V < 2.0; V *= 1.5) {
            ASSERT_OK(ihi_holtrop_resistance(h, model, &o, NULL, V, &r));
            assert_true(isfinite(r.total) && isfinite(r.rw) && isfinite(r.rb));
            assert_true(r.total >= prev); /* monotone rising from 0 */
            prev = r.total;
            /* at low speed friction, form, appendages and C_A dominate: R_W tiny */
            if (V < 1.0)
                assert_true(r.rw < 1e-3 * r.total);
        }
        ASSERT_OK(ihi_holtrop_resistance(h, model, &o, NULL, 1e-3, &r));
        assert_true(r.total < 1.0); /* -> 0 smoothly (~V^2) */
    }
    ihi_hull_destroy(h);
}

static void ittc57(void **state)
{
    (void)state;
    double cf;
    ASSERT_OK(ihi_ittc57_cf(1e9, &cf));
    ASSERT_NEAR(cf, 0.075 / 49.0, 1e-15);
    ASSERT_STATUS(ihi_ittc57_cf(50.0, &cf), IHI_ERR_OUT_OF_RANGE);
    ASSERT_STATUS(ihi_ittc57_cf(NAN, &cf), IHI_ERR_NOT_FINITE);
    ASSERT_STATUS(ihi_ittc57_cf(1e6, NULL), IHI_ERR_NULL);
}

static void bad_arguments(void **state)
{
    (void)state;
    ihi_hull *h = holtrop_example_hull();
    ihi_holtrop_result r = {.struct_size = sizeof r};
    ASSERT_STATUS(ihi_holtrop_resistance(NULL, 0, NULL, NULL, 1.0, &r), IHI_ERR_NULL);
    ASSERT_STATUS(ihi_holtrop_resistance(h, 7, NULL, NULL, 1.0, &r), IHI_ERR_INVALID_KIND);
    ASSERT_STATUS(ihi_holtrop_resistance(h, 0, NULL, NULL, -1.0, &r), IHI_ERR_OUT_OF_RANGE);
    ASSERT_STATUS(ihi_holtrop_resistance(h, 0, NULL, NULL, INFINITY, &r), IHI_ERR_NOT_FINITE);
    r.struct_size = 3;
    ASSERT_STATUS(ihi_holtrop_resistance(h, 0, NULL, NULL, 1.0, &r), IHI_ERR_STRUCT_SIZE);
    ihi_hull_destroy(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(holtrop_1982_worked_example),
        cmocka_unit_test(holtrop_1984_differs_where_it_should),
        cmocka_unit_test(low_speed_limit),
        cmocka_unit_test(ittc57),
        cmocka_unit_test(bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
