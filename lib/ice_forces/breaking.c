/* Breaking force (THEORY 8.2-8.3; Liu, Lau & Williams 2006 after Wang 2001,
 * the structure of Su, Riska & Moan 2010): per waterline panel in intact
 * ice, the crushed area on the sloped face, the crushing force, friction
 * split by the relative velocity, and per contact zone the bending capacity
 * of an ice wedge. */
#include <math.h>
#include <string.h>

#include "ice_internal.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* directions of the samples of the circle that measures the edge opening
 * angle: cos and sin of 2 pi (k + 0.5) / 24 */
static const double theta_dir[IHI__THETA_SAMPLES][2] = {
    {0.99144486137381, 0.13052619222005},   {0.92387953251129, 0.38268343236509},
    {0.79335334029124, 0.60876142900872},   {0.60876142900872, 0.79335334029124},
    {0.38268343236509, 0.92387953251129},   {0.13052619222005, 0.99144486137381},
    {-0.13052619222005, 0.99144486137381},  {-0.38268343236509, 0.92387953251129},
    {-0.60876142900872, 0.79335334029124},  {-0.79335334029124, 0.60876142900872},
    {-0.92387953251129, 0.38268343236509},  {-0.99144486137381, 0.13052619222005},
    {-0.99144486137381, -0.13052619222005}, {-0.92387953251129, -0.38268343236509},
    {-0.79335334029124, -0.60876142900872}, {-0.60876142900872, -0.79335334029124},
    {-0.38268343236509, -0.92387953251129}, {-0.13052619222005, -0.99144486137381},
    {0.13052619222005, -0.99144486137381},  {0.38268343236509, -0.92387953251129},
    {0.60876142900872, -0.79335334029124},  {0.79335334029124, -0.60876142900872},
    {0.92387953251129, -0.38268343236509},  {0.99144486137381, -0.13052619222005},
};

double ihi__char_length(double E, double h, double nu, double rho_w)
{
    return pow(E * h * h * h / (12.0 * (1.0 - nu * nu) * rho_w * IHI__G), 0.25);
}

static double grid_h(const ihi_ice_field *f, double x, double y)
{
    const ihi_ice_field_def *d = &f->def;
    double gx = (x - d->grid_x0) / d->grid_dx, gy = (y - d->grid_y0) / d->grid_dy;
    gx = ihi__clampd(gx, 0.0, d->grid_nx - 1.0);
    gy = ihi__clampd(gy, 0.0, d->grid_ny - 1.0);
    int32_t i = (int32_t)floor(gx), j = (int32_t)floor(gy);
    if (i >= d->grid_nx - 1)
        i = d->grid_nx - 2;
    if (j >= d->grid_ny - 1)
        j = d->grid_ny - 2;
    double ax = gx - i, ay = gy - j;
    const double *g = f->grid_copy;
    int32_t nx = d->grid_nx;
    return (g[j * nx + i] * (1 - ax) + g[j * nx + i + 1] * ax) * (1 - ay) +
           (g[(j + 1) * nx + i] * (1 - ax) + g[(j + 1) * nx + i + 1] * ax) * ay;
}

double ihi__ice_thickness(const ihi_ice_field *f, double x, double y)
{
    if (f->def.thickness_fn) {
        double h = f->def.thickness_fn(x, y, f->def.variation_user_data);
        if (isfinite(h) && h >= IHI__ICE_MIN_THICKNESS && h <= IHI__ICE_MAX_THICKNESS)
            return h;
        /* the caller returns IHI_ERR_CALLBACK, with this message */
        (void)ihi__fail(NULL, 0, IHI_ERR_CALLBACK,
                        "thickness_fn returned %g m at (%g, %g) m: it must be finite and in "
                        "[%g, %g] m",
                        h, x, y, IHI__ICE_MIN_THICKNESS, IHI__ICE_MAX_THICKNESS);
        return -1.0;
    }
    if (f->grid_copy)
        return grid_h(f, x, y);
    return f->def.thickness;
}

double ihi__ice_strength_factor(const ihi_ice_field *f, double x, double y)
{
    if (!f->def.strength_fn)
        return 1.0;
    double k = f->def.strength_fn(x, y, f->def.variation_user_data);
    /* the strengths it scales stay within the def's bounds */
    double kmax = fmin(IHI__ICE_MAX_FLEXURAL / f->def.flexural_strength,
                       IHI__ICE_MAX_CRUSHING / f->def.crushing_strength);
    if (isfinite(k) && k > 0.0 && k <= kmax)
        return k;
    (void)ihi__fail(NULL, 0, IHI_ERR_CALLBACK,
                    "strength_fn returned %g at (%g, %g) m: it must be finite, > 0 and at most "
                    "%g (the factor that takes flexural_strength to %g Pa or crushing_strength "
                    "to %g Pa)",
                    k, x, y, kmax, IHI__ICE_MAX_FLEXURAL, IHI__ICE_MAX_CRUSHING);
    return -1.0;
}

static void *cache_array(const ihi_allocator *a, int32_t n, size_t size, int *fail)
{
    void *p = ihi__alloc(a, (size_t)(n ? n : 1) * size);
    if (!p)
        *fail = 1;
    return p;
}

#define is_sample ihi__is_sample

/* The extremes e (min, max of n_x, n_y, arm) over m consecutive factor triples f (the cache's
 * pvn or svn): the values ihi__block_extremes finds from the nodes. */
static void factor_extremes(const double *f, int32_t m, double e[6])
{
    e[0] = e[2] = e[4] = INFINITY, e[1] = e[3] = e[5] = -INFINITY;
    for (int32_t k = 0; k < m; k++)
        for (int q = 0; q < 3; q++)
            e[2 * q] = fmin(e[2 * q], f[3 * k + q]), e[2 * q + 1] = fmax(e[2 * q + 1], f[3 * k + q]);
}

