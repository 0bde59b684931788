/* Waterline geometry (THEORY 8.1): a closed polygon of panels built from an
 * offsets table or a parametric icebreaker bow, resampled at a given panel
 * length, with outward normals and a hull slope angle on every panel. */
#include <math.h>
#include <string.h>

#include "hull_internal.h"

/* A growable list of polygon vertices with their slope angle. The three
 * arrays grow one after another, so each keeps its own capacity: when a later
 * one fails to grow, the earlier ones are freed with their true size. s grows
 * last, so cs is the capacity all three have reached. */
typedef struct vlist {
    double *x, *y, *s;
    int32_t n;
    int32_t cx, cy, cs; /* each array's own capacity */
    const ihi_allocator *a;
    int failed;
    int too_many; /* the pieces would give more than IHI__MAX_NODES vertices: none added */
} vlist;

static int vl_grow(const ihi_allocator *a, double **p, int32_t *cap, int32_t nc)
{
    if (*cap >= nc)
        return 1;
    double *q = ihi__realloc(a, *p, (size_t)*cap * sizeof(double), (size_t)nc * sizeof(double));
    if (!q)
        return 0;
    *p = q;
    *cap = nc;
    return 1;
}

static void vl_push(vlist *v, double x, double y, double s)
{
    if (v->failed)
        return;
    if (v->n == v->cs) {
        int32_t nc = v->cs ? 2 * v->cs : 256;
        if (!vl_grow(v->a, &v->x, &v->cx, nc) || !vl_grow(v->a, &v->y, &v->cy, nc) ||
            !vl_grow(v->a, &v->s, &v->cs, nc)) {
            v->failed = 1;
            return;
        }
    }
    v->x[v->n] = x;
    v->y[v->n] = y;
    v->s[v->n] = s;
    v->n++;
}

static void vl_free(vlist *v)
{
    ihi__free(v->a, v->x, (size_t)v->cx * sizeof(double));
    ihi__free(v->a, v->y, (size_t)v->cy * sizeof(double));
    ihi__free(v->a, v->s, (size_t)v->cs * sizeof(double));
    memset(v, 0, sizeof *v);
}

/* Append one "piece" of the starboard half given densely by (x, y, s)[0..m),
 * resampled at equal arc length into ceil(len/ds) edges. The piece's first
 * point is assumed already in the list (it is the previous piece's last). */
static void add_piece(vlist *out, const double *x, const double *y, const double *s, int32_t m,
                      double ds)
{
    double len = 0.0;
    for (int32_t i = 1; i < m; i++)
        len += hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
    if (len <= 0.0 || out->too_many)
        return;
    /* counted in double before any int or allocation: a tiny ds gives too many, said once */
    double kd = ceil(len / ds - 1e-9);
    if (!(kd + out->n <= IHI__MAX_NODES)) {
        out->too_many = 1;
        return;
    }
    int32_t k = (int32_t)kd;
    if (k < 1)
        k = 1;
    double step = len / k, acc = 0.0;
    int32_t j = 1;
    for (int32_t e = 1; e <= k; e++) {
        double target = e * step;
        if (e == k) {
            vl_push(out, x[m - 1], y[m - 1], s[m - 1]);
            break;
        }
        for (;;) {
            double seg = hypot(x[j] - x[j - 1], y[j] - y[j - 1]);
            if (acc + seg >= target || j == m - 1) {
                double f = seg > 0.0 ? (target - acc) / seg : 0.0;
                f = ihi__clampd(f, 0.0, 1.0);
                vl_push(out, x[j - 1] + f * (x[j] - x[j - 1]), y[j - 1] + f * (y[j] - y[j - 1]),
                        s[j - 1] + f * (s[j] - s[j - 1]));
                break;
            }
            acc += seg;
            j++;
        }
    }
}

/* Bow/stern plan-shape family f(t), f(0) = 1, f'(0) = 0, f(1) = 0,
 * f'(1) = -k: a cubic for k <= 2 and the power law 1 - t^k for k >= 2 (they
 * coincide at k = 2). Monotone for every k > 0. */
static double shape_f(double t, double k)
{
    if (k <= 2.0)
        return 1.0 + (k - 3.0) * t * t + (2.0 - k) * t * t * t;
    return 1.0 - pow(t, k);
}
static double shape_df(double t, double k)
{
    if (k <= 2.0)
        return 2.0 * (k - 3.0) * t + 3.0 * (2.0 - k) * t * t;
    return -k * pow(t, k - 1.0);
}

