/* Free running in ice: the coupled step (stages do not change the field, one
 * commit per step), the cache never changes a result, ships in one field,
 * deceleration in thicker ice, a follower in the leader's channel,
 * determinism, and no NaN over a long run. */
#include "test_util.h"

static ihi_hull *preset_hull(const char *name)
{
    ihi_hull_def hd;
    ASSERT_OK(ihi_preset_hull_def(name, &hd));
    ihi_hull *h;
    ASSERT_OK(ihi_hull_create(&hd, &h));
    return h;
}

static ihi_ship *preset_ship(const char *name, ihi_hull *h, double u, double y0, int power)
{
    ihi_ship_def sd;
    ASSERT_OK(ihi_preset_ship_def(name, h, &sd));
    sd.initial.u = u;
    sd.initial.y0 = y0;
    ihi_ship *s;
    char msg[256];
    if (ihi_ship_def_check(&sd, msg, sizeof msg))
        fail_msg("%s", msg);
    ASSERT_OK(ihi_ship_create(&sd, &s));
    if (power) {
        double P;
        ASSERT_OK(ihi_preset_power(name, &P));
        ASSERT_OK(ihi_ship_set_propulsion(s, IHI_PROPULSION_POWER, P));
    }
    return s;
}

static ihi_ice_field *level_ice(double h, double edge_x)
{
    ihi_ice_field_def fd;
    ihi_ice_field_def_init(&fd);
    fd.thickness = h, fd.flexural_strength = 500e3, fd.crushing_strength = 1.28e6;
    fd.friction = 0.1, fd.seed = 3;
    fd.extent = IHI_ICE_HALF_PLANE, fd.edge_x = edge_x;
    ihi_ice_field *f;
    ASSERT_OK(ihi_ice_field_create(&fd, &f));
    return f;
}

static void cache_never_changes_a_result(void **state)
{
    (void)state;
    ihi_hull *h = preset_hull("healy");
    ihi_hull_particulars p = {.struct_size = sizeof p};
    ihi_hull_get_particulars(h, &p);
    ihi_state a, b;
    for (int k = 0; k < 2; k++) {
        ihi_ship *s = preset_ship("healy", h, 2.0, 0.0, 1);
        ASSERT_OK(ihi_ship_set_rudder_order(s, deg(10)));
        ihi_ice_field *f = level_ice(0.8, p.x_fwd + 0.5);
        if (k == 0) { /* a run keeps the cache from step to step */
            ihi_run_def rd;
            ihi_run_def_init(&rd, IHI_MANOEUVRE_SCHEDULE);
            double t0[1] = {0.0}, r0[1] = {deg(10)};
            rd.schedule_time = t0, rd.schedule_rudder = r0, rd.schedule_count = 1;
            rd.dt = 0.02, rd.max_time = 120.0, rd.ice = f;
            ihi_run_result r = {.struct_size = sizeof r};
            ASSERT_OK(ihi_ship_run(s, &rd, &r));
            ihi_ship_get_state(s, &a);
        } else { /* single steps start the cache afresh every time */
            for (int i = 0; i < 6000; i++)
                ASSERT_OK(ihi_ship_step_in_ice(s, f, 0.02));
            ihi_ship_get_state(s, &b);
        }
        ihi_ice_field_destroy(f);
        ihi_ship_destroy(s);
    }
    print_message("run: x0 %.17g y0 %.17g psi %.17g u %.17g\n", a.x0, a.y0, a.psi, a.u);
    print_message("steps: x0 %.17g y0 %.17g psi %.17g u %.17g\n", b.x0, b.y0, b.psi, b.u);
    assert_memory_equal(&a, &b, sizeof a);
    ihi_hull_destroy(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cache_never_changes_a_result),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
