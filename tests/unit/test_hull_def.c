/* Hull def validation: every bad field gives its own status and a message
 * naming it, create leaves *out NULL and nothing allocated; good defs give
 * the right derived particulars. */
#include "test_util.h"

static const double box_x[] = {-50.0, 0.0, 50.0};
static const double box_y[] = {10.0, 10.0, 10.0};
static const double box_s[] = {1.5707963267948966, 1.5707963267948966, 1.5707963267948966};
/* the same box measured from the aft perpendicular, and one spread over 1.6 L_pp */
static const double ap_x[] = {0.0, 50.0, 100.0};
static const double wide_x[] = {-80.0, 0.0, 80.0};
/* a wedge bow and a transom, written with x aft-positive (bow first): the transom comes out forward */
static const double rev_y[] = {0.0, 10.0, 10.0};

typedef struct bad_case {
    const char *name;
    void (*mutate)(ihi_hull_def *d);
    int32_t status;
    const char *needle; /* must appear in the message */
} bad_case;

static double bad_x[] = {-50.0, 10.0, 0.0, 50.0};
static double bad_y[] = {5.0, 10.0, 10.0, 5.0};
static double bad_s[] = {1.0, 1.0, 1.0, 1.0};
static double pinch_x[] = {-50.0, 0.0, 50.0};
static double pinch_y[] = {10.0, 0.0, 10.0};
static double neg_y[] = {10.0, -1.0, 10.0};
static double narrow_y[] = {5.0, 5.0, 5.0};
static double flat_s[] = {1.0, 0.0, 1.0};

static void m_lpp_neg(ihi_hull_def *d) { d->lpp = -3.0; }
static void m_lpp_nan(ihi_hull_def *d) { d->lpp = NAN; }
static void m_beam_zero(ihi_hull_def *d) { d->beam = 0.0; }
static void m_beam_inf(ihi_hull_def *d) { d->beam = INFINITY; }
static void m_beam_long(ihi_hull_def *d) { d->beam = 120.0; }
static void m_tf(ihi_hull_def *d) { d->draft_fore = -1.0; }
static void m_ta(ihi_hull_def *d) { d->draft_aft = NAN; }
static void m_depth(ihi_hull_def *d) { d->depth = 6.0; }
static void m_cb_big(ihi_hull_def *d) { d->cb = 1.2; }
static void m_cb_vol(ihi_hull_def *d) { d->displacement_volume = 5000.0; }
static void m_vol_big(ihi_hull_def *d) { d->cb = 0.0, d->displacement_volume = 20000.0; }
static void m_none(ihi_hull_def *d) { d->cb = 0.0, d->displacement_volume = 0.0; }
static void m_vol_neg(ihi_hull_def *d) { d->cb = 0.0, d->displacement_volume = -1.0; }
static void m_cm(ihi_hull_def *d) { d->cm = 1.5; }
static void m_cm_small(ihi_hull_def *d) { d->cm = 0.5; }
static void m_cwp_small(ihi_hull_def *d) { d->cwp = 0.5; }
static void m_lcb(ihi_hull_def *d) { d->lcb = 12.0; }
static void m_xg(ihi_hull_def *d) { d->xg = 60.0; }
static void m_kzz(ihi_hull_def *d) { d->kzz = -1.0; }
static void m_kzz_big(ihi_hull_def *d) { d->kzz = 150.0; }
static void m_kzz_fraction(ihi_hull_def *d) { d->kzz = 0.25; } /* meant 0.25 L_pp */
static void m_lwl(ihi_hull_def *d) { d->lwl = 20.0; }
static void m_rho(ihi_hull_def *d) { d->water_density = 0.0; }
static void m_spacing(ihi_hull_def *d) { d->node_spacing = -0.5; }
static void m_spacing_tiny(ihi_hull_def *d) { d->node_spacing = 1e-4; }
static void m_bulb(ihi_hull_def *d) { d->bulb_area = 500.0; }
static void m_bulb_h(ihi_hull_def *d) { d->bulb_area = 5.0, d->bulb_centre_height = 9.0; }
static void m_transom(ihi_hull_def *d) { d->transom_area = -2.0; }
static void m_cstern(ihi_hull_def *d) { d->stern_coefficient = 50.0; }
static void m_ie(ihi_hull_def *d) { d->half_entrance_angle = 2.0; }
static void m_kind(ihi_hull_def *d) { d->waterline_kind = 7; }
static void m_size(ihi_hull_def *d) { d->struct_size = 8; }
static void m_stem(ihi_hull_def *d) { d->bow.stem_angle = 0.0; }
static void m_entr(ihi_hull_def *d) { d->bow.entrance_angle = 1.6; }
static void m_side(ihi_hull_def *d) { d->bow.side_slope = -0.1; }
static void m_pm(ihi_hull_def *d) { d->bow.parallel_midbody_length = 90.0; }
static void m_tr(ihi_hull_def *d) { d->bow.transom_breadth_ratio = 1.0; }
static void m_sa(ihi_hull_def *d) { d->bow.stern_angle = NAN; }
static void use_offsets(ihi_hull_def *d, const double *x, const double *y, const double *s,
                        int32_t n)
{
    d->waterline_kind = IHI_WATERLINE_OFFSETS;
    d->offsets.x = x, d->offsets.half_breadth = y, d->offsets.slope = s, d->offsets.count = n;
}
static void m_off_null(ihi_hull_def *d) { use_offsets(d, box_x, NULL, box_s, 3); }
static void m_off_one(ihi_hull_def *d) { use_offsets(d, box_x, box_y, box_s, 1); }
static void m_off_mono(ihi_hull_def *d) { use_offsets(d, bad_x, bad_y, bad_s, 4); }
static void m_off_pinch(ihi_hull_def *d) { use_offsets(d, pinch_x, pinch_y, box_s, 3); }
static void m_off_neg(ihi_hull_def *d) { use_offsets(d, pinch_x, neg_y, box_s, 3); }
static void m_off_beam(ihi_hull_def *d) { use_offsets(d, box_x, narrow_y, box_s, 3); }
static void m_off_slope(ihi_hull_def *d) { use_offsets(d, box_x, box_y, flat_s, 3); }
static void m_off_ap(ihi_hull_def *d) { use_offsets(d, ap_x, box_y, box_s, 3); }
static void m_off_wide(ihi_hull_def *d) { use_offsets(d, wide_x, box_y, box_s, 3); }
static void m_off_reversed(ihi_hull_def *d) { use_offsets(d, box_x, rev_y, box_s, 3); }
static void m_off_lwl(ihi_hull_def *d)
{
    use_offsets(d, box_x, box_y, box_s, 3);
    d->lwl = 80.0;
}

