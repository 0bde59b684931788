/* Waterline geometry: node count against spacing, port/starboard symmetry,
 * unit outward normals, slope angles, and enclosed area against analytic
 * areas. */
#include "test_util.h"

static ihi_waterline_node *get_nodes(ihi_hull *h, int32_t *n)
{
    *n = ihi_hull_waterline_count(h);
    assert_true(*n > 0);
    ihi_waterline_node *w = calloc((size_t)*n, sizeof *w);
    int32_t got = 0;
    ASSERT_STATUS(ihi_hull_get_waterline(h, w, *n - 1, &got), IHI_ERR_BUFFER_TOO_SMALL);
    assert_int_equal(got, *n);
    ASSERT_OK(ihi_hull_get_waterline(h, w, *n, &got));
    return w;
}

static ihi_hull *make(const ihi_hull_def *d)
{
    ihi_hull *h = NULL;
    char msg[256];
    int32_t st = ihi_hull_def_check(d, msg, sizeof msg);
    if (st)
        fail_msg("def rejected: %s", msg);
    ASSERT_OK(ihi_hull_create(d, &h));
    return h;
}

/* Point in polygon (crossing number) over the panel polygon. */
static int inside(const ihi_waterline_node *w, int32_t n, double px, double py)
{
    int c = 0;
    for (int32_t i = 0; i < n; i++) {
        double ax = w[i].x - 0.5 * w[i].length * w[i].tx, ay = w[i].y - 0.5 * w[i].length * w[i].ty;
        double bx = w[i].x + 0.5 * w[i].length * w[i].tx, by = w[i].y + 0.5 * w[i].length * w[i].ty;
        if ((ay > py) != (by > py) && px < ax + (py - ay) * (bx - ax) / (by - ay))
            c = !c;
    }
    return c;
}

static void count_follows_spacing(void **state)
{
    (void)state;
    ihi_hull_def d;
    sample_hull_def(&d);
    int32_t prev = 0;
    for (double ds = 2.0; ds >= 0.124; ds *= 0.5) {
        d.node_spacing = ds;
        ihi_hull *h = make(&d);
        int32_t n;
        ihi_waterline_node *w = get_nodes(h, &n);
        double perim = 0.0;
        for (int32_t i = 0; i < n; i++) {
            if (w[i].length > ds * (1.0 + 1e-9))
                fail_msg("panel %d length %g exceeds spacing %g", (int)i, w[i].length, ds);
            perim += w[i].length;
        }
        /* perimeter / spacing panels, rounded up per piece (at most 10 pieces) */
        assert_true(n >= (int32_t)(perim / ds) && n <= (int32_t)(perim / ds) + 10);
        if (prev)
            ASSERT_NEAR((double)n / prev, 2.0, 0.06);
        prev = n;
        free(w);
        ihi_hull_destroy(h);
    }
}

static void mirror_symmetric(void **state)
{
    (void)state;
    ihi_hull_def d;
    sample_hull_def(&d);
    d.bow.side_slope = deg(80.0);
    ihi_hull *h = make(&d);
    int32_t n;
    ihi_waterline_node *w = get_nodes(h, &n);
    for (int32_t i = 0; i < n; i++) {
        int found = 0;
        for (int32_t j = 0; j < n && !found; j++) {
            if (fabs(w[j].x - w[i].x) < 1e-9 && fabs(w[j].y + w[i].y) < 1e-9) {
                found = 1;
                ASSERT_NEAR(w[j].nx, w[i].nx, 1e-12);
                ASSERT_NEAR(w[j].ny, -w[i].ny, 1e-12);
                ASSERT_NEAR(w[j].slope, w[i].slope, 1e-12);
                ASSERT_NEAR(w[j].length, w[i].length, 1e-12);
            }
        }
        if (!found)
            fail_msg("panel %d at (%g, %g) has no mirror image", (int)i, w[i].x, w[i].y);
    }
    free(w);
    ihi_hull_destroy(h);
}

