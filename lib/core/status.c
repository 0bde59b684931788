/* Status strings and names, generated from the one list in ihi/common.h. */
#include "ihi/common.h"

const char *ihi_status_string(int32_t status)
{
    switch (status) {
#define IHI_STATUS_CASE_(name, value, text) \
    case value:                             \
        return text;
        IHI_STATUS_LIST(IHI_STATUS_CASE_)
#undef IHI_STATUS_CASE_
    default:
        return "unknown status";
    }
}

const char *ihi_status_name(int32_t status)
{
    switch (status) {
#define IHI_STATUS_CASE_(name, value, text) \
    case value:                             \
        return #name;
        IHI_STATUS_LIST(IHI_STATUS_CASE_)
#undef IHI_STATUS_CASE_
    default:
        return "IHI_UNKNOWN";
    }
}