static const bad_case cases[] = {
    {"lpp negative", m_lpp_neg, IHI_ERR_OUT_OF_RANGE, "lpp"},
    {"lpp NaN", m_lpp_nan, IHI_ERR_NOT_FINITE, "lpp"},
    {"beam zero", m_beam_zero, IHI_ERR_OUT_OF_RANGE, "beam"},
    {"beam infinite", m_beam_inf, IHI_ERR_NOT_FINITE, "beam"},
    {"beam longer than lpp", m_beam_long, IHI_ERR_INCONSISTENT, "beam"},
    {"draft_fore negative", m_tf, IHI_ERR_OUT_OF_RANGE, "draft_fore"},
    {"draft_aft NaN", m_ta, IHI_ERR_NOT_FINITE, "draft_aft"},
    {"depth below draught", m_depth, IHI_ERR_INCONSISTENT, "depth"},
    {"cb above 1", m_cb_big, IHI_ERR_OUT_OF_RANGE, "cb"},
    {"cb disagrees with volume", m_cb_vol, IHI_ERR_INCONSISTENT, "cb"},
    {"volume gives cb > 1", m_vol_big, IHI_ERR_INCONSISTENT, "cb ="},
    {"neither volume nor cb", m_none, IHI_ERR_OUT_OF_RANGE, "displacement_volume or cb"},
    {"volume negative", m_vol_neg, IHI_ERR_OUT_OF_RANGE, "displacement_volume"},
    {"cm above 1", m_cm, IHI_ERR_OUT_OF_RANGE, "cm"},
    {"cm below cb", m_cm_small, IHI_ERR_INCONSISTENT, "cm"},
    {"cwp below cb", m_cwp_small, IHI_ERR_INCONSISTENT, "cwp"},
    {"lcb out of range", m_lcb, IHI_ERR_OUT_OF_RANGE, "lcb"},
    {"xg off the hull", m_xg, IHI_ERR_OUT_OF_RANGE, "xg"},
    {"kzz negative", m_kzz, IHI_ERR_OUT_OF_RANGE, "kzz"},
    {"kzz above lpp", m_kzz_big, IHI_ERR_INCONSISTENT, "kzz"},
    {"kzz given as a fraction of L_pp", m_kzz_fraction, IHI_ERR_OUT_OF_RANGE, "not a fraction of L_pp"},
    {"lwl far from lpp", m_lwl, IHI_ERR_INCONSISTENT, "lwl"},
    {"water density zero", m_rho, IHI_ERR_OUT_OF_RANGE, "water_density"},
    {"node spacing negative", m_spacing, IHI_ERR_OUT_OF_RANGE, "node_spacing"},
    {"node spacing too fine", m_spacing_tiny, IHI_ERR_OUT_OF_RANGE, "node_spacing"},
    {"bulb larger than section", m_bulb, IHI_ERR_INCONSISTENT, "bulb_area"},
    {"bulb centre above draught", m_bulb_h, IHI_ERR_INCONSISTENT, "bulb_centre_height"},
    {"transom area negative", m_transom, IHI_ERR_OUT_OF_RANGE, "transom_area"},
    {"stern coefficient absurd", m_cstern, IHI_ERR_OUT_OF_RANGE, "stern_coefficient"},
    {"entrance angle absurd", m_ie, IHI_ERR_OUT_OF_RANGE, "half_entrance_angle"},
    {"unknown waterline kind", m_kind, IHI_ERR_INVALID_KIND, "waterline_kind"},
    {"wrong struct_size", m_size, IHI_ERR_STRUCT_SIZE, "struct_size"},
    {"stem angle zero", m_stem, IHI_ERR_OUT_OF_RANGE, "bow.stem_angle"},
    {"entrance angle 92 deg", m_entr, IHI_ERR_OUT_OF_RANGE, "bow.entrance_angle"},
    {"side slope negative", m_side, IHI_ERR_OUT_OF_RANGE, "bow.side_slope"},
    {"midbody leaves no bow", m_pm, IHI_ERR_INCONSISTENT, "parallel_midbody_length"},
    {"transom as wide as beam", m_tr, IHI_ERR_OUT_OF_RANGE, "bow.transom_breadth_ratio"},
    {"stern angle NaN", m_sa, IHI_ERR_NOT_FINITE, "bow.stern_angle"},
    {"offsets NULL column", m_off_null, IHI_ERR_NULL, "offsets"},
    {"offsets one station", m_off_one, IHI_ERR_TOO_FEW, "offsets.count"},
    {"offsets not monotonic", m_off_mono, IHI_ERR_NOT_MONOTONIC, "offsets.x"},
    {"offsets pinch", m_off_pinch, IHI_ERR_SELF_INTERSECTING, "offsets.half_breadth[1]"},
    {"offsets negative breadth", m_off_neg, IHI_ERR_OUT_OF_RANGE, "offsets.half_breadth[1]"},
    {"offsets narrower than beam", m_off_beam, IHI_ERR_INCONSISTENT, "beam"},
    {"offsets flat slope", m_off_slope, IHI_ERR_OUT_OF_RANGE, "offsets.slope[1]"},
    {"offsets span differs from lwl", m_off_lwl, IHI_ERR_INCONSISTENT, "lwl"},
    {"offsets from the aft perpendicular", m_off_ap, IHI_ERR_OUT_OF_RANGE, "measured from midship"},
    {"offsets beyond 0.75 L_pp", m_off_wide, IHI_ERR_OUT_OF_RANGE, "beyond 0.75 L_pp"},
    {"offsets with the transom forward", m_off_reversed, IHI_ERR_INCONSISTENT, "transom is"},
};

