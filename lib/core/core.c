/* Allocation, messages and value checks used by every module. */
#include "core.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *ihi__realloc(const ihi_allocator *a, void *ptr, size_t old_size, size_t new_size)
{
    if (new_size == 0) {
        ihi__free(a, ptr, old_size);
        return NULL;
    }
    if (a && a->realloc_fn)
        return a->realloc_fn(ptr, old_size, new_size, a->user_data);
    return realloc(ptr, new_size);
}

void *ihi__alloc(const ihi_allocator *a, size_t size)
{
    void *p = ihi__realloc(a, NULL, 0, size ? size : 1);
    if (p)
        memset(p, 0, size ? size : 1);
    return p;
}

void ihi__free(const ihi_allocator *a, void *ptr, size_t size)
{
    if (!ptr)
        return;
    if (a && a->realloc_fn)
        (void)a->realloc_fn(ptr, size, 0, a->user_data);
    else
        free(ptr);
}

int32_t ihi__fail(char *msg, size_t cap, int32_t status, const char *fmt, ...)
{
    if (msg && cap > 0) {
        va_list ap;
        va_start(ap, fmt);
        (void)vsnprintf(msg, cap, fmt, ap);
        va_end(ap);
    }
    return status;
}

int32_t ihi__check_finite(char *msg, size_t cap, const char *what, double v)
{
    if (!isfinite(v))
        return ihi__fail(msg, cap, IHI_ERR_NOT_FINITE, "%s must be finite, got %g", what, v);
    return IHI_OK;
}

int32_t ihi__check_fields(char *msg, size_t cap, const void *def, const ihi__field *fields,
                          size_t n)
{
    for (size_t k = 0; k < n; k++) { /* a NaN anywhere is reported as such first */
        double v;
        memcpy(&v, (const char *)def + fields[k].offset, sizeof v);
        TRY(ihi__check_finite(msg, cap, fields[k].name, v));
    }
    for (size_t k = 0; k < n; k++) {
        double v;
        memcpy(&v, (const char *)def + fields[k].offset, sizeof v);
        if (v < fields[k].lo || v > fields[k].hi)
            return ihi__fail(msg, cap, IHI_ERR_OUT_OF_RANGE,
                             "%s %g is beyond any ship or ice sheet: the plausible range is "
                             "[%g, %g]",
                             fields[k].name, v, fields[k].lo, fields[k].hi);
    }
    return IHI_OK;
}

int32_t ihi__check_positive(char *msg, size_t cap, const char *what, double v)
{
    int32_t s = ihi__check_finite(msg, cap, what, v);
    if (s)
        return s;
    if (!(v > 0.0))
        return ihi__fail(msg, cap, IHI_ERR_OUT_OF_RANGE, "%s must be > 0, got %g", what, v);
    return IHI_OK;
}

int32_t ihi__check_nonneg(char *msg, size_t cap, const char *what, double v)
{
    int32_t s = ihi__check_finite(msg, cap, what, v);
    if (s)
        return s;
    if (!(v >= 0.0))
        return ihi__fail(msg, cap, IHI_ERR_OUT_OF_RANGE, "%s must be >= 0, got %g", what, v);
    return IHI_OK;
}

int32_t ihi__check_range(char *msg, size_t cap, const char *what, double v, double lo, double hi,
                         int lo_open, int hi_open)
{
    int32_t s = ihi__check_finite(msg, cap, what, v);
    if (s)
        return s;
    int bad_lo = lo_open ? !(v > lo) : !(v >= lo);
    int bad_hi = hi_open ? !(v < hi) : !(v <= hi);
    if (bad_lo || bad_hi)
        return ihi__fail(msg, cap, IHI_ERR_OUT_OF_RANGE, "%s must be in %c%g, %g%c, got %g", what,
                         lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']', v);
    return IHI_OK;
}
