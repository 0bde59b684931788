/* The header's version and the library's agree. */
#include "test_util.h"

static void header_matches_library(void **state)
{
    (void)state;
    assert_int_equal(ihi_version_number(), (uint32_t)IHI_VERSION_NUMBER);
    assert_string_equal(ihi_version_string(), IHI_VERSION_STRING);
    char buf[32];
    snprintf(buf, sizeof buf, "%d.%d.%d", IHI_VERSION_MAJOR, IHI_VERSION_MINOR, IHI_VERSION_PATCH);
    assert_string_equal(buf, ihi_version_string());
    uint32_t v = ihi_version_number();
    assert_int_equal(v >> 16, IHI_VERSION_MAJOR);
    assert_int_equal((v >> 8) & 0xff, IHI_VERSION_MINOR);
    assert_int_equal(v & 0xff, IHI_VERSION_PATCH);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(header_matches_library)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