int32_t ihi__panel_cache_init(ihi__panel_cache *c, const ihi_allocator *a, const ihi_hull *h)
{
    memset(c, 0, sizeof *c);
    int32_t n = h->n_nodes, ns = 0;
    for (int32_t i = 0; i < n; i++)
        ns += is_sample(h->nodes, n, i);
    int fail = 0;
    c->n = n, c->ns = ns;
    c->nb = (n + IHI__BLOCK - 1) / IHI__BLOCK;
    c->nsb = (ns + IHI__BLOCK - 1) / IHI__BLOCK;
    const size_t D = sizeof(double);
    c->r = cache_array(a, n, D, &fail), c->k = cache_array(a, n, D, &fail);
    c->rb = cache_array(a, n, D, &fail);
    c->kb = cache_array(a, c->nb, D, &fail), c->br = cache_array(a, c->nb, D, &fail);
    c->sp = cache_array(a, ns, sizeof(int32_t), &fail);
    c->sab = cache_array(a, 2 * ns, D, &fail);
    c->rc = cache_array(a, ns, D, &fail), c->kc = cache_array(a, ns, D, &fail);
    c->ki = cache_array(a, ns, D, &fail), c->ix = cache_array(a, ns, D, &fail);
    c->iy = cache_array(a, ns, D, &fail), c->ir = cache_array(a, ns, D, &fail);
    c->qg = cache_array(a, ns, sizeof(uint32_t), &fail);
    c->pcm = cache_array(a, n, sizeof(ihi__cell_memo), &fail);
    c->kbs = cache_array(a, c->nsb, D, &fail), c->brc = cache_array(a, c->nsb, D, &fail);
    c->bbs = cache_array(a, 4 * c->nsb, D, &fail);
    c->inm = cache_array(a, c->nsb, sizeof(uint32_t), &fail);
    c->unk = cache_array(a, c->nsb, sizeof(uint32_t), &fail);
    c->flm = cache_array(a, c->nsb, sizeof(uint32_t), &fail);
    c->nin = cache_array(a, c->nsb, sizeof(int32_t), &fail);
    c->skip = cache_array(a, c->nsb, 1, &fail);
    c->sj = cache_array(a, n, sizeof(int32_t), &fail);
    c->qgb = cache_array(a, c->nsb, sizeof(uint32_t), &fail);
    c->ext = cache_array(a, 6 * c->nb, D, &fail);
    c->sext = cache_array(a, 6 * c->nsb, D, &fail);
    c->bco = cache_array(a, IHI__BUOY_COEFS * c->nsb, D, &fail);
    c->cvm = cache_array(a, c->nsb, sizeof(uint32_t), &fail);
    c->swt = cache_array(a, IHI__BUOY_WEIGHTS * ns, D, &fail);
    c->bsm = cache_array(a, c->nsb, sizeof(uint32_t), &fail);
    c->pvn = cache_array(a, 3 * n, D, &fail), c->svn = cache_array(a, 3 * ns, D, &fail);
    if (fail) {
        ihi__panel_cache_free(c, a);
        return IHI_ERR_NOMEM;
    }
    for (int32_t i = 0, j = 0; i < n; i++) {
        c->sj[i] = is_sample(h->nodes, n, i) ? j : -1;
        if (c->sj[i] >= 0) {
            ihi__ice_sample_areas(h, i, &c->sab[2 * j]);
            ihi__ice_sample_weights(h, i, &c->swt[IHI__BUOY_WEIGHTS * j]);
            c->sp[j++] = i;
        }
    }
    for (int32_t i = 0; i < n; i++) {
        const ihi_waterline_node *wi = &h->nodes[i];
        c->pvn[3 * i] = wi->nx, c->pvn[3 * i + 1] = wi->ny;
        c->pvn[3 * i + 2] = wi->x * wi->ny - wi->y * wi->nx;
    }
    for (int32_t j = 0; j < ns; j++)
        memcpy(&c->svn[3 * j], &c->pvn[3 * c->sp[j]], 3 * sizeof(double));
    for (int32_t b = 0; b < c->nsb; b++) {
        int32_t j0 = b * IHI__BLOCK, m = ns - j0 < IHI__BLOCK ? ns - j0 : IHI__BLOCK;
        factor_extremes(&c->svn[3 * j0], m, &c->sext[6 * b]);
        c->cvm[b] = 0, c->bsm[b] = UINT32_MAX; /* no sums formed yet */
    }
    for (int32_t i = 0; i < n; i++)
        c->r[i] = sqrt(h->nodes[i].x * h->nodes[i].x + h->nodes[i].y * h->nodes[i].y);
    for (int32_t b = 0; b < c->nb; b++) {
        double rmax = 0.0;
        for (int32_t i = b * IHI__BLOCK; i < n && i < (b + 1) * IHI__BLOCK; i++)
            rmax = c->r[i] > rmax ? c->r[i] : rmax;
        c->br[b] = rmax;
        for (int32_t i = b * IHI__BLOCK; i < n && i < (b + 1) * IHI__BLOCK; i++)
            c->rb[i] = rmax - c->r[i];
        /* the extremes of n_x, n_y and the normal-speed arm x n_y - y n_x over the block */
        int32_t i0 = b * IHI__BLOCK, m = n - i0 < IHI__BLOCK ? n - i0 : IHI__BLOCK;
        factor_extremes(&c->pvn[3 * i0], m, &c->ext[6 * b]);
    }
    c->dc = -1.0;
    return IHI_OK;
}

void ihi__panel_cache_bind(ihi__panel_cache *c, const ihi_ice_field *f)
{
    if (c->field != f || c->field_uid != f->uid)
        c->valid = 0;
    c->field = f, c->field_uid = f->uid;
}

void ihi__panel_cache_free(ihi__panel_cache *c, const ihi_allocator *a)
{
    const size_t D = sizeof(double);
    size_t bn = (size_t)(c->n ? c->n : 1), bb = (size_t)(c->nb ? c->nb : 1);
    size_t bs = (size_t)(c->ns ? c->ns : 1), bsb = (size_t)(c->nsb ? c->nsb : 1);
    ihi__free(a, c->r, bn * D), ihi__free(a, c->k, bn * D), ihi__free(a, c->rb, bn * D);
    ihi__free(a, c->kb, bb * D), ihi__free(a, c->br, bb * D);
    ihi__free(a, c->sp, bs * sizeof(int32_t));
    ihi__free(a, c->sab, 2 * bs * D);
    ihi__free(a, c->rc, bs * D), ihi__free(a, c->kc, bs * D), ihi__free(a, c->ki, bs * D);
    ihi__free(a, c->ix, bs * D), ihi__free(a, c->iy, bs * D), ihi__free(a, c->ir, bs * D);
    ihi__free(a, c->qg, bs * sizeof(uint32_t));
    ihi__free(a, c->pcm, bn * sizeof(ihi__cell_memo));
    ihi__free(a, c->kbs, bsb * D), ihi__free(a, c->brc, bsb * D);
    ihi__free(a, c->bbs, 4 * bsb * D);
    ihi__free(a, c->inm, bsb * sizeof(uint32_t)), ihi__free(a, c->qgb, bsb * sizeof(uint32_t));
    ihi__free(a, c->unk, bsb * sizeof(uint32_t)), ihi__free(a, c->flm, bsb * sizeof(uint32_t));
    ihi__free(a, c->nin, bsb * sizeof(int32_t)), ihi__free(a, c->skip, bsb);
    ihi__free(a, c->sj, bn * sizeof(int32_t));
    ihi__free(a, c->ext, 6 * bb * D);
    ihi__free(a, c->sext, 6 * bsb * D), ihi__free(a, c->bco, IHI__BUOY_COEFS * bsb * D);
    ihi__free(a, c->cvm, bsb * sizeof(uint32_t)), ihi__free(a, c->bsm, bsb * sizeof(uint32_t));
    ihi__free(a, c->swt, IHI__BUOY_WEIGHTS * bs * D);
    ihi__free(a, c->pvn, 3 * bn * D), ihi__free(a, c->svn, 3 * bs * D);
    memset(c, 0, sizeof *c);
}

size_t ihi__panel_cache_bytes(const ihi__panel_cache *c)
{
    /* the arrays ihi__panel_cache_free frees, by kind: per panel, per panel block, per sample
     * and per sample block */
    const size_t D = sizeof(double), U = sizeof(uint32_t), I = sizeof(int32_t);
    size_t bn = (size_t)(c->n ? c->n : 1), bb = (size_t)(c->nb ? c->nb : 1);
    size_t bs = (size_t)(c->ns ? c->ns : 1), bsb = (size_t)(c->nsb ? c->nsb : 1);
    return sizeof *c + bn * (6 * D + sizeof(ihi__cell_memo) + I) + bb * (8 * D) +
           bs * (8 * D + I + U + IHI__BUOY_WEIGHTS * D + 3 * D) +
           bsb * (12 * D + IHI__BUOY_COEFS * D + 6 * U + I + 1);
}

