/* Library version, from the generated ihi/version.h. */
#include "ihi/common.h"
#include "ihi/version.h"

uint32_t ihi_version_number(void) { return (uint32_t)IHI_VERSION_NUMBER; }

const char *ihi_version_string(void) { return IHI_VERSION_STRING; }