static void normals_unit_and_outward(void **state)
{
    (void)state;
    ihi_hull_def d;
    sample_hull_def(&d);
    d.bow.entrance_angle = deg(15.0); /* hollow bow: not convex */
    ihi_hull *h = make(&d);
    int32_t n;
    ihi_waterline_node *w = get_nodes(h, &n);
    for (int32_t i = 0; i < n; i++) {
        ASSERT_NEAR(hypot(w[i].nx, w[i].ny), 1.0, 1e-12);
        ASSERT_NEAR(hypot(w[i].tx, w[i].ty), 1.0, 1e-12);
        ASSERT_NEAR(w[i].nx * w[i].tx + w[i].ny * w[i].ty, 0.0, 1e-12);
        double e = 1e-3;
        if (inside(w, n, w[i].x + e * w[i].nx, w[i].y + e * w[i].ny))
            fail_msg("normal of panel %d at (%g, %g) points inward", (int)i, w[i].x, w[i].y);
        if (!inside(w, n, w[i].x - e * w[i].nx, w[i].y - e * w[i].ny))
            fail_msg("panel %d: point just inside is outside", (int)i);
    }
    /* starboard midbody panels face +y, the stem panels face forward */
    int mid = 0;
    for (int32_t i = 0; i < n; i++)
        if (fabs(w[i].x) < 5.0 && w[i].y > 0) {
            ASSERT_NEAR(w[i].ny, 1.0, 1e-12);
            mid++;
        }
    assert_true(mid >= 8);
    free(w);
    ihi_hull_destroy(h);
}

static double shape_area(double k) { return k <= 2.0 ? (6.0 + k) / 12.0 : k / (k + 1.0); }

static void area_parametric(void **state)
{
    (void)state;
    double entr[] = {10.0, 30.0, 45.0, 70.0};
    for (int e = 0; e < 4; e++) {
        ihi_hull_def d;
        sample_hull_def(&d);
        d.bow.entrance_angle = deg(entr[e]);
        d.node_spacing = 0.05;
        ihi_hull *h = make(&d);
        ihi_hull_particulars p = {.struct_size = sizeof p};
        ASSERT_OK(ihi_hull_get_particulars(h, &p));
        double hb = 10.0, lb = 40.0, ls = 20.0, pm = 40.0, yt = 0.6 * hb;
        double kb = 2.0 * lb * tan(deg(entr[e])) / 20.0;
        double ks = ls * tan(deg(20.0)) / (hb - yt);
        double a = 2.0 * (ls * (yt + (hb - yt) * shape_area(ks)) + pm * hb + lb * hb * shape_area(kb));
        ASSERT_REL(p.waterline_area, a, 2e-5);
        /* stem panels: Lindqvist normal angle atan(tan(stem)/sin(entrance)) */
        int32_t n;
        ihi_waterline_node *w = get_nodes(h, &n);
        double best = -1e9, slope = 0;
        for (int32_t i = 0; i < n; i++)
            if (w[i].x > best)
                best = w[i].x, slope = w[i].slope;
        double want = atan(tan(deg(25.0)) / sin(deg(entr[e])));
        ASSERT_NEAR(slope, want, 0.01);
        free(w);
        ihi_hull_destroy(h);
    }
}

/* An offsets hull's C_WP and half entrance angle come from its table, not from regressions:
 * the wedge bow of 20 m over a half breadth of 10 m has i_E = atan(10 / 20), the waterplane
 * 1800 m^2 over 100 x 20 m is C_WP 0.9; given values still win. */
static void offsets_define_the_waterplane(void **state)
{
    (void)state;
    double x[] = {-50.0, 0.0, 30.0, 50.0}, y[] = {10.0, 10.0, 10.0, 0.0};
    double s[] = {deg(90), deg(90), deg(60), deg(20)};
    ihi_hull_def d;
    sample_hull_def(&d);
    d.waterline_kind = IHI_WATERLINE_OFFSETS;
    d.offsets.x = x, d.offsets.half_breadth = y, d.offsets.slope = s, d.offsets.count = 4;
    d.cwp = 0.0, d.half_entrance_angle = 0.0;
    ihi_hull *h = make(&d);
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ASSERT_NEAR(p.cwp, 1800.0 / (100.0 * 20.0), 1e-12);
    assert_int_equal(p.cwp_estimated, 0);
    ASSERT_NEAR(p.half_entrance_angle, atan2(10.0, 20.0), 1e-12);
    assert_int_equal(p.entrance_angle_estimated, 0);
    ihi_hull_destroy(h);
    d.cwp = 0.85, d.half_entrance_angle = deg(30);
    h = make(&d);
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ASSERT_NEAR(p.cwp, 0.85, 0.0);
    ASSERT_NEAR(p.half_entrance_angle, deg(30), 0.0);
    ihi_hull_destroy(h);
    /* a parametric hull still takes the regressions */
    sample_hull_def(&d);
    d.cwp = 0.0;
    h = make(&d);
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    assert_int_equal(p.cwp_estimated, 1);
    assert_int_equal(p.entrance_angle_estimated, 1);
    ihi_hull_destroy(h);
}