void ihi__block_extremes(const ihi_waterline_node *w, const int32_t *idx, int32_t m, double e[6])
{
    e[0] = e[2] = e[4] = INFINITY, e[1] = e[3] = e[5] = -INFINITY;
    for (int32_t k = 0; k < m; k++) {
        const ihi_waterline_node *wi = &w[idx[k]];
        double arm = wi->x * wi->ny - wi->y * wi->nx;
        e[0] = fmin(e[0], wi->nx), e[1] = fmax(e[1], wi->nx);
        e[2] = fmin(e[2], wi->ny), e[3] = fmax(e[3], wi->ny);
        e[4] = fmin(e[4], arm), e[5] = fmax(e[5], arm);
    }
}

static inline double mind(double a, double b) { return a < b ? a : b; }
static inline double maxd(double a, double b) { return a > b ? a : b; }

/* The low n bits (n <= 64). */
static inline uint64_t low_bits(int32_t n) { return n >= 64 ? ~0ULL : (1ULL << n) - 1; }

/* Bit i - a for each i in [a, b) (b - a <= 64) that is due, its deadline passed:
 * !(St + Sr R[i] < K[i]). Set without a branch per item, whose outcome changes at random from
 * one evaluation to the next. */
static inline uint64_t deadlines_due(const double *R, const double *K, int32_t a, int32_t b,
                                     double St, double Sr)
{
    uint64_t due = 0;
    int32_t i = a;
#if defined(__SSE2__)
    /* two at a time: the same product, sum and comparison (cmpnlt is !(x < y), true for a
     * NaN as the scalar test is), so the same bits */
    const __m128d vs = _mm_set1_pd(St), vr = _mm_set1_pd(Sr);
    for (; i + 2 <= b; i += 2) {
        __m128d t = _mm_add_pd(vs, _mm_mul_pd(vr, _mm_loadu_pd(R + i)));
        due |= (uint64_t)(unsigned)_mm_movemask_pd(_mm_cmpnlt_pd(t, _mm_loadu_pd(K + i)))
               << (i - a);
    }
#endif
    for (; i < b; i++)
        due |= (uint64_t)!(St + Sr * R[i] < K[i]) << (i - a);
    return due;
}

/* A block's deadline: the smallest over its panels [a, b) of K[i] + Sr RB[i]. A minimum is
 * exact in any order; two lanes at a time where there are SSE2 (minpd is a < b ? a : b, as
 * mind) */
static inline double block_deadline(const double *K, const double *RB, int32_t a, int32_t b,
                                    double Sr)
{
    int32_t i = a;
    double kmin = INFINITY;
#if defined(__SSE2__)
    const __m128d vr = _mm_set1_pd(Sr);
    __m128d m = _mm_set1_pd(INFINITY);
    for (; i + 2 <= b; i += 2)
        m = _mm_min_pd(m, _mm_add_pd(_mm_loadu_pd(K + i), _mm_mul_pd(vr, _mm_loadu_pd(RB + i))));
    double lanes[2];
    _mm_storeu_pd(lanes, m);
    kmin = mind(lanes[0], lanes[1]);
#endif
    for (; i < b; i++)
        kmin = mind(kmin, K[i] + Sr * RB[i]);
    return kmin;
}

/* Whether every change of the field after version since (and up to its
 * version now) lowered the distance only farther than R from the box b (x0, y0, x1,
 * y1). */
static int commits_miss(const ihi_ice_field *f, uint32_t since, const double b[4], double R)
{
    uint32_t now = f->version;
    if (now - since > IHI__COMMIT_LOG)
        return 0; /* older than the log */
    for (uint32_t g = since + 1; g != now + 1; g++) {
        const int32_t nb = f->log[g % IHI__COMMIT_LOG].n;
        for (int32_t k = 0; k < nb; k++) {
            const double *lb = f->log[g % IHI__COMMIT_LOG].box[k];
            double dx = maxd(maxd(lb[0] - b[2], b[0] - lb[2]), 0.0);
            double dy = maxd(maxd(lb[1] - b[3], b[1] - lb[3]), 0.0);
            if (dx * dx + dy * dy <= R * R)
                return 0;
        }
    }
    return 1;
}

int ihi__ice_changes_beyond(const ihi_ice_field *f, const ihi__panel_cache *c, uint32_t since,
                            const ihi_state *s)
{
    if (!c->valid || c->field != f || c->field_uid != f->uid || !(c->rlook > 0.0))
        return 0;
    /* A change lowered values only inside its logged boxes (its shapes grown by the band and two
     * cells), and a tile it lowered may have collapsed, reading ch.deep wherever it held less:
     * within a tile's width of a box on either axis, sqrt(2) tiles on the diagonal. A stage reads
     * the corners of the cells of its panels and coverage samples, within rlook of midship and a
     * cell's diagonal more (the opening angle's samples are a commit's and a query's). */
    const double R = c->rlook + 1.4142135623730951 * (IHI__TILE + 1) * f->ch.c;
    const double at[4] = {s->x0, s->y0, s->x0, s->y0};
    return commits_miss(f, since, at, R);
}

/* Lipschitz factor of the bilinear interpolant of a 1-Lipschitz grid function
 * (its gradient is below sqrt(2)); 2 quanta cover the rounding of the values. */
#define LIP 1.5
/* margins are divided by LIP by multiplying (a division on the lookups' critical path); the
 * product is within an ulp of the quotient, far inside the two quanta of slack */
#define INV_LIP (1.0 / LIP)

/* Every third point is looked up; a point between is decided by a looked-up
 * neighbour whose |psi| exceeds LIP times their distance (plus the rounding
 * slack), which the Lipschitz bound makes exact, and looked up otherwise. To
 * settle count >= need early, the points are taken from the side (ux, uy)
 * where the ice lies (the zero vector: any order) and counted as they are
 * decided: first the looked-up points, each with the points between that its
 * value decides to be in ice, then, once all are looked up, the points the
 * bounds leave open, and only while the outcome is open. */
