/* Status codes: pinned values, distinct strings and names, unknown codes. */
#include "test_util.h"

static void pinned_values(void **state)
{
    (void)state;
    /* These values are part of the ABI: they must never change. */
    assert_int_equal(IHI_OK, 0);
    assert_int_equal(IHI_ERR_NULL, -1);
    assert_int_equal(IHI_ERR_STRUCT_SIZE, -2);
    assert_int_equal(IHI_ERR_NOMEM, -3);
    assert_int_equal(IHI_ERR_NOT_FINITE, -4);
    assert_int_equal(IHI_ERR_OUT_OF_RANGE, -5);
    assert_int_equal(IHI_ERR_INCONSISTENT, -6);
    assert_int_equal(IHI_ERR_NOT_MONOTONIC, -7);
    assert_int_equal(IHI_ERR_SELF_INTERSECTING, -8);
    assert_int_equal(IHI_ERR_BUFFER_TOO_SMALL, -9);
    assert_int_equal(IHI_ERR_INVALID_KIND, -10);
    assert_int_equal(IHI_ERR_STEP_FAILED, -11);
    assert_int_equal(IHI_ERR_UNSUPPORTED, -12);
    assert_int_equal(IHI_ERR_BUSY, -13);
    assert_int_equal(IHI_ERR_NOT_FOUND, -14);
    assert_int_equal(IHI_ERR_NO_CONVERGENCE, -15);
    assert_int_equal(IHI_ERR_CALLBACK, -16);
    assert_int_equal(IHI_ERR_TOO_FEW, -17);
}

#define CODE(name, value, text) value,
static const int32_t all_codes[] = {IHI_STATUS_LIST(CODE)};
#undef CODE

static void strings_distinct(void **state)
{
    (void)state;
    size_t n = sizeof all_codes / sizeof all_codes[0];
    assert_true(n >= 18);
    for (size_t i = 0; i < n; i++) {
        const char *s = ihi_status_string(all_codes[i]);
        const char *nm = ihi_status_name(all_codes[i]);
        assert_non_null(s);
        assert_true(strlen(s) > 3);
        assert_string_not_equal(s, "unknown status");
        assert_true(strncmp(nm, "IHI_", 4) == 0);
        if (i > 0)
            assert_true(all_codes[i] < 0);
        for (size_t j = 0; j < i; j++) {
            assert_int_not_equal(all_codes[i], all_codes[j]);
            assert_string_not_equal(s, ihi_status_string(all_codes[j]));
            assert_string_not_equal(nm, ihi_status_name(all_codes[j]));
        }
    }
    assert_string_equal(ihi_status_name(IHI_ERR_NULL), "IHI_ERR_NULL");
}

static void unknown_codes(void **state)
{
    (void)state;
    assert_string_equal(ihi_status_string(12345), "unknown status");
    assert_string_equal(ihi_status_string(-999), "unknown status");
    assert_string_equal(ihi_status_name(7), "IHI_UNKNOWN");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(pinned_values),
        cmocka_unit_test(strings_distinct),
        cmocka_unit_test(unknown_codes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
