/* Determinism: a fixed manoeuvre gives the same bits every run, in the
 * shared and the static build, with every supported compiler. The golden
 * hash below changes only when the physics changes on purpose: then update
 * it in the same commit and say why. */
#include <stddef.h>

#include "ship_fixture.h"

/* FNV-1a over the bytes of the final state. */
static uint64_t fnv1a(const void *p, size_t n)
{
    const unsigned char *b = p;
    uint64_t h = 1469598103934665603ULL;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ULL;
    return h;
}

static ihi_state golden_run(void)
{
    ihi_hull *h = kv_hull();
    ihi_ship_def sd;
    kv_def(h, &sd);
    /* exercise the B-series and Holtrop paths as well as the MMG ones */
    sd.propeller.model = IHI_PROPELLER_BSERIES;
    sd.propeller.reynolds_correction = 1;
    sd.resistance.model = IHI_RESISTANCE_HOLTROP_1984;
    ihi_ship *s = kv_ship_from(&sd);
    ihi_run_def rd;
    ihi_run_def_init(&rd, IHI_MANOEUVRE_ZIGZAG);
    rd.dt = 0.01;
    rd.max_time = 120.0;
    ihi_run_result r = {.struct_size = sizeof r};
    ASSERT_OK(ihi_ship_run(s, &rd, &r));
    ihi_state st;
    ihi_ship_get_state(s, &st);
    ihi_ship_destroy(s);
    ihi_hull_destroy(h);
    return st;
}

#define GOLDEN 0x2171e682b4da902eULL

static void golden_trajectory(void **state)
{
    (void)state;
    ihi_state a = golden_run(), b = golden_run();
    assert_memory_equal(&a, &b, sizeof a);
    /* t .. rps: the state as it was before 0.4 added the pitch of a controllable-pitch
     * propeller (0 here, a fixed pitch), so that the hash still says the physics did not move */
    assert_true(a.pitch == 0.0);
    uint64_t hash = fnv1a(&a, offsetof(ihi_state, pitch));
    print_message("final state t %.17g x0 %.17g y0 %.17g psi %.17g u %.17g: hash 0x%016llx\n", a.t,
                  a.x0, a.y0, a.psi, a.u, (unsigned long long)hash);
    if (hash != GOLDEN)
        fail_msg("golden hash 0x%016llx, expected 0x%016llx", (unsigned long long)hash,
                 (unsigned long long)GOLDEN);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(golden_trajectory)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
