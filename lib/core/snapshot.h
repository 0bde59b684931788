/* Snapshots of a handle's state in a caller's buffer (ihi_ship_save, ihi_ice_field_save):
 * a header, then a payload written and read as a byte stream.
 *
 * Header (IHI__SNAP_HEADER bytes): magic (8 bytes, which handle), format version (u32), a byte
 * order mark (u32 0x01020304 as written), payload size (u64), FNV-1a 64 checksum of the payload,
 * a fingerprint of what the handle was created from (u64: a restore needs the same), the
 * library's version number (u32, information only), and 4 reserved bytes (0). Values are in
 * the writer's byte order and IEEE-754 layout: a buffer is portable between processes and
 * machines of one byte order, never silently across them (the mark says so). */
#ifndef IHI_SNAPSHOT_H
#define IHI_SNAPSHOT_H

#include <string.h>

#include "core.h"

#define IHI__SNAP_HEADER 48
#define IHI__SNAP_FORMAT 1u

/* A writer into buf[0..cap); with buf NULL it only counts. Writes past cap are counted, not
 * made. */
typedef struct ihi__wbuf {
    unsigned char *buf;
    size_t cap, n;
} ihi__wbuf;

static inline void ihi__put(ihi__wbuf *w, const void *p, size_t k)
{
    if (w->buf && w->n + k <= w->cap)
        memcpy(w->buf + w->n, p, k);
    w->n += k;
}
static inline void ihi__put_u32(ihi__wbuf *w, uint32_t v) { ihi__put(w, &v, sizeof v); }
static inline void ihi__put_i32(ihi__wbuf *w, int32_t v) { ihi__put(w, &v, sizeof v); }
static inline void ihi__put_f64(ihi__wbuf *w, double v) { ihi__put(w, &v, sizeof v); }

/* A reader of buf[0..n); a read past the end fails (and every later one). */
typedef struct ihi__rbuf {
    const unsigned char *buf;
    size_t n, at;
    int bad;
} ihi__rbuf;

static inline int ihi__get(ihi__rbuf *r, void *p, size_t k)
{
    if (r->bad || k > r->n - r->at) {
        r->bad = 1;
        memset(p, 0, k);
        return 0;
    }
    memcpy(p, r->buf + r->at, k);
    r->at += k;
    return 1;
}
static inline uint32_t ihi__get_u32(ihi__rbuf *r)
{
    uint32_t v;
    ihi__get(r, &v, sizeof v);
    return v;
}
static inline int32_t ihi__get_i32(ihi__rbuf *r)
{
    int32_t v;
    ihi__get(r, &v, sizeof v);
    return v;
}
static inline double ihi__get_f64(ihi__rbuf *r)
{
    double v;
    ihi__get(r, &v, sizeof v);
    return v;
}

/* FNV-1a, 64 bits, continued from h (start with IHI__FNV_START). */
#define IHI__FNV_START 1469598103934665603ULL
static inline uint64_t ihi__fnv1a(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ULL;
    return h;
}

/* Save a handle's state: write(handle, w) writes the payload (called twice: to count, then to
 * write). buf NULL: *size the bytes needed; IHI_ERR_BUFFER_TOO_SMALL when cap is short (what
 * names the handle in the message). */
typedef void (*ihi__snap_writer)(const void *handle, ihi__wbuf *w);
IHI__HIDDEN int32_t ihi__snap_save(const void *handle, ihi__snap_writer write, void *buf,
                                   size_t cap, size_t *size, const char magic[8],
                                   uint64_t fingerprint, const char *what);

/* Frame a payload already written at buf + IHI__SNAP_HEADER (payload bytes): the header. */
IHI__HIDDEN void ihi__snap_frame(unsigned char *buf, const char magic[8], size_t payload,
                                 uint64_t fingerprint);
/* Check a buffer's header against magic and fingerprint and its checksum; on success *r reads
 * the payload. IHI_OK, or IHI_ERR_NULL / IHI_ERR_INCONSISTENT with a message that says what is
 * wrong (not a snapshot of this kind, another format or byte order, truncated, corrupt, or
 * made from a handle created otherwise: what names it). */
IHI__HIDDEN int32_t ihi__snap_open(const void *buf, size_t size, const char magic[8],
                                   uint64_t fingerprint, const char *what, ihi__rbuf *r);

#endif
