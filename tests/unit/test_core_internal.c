/* Internal helpers of the core that the numerical hygiene rests on. */
#include <float.h>
#include <math.h>

#include "core/core.h"
#include "test_util.h"

/* The branch-free finiteness check finds a NaN or an infinity in any slot and
 * passes every finite value, the extremes included. */
static void all_finite4_finds_every_bad_slot(void **state)
{
    (void)state;
    enum { N = 52 };
    double v[N];
    const double fine[] = {0.0, -0.0, 1.0, -DBL_MAX, DBL_MAX, DBL_MIN, 4.9e-324, -3.5e17};
    for (int i = 0; i < N; i++)
        v[i] = fine[i % (int)(sizeof fine / sizeof fine[0])];
    assert_true(ihi__all_finite4(v, N));
    const double bad[] = {NAN, -NAN, INFINITY, -INFINITY};
    for (int i = 0; i < N; i++)
        for (int k = 0; k < 4; k++) {
            double keep = v[i];
            v[i] = bad[k];
            if (ihi__all_finite4(v, N))
                fail_msg("value %g in slot %d passed", bad[k], i);
            v[i] = keep;
        }
    /* two infinities of opposite sign do not cancel */
    v[3] = INFINITY, v[7] = -INFINITY;
    assert_false(ihi__all_finite4(v, N));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(all_finite4_finds_every_bad_slot),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
