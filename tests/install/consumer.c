/* Compiled against an installed libihi: the header and library versions agree. */
#include <stdio.h>

#include <ihi/ihi.h>

int main(void)
{
    unsigned v = ihi_version_number();
    printf("libihi %s (0x%06x)\n", ihi_version_string(), v);
    return v == (unsigned)IHI_VERSION_NUMBER ? 0 : 1;
}