int ihi__ice_samples_in_ice(const ihi_ice_field *f, double x, double y, double rho, double ux,
                            double uy, int need, ihi__lookup *lk)
{
    const double qslack = 2.0 * f->ch.q;
    enum { N = IHI__THETA_SAMPLES, STRIDE = 3, M = N / STRIDE };
    _Static_assert(N % STRIDE == 0, "the coarse points divide the circle");
    /* chords to the looked-up points one and two steps away */
    const double d1 = LIP * 2.0 * rho * sin(IHI__PI / N) + qslack;
    const double d2 = LIP * 2.0 * rho * sin(2.0 * IHI__PI / N) + qslack;
    const int settle = need <= N; /* else the exact count */
    double pv[M];
    unsigned known = 0, counted = 0; /* coarse points looked up; points between counted in */
    int in = 0;
    /* the coarse point nearest the ice side first, then alternately either side of it */
    int m0 = 0;
    double best = -INFINITY;
    for (int m = 0; m < M; m++) {
        double dot = theta_dir[m * STRIDE][0] * ux + theta_dir[m * STRIDE][1] * uy;
        if (dot > best)
            best = dot, m0 = m;
    }
    for (int step = 0; step < M; step++) {
        int off = (step + 1) / 2, m = (m0 + (step % 2 ? off : M - off)) % M;
        int k = m * STRIDE;
        pv[m] = ihi__channel_psi(&f->ch, x + rho * theta_dir[k][0], y + rho * theta_dir[k][1], lk);
        known |= 1u << m;
        in += pv[m] > 0.0;
        /* the four points between m and its neighbours: one and two steps from m */
        for (int side = 0; side < 2; side++) {
            int mo = side ? (m + M - 1) % M : (m + 1) % M; /* the other end of the gap */
            for (int o = 1; o < STRIDE; o++) {
                int g = side ? mo * STRIDE + (STRIDE - o) : m * STRIDE + o; /* o steps from m */
                int idx = g - g / STRIDE - 1;                             /* its index, 0..15 */
                if (counted >> idx & 1u)
                    continue;
                double dm = o == 1 ? d1 : d2, dother = o == 1 ? d2 : d1;
                if (pv[m] > dm || ((known >> mo & 1u) && pv[mo] > dother))
                    counted |= 1u << idx, in++;
            }
        }
        if (settle && in >= need)
            return in; /* settled: count >= need */
    }
    int open[N - M], nopen = 0;
    for (int m = 0; m < M; m++) {
        double lo = pv[m], hi = pv[(m + 1) % M];
        for (int o = 1; o < STRIDE; o++) {
            int g = m * STRIDE + o, idx = g - g / STRIDE - 1;
            if (counted >> idx & 1u)
                continue;
            double near = o == 1 ? lo : hi, far = o == 1 ? hi : lo; /* one and two steps away */
            if (near > d1 || far > d2)
                in++;
            else if (!(near < -d1 || far < -d2))
                open[nopen++] = g;
        }
    }
    for (int u = 0; u < nopen; u++) {
        if (settle && (in >= need || in + (nopen - u) < need))
            break; /* settled */
        int k = open[u];
        in += ihi__channel_psi(&f->ch, x + rho * theta_dir[k][0], y + rho * theta_dir[k][1],
                               lk) > 0.0;
    }
    return in;
}

/* The bending capacity for an opening angle of count samples in ice, by the
 * expressions of the evaluation (it must give the same bits). */
static double capacity_of(int count, double pf_pi, double min_angle)
{
    double theta = 2.0 * IHI__PI * count / IHI__THETA_SAMPLES;
    if (theta > IHI__PI)
        theta = IHI__PI; /* a concave (re-entrant) edge fails like a straight one */
    if (theta < min_angle)
        theta = min_angle;
    return pf_pi * ihi__sq(theta / IHI__PI);
}

/* The area of each zone's patch: the zone and its neighbours along the waterline whose gap
 * (the panels between them, none in contact) is shorter than gap, chained; 0 gap: each zone
 * alone. Zones are in cyclic order round the waterline. */
static void patch_areas(ihi__zone *Z, int32_t nz, const double *arc, int32_t n, double gap)
{
    for (int32_t z = 0; z < nz; z++)
        Z[z].patch_area = Z[z].area;
    if (!(gap > 0.0) || nz < 2)
        return;
    /* joined: the zone joins the next one (cyclically); the gap is the length of the panels
     * between them, from the cumulative arc (round the end of the waterline when it wraps) */
    int32_t start = -1;
    for (int32_t z = 0; z < nz; z++) {
        ihi__zone *a = &Z[z];
        const ihi__zone *b = &Z[z + 1 < nz ? z + 1 : 0];
        int32_t e = a->first + a->count; /* one past a's last panel, maybe past n - 1 */
        double g = e <= n ? arc[b->first] - arc[e] : arc[b->first] - arc[e - n];
        if (g < 0.0)
            g += arc[n];
        a->joined = g < gap;
        if (!a->joined && start < 0)
            start = z + 1 < nz ? z + 1 : 0;
    }
    if (start < 0) /* every zone joins the next: one patch all round, from zone 0 */
        start = 0;
    for (int32_t k = 0; k < nz;) { /* patches from `start`, each ending at a zone not joined */
        int32_t z0 = (start + k) % nz, m = 0;
        double sum = 0.0;
        int more;
        do {
            const ihi__zone *zz = &Z[(z0 + m) % nz];
            sum += zz->area;
            more = zz->joined;
            m++;
        } while (more && k + m < nz);
        for (int32_t j = 0; j < m; j++)
            Z[(z0 + j) % nz].patch_area = sum;
        k += m;
    }
}

