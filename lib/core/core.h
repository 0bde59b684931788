/* Internal helpers shared by every module: allocation through the user's
 * hook, error messages, reference counts and value checks. Not installed. */
#ifndef IHI_CORE_H
#define IHI_CORE_H

#include <stdarg.h>
#include <stdatomic.h>
#include <float.h>
#include <stddef.h>
#include <stdint.h>

#include "ihi/common.h"

#define IHI__HIDDEN __attribute__((visibility("hidden")))
#define IHI__PI 3.14159265358979323846
/* gravity, m/s^2: 9.81, the value of the reference cases (Holtrop's worked example, l_c) */
#define IHI__G 9.81
#define IHI__MSG_CAP 256

/* Memory through the def's hook (or the C library). ihi__alloc zeroes. */
IHI__HIDDEN void *ihi__alloc(const ihi_allocator *a, size_t size);
IHI__HIDDEN void *ihi__realloc(const ihi_allocator *a, void *ptr, size_t old_size, size_t new_size);
IHI__HIDDEN void ihi__free(const ihi_allocator *a, void *ptr, size_t size);

/* Format a message into a caller buffer (NULL/0 allowed). Returns status. */
IHI__HIDDEN int32_t ihi__fail(char *msg, size_t cap, int32_t status, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Field checks: each returns IHI_OK or the error status with a message that
 * names `what`, its value and the rule. */
IHI__HIDDEN int32_t ihi__check_finite(char *msg, size_t cap, const char *what, double v);
IHI__HIDDEN int32_t ihi__check_positive(char *msg, size_t cap, const char *what, double v);
IHI__HIDDEN int32_t ihi__check_nonneg(char *msg, size_t cap, const char *what, double v);
IHI__HIDDEN int32_t ihi__check_range(char *msg, size_t cap, const char *what, double v, double lo,
                                     double hi, int lo_open, int hi_open);

/* Every double field of a def, by name and offset, with its plausible range:
 * whatever a def's kind or model makes of a field, a NaN or an infinity in
 * it is an error (IHI_ERR_NOT_FINITE naming the field), never "use the
 * default", and so is a value beyond the range (IHI_ERR_OUT_OF_RANGE), which
 * bounds the absurd (1e300 m); each def's own checks then apply its finer
 * rules. */
typedef struct ihi__field {
    const char *name;
    size_t offset;
    double lo, hi;
} ihi__field;
#define IHI__FIELD(type, member) {#member, offsetof(type, member), -DBL_MAX, DBL_MAX}
#define IHI__FIELD_IN(type, member, lo, hi) {#member, offsetof(type, member), lo, hi}
#define IHI__COUNT(a) (sizeof(a) / sizeof((a)[0]))
IHI__HIDDEN int32_t ihi__check_fields(char *msg, size_t cap, const void *def,
                                      const ihi__field *fields, size_t n);

/* Return the status of a fallible call unless it is IHI_OK. */
#define TRY(expr)            \
    do {                     \
        int32_t s_ = (expr); \
        if (s_ != IHI_OK)    \
            return s_;       \
    } while (0)

static inline double ihi__sq(double x) { return x * x; }
static inline double ihi__clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}
static inline double ihi__deg(double d) { return d * (IHI__PI / 180.0); }

/* The index of the lowest set bit of x != 0. */
static inline int ihi__ctz64(uint64_t x)
{
#if defined(__GNUC__)
    return __builtin_ctzll(x);
#else
    int k = 0;
    while (!(x & 1u))
        x >>= 1, k++;
    return k;
#endif
}

/* Whether the n values (a multiple of 4) are all finite, without a branch per value: x - x is
 * 0 for a finite x and NaN for a NaN or an infinity, and a NaN survives the sums. (Not valid
 * under -ffinite-math-only, which the build never sets.) */
static inline int ihi__all_finite4(const double *v, size_t n)
{
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
    for (size_t i = 0; i + 4 <= n; i += 4) {
        a0 += v[i] - v[i], a1 += v[i + 1] - v[i + 1];
        a2 += v[i + 2] - v[i + 2], a3 += v[i + 3] - v[i + 3];
    }
    return a0 + a1 + a2 + a3 == 0.0;
}

#endif
