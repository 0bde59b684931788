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
/* e^(-pi/4): the largest bending moment in a floating strip under an edge load P is
 * e^(-pi/4) l_c P (Hetenyi 1946) */
#define IHI__HETENYI_K 0.45593812776599624
/* gravity, m/s^2: 9.81, the value of the reference cases (Holtrop's worked example, l_c) */
#define IHI__G 9.81
#define IHI__MSG_CAP 512

/* Memory through the def's hook (or the C library). ihi__alloc zeroes. A hook's blocks must be
 * aligned to IHI__ALLOC_ALIGN bytes (doubles and 64-bit integers are stored in them); one that
 * is not is handed back and counts as an allocation failure. */
#define IHI__ALLOC_ALIGN 8
IHI__HIDDEN void *ihi__alloc(const ihi_allocator *a, size_t size);
IHI__HIDDEN void *ihi__realloc(const ihi_allocator *a, void *ptr, size_t old_size, size_t new_size);
IHI__HIDDEN void ihi__free(const ihi_allocator *a, void *ptr, size_t size);

/* Format a message into a caller buffer (NULL/0 allowed), and into the calling thread's
 * message (ihi_last_error). Returns status. */
IHI__HIDDEN int32_t ihi__fail(char *msg, size_t cap, int32_t status, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* The calling thread's message of its last public call. Every public function that returns
 * a status brackets its work with ihi__begin() and ihi__end(): a success clears the message
 * (and the handle's), an error leaves one that names the function (the function's own
 * message, or the status's description when it wrote none) and copies it to the handle's
 * buffer `herr` (NULL: none, or the handle is another thread's). */
IHI__HIDDEN void ihi__begin(void);
IHI__HIDDEN int32_t ihi__end(const char *fn, char *herr, int32_t status);
IHI__HIDDEN const char *ihi__thread_msg(void);

/* Handles that user callbacks and other threads can reach (ships, ice fields): a reference
 * count (the user's reference, and one for each call that runs on the handle, so that a
 * destroy from inside a callback or from another thread takes effect when the last call
 * returns) and a use word (0 free, n > 0 readers, -1 one writer), both atomic: a call that
 * finds the handle in use returns IHI_ERR_BUSY and touches nothing. */
typedef struct ihi__handle {
    atomic_int refs;
    atomic_int use;
} ihi__handle;
static inline void ihi__handle_init(ihi__handle *h)
{
    atomic_init(&h->refs, 1);
    atomic_init(&h->use, 0);
}
/* 1 when acquired (a writer alone, or one of the readers), 0 when in use */
IHI__HIDDEN int ihi__acquire(ihi__handle *h, int writer);
IHI__HIDDEN void ihi__release(ihi__handle *h, int writer);
/* A writer's hold becomes a reader's (its callback may read the handle) and back; the way back
 * waits for readers another thread took meanwhile to leave. */
IHI__HIDDEN void ihi__downgrade(ihi__handle *h);
IHI__HIDDEN void ihi__upgrade(ihi__handle *h);
static inline void ihi__retain(ihi__handle *h)
{
    atomic_fetch_add_explicit(&h->refs, 1, memory_order_relaxed);
}
/* drop a reference: 1 when it was the last (the caller frees the handle) */
static inline int ihi__unref(ihi__handle *h)
{
    return atomic_fetch_sub_explicit(&h->refs, 1, memory_order_acq_rel) == 1;
}
/* The handle's message buffer for a call that holds it, or NULL when other readers hold it
 * too (they would write it at the same time: their message is the thread's alone). */
static inline char *ihi__own_msg(ihi__handle *h, char *msg)
{
    /* (acquire: a reader that left before this load released the writes it made) */
    int v = atomic_load_explicit(&h->use, memory_order_acquire);
    return v == -1 || v == 1 ? msg : NULL;
}
/* whether only the running calls hold the handle (the user destroyed it meanwhile) */
static inline int ihi__orphaned(ihi__handle *h, int held)
{
    return atomic_load_explicit(&h->refs, memory_order_acquire) <= held;
}

/* Field checks: each returns IHI_OK or the error status with a message that
 * names `what`, its value and the rule. */
IHI__HIDDEN int32_t ihi__check_finite(char *msg, size_t cap, const char *what, double v);
/* A caller's output struct: not NULL, and its struct_size (its first member) that of `type`.
 * IHI_OK, or IHI_ERR_NULL / IHI_ERR_STRUCT_SIZE with a message. */
IHI__HIDDEN int32_t ihi__check_out(const void *out, uint32_t struct_size, size_t want,
                                   const char *type);
#define IHI__CHECK_OUT(out, type)                                                             \
    ihi__check_out((out), (out) ? (out)->struct_size : 0u, sizeof(type), #type)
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