int32_t ihi__ice_evaluate(const ihi_ice_field *f, const ihi_hull *hull, const ihi_state *s,
                          ihi__panel_cache *cache, int failure, ihi_ice_forces *out,
                          int32_t *nzones)
{
    if (cache && cache->n != hull->n_nodes)
        cache = NULL;
    const ihi_ice_field_def *d = &f->def;
    const ihi_ice_params *pr = &d->params;
    int32_t n = hull->n_nodes;
    const ihi_waterline_node *w = hull->nodes;
    ihi__node_tmp *T = f->tmp;
    ihi__zone *Z = f->zones;
    double c, sn;
    ihi__cache_sincos(cache, s->psi, &c, &sn);
    ihi__lookup lk = {0};
    uint32_t size = out->struct_size;
    memset(out, 0, sizeof *out);
    out->struct_size = size;
    out->node_count = n;
    double Dc = pr->coverage_distance > 0.0 ? pr->coverage_distance : 0.25 * hull->part.beam;
    const double pose[6] = {s->x0, s->y0, s->psi, s->u, s->v, s->r};
    if (cache && failure == IHI__EVAL_STAGE && cache->valid && cache->memo_ok &&
        memcmp(pose, cache->memo_pose, sizeof pose) == 0 &&
        (cache->memo_version == f->version ||
         ihi__ice_changes_beyond(f, cache, cache->memo_version, s))) {
        /* the last commit's evaluation, at this very pose, in this field or one changed only
         * beyond its reach (bit for bit: another ship's breaks far away, in a fleet's commit) */
        cache->memo_version = f->version;
        *out = cache->memo;
        out->struct_size = size;
        *nzones = cache->memo.zones;
        return IHI_OK;
    }
    if (cache)
        cache->memo_ok = 0;

    /* odometers: how far the hull can have moved since any earlier evaluation of this call */
    double St = 0.0, Sr = 0.0, qslack = 2.0 * f->ch.q;
    if (cache) {
        if (!cache->valid || cache->dc != Dc) { /* a new field (or params): all looked up */
            cache->blen = ihi__ice_buoyancy_length(hull);
            cache->bottom = ihi__ice_bottom_length(hull);
            cache->ccos2 = ihi__ice_clearing_cos2(f, hull);
            cache->st = cache->sr = 0.0;
            cache->has_last = 0;
            for (int32_t i = 0; i < n; i++)
                cache->k[i] = -INFINITY, cache->pcm[i].ok = 0;
            for (int32_t b = 0; b < cache->nb; b++)
                cache->kb[b] = -INFINITY;
            for (int32_t j = 0; j < cache->ns; j++)
                cache->kc[j] = cache->ki[j] = -INFINITY;
            for (int32_t b = 0; b < cache->nsb; b++)
                cache->kbs[b] = -INFINITY, cache->inm[b] = cache->unk[b] = 0, cache->nin[b] = 0;
            if (cache->dc != Dc) {
                for (int32_t j = 0; j < cache->ns; j++) {
                    int32_t i = cache->sp[j];
                    double qx = w[i].x + Dc * w[i].nx, qy = w[i].y + Dc * w[i].ny;
                    cache->rc[j] = sqrt(qx * qx + qy * qy);
                }
                double rl = 0.0; /* the largest panel (block) or sample (block) radius */
                for (int32_t b = 0; b < cache->nb; b++)
                    rl = cache->br[b] > rl ? cache->br[b] : rl;
                for (int32_t b = 0; b < cache->nsb; b++) {
                    double rmax = 0.0;
                    for (int32_t j = b * IHI__BLOCK; j < cache->ns && j < (b + 1) * IHI__BLOCK; j++)
                        rmax = cache->rc[j] > rmax ? cache->rc[j] : rmax;
                    cache->brc[b] = rmax;
                    rl = rmax > rl ? rmax : rl;
                }
                cache->rlook = rl;
                cache->dc = Dc;
            }
        }
        if (cache->has_last) {
            double dx = s->x0 - cache->lx, dy = s->y0 - cache->ly;
            cache->st += sqrt(dx * dx + dy * dy);
            cache->sr += fabs(s->psi - cache->lpsi);
        }
        cache->lx = s->x0, cache->ly = s->y0, cache->lpsi = s->psi, cache->has_last = 1;
        St = cache->st, Sr = cache->sr;
    }

    /* a steep face, whose full thickness comes into contact within a penetration
     * h / tan(phi) < steep_depth, touches it at once: it is in contact where it lies within
     * steep_contact_tolerance of the edge (3. below). Told by the nominal thickness here, by the
     * local one in 3. */
    const double touch = pr->steep_contact_tolerance, sdep = pr->steep_depth;
    /* 1. panels in intact ice and their penetration; CL lists them in ascending order. Only a
     * panel that moves into the ice (v_n > 0) can be in contact: crushing is plastic (3. below),
     * so one at rest or moving away takes no force, and is not looked up */
    /* v_n = u n_x + v n_y + r (x n_y - y n_x), in this order everywhere (the block bound below
     * relies on it) */
#define ADVANCING(i)                                                                            \
    (s->u * w[i].nx + s->v * w[i].ny + s->r * (w[i].x * w[i].ny - w[i].y * w[i].nx) > vmin)
    /* (a side gliding along the edge has v_n of a rounding error, of either sign: below 1e-3 v_g,
     * a thousandth of the force, a panel counts as at rest, on both sides alike) */
    const double vmin = 1e-3 * pr->crushing_gate_speed;
    uint8_t *FL = f->flag;
    int32_t *CL = f->clist;
    int32_t ncontact = 0;
    memset(FL, 0, (size_t)n);
    if (!cache) {
        for (int32_t i = 0; i < n; i++) {
            ihi__node_tmp *t = &T[i];
            t->zone = -1;
            t->area = t->fcr = t->fv = t->vn = t->h = 0.0;
            t->px = s->x0 + w[i].x * c - w[i].y * sn;
            t->py = s->y0 + w[i].x * sn + w[i].y * c;
            t->d = 0.0;
            if (!ADVANCING(i))
                continue;
            double psi = ihi__channel_psi(&f->ch, t->px, t->py, &lk);
            t->d = psi > 0.0 ? psi : 0.0;
            if (psi > 0.0 ||
                (psi > -touch && ihi__ice_steep(d->thickness, hull->trig[3 * i + 2], sdep)))
                FL[i] = 1, CL[ncontact++] = i;
        }
    } else {
        const ihi__vn_bound vb = ihi__vn_bound_of(s->u, s->v, s->r);
        /* the blocks due, 64 at a time as bits, then each in order (the others are provably
         * still in open water) */
        for (int32_t g0 = 0; g0 < cache->nb; g0 += 64) {
            int32_t g1 = g0 + 64 < cache->nb ? g0 + 64 : cache->nb;
            uint64_t due = deadlines_due(cache->br, cache->kb, g0, g1, St, Sr);
            for (; due; due &= due - 1) {
                int32_t blk = g0 + ihi__ctz64(due), b0 = blk * IHI__BLOCK;
                int32_t b1 = b0 + IHI__BLOCK < n ? b0 + IHI__BLOCK : n;
                /* a block none of whose panels advances is left as it is: the largest v_n of
                 * its panels is at most the bound from the extremes of n_x, n_y and the arm
                 * (IEEE rounding is monotonic, and the terms are summed as in ADVANCING) */
                if (ihi__vn_hi(&vb, &cache->ext[6 * blk]) <= vmin)
                    continue;
                /* the panels due, likewise */
                unsigned pdue = (unsigned)deadlines_due(cache->r, cache->k, b0, b1, St, Sr);
                for (unsigned m = pdue; m; m &= m - 1) { /* due, but not advancing: left due */
                    const double *a = &cache->pvn[3 * (b0 + ihi__ctz64(m))]; /* as ADVANCING */
                    if (!(s->u * a[0] + s->v * a[1] + s->r * a[2] > vmin))
                        pdue &= ~(1u << ihi__ctz64(m));
                }
                /* the lookups first, then what depends on their values: the lookups of a
                 * block's panels due can overlap */
                double bpx[IHI__BLOCK], bpy[IHI__BLOCK], bpsi[IHI__BLOCK];
                for (unsigned m = pdue; m; m &= m - 1) {
                    int q = ihi__ctz64(m), i = b0 + q;
                    bpx[q] = s->x0 + w[i].x * c - w[i].y * sn;
                    bpy[q] = s->y0 + w[i].x * sn + w[i].y * c;
                    bpsi[q] = ihi__channel_psi_memo(&f->ch, bpx[q], bpy[q], &lk,
                                                    &cache->pcm[i], f->version);
                }
                for (; pdue; pdue &= pdue - 1) {
                    int q = ihi__ctz64(pdue);
                    int32_t i = b0 + q;
                    double base_k = St + Sr * cache->r[i], psi = bpsi[q];
                    /* the margin to contact, which a steep face makes at -touch */
                    cache->k[i] = psi < -(qslack + touch)
                                      ? base_k + (-psi - touch - qslack) * INV_LIP
                                      : -INFINITY;
                    if (psi > 0.0 ||
                (psi > -touch && ihi__ice_steep(d->thickness, hull->trig[3 * i + 2], sdep))) {
                        /* only the panels in contact are read further on a cached evaluation */
                        ihi__node_tmp *t = &T[i];
                        t->area = t->fcr = t->fv = t->vn = t->h = 0.0;
                        t->px = bpx[q], t->py = bpy[q], t->d = psi > 0.0 ? psi : 0.0;
                        FL[i] = 1, CL[ncontact++] = i;
                    }
                }
                cache->kb[blk] = block_deadline(cache->k, cache->rb, b0, b1, Sr);
            }
        }
    }
    /* 2. contact zones: cyclic runs of panels in ice, in the order of a walk that starts after
     * the first panel in open water (a run through panel 0 comes last, joined to a run that
     * ends at panel n - 1) */
    int32_t nz = 0;
    if (ncontact == n) {
        Z[0] = (ihi__zone){.first = 0, .count = n};
        nz = 1;
    } else if (ncontact > 0) {
        int32_t k = 0, head = 0;
        if (CL[0] == 0) {
            while (head + 1 < ncontact && CL[head + 1] == head + 1)
                head++;
            k = ++head; /* panels 0 .. head - 1 */
        }
        while (k < ncontact) {
            int32_t first = CL[k], len = 1;
            while (k + len < ncontact && CL[k + len] == first + len)
                len++;
            Z[nz++] = (ihi__zone){.first = first, .count = len};
            k += len;
        }
        if (head > 0) {
            if (nz > 0 && Z[nz - 1].first + Z[nz - 1].count == n)
                Z[nz - 1].count += head;
            else
                Z[nz++] = (ihi__zone){.first = 0, .count = head};
        }
    }
    /* 3. crushing, friction and bending per zone */
    double vfloor2 = pr->friction_speed_floor * pr->friction_speed_floor;
    const double vg = pr->crushing_gate_speed;
    double mu = d->friction;
    double F[3] = {0.0, 0.0, 0.0};
    const int uniform = !d->thickness_fn && !f->grid_copy;
    for (int32_t z = 0; z < nz; z++) {
        ihi__zone *zn = &Z[z];
        double hsum = 0.0, area = 0.0, zlen = 0.0;
        /* the zone's ends, to the edge: a panel counts in contact by its centre, so a run's
         * contact length would move by whole panels as its ends cross centres; the end panels
         * count instead from their centre to where the edge crosses the line to the next centre
         * outside (linear in psi), which makes the contact length continuous and the forces
         * converge with the panel length (docs/validation.md, convergence) */
        double end_len[2] = {-1.0, -1.0};
        if (zn->count < n) {
            int32_t ends[2] = {zn->first, (zn->first + zn->count - 1) % n};
            int32_t outs[2] = {(zn->first - 1 + n) % n, (zn->first + zn->count) % n};
            for (int e = 0; e < 2; e++) {
                int32_t i = ends[e], j = outs[e];
                /* psi taken linear along the waterline, from centre to centre. Only towards a
                 * neighbour that advances: one that does not takes no force whatever the edge
                 * does, and the contact ends at the panel's own end (a corner, a side gliding
                 * along the edge); it is not looked up */
                end_len[e] = 0.5 * w[i].length;
                if (!ADVANCING(j))
                    continue;
                double jx = s->x0 + w[j].x * c - w[j].y * sn, jy = s->y0 + w[j].x * sn + w[j].y * c;
                double psj = cache ? ihi__channel_psi_memo(&f->ch, jx, jy, &lk,
                                                           &cache->pcm[j], f->version)
                                   : ihi__channel_psi(&f->ch, jx, jy, &lk);
                int steep = ihi__ice_steep(d->thickness, hull->trig[3 * i + 2], sdep);
                double lvl = steep ? -touch : 0.0, psi_i = maxd(T[i].d, lvl);
                double arc = 0.5 * (w[i].length + w[j].length);
                end_len[e] = psj > lvl || !(psi_i - psj > 0.0)
                                 ? arc
                                 : arc * ihi__clampd((psi_i - lvl) / (psi_i - psj), 0.0, 1.0);
            }
        }
        /* the zone's panels, first .. first + count - 1 round the waterline (no % per panel) */
        for (int32_t k = 0, i = zn->first; k < zn->count; k++, i = i + 1 == n ? 0 : i + 1) {
            ihi__node_tmp *t = &T[i];
            double h = uniform ? d->thickness : ihi__ice_thickness(f, t->px, t->py);
            if (!(h > 0.0))
                return IHI_ERR_CALLBACK;
            t->h = h;
            t->zone = z;
            const double *tr = &hull->trig[3 * i]; /* cos, sin, tan of the slope */
            /* crushed length on the sloped face: d / cos(phi) until the full thickness is in
             * contact (d tan(phi) >= h), then h / sin(phi). A steep face touches the full
             * thickness at once (its force is set by its normal speed, below) */
            double lc = ihi__ice_steep(h, tr[2], pr->steep_depth) || t->d * tr[2] >= h ? h / tr[1]
                                                                             : t->d / tr[0];
            double len = w[i].length;
            if (end_len[0] >= 0.0 && (k == 0 || k == zn->count - 1))
                len = (k == 0 ? end_len[0] : 0.5 * w[i].length) +
                      (k == zn->count - 1 ? end_len[1] : 0.5 * w[i].length);
            t->area = lc * len;
            area += t->area;
            hsum += h * w[i].length;
            zlen += w[i].length;
        }
        /* a uniform sheet's zones are at its thickness exactly (and its l_c is the field's) */
        zn->h = uniform ? d->thickness : hsum / zlen;
        zn->area = area;
    }
    /* the pressure-area law's area: a zone's, with the zones less than pressure_area_gap away
     * along the waterline, one contact process (docs/theory.md 11.2) */
    if (pr->pressure_area_exponent != 0.0)
        patch_areas(Z, nz, hull->arc, n, pr->pressure_area_gap);
    for (int32_t z = 0; z < nz; z++) {
        ihi__zone *zn = &Z[z];
        const double area = zn->area;
        double cx = 0.0, cy = 0.0, vn = 0.0, fv = 0.0, sf_sum = 0.0, ecx = 0.0, ecy = 0.0;
        double fh_sum = 0.0; /* the horizontal normal forces, for the edge moment below */
        /* the pressure-area law p = sigma_c (A / A_0)^ex over the patch's area (one pow a zone) */
        double pa = pr->pressure_area_exponent != 0.0 && zn->patch_area > 0.0
                        ? pow(zn->patch_area / pr->pressure_area_reference,
                              pr->pressure_area_exponent)
                        : 1.0;
        for (int32_t k = 0, i = zn->first; k < zn->count; k++, i = i + 1 == n ? 0 : i + 1) {
            ihi__node_tmp *t = &T[i];
            double sf = d->strength_fn ? ihi__ice_strength_factor(f, t->px, t->py) : 1.0;
            if (!(sf > 0.0))
                return IHI_ERR_CALLBACK;
            sf_sum += sf * t->area;
            double p = d->crushing_strength * sf * pa;
            /* relative velocity of the hull point against the (still) ice */
            double vx = s->u - s->r * w[i].y, vy = s->v + s->r * w[i].x;
            double vnorm = vx * w[i].nx + vy * w[i].ny, vt = vx * w[i].tx + vy * w[i].ty;
            /* crushing is plastic (docs/theory.md 11.2): the ice crushes as fast as the face
             * moves into it, and the force is the pressure on the contact area from a normal speed
             * of v_g on, in proportion below it, none at rest or moving out. A contact that does
             * not advance (a side gliding along the edge its shoulder crushed, a hull backing
             * away) is not pushed, and the ice never does work on the hull */
            const double *tr = &hull->trig[3 * i];
            double gate = vg > 0.0 ? ihi__clampd(vnorm / vg, 0.0, 1.0) : (double)(vnorm > 0.0);
            double fcr = p * t->area * gate;
            double cphi = tr[0], sphi = tr[1], vn1 = vnorm * cphi;
            double den = sqrt(vt * vt + vn1 * vn1 + vfloor2);
            double fh = mu * fcr * vt / den;          /* signed: opposes v_t */
            double fvf = mu * fcr * fabs(vn1) / den;
            double FH = fcr * sphi + fvf * cphi; /* horizontal, normal to the waterline */
            double FV = fcr * cphi - fvf * sphi; /* vertical */
            double fx = -FH * w[i].nx - fh * w[i].tx, fy = -FH * w[i].ny - fh * w[i].ty;
            F[0] += fx;
            F[1] += fy;
            F[2] += w[i].x * fy - w[i].y * fx;
            t->fcr = fcr;
            t->fv = FV;
            t->vn = vnorm;
            fv += FV;
            fh_sum += FH;
            cx += t->px * t->area;
            cy += t->py * t->area;
            if (failure) { /* where the panel's normal meets the edge, for the cusp's centre */
                ecx += (t->px - t->d * (w[i].nx * c - w[i].ny * sn)) * t->area;
                ecy += (t->py - t->d * (w[i].nx * sn + w[i].ny * c)) * t->area;
            }
            vn += vnorm * t->area;
            out->contact_area += t->area;
            if (t->d > out->max_penetration)
                out->max_penetration = t->d;
        }
        zn->fv = fv;
        /* the load that bends the edge (docs/theory.md 11.3, "Steep and oblique contacts"): the
         * vertical force, plus the moment of the horizontal crushing force about the sheet's
         * middle plane, F_H e with e = eta h, as the edge load that gives the same largest
         * bending moment in a floating strip (Hetenyi: M_max = e^(-pi/4) l_c P, so P = M / (e^(-pi/4) l_c)). A steep face,
         * whose vertical force is nil, thereby fails once its zone is long enough */
        double lcz = uniform ? f->lc
                             : ihi__char_length(d->youngs_modulus, zn->h, d->poisson_ratio,
                                                d->water_density);
        zn->fb = fv + (fh_sum > 0.0
                           ? pr->crushing_eccentricity * zn->h / (IHI__HETENYI_K * lcz) * fh_sum
                           : 0.0);
        if (area > 0.0) {
            zn->cx = cx / area, zn->cy = cy / area, zn->vn = vn / area;
            zn->ex = ecx / area, zn->ey = ecy / area;
        } else {
            int32_t i = zn->first;
            zn->cx = zn->ex = T[i].px, zn->cy = zn->ey = T[i].py, zn->vn = 0.0;
        }
        /* opening angle of the ice edge at the contact: step from the contact centre to the
         * nearest edge point, then theta = 2 pi x the fraction of a small circle around it that
         * lies in ice (pi for a straight edge, the wedge angle at a horn between two cusps) */
        double theta = IHI__PI;
        int decided = -1; /* whether the zone fails, when the count decided it */
        double sfz = area > 0.0 ? sf_sum / area : 1.0;
        /* dynamic bending: the capacity grows with the loading rate, the zone's normal speed
         * into the ice, by Lindqvist's (1989) factor on the breaking resistance,
         * 1 + C v / sqrt(g h) (docs/theory.md 11.3) */
        double dyn = 1.0 + pr->bending_speed_coefficient * maxd(zn->vn, 0.0) / sqrt(IHI__G * zn->h);
        double pf_pi = pr->bending_coefficient * d->flexural_strength * sfz * zn->h * zn->h * dyn;
        double pf_min = pf_pi * ihi__sq(pr->min_opening_angle / IHI__PI);
        /* theta decides only between the smallest and the largest capacity: a zone below the
         * smallest cannot fail, one above the largest fails whatever the angle */
        if (failure == IHI__EVAL_QUERY || (failure && zn->fb >= pf_min && zn->fb < pf_pi)) {
            double gx, gy;
            double pc = ihi__channel_psi_grad(&f->ch, zn->cx, zn->cy, &gx, &gy, &lk);
            double gl = hypot(gx, gy);
            double ex = zn->cx, ey = zn->cy;
            if (gl > 0.0 && pc > 0.0)
                ex -= pc * gx / gl, ey -= pc * gy / gl;
            /* at the scale of the ice and of the zone: a fraction of l_c, or half the zone's
             * chord if that is longer (and never below 1.5 cells, where the grid could not
             * tell the angle). A radius in cells made theta, and so the resistance, depend on
             * the cell (docs/validation.md, convergence) */
            int32_t ia = zn->first, ib = (zn->first + zn->count - 1) % n;
            double chx = T[ib].px - T[ia].px, chy = T[ib].py - T[ia].py;
            double rho = maxd(maxd(pr->opening_angle_radius * lcz, 1.5 * f->ch.c),
                              0.5 * sqrt(chx * chx + chy * chy));
            /* a commit needs only whether the zone fails: whether the count is at most the
             * largest that still fails, need - 1 (the capacity grows with the count) */
            int need = IHI__THETA_SAMPLES + 1; /* a query: the count itself */
            if (failure != IHI__EVAL_QUERY) {
                double zf = zn->fb, amin = pr->min_opening_angle;
                int k = (int)(0.5 * IHI__THETA_SAMPLES * sqrt(zf / pf_pi)); /* a first guess */
                k = k < 0 ? 0 : (k > IHI__THETA_SAMPLES ? IHI__THETA_SAMPLES : k);
                while (k < IHI__THETA_SAMPLES && zf >= capacity_of(k + 1, pf_pi, amin))
                    k++;
                while (k >= 0 && !(zf >= capacity_of(k, pf_pi, amin)))
                    k--;
                need = zf > 0.0 ? k + 1 : 0;
            }
            double ux = gl > 0.0 ? gx / gl : 0.0, uy = gl > 0.0 ? gy / gl : 0.0;
            int in = ihi__ice_samples_in_ice(f, ex, ey, rho, ux, uy, need, &lk);
            if (failure != IHI__EVAL_QUERY)
                decided = in < need; /* the count itself may be partial */
            theta = 2.0 * IHI__PI * in / IHI__THETA_SAMPLES;
            if (theta > IHI__PI)
                theta = IHI__PI; /* a concave (re-entrant) edge fails like a straight one */
        }
        if (theta < pr->min_opening_angle)
            theta = pr->min_opening_angle;
        zn->theta = theta;
        zn->pf = pf_pi * ihi__sq(theta / IHI__PI);
        zn->failing = decided >= 0 ? decided : failure && zn->fb >= zn->pf && zn->fb > 0.0;
        out->vertical_force += fv;
        if (zn->failing)
            out->failing_zones++;
    }
#undef ADVANCING
    out->breaking[0] = F[0], out->breaking[1] = F[1], out->breaking[2] = F[2];
    out->contact_nodes = ncontact;
    out->zones = nz;

    /* 4. ice around the hull: coverage of the forward- and side-facing panels */
    int32_t looked = 0, covered = 0;
    int around = (pr->buoyancy || pr->clearing) && failure != IHI__EVAL_COMMIT; /* not needed */
    if (around && !cache) {
        for (int32_t i = 0; i < n; i++) {
            if (!is_sample(w, n, i))
                continue;
            looked++;
            if (FL[i]) {
                covered++; /* the panel itself is in ice */
                FL[i] |= IHI__FL_COVERED;
                continue;
            }
            double qx = w[i].x + Dc * w[i].nx, qy = w[i].y + Dc * w[i].ny;
            if (ihi__channel_psi(&f->ch, s->x0 + qx * c - qy * sn, s->y0 + qx * sn + qy * c,
                                 &lk) > 0.0)
                covered++, FL[i] |= IHI__FL_COVERED;
        }
    } else if (around) {
        looked = cache->ns;
        const int32_t *sp = cache->sp;
        const uint32_t now = f->version;
        for (int32_t k = 0; k < ncontact; k++) { /* the samples whose panel is in ice */
            int32_t j = cache->sj[CL[k]];
            if (j >= 0)
                cache->flm[j / IHI__BLOCK] |= 1u << (j % IHI__BLOCK);
        }
        for (int32_t g0 = 0; g0 < cache->nsb; g0 += 64) {
            int32_t g1 = g0 + 64 < cache->nsb ? g0 + 64 : cache->nsb;
            /* the blocks due, entered below, and those whose deadline holds, as bits */
            uint64_t enter = deadlines_due(cache->brc, cache->kbs, g0, g1, St, Sr);
            uint64_t hold = ~enter & low_bits(g1 - g0);
            for (; hold; hold &= hold - 1) {
                int32_t blk = g0 + ihi__ctz64(hold);
                uint32_t qgb = cache->qgb[blk];
                if (!(cache->unk[blk] & ~cache->flm[blk]) &&
                    (qgb == now || !cache->inm[blk] ||
                     commits_miss(f, qgb, cache->bbs + 4 * blk, 0.0))) {
                    /* every sample still where it was: inside ice, or in open water where only
                     * a panel in ice itself counts (added below from the contact list) */
                    covered += cache->nin[blk];
                    cache->cvm[blk] = cache->inm[blk] | cache->flm[blk];
                    cache->qgb[blk] = now;
                    cache->skip[blk] = 1;
                } else {
                    enter |= 1ULL << (blk - g0);
                }
            }
            for (; enter; enter &= enter - 1) {
                int32_t blk = g0 + ihi__ctz64(enter), j0 = blk * IHI__BLOCK;
                cache->skip[blk] = 0;
                int32_t nq = j0 + IHI__BLOCK < cache->ns ? IHI__BLOCK : cache->ns - j0;
                double kmin = INFINITY, bb[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
                unsigned inm_was = cache->inm[blk], inm = 0, unk = 0, cvm = 0;
                uint32_t qgb = cache->qgb[blk];
                int32_t nin = 0;
                for (int32_t q = 0; q < nq; q++) {
                    int32_t j = j0 + q, i = sp[j];
                    double base_k = St + Sr * cache->rc[j];
                    double rs = Sr * (cache->brc[blk] - cache->rc[j]); /* see the panel blocks */
                    /* the commits checked since its lookup: for the block's box, if it was in ice
                     * then and the box was checked later (the box holds its disc) */
                    uint32_t since = cache->qg[j];
                    if ((inm_was >> q & 1u) && now - qgb < now - since)
                        since = qgb;
                    int in_ice = base_k < cache->ki[j] &&
                                 (since == now ||
                                  commits_miss(f, since,
                                               (const double[4]){cache->ix[j], cache->iy[j],
                                                                 cache->ix[j], cache->iy[j]},
                                               cache->ir[j]));
                    if (in_ice) {
                        cache->qg[j] = now;
                    } else if (FL[i] || base_k < cache->kc[j]) {
                        /* in ice itself, or the sample still in open water */
                        covered += FL[i];
                        cvm |= (unsigned)FL[i] << q;
                        if (base_k < cache->kc[j])
                            kmin = mind(kmin, cache->kc[j] + rs);
                        else
                            unk |= 1u << q;
                        continue;
                    } else {
                        double qx = w[i].x + Dc * w[i].nx, qy = w[i].y + Dc * w[i].ny;
                        double ex = s->x0 + qx * c - qy * sn, ey = s->y0 + qx * sn + qy * c;
                        double psi = ihi__channel_psi(&f->ch, ex, ey, &lk);
                        double mo = (-psi - qslack) * INV_LIP, mi = (psi - qslack) * INV_LIP;
                        cache->kc[j] = psi < -qslack ? base_k + mo : -INFINITY;
                        cache->ki[j] = psi > qslack ? base_k + mi : -INFINITY;
                        cache->ix[j] = ex, cache->iy[j] = ey;
                        cache->ir[j] = psi > qslack ? mi : 0.0;
                        cache->qg[j] = now;
                        if (!(psi > qslack)) {
                            int cv = psi > 0.0 || FL[i];
                            covered += cv;
                            cvm |= (unsigned)cv << q;
                            if (psi < -qslack)
                                kmin = mind(kmin, cache->kc[j] + rs);
                            else
                                unk |= 1u << q; /* at the edge: looked up again next time */
                            continue;
                        }
                    }
                    covered++; /* inside ice */
                    cvm |= 1u << q;
                    inm |= 1u << q, nin++;
                    kmin = mind(kmin, cache->ki[j] + rs);
                    double R = cache->ir[j];
                    bb[0] = mind(bb[0], cache->ix[j] - R), bb[1] = mind(bb[1], cache->iy[j] - R);
                    bb[2] = maxd(bb[2], cache->ix[j] + R), bb[3] = maxd(bb[3], cache->iy[j] + R);
                }
                cache->kbs[blk] = kmin;
                cache->cvm[blk] = cvm;
                cache->inm[blk] = inm;
                cache->unk[blk] = unk;
                cache->nin[blk] = nin;
                cache->qgb[blk] = now;
                memcpy(cache->bbs + 4 * blk, bb, sizeof bb);
            }
        }
        for (int32_t k = 0; k < ncontact; k++) { /* panels in ice in the skipped blocks */
            int32_t j = cache->sj[CL[k]];
            if (j < 0)
                continue;
            cache->flm[j / IHI__BLOCK] = 0;
            if (cache->skip[j / IHI__BLOCK] &&
                !(cache->inm[j / IHI__BLOCK] >> (j % IHI__BLOCK) & 1u))
                covered++;
        }
    }
    out->coverage = looked ? (double)covered / looked : 0.0;
    double hb = 0.0;
    if (out->coverage > 0.0) {
        double bx = s->x0 + hull->part.x_fwd * c, by = s->y0 + hull->part.x_fwd * sn;
        hb = ihi__ice_thickness(f, bx, by);
        if (!(hb > 0.0))
            return IHI_ERR_CALLBACK;
        if (pr->buoyancy == IHI_ICE_BUOYANCY_LINDQVIST) {
            double blen = cache ? cache->blen : ihi__ice_buoyancy_length(hull);
            ihi__ice_buoyancy(f, hull, s, hb, out->coverage, blen, out->buoyancy);
        } else if (pr->buoyancy == IHI_ICE_BUOYANCY_PANELS) {
            double bl = cache ? cache->bottom : ihi__ice_bottom_length(hull);
            if (ihi__ice_buoyancy_panels(f, hull, s, cache, FL, bl, out->buoyancy) != IHI_OK)
                return IHI_ERR_CALLBACK;
        }
        if (pr->clearing) {
            double ccos2 = cache ? cache->ccos2 : ihi__ice_clearing_cos2(f, hull);
            ihi__ice_clearing(f, hull, s, hb, out->coverage, ccos2, out->clearing);
        }
    }
    for (int k = 0; k < 3; k++)
        out->total[k] = out->breaking[k] + out->buoyancy[k] + out->clearing[k];
    out->cells_visited = lk.work;
    *nzones = nz;
    if (cache)
        cache->valid = 1;
    for (int k = 0; k < 3; k++)
        if (!isfinite(out->total[k]) || !isfinite(out->breaking[k]))
            return IHI_ERR_STEP_FAILED;
    if (cache && failure == IHI__EVAL_COMMIT_MEMO) {
        /* what a stage evaluation here gives: the same, with no zone failing (a stage does not
         * decide failure) */
        cache->memo = *out;
        cache->memo.failing_zones = 0;
        cache->memo_version = f->version;
        memcpy(cache->memo_pose, pose, sizeof pose);
        cache->memo_ok = 1;
    }
    return IHI_OK;
}
