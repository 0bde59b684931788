/* Allocation, messages and value checks used by every module. */
#include "core.h"

#include <math.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *ihi__realloc(const ihi_allocator *a, void *ptr, size_t old_size, size_t new_size)
{
    if (new_size == 0) {
        ihi__free(a, ptr, old_size);
        return NULL;
    }
    if (!(a && a->realloc_fn))
        return realloc(ptr, new_size);
    /* through the hook, a resize is a new block, a copy and a free: a failure, or a block the
     * library cannot store doubles in (handed back at once), leaves ptr as it was */
    void *p = a->realloc_fn(NULL, 0, new_size, a->user_data);
    if (p && (uintptr_t)p % IHI__ALLOC_ALIGN != 0) {
        (void)a->realloc_fn(p, new_size, 0, a->user_data);
        (void)ihi__fail(NULL, 0, IHI_ERR_NOMEM,
                        "the allocator hook returned a block at %p, not aligned to %d bytes",
                        p, IHI__ALLOC_ALIGN);
        return NULL;
    }
    if (p && ptr) {
        memcpy(p, ptr, old_size < new_size ? old_size : new_size);
        (void)a->realloc_fn(ptr, old_size, 0, a->user_data);
    }
    return p;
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

/* The calling thread's message (the one piece of library state outside the handles). */
static _Thread_local char tls_msg[IHI__MSG_CAP];

const char *ihi__thread_msg(void) { return tls_msg; }

const char *ihi_last_error(void) { return tls_msg; }

void ihi__begin(void) { tls_msg[0] = '\0'; }

int32_t ihi__end(const char *fn, char *herr, int32_t status)
{
    if (status >= 0) {
        tls_msg[0] = '\0';
        if (herr)
            herr[0] = '\0';
        return status;
    }
    size_t n = strlen(fn);
    if (!(strncmp(tls_msg, fn, n) == 0 && tls_msg[n] == ':')) {
        /* "fn: message", cut to the buffer (a nested public call of the same name already
         * named it) */
        char tmp[IHI__MSG_CAP];
        const char *why = tls_msg[0] ? tls_msg : ihi_status_string(status);
        size_t k = n < IHI__MSG_CAP - 3 ? n : IHI__MSG_CAP - 3;
        memcpy(tmp, fn, k);
        tmp[k] = ':', tmp[k + 1] = ' ';
        size_t room = IHI__MSG_CAP - k - 3, w = strlen(why);
        if (w > room)
            w = room;
        memcpy(tmp + k + 2, why, w);
        tmp[k + 2 + w] = '\0';
        memcpy(tls_msg, tmp, sizeof tls_msg);
    }
    if (herr)
        memcpy(herr, tls_msg, IHI__MSG_CAP);
    return status;
}

int32_t ihi__fail(char *msg, size_t cap, int32_t status, const char *fmt, ...)
{
    char tmp[IHI__MSG_CAP];
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    memcpy(tls_msg, tmp, sizeof tls_msg);
    if (msg && cap > 0)
        (void)snprintf(msg, cap, "%s", tmp);
    return status;
}

int ihi__acquire(ihi__handle *h, int writer)
{
    int v = 0;
    if (writer)
        return atomic_compare_exchange_strong_explicit(&h->use, &v, -1, memory_order_acquire,
                                                       memory_order_relaxed);
    v = atomic_load_explicit(&h->use, memory_order_relaxed);
    while (v >= 0)
        if (atomic_compare_exchange_weak_explicit(&h->use, &v, v + 1, memory_order_acquire,
                                                  memory_order_relaxed))
            return 1;
    return 0;
}

void ihi__downgrade(ihi__handle *h) { atomic_store_explicit(&h->use, 1, memory_order_release); }

void ihi__upgrade(ihi__handle *h)
{
    int one = 1;
    while (!atomic_compare_exchange_weak_explicit(&h->use, &one, -1, memory_order_acquire,
                                                  memory_order_relaxed)) {
        one = 1;
        sched_yield();
    }
}

void ihi__release(ihi__handle *h, int writer)
{
    if (writer)
        atomic_store_explicit(&h->use, 0, memory_order_release);
    else
        atomic_fetch_sub_explicit(&h->use, 1, memory_order_release);
}

int32_t ihi__check_finite(char *msg, size_t cap, const char *what, double v)
{
    if (!isfinite(v))
        return ihi__fail(msg, cap, IHI_ERR_NOT_FINITE, "%s must be finite, got %g", what, v);
    return IHI_OK;
}

int32_t ihi__check_out(const void *out, uint32_t struct_size, size_t want, const char *type)
{
    if (!out)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "out is NULL");
    if (struct_size != want)
        return ihi__fail(NULL, 0, IHI_ERR_STRUCT_SIZE,
                         "out->struct_size is %u, expected sizeof(%s) = %u",
                         (unsigned)struct_size, type, (unsigned)want);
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