static void area_and_slope_offsets(void **state)
{
    (void)state;
    /* a box with a wedge bow: area = 80*20 + 20*20/2 */
    double x[] = {-50.0, 0.0, 30.0, 50.0}, y[] = {10.0, 10.0, 10.0, 0.0};
    double s[] = {deg(90), deg(90), deg(60), deg(20)};
    ihi_hull_def d;
    sample_hull_def(&d);
    d.waterline_kind = IHI_WATERLINE_OFFSETS;
    d.offsets.x = x, d.offsets.half_breadth = y, d.offsets.slope = s, d.offsets.count = 4;
    d.node_spacing = 0.5;
    ihi_hull *h = make(&d);
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ASSERT_OK(ihi_hull_get_particulars(h, &p));
    ASSERT_NEAR(p.waterline_area, 1800.0, 1e-9);
    /* within 0.1 % of B/2: from the transom to x = 30 + 0.001 * 20 on the wedge */
    ASSERT_NEAR(p.parallel_midbody_length, 80.02, 1e-9);
    ASSERT_NEAR(p.bow_length, 19.98, 1e-9);
    ASSERT_NEAR(p.stern_length, 0.0, 1e-9);
    ASSERT_NEAR(p.stem_angle, deg(20), 1e-12);
    int32_t n;
    ihi_waterline_node *w = get_nodes(h, &n);
    for (int32_t i = 0; i < n; i++) {
        double want;
        if (w[i].x < -50.0 + 1e-9)
            want = deg(90); /* transom */
        else if (w[i].x <= 0.0)
            want = deg(90);
        else if (w[i].x <= 30.0)
            want = deg(90) + (deg(60) - deg(90)) * (w[i].x / 30.0);
        else
            want = deg(60) + (deg(20) - deg(60)) * ((w[i].x - 30.0) / 20.0);
        ASSERT_NEAR(w[i].slope, want, 1e-9);
    }
    free(w);
    ihi_hull_destroy(h);
}

static void vertical_box(void **state)
{
    (void)state;
    /* a rectangular waterline: four sides, normals exactly +-x and +-y */
    double x[] = {-50.0, 50.0}, y[] = {10.0, 10.0}, s[] = {deg(90), deg(90)};
    ihi_hull_def d;
    sample_hull_def(&d);
    d.waterline_kind = IHI_WATERLINE_OFFSETS;
    d.offsets.x = x, d.offsets.half_breadth = y, d.offsets.slope = s, d.offsets.count = 2;
    d.node_spacing = 1.0;
    ihi_hull *h = make(&d);
    int32_t n;
    ihi_waterline_node *w = get_nodes(h, &n);
    assert_int_equal(n, 2 * 100 + 2 * 20);
    double sum_nx = 0, sum_ny = 0;
    for (int32_t i = 0; i < n; i++) {
        sum_nx += w[i].nx * w[i].length;
        sum_ny += w[i].ny * w[i].length;
        if (w[i].x > 49.9)
            ASSERT_NEAR(w[i].nx, 1.0, 1e-12);
    }
    /* a closed polygon's normals integrate to zero */
    ASSERT_NEAR(sum_nx, 0.0, 1e-9);
    ASSERT_NEAR(sum_ny, 0.0, 1e-9);
    free(w);
    ihi_hull_destroy(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(count_follows_spacing),  cmocka_unit_test(mirror_symmetric),
        cmocka_unit_test(normals_unit_and_outward), cmocka_unit_test(area_parametric),
        cmocka_unit_test(area_and_slope_offsets),
        cmocka_unit_test(offsets_define_the_waterplane), cmocka_unit_test(vertical_box),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
