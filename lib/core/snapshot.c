/* Snapshot framing (snapshot.h). */
#include "snapshot.h"

#include "ihi/version.h"

#define BOM 0x01020304u

void ihi__snap_frame(unsigned char *buf, const char magic[8], size_t payload, uint64_t fingerprint)
{
    uint32_t format = IHI__SNAP_FORMAT, bom = BOM, ver = IHI_VERSION_NUMBER, zero = 0;
    uint64_t size = payload;
    uint64_t sum = ihi__fnv1a(IHI__FNV_START, buf + IHI__SNAP_HEADER, payload);
    unsigned char *p = buf;
    memcpy(p, magic, 8), p += 8;
    memcpy(p, &format, 4), p += 4;
    memcpy(p, &bom, 4), p += 4;
    memcpy(p, &size, 8), p += 8;
    memcpy(p, &sum, 8), p += 8;
    memcpy(p, &fingerprint, 8), p += 8;
    memcpy(p, &ver, 4), p += 4;
    memcpy(p, &zero, 4);
}

int32_t ihi__snap_open(const void *buf, size_t size, const char magic[8], uint64_t fingerprint,
                       const char *what, ihi__rbuf *r)
{
    if (!buf)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "buffer is NULL");
    const unsigned char *b = buf;
    if (size < IHI__SNAP_HEADER || memcmp(b, magic, 8) != 0)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the buffer (%zu bytes) is not a saved %s: its first 8 bytes are not "
                         "\"%.8s\"",
                         size, what, magic);
    uint32_t format, bom;
    uint64_t psize, sum, fp;
    memcpy(&format, b + 8, 4), memcpy(&bom, b + 12, 4);
    memcpy(&psize, b + 16, 8), memcpy(&sum, b + 24, 8), memcpy(&fp, b + 32, 8);
    if (bom != BOM)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the saved %s was written on a machine of the other byte order: "
                         "snapshots are portable only between machines of one byte order",
                         what);
    if (format != IHI__SNAP_FORMAT)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the saved %s has snapshot format %u; this library reads format %u",
                         what, (unsigned)format, (unsigned)IHI__SNAP_FORMAT);
    if (psize != size - IHI__SNAP_HEADER)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the saved %s is %zu bytes, its header says %llu: truncated or padded",
                         what, size, (unsigned long long)(psize + IHI__SNAP_HEADER));
    if (ihi__fnv1a(IHI__FNV_START, b + IHI__SNAP_HEADER, (size_t)psize) != sum)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the saved %s is corrupt: its checksum does not match", what);
    if (fp != fingerprint)
        return ihi__fail(NULL, 0, IHI_ERR_INCONSISTENT,
                         "the saved %s was made from a %s created from another def: restore "
                         "it into one created as that one was (or use its clone)",
                         what, what);
    *r = (ihi__rbuf){b + IHI__SNAP_HEADER, (size_t)psize, 0, 0};
    return IHI_OK;
}

int32_t ihi__snap_save(const void *handle, ihi__snap_writer write, void *buf, size_t cap,
                       size_t *size, const char magic[8], uint64_t fingerprint, const char *what)
{
    if (!size)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "size is NULL");
    ihi__wbuf count = {NULL, 0, 0};
    write(handle, &count);
    *size = IHI__SNAP_HEADER + count.n;
    if (!buf)
        return IHI_OK; /* the size asked for */
    if (cap < *size)
        return ihi__fail(NULL, 0, IHI_ERR_BUFFER_TOO_SMALL,
                         "the %s's state takes %zu bytes, the buffer has %zu", what, *size, cap);
    ihi__wbuf w = {(unsigned char *)buf + IHI__SNAP_HEADER, count.n, 0};
    write(handle, &w);
    ihi__snap_frame(buf, magic, count.n, fingerprint);
    return IHI_OK;
}