#define DENSE 512

static int32_t build_parametric(const ihi_hull_def *def, double lwl, double ds, vlist *half,
                                char *msg, size_t cap)
{
    const ihi_bow_def *b = &def->bow;
    double hb = 0.5 * def->beam;
    double x_fwd = 0.5 * def->lpp, x_aft = x_fwd - lwl;
    double pm = b->parallel_midbody_length > 0.0 ? b->parallel_midbody_length : 0.35 * lwl;
    double ls = b->stern_length > 0.0 ? b->stern_length : 0.20 * lwl;
    double lb = lwl - pm - ls;
    if (!(lb > 0.01 * lwl))
        return ihi__fail(msg, cap, IHI_ERR_INCONSISTENT,
                         "bow: parallel_midbody_length (%g) + stern_length (%g) must leave a bow "
                         "of at least 1%% of lwl (%g)",
                         pm, ls, lwl);
    double x_pf = x_fwd - lb, x_pa = x_aft + ls;
    double yt = b->transom_breadth_ratio * hb;
    double side = b->side_slope, tphi = tan(b->stem_angle);
    double kb = 2.0 * lb * tan(b->entrance_angle) / def->beam;
    double ks = ls * tan(b->stern_angle) / (hb - yt); /* >= 0; 0 is the smoothstep */
    double X[DENSE], Y[DENSE], S[DENSE];

    /* an icebreaking stern: its slope at the transom, and along the stern run Lindqvist's normal
     * angle of it (as on the bow); 0: the side slope */
    const double sslope = b->stern_slope > 0.0 ? fmin(b->stern_slope, side) : side;
    const double tstern = tan(sslope);
    /* transom: (x_aft, 0) -> (x_aft, yt) */
    vl_push(half, x_aft, 0.0, sslope);
    if (yt > 0.0) {
        X[0] = x_aft, Y[0] = 0.0, S[0] = sslope;
        X[1] = x_aft, Y[1] = yt, S[1] = sslope;
        add_piece(half, X, Y, S, 2, ds);
    }
    /* stern run: y = yt + (hb - yt) f(1 - t), t from 0 at transom to 1 at midbody */
    for (int i = 0; i < DENSE; i++) {
        double t = (double)i / (DENSE - 1);
        X[i] = x_aft + t * ls;
        Y[i] = yt + (hb - yt) * shape_f(1.0 - t, ks);
        if (b->stern_slope > 0.0) {
            double alpha = atan(fabs((hb - yt) * shape_df(1.0 - t, ks)) / ls);
            double sa = sin(alpha);
            double psi = sa > 0.0 ? atan(tstern / sa) : 0.5 * IHI__PI;
            S[i] = psi < side ? psi : side;
        } else {
            S[i] = side;
        }
    }
    add_piece(half, X, Y, S, DENSE, ds);
    /* parallel midbody */
    if (pm > 0.0) {
        X[0] = x_pa, Y[0] = hb, S[0] = side;
        X[1] = x_pf, Y[1] = hb, S[1] = side;
        add_piece(half, X, Y, S, 2, ds);
    }
    /* bow: y = hb f(t), slope = Lindqvist normal angle atan(tan(stem)/sin(alpha)), capped at the
     * side slope, alpha the local waterline angle */
    for (int i = 0; i < DENSE; i++) {
        double t = (double)i / (DENSE - 1);
        X[i] = x_pf + t * lb;
        Y[i] = hb * shape_f(t, kb);
        double alpha = atan(fabs(hb * shape_df(t, kb)) / lb);
        double sa = sin(alpha);
        double psi = sa > 0.0 ? atan(tphi / sa) : 0.5 * IHI__PI;
        S[i] = psi < side ? psi : side;
    }
    /* the stem panel carries the stem's own normal slope */
    add_piece(half, X, Y, S, DENSE, ds);
    return IHI_OK;
}

