/* Status strings and names, generated from the one list in ihi/common.h. */
#include "ihi/common.h"

const char *ihi_status_string(int32_t status)
{
    switch (status) {
#define IHI__STATUS_CASE(name, value, text) \
    case value:                             \
        return text;
        IHI_STATUS_LIST(IHI__STATUS_CASE)
#undef IHI__STATUS_CASE
    default:
        return "unknown status";
    }
}

const char *ihi_status_name(int32_t status)
{
    switch (status) {
#define IHI__STATUS_CASE(name, value, text) \
    case value:                             \
        return #name;
        IHI_STATUS_LIST(IHI__STATUS_CASE)
#undef IHI__STATUS_CASE
    default:
        return "IHI_UNKNOWN";
    }
}
