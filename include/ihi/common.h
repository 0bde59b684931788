/// @file common.h
/// Shared definitions of the libihi public API: export macro, status codes,
/// version query, allocator hook and the threading contract.
///
/// Threading contract: the library has no global mutable state (the one
/// piece of state outside the handles is each thread's own last message,
/// ihi_last_error()). Distinct handles are independent and may be used from
/// different threads at the same time. One ship or ice field is used by one
/// thread at a time; a call that finds it in use by another thread, or by the
/// call whose callback it is made from, returns IHI_ERR_BUSY and changes
/// nothing (the check is atomic, so misuse is reported, never a silent
/// corruption). A hull is immutable after creation and may be shared (read) by
/// ships on different threads; its reference count is atomic.
///
/// Destroying a handle from one of its own callbacks (an observer, a
/// thickness_fn, an external force hook) or while another thread runs a call on
/// it is safe: the handle is freed when the last running call returns, and a
/// manoeuvre run whose ship or field was destroyed by its observer stops with
/// IHI_ERR_CALLBACK.
///
/// Units: SI throughout (m, s, kg, N, N m, W, Pa, rad). Angles are radians.
#ifndef IHI_COMMON_H
#define IHI_COMMON_H

#ifndef IHI_CDEF
#include <stddef.h>
#include <stdint.h>
#endif

#if defined(IHI_CDEF)
#define IHI_API
#elif defined(_WIN32) && defined(IHI_SHARED_BUILD)
#define IHI_API __declspec(dllexport)
#elif defined(_WIN32) && defined(IHI_SHARED)
#define IHI_API __declspec(dllimport)
#elif defined(__GNUC__)
#define IHI_API __attribute__((visibility("default")))
#else
#define IHI_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/// The status list: name, pinned value, description. Values never change.
/// 0 is success, every error is negative.
#define IHI_STATUS_LIST(X)                                                                 \
    X(IHI_OK, 0, "success")                                                                \
    X(IHI_ERR_NULL, -1, "a required pointer argument is NULL")                             \
    X(IHI_ERR_STRUCT_SIZE, -2, "struct_size is not that of a known version of the struct") \
    X(IHI_ERR_NOMEM, -3, "memory allocation failed")                                       \
    X(IHI_ERR_NOT_FINITE, -4, "a value is NaN or infinite")                                \
    X(IHI_ERR_OUT_OF_RANGE, -5, "a value is outside its valid range")                      \
    X(IHI_ERR_INCONSISTENT, -6, "values are inconsistent with each other")                 \
    X(IHI_ERR_NOT_MONOTONIC, -7, "table abscissae are not strictly increasing")            \
    X(IHI_ERR_SELF_INTERSECTING, -8, "the waterline polygon intersects itself")            \
    X(IHI_ERR_BUFFER_TOO_SMALL, -9, "the caller's buffer is too small")                    \
    X(IHI_ERR_INVALID_KIND, -10, "an enumerated kind or id has an unknown value")          \
    X(IHI_ERR_STEP_FAILED, -11, "the step produced a non-finite state; state unchanged")   \
    X(IHI_ERR_UNSUPPORTED, -12, "the requested combination is not supported")             \
    X(IHI_ERR_BUSY, -13, "the handle is in use (a running call, its callback, another thread)") \
    X(IHI_ERR_NOT_FOUND, -14, "no item with that name or index")                           \
    X(IHI_ERR_NO_CONVERGENCE, -15, "an iterative solution did not converge")               \
    X(IHI_ERR_CALLBACK, -16, "a user callback returned an error")                          \
    X(IHI_ERR_TOO_FEW, -17, "too few points or items")

#define IHI_STATUS_ENUM_ITEM(name, value, text) name = value,
/// Status codes returned as int32_t by every fallible function.
enum { IHI_STATUS_LIST(IHI_STATUS_ENUM_ITEM) IHI_STATUS_END_MARK = -1000 };
#undef IHI_STATUS_ENUM_ITEM

/// pi, and the radians in a degree: angles in the API are in radians
/// (`20.0 * IHI_DEG` is 20 degrees), without M_PI, which C11 does not define.
#define IHI_PI 3.14159265358979323846
#define IHI_DEG (IHI_PI / 180.0)

/// An output struct ready for a call: its struct_size set and the rest zero,
/// in C and C++ alike (`ihi_forces f = IHI_OUT_INIT(ihi_forces);`; a
/// designated `{.struct_size = sizeof f}` is C++20, `{sizeof f}` warns of the
/// fields it leaves out).
#ifdef __cplusplus
#define IHI_OUT_INIT(type) (ihi_cxx::out_init<type>())
#else
#define IHI_OUT_INIT(type) {.struct_size = (uint32_t)sizeof(type)}
#endif

/// A short, static, English description of a status code. Never NULL; an
/// unknown code gives "unknown status". The string is owned by the library.
IHI_API const char *ihi_status_string(int32_t status);

/// The symbolic name of a status code ("IHI_ERR_NULL"), or "IHI_UNKNOWN".
IHI_API const char *ihi_status_name(int32_t status);

/// The message of the calling thread's last call that returned a status: ""
/// after a success; after an error, one that starts with the function's name
/// and says what was wrong (the field, its value and the rule where there is
/// one). Thread-local: each thread sees its own calls only. Valid until the
/// thread's next call into the library. Handles keep their own copy
/// (ihi_ship_last_error(), ihi_ice_field_last_error()), except after an
/// IHI_ERR_BUSY that another thread's use caused.
IHI_API const char *ihi_last_error(void);

/// The library's version as (major << 16) | (minor << 8) | patch.
IHI_API uint32_t ihi_version_number(void);

/// The library's version as "major.minor.patch". Static storage.
IHI_API const char *ihi_version_string(void);

/// Allocator hook, carried in every def. One function does everything:
/// new_size > 0 allocates or resizes (ptr may be NULL), new_size == 0 frees
/// ptr and returns NULL. old_size is the size of the block being resized or
/// freed (0 when ptr is NULL). Returning NULL for new_size > 0 is an
/// allocation failure, which the library reports as IHI_ERR_NOMEM and
/// survives. A def whose `realloc_fn` is NULL uses the C library's realloc/free.
/// Blocks must be aligned to 8 bytes at least (the library stores doubles and
/// 64-bit integers in them): a block that is not is handed back at once and
/// the allocation fails with IHI_ERR_NOMEM and a message saying so. The library
/// resizes a block as a new block, a copy and a free, so a hook is only ever
/// asked to allocate (ptr NULL) or to free (new_size 0).
typedef struct ihi_allocator {
    void *(*realloc_fn)(void *ptr, size_t old_size, size_t new_size, void *user_data);
    void *user_data;
} ihi_allocator;

#ifdef __cplusplus
}
namespace ihi_cxx {
/// (C++) a value-initialised output struct with its struct_size set: see IHI_OUT_INIT.
template <class T> inline T out_init()
{
    T t{};
    t.struct_size = static_cast<uint32_t>(sizeof(T));
    return t;
}
} // namespace ihi_cxx
#endif
#endif