static int32_t build_offsets(const ihi_hull_def *def, double ds, vlist *half)
{
    const ihi_offsets_table *o = &def->offsets;
    int32_t m = o->count;
    double X[2], Y[2], S[2];
    vl_push(half, o->x[0], 0.0, o->slope[0]);
    if (o->half_breadth[0] > 0.0) {
        X[0] = o->x[0], Y[0] = 0.0, S[0] = o->slope[0];
        X[1] = o->x[0], Y[1] = o->half_breadth[0], S[1] = o->slope[0];
        add_piece(half, X, Y, S, 2, ds);
    }
    for (int32_t i = 1; i < m; i++) {
        X[0] = o->x[i - 1], Y[0] = o->half_breadth[i - 1], S[0] = o->slope[i - 1];
        X[1] = o->x[i], Y[1] = o->half_breadth[i], S[1] = o->slope[i];
        add_piece(half, X, Y, S, 2, ds);
    }
    if (o->half_breadth[m - 1] > 0.0) {
        X[0] = o->x[m - 1], Y[0] = o->half_breadth[m - 1], S[0] = o->slope[m - 1];
        X[1] = o->x[m - 1], Y[1] = 0.0, S[1] = o->slope[m - 1];
        add_piece(half, X, Y, S, 2, ds);
    }
    return IHI_OK;
}

/* Proper intersection of segments p1p2 and p3p4 (touching at shared ends of
 * neighbours is excluded by the caller). */
static int seg_cross(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                     double y4)
{
    double d1 = (x4 - x3) * (y1 - y3) - (y4 - y3) * (x1 - x3);
    double d2 = (x4 - x3) * (y2 - y3) - (y4 - y3) * (x2 - x3);
    double d3 = (x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1);
    double d4 = (x2 - x1) * (y4 - y1) - (y2 - y1) * (x4 - x1);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return 1;
    /* collinear overlap or a vertex lying on the other segment */
    if (d1 == 0 && fmin(x3, x4) <= x1 && x1 <= fmax(x3, x4) && fmin(y3, y4) <= y1 &&
        y1 <= fmax(y3, y4))
        return 1;
    if (d3 == 0 && fmin(x1, x2) <= x3 && x3 <= fmax(x1, x2) && fmin(y1, y2) <= y3 &&
        y3 <= fmax(y1, y2))
        return 1;
    return 0;
}

/* Check the station polygon of an offsets table (mirrored) for crossings. */
static int32_t check_simple(const double *x, const double *y, int32_t n, char *msg, size_t cap)
{
    for (int32_t i = 0; i < n; i++) {
        int32_t i2 = (i + 1) % n;
        for (int32_t j = i + 2; j < n; j++) {
            int32_t j2 = (j + 1) % n;
            if (j2 == i)
                continue;
            if (seg_cross(x[i], y[i], x[i2], y[i2], x[j], y[j], x[j2], y[j2]))
                return ihi__fail(msg, cap, IHI_ERR_SELF_INTERSECTING,
                                 "waterline: edge %d (%g, %g)-(%g, %g) crosses edge %d (%g, %g)-(%g, "
                                 "%g)",
                                 (int)i, x[i], y[i], x[i2], y[i2], (int)j, x[j], y[j], x[j2], y[j2]);
        }
    }
    return IHI_OK;
}