static void each_bad_field(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        counting_alloc ca = {0};
        ihi_hull_def d;
        sample_hull_def(&d);
        d.allocator = counting_allocator(&ca);
        cases[i].mutate(&d);
        char msg[256] = "untouched";
        int32_t st = ihi_hull_def_check(&d, msg, sizeof msg);
        if (st != cases[i].status)
            fail_msg("case '%s': check gave %s, expected %s (%s)", cases[i].name,
                     ihi_status_name(st), ihi_status_name(cases[i].status), msg);
        if (!strstr(msg, cases[i].needle))
            fail_msg("case '%s': message '%s' does not name '%s'", cases[i].name, msg,
                     cases[i].needle);
        ihi_hull *h = (ihi_hull *)&d; /* must be overwritten with NULL */
        st = ihi_hull_create(&d, &h);
        if (st != cases[i].status)
            fail_msg("case '%s': create gave %s", cases[i].name, ihi_status_name(st));
        assert_null(h);
        if (ca.live_blocks != 0 || ca.live_bytes != 0)
            fail_msg("case '%s': %ld blocks (%lld bytes) left allocated", cases[i].name,
                     ca.live_blocks, ca.live_bytes);
    }
}

static void null_arguments(void **state)
{
    (void)state;
    ihi_hull *h = NULL;
    ihi_hull_def d;
    sample_hull_def(&d);
    ASSERT_STATUS(ihi_hull_create(NULL, &h), IHI_ERR_NULL);
    assert_null(h);
    ASSERT_STATUS(ihi_hull_create(&d, NULL), IHI_ERR_NULL);
    ASSERT_STATUS(ihi_hull_def_check(NULL, NULL, 0), IHI_ERR_NULL);
    ihi_hull_destroy(NULL); /* no-op */
    ihi_hull_def_init(NULL);
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_STATUS(ihi_hull_get_particulars(NULL, &p), IHI_ERR_NULL);
    ASSERT_STATUS(ihi_hull_waterline_count(NULL), IHI_ERR_NULL);
    int32_t n = 0;
    ASSERT_STATUS(ihi_hull_get_waterline(NULL, NULL, 0, &n), IHI_ERR_NULL);
}

