/* Channel edges for a renderer: the intact-ice boundary inside a box as ordered polylines with
 * the ice on one documented side, taken as a snapshot that any thread may read, and the boxes a
 * field's changes since a version touched, so that a frame re-extracts only those. */
#include <math.h>
#include <string.h>

#include "ice_internal.h"

struct ihi_ice_edges {
    ihi_allocator alloc;
    uint32_t version; /* the field's version the snapshot was taken at */
    int32_t npoly, npts;
    double *xy;       /* x, y of every point, polyline after polyline */
    int32_t *first;   /* npoly + 1 offsets into the points */
    int32_t *closed;  /* per polyline */
};

/* ---- the segments of the contour, collected and linked ---- */

typedef struct seg {
    double p[2], q[2];
    uint64_t ks, ke;
} seg;

typedef struct collect {
    const ihi_allocator *a;
    seg *s;
    int32_t n, cap;
    int failed;
} collect;

static void on_segment(void *ctx, const double p[2], const double q[2], uint64_t ks, uint64_t ke)
{
    collect *c = ctx;
    if (c->failed)
        return;
    if (c->n == c->cap) {
        int32_t nc = c->cap ? 2 * c->cap : 256;
        seg *ns = ihi__realloc(c->a, c->s, (size_t)c->cap * sizeof *ns, (size_t)nc * sizeof *ns);
        if (!ns) {
            c->failed = 1;
            return;
        }
        c->s = ns, c->cap = nc;
    }
    seg *g = &c->s[c->n++];
    g->p[0] = p[0], g->p[1] = p[1], g->q[0] = q[0], g->q[1] = q[1];
    g->ks = ks, g->ke = ke;
}

static inline uint32_t key_hash(uint64_t k)
{
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return (uint32_t)k;
}

static void edges_free(ihi_ice_edges *e)
{
    if (!e)
        return;
    ihi_allocator a = e->alloc;
    ihi__free(&a, e->xy, (size_t)(e->npts ? e->npts : 1) * 2 * sizeof(double));
    ihi__free(&a, e->first, (size_t)(e->npoly + 1) * sizeof(int32_t));
    ihi__free(&a, e->closed, (size_t)(e->npoly ? e->npoly : 1) * sizeof(int32_t));
    ihi__free(&a, e, sizeof *e);
}

/* Link the segments into chains: a segment's successor starts at the grid edge it ends on.
 * Chains without a predecessor (they meet the box) are open; the rest are closed loops. */
static int32_t build(const ihi_allocator *a, const seg *s, int32_t n, uint32_t version,
                     ihi_ice_edges **out)
{
    int32_t st = IHI_ERR_NOMEM;
    uint32_t hcap = 16;
    while (hcap < 2u * (uint32_t)n)
        hcap *= 2;
    int32_t *table = ihi__alloc(a, hcap * sizeof(int32_t));
    int32_t *next = ihi__alloc(a, (size_t)(n ? n : 1) * sizeof(int32_t));
    uint8_t *mark = ihi__alloc(a, (size_t)(n ? n : 1)); /* bit 1: has a predecessor, 2: used */
    ihi_ice_edges *e = ihi__alloc(a, sizeof *e);
    if (e)
        memset(e, 0, sizeof *e), e->alloc = *a, e->version = version;
    if (!table || !next || !mark || !e)
        goto done;
    memset(table, 0xff, hcap * sizeof(int32_t));
    memset(mark, 0, (size_t)(n ? n : 1));
    for (int32_t i = 0; i < n; i++) {
        uint32_t h = key_hash(s[i].ks) & (hcap - 1);
        while (table[h] >= 0)
            h = (h + 1) & (hcap - 1);
        table[h] = i;
    }
    int32_t npoly = 0, npts = 0;
    for (int32_t i = 0; i < n; i++) {
        next[i] = -1;
        for (uint32_t h = key_hash(s[i].ke) & (hcap - 1); table[h] >= 0; h = (h + 1) & (hcap - 1))
            if (s[table[h]].ks == s[i].ke) {
                next[i] = table[h];
                break;
            }
        if (next[i] >= 0)
            mark[next[i]] |= 1;
    }
    /* count, then fill: open chains first, in the order of their first segment, then loops */
    for (int pass = 0; pass < 2; pass++) {
        for (int32_t i = 0; i < n; i++)
            mark[i] &= 1;
        int32_t pl = 0, pt = 0;
        for (int loops = 0; loops < 2; loops++)
            for (int32_t i = 0; i < n; i++) {
                if ((mark[i] & 2) || (!loops && (mark[i] & 1)))
                    continue;
                if (pass)
                    e->first[pl] = pt, e->closed[pl] = loops;
                if (pass)
                    e->xy[2 * pt] = s[i].p[0], e->xy[2 * pt + 1] = s[i].p[1];
                pt++;
                int32_t k = i;
                while (k >= 0 && !(mark[k] & 2)) {
                    mark[k] |= 2;
                    int32_t nx = next[k];
                    if (!(loops && nx == i)) { /* a loop's last end is its first point */
                        if (pass)
                            e->xy[2 * pt] = s[k].q[0], e->xy[2 * pt + 1] = s[k].q[1];
                        pt++;
                    }
                    k = nx;
                }
                pl++;
            }
        if (!pass) {
            npoly = pl, npts = pt;
            e->xy = ihi__alloc(a, (size_t)(npts ? npts : 1) * 2 * sizeof(double));
            e->first = ihi__alloc(a, (size_t)(npoly + 1) * sizeof(int32_t));
            e->closed = ihi__alloc(a, (size_t)(npoly ? npoly : 1) * sizeof(int32_t));
            e->npoly = npoly, e->npts = npts;
            if (!e->xy || !e->first || !e->closed)
                goto done;
        } else {
            e->first[pl] = pt;
        }
    }
    *out = e;
    e = NULL;
    st = IHI_OK;
done:
    ihi__free(a, table, hcap * sizeof(int32_t));
    ihi__free(a, next, (size_t)(n ? n : 1) * sizeof(int32_t));
    ihi__free(a, mark, (size_t)(n ? n : 1));
    edges_free(e);
    return st == IHI_OK ? st : ihi__fail(NULL, 0, st, "out of memory for the edges");
}