int32_t ihi__waterline_build(const ihi_hull_def *def, double lwl, double ds,
                             const ihi_allocator *a, ihi_waterline_node **nodes, int32_t *count,
                             ihi__wl_info *info, char *msg, size_t cap)
{
    int32_t st = IHI_OK;
    vlist half = {.a = a}, poly = {.a = a};
    *nodes = NULL;
    *count = 0;
    memset(info, 0, sizeof *info);

    if (def->waterline_kind == IHI_WATERLINE_OFFSETS) {
        const ihi_offsets_table *o = &def->offsets;
        /* general crossing check on the mirrored station polygon */
        int32_t m = o->count, cap2 = 2 * m, n = 0;
        double *px = ihi__alloc(a, (size_t)cap2 * sizeof(double));
        double *py = ihi__alloc(a, (size_t)cap2 * sizeof(double));
        if (!px || !py) {
            ihi__free(a, px, (size_t)cap2 * sizeof(double));
            ihi__free(a, py, (size_t)cap2 * sizeof(double));
            return ihi__fail(msg, cap, IHI_ERR_NOMEM, "waterline: out of memory");
        }
        for (int32_t i = 0; i < m; i++)
            px[n] = o->x[i], py[n++] = o->half_breadth[i];
        for (int32_t i = m - 1; i >= 0; i--)
            if (o->half_breadth[i] > 0.0) /* a zero end is already in the list */
                px[n] = o->x[i], py[n++] = -o->half_breadth[i];
        st = check_simple(px, py, n, msg, cap);
        ihi__free(a, px, (size_t)cap2 * sizeof(double));
        ihi__free(a, py, (size_t)cap2 * sizeof(double));
        if (st)
            return st;
        st = build_offsets(def, ds, &half);
    } else {
        st = build_parametric(def, lwl, ds, &half, msg, cap);
    }
    if (st)
        goto done;
    if (half.too_many) {
        st = ihi__fail(msg, cap, IHI_ERR_OUT_OF_RANGE,
                       "node_spacing %g m gives more than the limit of %d panels (the waterline "
                       "is resampled at node_spacing): use a spacing of at least %g m",
                       ds, IHI__MAX_NODES, 2.0 * lwl / IHI__MAX_NODES);
        goto done;
    }
    if (half.failed) {
        st = ihi__fail(msg, cap, IHI_ERR_NOMEM, "waterline: out of memory");
        goto done;
    }
    /* mirror: starboard half from (x_aft, 0) to (x_fwd, 0), then port back */
    for (int32_t i = 0; i < half.n; i++)
        vl_push(&poly, half.x[i], half.y[i], half.s[i]);
    for (int32_t i = half.n - 2; i >= 1; i--)
        vl_push(&poly, half.x[i], -half.y[i], half.s[i]);
    if (poly.failed) {
        st = ihi__fail(msg, cap, IHI_ERR_NOMEM, "waterline: out of memory");
        goto done;
    }
    int32_t n = poly.n;
    if (n > IHI__MAX_NODES) {
        st = ihi__fail(msg, cap, IHI_ERR_OUT_OF_RANGE,
                       "node_spacing %g m gives %d panels, more than the limit %d", ds, (int)n,
                       IHI__MAX_NODES);
        goto done;
    }
    if (n < 3) {
        st = ihi__fail(msg, cap, IHI_ERR_TOO_FEW, "waterline: only %d vertices", (int)n);
        goto done;
    }
    ihi_waterline_node *w = ihi__alloc(a, (size_t)n * sizeof *w);
    if (!w) {
        st = ihi__fail(msg, cap, IHI_ERR_NOMEM, "waterline: out of memory");
        goto done;
    }
    double area2 = 0.0;
    info->x_fwd = -INFINITY;
    info->x_aft = INFINITY;
    for (int32_t i = 0; i < n; i++) {
        int32_t j = (i + 1) % n;
        double dx = poly.x[j] - poly.x[i], dy = poly.y[j] - poly.y[i], len = hypot(dx, dy);
        w[i].x = 0.5 * (poly.x[i] + poly.x[j]);
        w[i].y = 0.5 * (poly.y[i] + poly.y[j]);
        w[i].tx = dx / len;
        w[i].ty = dy / len;
        w[i].nx = -w[i].ty; /* outward: the polygon runs clockwise in (x, y) */
        w[i].ny = w[i].tx;
        w[i].length = len;
        w[i].slope = 0.5 * (poly.s[i] + poly.s[j]);
        area2 += poly.x[i] * poly.y[j] - poly.x[j] * poly.y[i];
        info->x_fwd = fmax(info->x_fwd, poly.x[i]);
        info->x_aft = fmin(info->x_aft, poly.x[i]);
        info->max_half_breadth = fmax(info->max_half_breadth, fabs(poly.y[i]));
    }
    info->area = -0.5 * area2;
    /* parallel midbody: where the starboard half-breadth is within 0.1 % of its maximum */
    double thr = (1.0 - 1e-3) * info->max_half_breadth;
    info->pm_fwd = -INFINITY;
    info->pm_aft = INFINITY;
    for (int32_t i = 0; i + 1 < half.n; i++) {
        double x0 = half.x[i], x1 = half.x[i + 1], y0 = half.y[i], y1 = half.y[i + 1];
        if (y0 >= thr) {
            info->pm_aft = fmin(info->pm_aft, x0);
            info->pm_fwd = fmax(info->pm_fwd, x0);
        }
        if ((y0 >= thr) != (y1 >= thr) && y1 != y0) {
            double xc = x0 + (thr - y0) / (y1 - y0) * (x1 - x0);
            info->pm_aft = fmin(info->pm_aft, xc);
            info->pm_fwd = fmax(info->pm_fwd, xc);
        }
    }
    if (half.y[half.n - 1] >= thr) {
        info->pm_aft = fmin(info->pm_aft, half.x[half.n - 1]);
        info->pm_fwd = fmax(info->pm_fwd, half.x[half.n - 1]);
    }
    /* stem slope: the panel touching the foremost starboard vertex */
    info->stem_slope = half.s[half.n - 1];
    *nodes = w;
    *count = n;
done:
    vl_free(&half);
    vl_free(&poly);
    return st;
}