static void good_def_particulars(void **state)
{
    (void)state;
    counting_alloc ca = {0};
    ihi_hull_def d;
    sample_hull_def(&d);
    d.allocator = counting_allocator(&ca);
    char msg[256];
    ASSERT_OK(ihi_hull_def_check(&d, msg, sizeof msg));
    assert_int_equal(ca.live_blocks, 0);
    ihi_hull *h = NULL;
    ASSERT_OK(ihi_hull_create(&d, &h));
    assert_non_null(h);
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ASSERT_NEAR(p.displacement_volume, 0.6 * 100 * 20 * 7, 1e-9);
    ASSERT_NEAR(p.mass, 1025.0 * 8400.0, 1e-6);
    ASSERT_NEAR(p.cp, 0.6 / 0.95, 1e-12);
    ASSERT_NEAR(p.kzz, 25.0, 1e-12);
    ASSERT_NEAR(p.izz, p.mass * 625.0, 1e-3);
    ASSERT_NEAR(p.lwl, 100.0, 1e-12);
    ASSERT_NEAR(p.x_fwd, 50.0, 1e-9);
    ASSERT_NEAR(p.x_aft, -50.0, 1e-9);
    ASSERT_NEAR(p.parallel_midbody_length, 40.0, 1e-12);
    ASSERT_NEAR(p.stern_length, 20.0, 1e-12);
    ASSERT_NEAR(p.bow_length, 40.0, 1e-12);
    assert_int_equal(p.wetted_surface_estimated, 1);
    assert_int_equal(p.cm_estimated, 0);
    assert_true(p.wetted_surface > 2000.0 && p.wetted_surface < 4000.0);
    assert_true(p.half_entrance_angle > deg(5) && p.half_entrance_angle < deg(60));
    assert_int_equal(p.node_count, ihi_hull_waterline_count(h));
    /* wrong struct_size on the output struct */
    ihi_hull_particulars q = {.struct_size = 4};
    ASSERT_STATUS(ihi_hull_get_particulars(h, &q), IHI_ERR_STRUCT_SIZE);
    ihi_hull_destroy(h);
    assert_int_equal(ca.live_blocks, 0);
    assert_int_equal(ca.live_bytes, 0);
}

static void cb_from_volume_and_estimates(void **state)
{
    (void)state;
    ihi_hull_def d;
    sample_hull_def(&d);
    d.cb = 0.0;
    d.cm = 0.0;
    d.cwp = 0.0;
    d.displacement_volume = 9800.0;
    ihi_hull *h;
    ASSERT_OK(ihi_hull_create(&d, &h));
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ASSERT_NEAR(p.cb, 0.7, 1e-12);
    assert_int_equal(p.cm_estimated, 1);
    assert_int_equal(p.cwp_estimated, 1);
    ASSERT_NEAR(p.cm, 1.006 - 0.0056 * pow(0.7, -3.56), 1e-12);
    ASSERT_NEAR(p.cwp, (1.0 + 1.4) / 3.0, 1e-12);
    ihi_hull_destroy(h);
}

static void def_is_copied(void **state)
{
    (void)state;
    double x[] = {-50.0, 50.0}, y[] = {10.0, 10.0}, s[] = {1.2, 1.2};
    ihi_hull_def d;
    sample_hull_def(&d);
    use_offsets(&d, x, y, s, 2);
    ihi_hull *h;
    ASSERT_OK(ihi_hull_create(&d, &h));
    int32_t n0 = ihi_hull_waterline_count(h);
    y[0] = y[1] = 3.0; /* mutating the caller's table must not matter */
    x[0] = 0.0;
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ASSERT_NEAR(p.waterline_area, 2000.0, 1e-9);
    assert_int_equal(ihi_hull_waterline_count(h), n0);
    ihi_hull_destroy(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(each_bad_field),
        cmocka_unit_test(null_arguments),
        cmocka_unit_test(good_def_particulars),
        cmocka_unit_test(cb_from_volume_and_estimates),
        cmocka_unit_test(def_is_copied),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