static int32_t get_polylines(const ihi_ice_field *f, double x0, double y0, double x1, double y1,
                             ihi_ice_edges **out)
{
    if (!out)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "out is NULL");
    *out = NULL;
    TRY(ihi__ice_check_box(f, x0, y0, x1, y1));
    collect c = {.a = &f->alloc};
    ihi__channel_contour(&f->ch, x0, y0, x1, y1, on_segment, &c);
    int32_t st = c.failed ? ihi__fail(NULL, 0, IHI_ERR_NOMEM, "out of memory for the edges")
                          : build(&f->alloc, c.s, c.n, f->version, out);
    ihi__free(&f->alloc, c.s, (size_t)c.cap * sizeof *c.s);
    return st;
}

int32_t ihi_ice_field_get_polylines(const ihi_ice_field *f, double x_min, double y_min,
                                    double x_max, double y_max, ihi_ice_edges **out)
{
    if (out)
        *out = NULL;
    FIELD_READ_CALL(f, get_polylines(f, x_min, y_min, x_max, y_max, out));
}

void ihi_ice_edges_destroy(ihi_ice_edges *e) { edges_free(e); }

int32_t ihi_ice_edges_info(const ihi_ice_edges *e, int32_t *polylines, int32_t *points,
                           uint32_t *version)
{
    ihi__begin();
    if (!e)
        return ihi__end(__func__, NULL, ihi__fail(NULL, 0, IHI_ERR_NULL, "edges is NULL"));
    if (polylines)
        *polylines = e->npoly;
    if (points)
        *points = e->npts;
    if (version)
        *version = e->version;
    return ihi__end(__func__, NULL, IHI_OK);
}

int32_t ihi_ice_edges_polyline(const ihi_ice_edges *e, int32_t index, const double **xy,
                               int32_t *count, int32_t *closed)
{
    ihi__begin();
    if (!e || !xy || !count)
        return ihi__end(__func__, NULL,
                        ihi__fail(NULL, 0, IHI_ERR_NULL, "%s is NULL",
                                  !e ? "edges" : !xy ? "xy" : "count"));
    if (index < 0 || index >= e->npoly)
        return ihi__end(__func__, NULL,
                        ihi__fail(NULL, 0, IHI_ERR_NOT_FOUND,
                                  "polyline %d: the snapshot has %d (0 .. %d)", (int)index,
                                  (int)e->npoly, (int)e->npoly - 1));
    *xy = e->xy + 2 * e->first[index];
    *count = e->first[index + 1] - e->first[index];
    if (closed)
        *closed = e->closed[index];
    return ihi__end(__func__, NULL, IHI_OK);
}

/* ---- what changed since a version ---- */

static int32_t changes(const ihi_ice_field *f, uint32_t since, double *boxes, int32_t capacity,
                       int32_t *count, uint32_t *version)
{
    if (!count)
        return ihi__fail(NULL, 0, IHI_ERR_NULL, "count is NULL");
    if (capacity < 0)
        return ihi__fail(NULL, 0, IHI_ERR_OUT_OF_RANGE, "capacity must be >= 0, got %d",
                         (int)capacity);
    uint32_t now = f->version;
    if (version)
        *version = now;
    *count = 0;
    if (now - since > (uint32_t)IHI__COMMIT_LOG)
        return ihi__fail(NULL, 0, IHI_ERR_NOT_FOUND,
                         "version %u is more than the field's log of %d changes behind its "
                         "version %u: take the edges of the whole view again",
                         (unsigned)since, IHI__COMMIT_LOG, (unsigned)now);
    int32_t n = 0;
    for (uint32_t g = since + 1; g != now + 1; g++) {
        int32_t nb = f->log[g % IHI__COMMIT_LOG].n;
        for (int32_t k = 0; k < nb; k++, n++)
            if (boxes && n < capacity)
                memcpy(boxes + 4 * n, f->log[g % IHI__COMMIT_LOG].box[k], 4 * sizeof(double));
    }
    *count = n;
    if (n > capacity)
        return ihi__fail(NULL, 0, IHI_ERR_BUFFER_TOO_SMALL,
                         "%d boxes changed since version %u, capacity is %d", (int)n,
                         (unsigned)since, (int)capacity);
    return IHI_OK;
}

int32_t ihi_ice_field_changes(const ihi_ice_field *f, uint32_t since, double *boxes,
                              int32_t capacity, int32_t *count, uint32_t *version)
{
    FIELD_READ_CALL(f, changes(f, since, boxes, capacity, count, version));
}
