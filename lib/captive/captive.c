/* Captive runs (seed: "captive run conditions"): the ship's motion is
 * imposed, as on a planar motion mechanism; the channel grows (one commit per
 * step, at the step's pose) and the ice forces there are recorded after it,
 * with no force feedback. */
#include <math.h>
#include <string.h>

#include "ice_forces/ice_internal.h"

void ihi_captive_def_init(ihi_captive_def *d, int32_t kind)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->kind = kind;
    d->speed = 1.0;
    d->period = 60.0;
    d->dt = 0.02;
    d->duration = 60.0;
}

static const ihi__field captive_fields[] = {
    IHI__FIELD(ihi_captive_def, speed),
    IHI__FIELD_IN(ihi_captive_def, amplitude, -1e4, 1e4),
    IHI__FIELD_IN(ihi_captive_def, yaw_amplitude, -IHI__PI, IHI__PI),
    IHI__FIELD_IN(ihi_captive_def, period, 0.0, 1e9),
    IHI__FIELD_IN(ihi_captive_def, radius, -1e7, 1e7),
    IHI__FIELD_IN(ihi_captive_def, x0, -1e8, 1e8),
    IHI__FIELD_IN(ihi_captive_def, y0, -1e8, 1e8),
    IHI__FIELD_IN(ihi_captive_def, psi0, -1e6, 1e6),
    IHI__FIELD_IN(ihi_captive_def, dt, 0.0, 60.0),
    IHI__FIELD(ihi_captive_def, duration),
    IHI__FIELD(ihi_captive_def, window_start),
};

static int32_t check(const ihi_captive_def *d, char *m, size_t c)
{
    if (d->struct_size != sizeof *d)
        return ihi__fail(m, c, IHI_ERR_STRUCT_SIZE, "captive def struct_size: call ihi_captive_def_init()");
    if (d->kind < IHI_CAPTIVE_STRAIGHT || d->kind > IHI_CAPTIVE_POSES)
        return ihi__fail(m, c, IHI_ERR_INVALID_KIND, "captive kind %d is not known", (int)d->kind);
    TRY(ihi__check_fields(m, c, d, captive_fields, IHI__COUNT(captive_fields)));
    int32_t st;
    if ((st = ihi__check_positive(m, c, "dt", d->dt)) || (st = ihi__check_positive(m, c, "duration", d->duration)) ||
        (st = ihi__check_range(m, c, "window_start", d->window_start, 0.0, d->duration, 0, 1)) ||
        (st = ihi__check_range(m, c, "speed", d->speed, -50.0, 50.0, 0, 0)))
        return st;
    if (d->duration / d->dt > 1e9)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "duration / dt exceeds 1e9 steps");
    if (d->kind >= IHI_CAPTIVE_PURE_SWAY && d->kind <= IHI_CAPTIVE_PMM)
        if ((st = ihi__check_positive(m, c, "period", d->period)))
            return st;
    if (d->kind == IHI_CAPTIVE_ROTATING_ARM && !(fabs(d->radius) > 0.0))
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "radius must not be 0");
    if (d->kind >= IHI_CAPTIVE_VELOCITIES) {
        if (!d->series_t || !d->series_a || !d->series_b || !d->series_c)
            return ihi__fail(m, c, IHI_ERR_NULL, "the time series arrays are required");
        if (d->series_count < 2)
            return ihi__fail(m, c, IHI_ERR_TOO_FEW, "series_count must be >= 2");
        for (int32_t i = 0; i < d->series_count; i++) {
            if (!isfinite(d->series_t[i]) || !isfinite(d->series_a[i]) ||
                !isfinite(d->series_b[i]) || !isfinite(d->series_c[i]))
                return ihi__fail(m, c, IHI_ERR_NOT_FINITE, "series row %d is not finite", (int)i);
            if (i > 0 && !(d->series_t[i] > d->series_t[i - 1]))
                return ihi__fail(m, c, IHI_ERR_NOT_MONOTONIC, "series_t must increase (row %d)", (int)i);
        }
    }
    if (d->record && d->record_capacity < 0)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "record_capacity must be >= 0");
    return IHI_OK;
}

static void interp(const ihi_captive_def *d, double t, double out[3])
{
    const double *T = d->series_t;
    int32_t n = d->series_count, k = 0;
    if (t <= T[0]) {
        out[0] = d->series_a[0], out[1] = d->series_b[0], out[2] = d->series_c[0];
        return;
    }
    if (t >= T[n - 1]) {
        out[0] = d->series_a[n - 1], out[1] = d->series_b[n - 1], out[2] = d->series_c[n - 1];
        return;
    }
    while (k + 1 < n && T[k + 1] < t)
        k++;
    double f = (t - T[k]) / (T[k + 1] - T[k]);
    out[0] = d->series_a[k] + f * (d->series_a[k + 1] - d->series_a[k]);
    out[1] = d->series_b[k] + f * (d->series_b[k + 1] - d->series_b[k]);
    out[2] = d->series_c[k] + f * (d->series_c[k + 1] - d->series_c[k]);
}

/* Imposed body velocities and heading at time t (all kinds but POSES). */
static void motion(const ihi_captive_def *d, double t, double *u, double *v, double *r, double *psi)
{
    double w = 2.0 * IHI__PI / (d->period > 0.0 ? d->period : 1.0);
    *u = d->speed, *v = 0.0, *r = 0.0, *psi = d->psi0;
    switch (d->kind) {
    case IHI_CAPTIVE_PURE_SWAY:
        *v = d->amplitude * w * cos(w * t);
        break;
    case IHI_CAPTIVE_PURE_YAW:
        *psi = d->psi0 + d->amplitude * sin(w * t);
        *r = d->amplitude * w * cos(w * t);
        break;
    case IHI_CAPTIVE_PMM:
        *v = d->amplitude * w * cos(w * t);
        *psi = d->psi0 + d->yaw_amplitude * sin(w * t);
        *r = d->yaw_amplitude * w * cos(w * t);
        break;
    case IHI_CAPTIVE_ROTATING_ARM:
        *r = d->speed / d->radius;
        *psi = d->psi0 + *r * t;
        break;
    case IHI_CAPTIVE_VELOCITIES: {
        double q[3];
        interp(d, t, q);
        *u = q[0], *v = q[1], *r = q[2];
        *psi = NAN; /* integrated by the caller */
        break;
    }
    default:
        break;
    }
}

/* Batch means (docs/theory.md 14): the window's steps are cut into IHI__BATCHES consecutive
 * batches of equal length; the batch means are close to independent when a batch is much longer
 * than the force's correlation time (a few breaks), and their spread gives the uncertainty of the
 * window's mean with Student's t for IHI__BATCHES - 1 degrees of freedom. */
#define IHI__BATCHES 10
#define IHI__T975_9 2.262 /* Student t, 97.5 % quantile, 9 degrees of freedom */

static int32_t captive_run(const ihi_hull *hull, ihi_ice_field *f, const ihi_captive_def *d,
                           ihi_captive_result *out);
static int32_t captive_steps(const ihi_hull *hull, ihi_ice_field *f, const ihi_captive_def *d,
                             ihi__panel_cache *cache, ihi_captive_result *out);

int32_t ihi_captive_run(const ihi_hull *hull, ihi_ice_field *f, const ihi_captive_def *d,
                        ihi_captive_result *out)
{
    ihi__begin();
    if (!hull || !f || !d || !out)
        return ihi__end(__func__, f ? f->err : NULL,
                        ihi__fail(NULL, 0, IHI_ERR_NULL, "%s is NULL",
                                  !hull ? "hull" : !f ? "field" : !d ? "def" : "result"));
    int32_t st = ihi__field_enter(f, IHI__FIELD_CHANGE, NULL);
    if (st)
        return ihi__end(__func__, NULL, st);
    ihi_hull *h = ihi__hull_retain((ihi_hull *)hull); /* the callbacks may destroy it */
    st = ihi__end(__func__, f->err, captive_run(h, f, d, out));
    ihi__hull_release(h);
    ihi__field_leave(f, IHI__FIELD_CHANGE);
    return st;
}

/* (the caller holds the field as its writer) */
static int32_t captive_run(const ihi_hull *hull, ihi_ice_field *f, const ihi_captive_def *d,
                           ihi_captive_result *out)
{
    if (out->struct_size != sizeof *out)
        return ihi__fail(NULL, 0, IHI_ERR_STRUCT_SIZE,
                         "result->struct_size is %u, expected sizeof(ihi_captive_result) = %u",
                         (unsigned)out->struct_size, (unsigned)sizeof *out);
    int32_t st = check(d, NULL, 0);
    if (st)
        return st;
    memset(out, 0, sizeof *out);
    out->struct_size = (uint32_t)sizeof *out;
    /* the panel cache of a ship's step, for the run: the same forces (a skip never changes a
     * result), the panels far from the ice left alone */
    ihi__panel_cache pc;
    if (ihi__panel_cache_init(&pc, &f->alloc, hull) != IHI_OK)
        return ihi__fail(NULL, 0, IHI_ERR_NOMEM,
                         "out of memory for the panel cache of %d panels; the field is unchanged",
                         (int)hull->n_nodes);
    ihi__panel_cache_bind(&pc, f);
    st = captive_steps(hull, f, d, &pc, out);
    ihi__panel_cache_free(&pc, &f->alloc);
    return st;
}

/* The steps of a captive run (captive_run has checked the def and cleared *out). */
static int32_t captive_steps(const ihi_hull *hull, ihi_ice_field *f, const ihi_captive_def *d,
                             ihi__panel_cache *cache, ihi_captive_result *out)
{
    int32_t st;
    ihi_state s = {0};
    s.x0 = d->x0, s.y0 = d->y0, s.psi = d->psi0;
    double sum[3] = {0}, sum2[3] = {0}, sb[3] = {0}, sy[3] = {0}, sc[3] = {0};
    long nwin = 0;
    int64_t nsteps = (int64_t)llround(d->duration / d->dt);
    /* the window's steps, and the batch each falls in */
    int64_t k0 = (int64_t)ceil((d->window_start - 1e-9) / d->dt);
    if (k0 < 0)
        k0 = 0;
    int64_t nw = nsteps - k0 + 1, per = nw / IHI__BATCHES;
    double bsum[IHI__BATCHES][3];
    memset(bsum, 0, sizeof bsum);
    for (int64_t k = 0; k <= nsteps; k++) {
        double t = k * d->dt;
        if (d->kind == IHI_CAPTIVE_POSES) {
            double q[3], q2[3], e = 1e-3 * d->dt;
            interp(d, t, q);
            interp(d, t + e, q2);
            double dx = (q2[0] - q[0]) / e, dy = (q2[1] - q[1]) / e;
            s.x0 = q[0], s.y0 = q[1], s.psi = q[2];
            s.u = dx * cos(q[2]) + dy * sin(q[2]);
            s.v = -dx * sin(q[2]) + dy * cos(q[2]);
            s.r = (q2[2] - q[2]) / e;
        } else {
            double u, v, r, psi;
            motion(d, t, &u, &v, &r, &psi);
            s.u = u, s.v = v, s.r = r;
            if (!isnan(psi))
                s.psi = psi;
        }
        s.t = t;
        /* the breaks at this pose first, then the forces on the field so committed: no force
         * includes ice the hull crushed or broke since the last step (theory 9) */
        ihi_ice_commit_result cr = {.struct_size = sizeof cr};
        st = ihi__ice_commit_cached(f, hull, &s, cache, &cr);
        if (st) {
            out->steps = (int32_t)k;
            return ihi__fail(NULL, 0, st, "the commit of step %lld at t = %g s: %s", (long long)k,
                             t, ihi__thread_msg());
        }
        out->breaks += cr.breaks;
        ihi_ice_forces fr = {.struct_size = sizeof fr};
        /* as ihi_ice_field_query (which also checks the grid's reach) */
        st = ihi__ice_query(f, hull, &s, cache, IHI__EVAL_QUERY, &fr);
        if (st) {
            /* the steps before stay committed in the field; *out counts them */
            out->steps = (int32_t)k;
            return ihi__fail(NULL, 0, st, "step %lld at t = %g s, (%g, %g) m: %s", (long long)k,
                             t, s.x0, s.y0, ihi__thread_msg());
        }
        if (d->record && out->recorded < d->record_capacity)
            d->record[out->recorded++] = fr;
        if (t >= d->window_start - 1e-9) {
            for (int i = 0; i < 3; i++) {
                sum[i] += fr.total[i];
                sum2[i] += fr.total[i] * fr.total[i];
                sb[i] += fr.breaking[i], sy[i] += fr.buoyancy[i], sc[i] += fr.clearing[i];
                if (fabs(fr.total[i]) > fabs(out->peak[i]))
                    out->peak[i] = fr.total[i];
            }
            if (per > 0 && (k - k0) / per < IHI__BATCHES)
                for (int i = 0; i < 3; i++)
                    bsum[(k - k0) / per][i] += fr.total[i];
            nwin++;
        }
        out->steps = (int32_t)k;
        if (k == nsteps)
            break;
        /* advance the pose: midpoint rule on the imposed velocities */
        if (d->kind != IHI_CAPTIVE_POSES) {
            double u, v, r, psi;
            motion(d, t + 0.5 * d->dt, &u, &v, &r, &psi);
            double pm = isnan(psi) ? s.psi + 0.5 * d->dt * r : psi;
            s.x0 += d->dt * (u * cos(pm) - v * sin(pm));
            s.y0 += d->dt * (u * sin(pm) + v * cos(pm));
            if (isnan(psi))
                s.psi += d->dt * r;
        }
    }
    for (int i = 0; i < 3; i++) {
        double m = nwin ? sum[i] / nwin : 0.0;
        out->mean[i] = m;
        out->std[i] = nwin ? sqrt(fmax(sum2[i] / nwin - m * m, 0.0)) : 0.0;
        out->mean_breaking[i] = nwin ? sb[i] / nwin : 0.0;
        out->mean_buoyancy[i] = nwin ? sy[i] / nwin : 0.0;
        out->mean_clearing[i] = nwin ? sc[i] / nwin : 0.0;
    }
    if (per >= 2) { /* at least two steps a batch */
        out->batches = IHI__BATCHES;
        for (int i = 0; i < 3; i++) {
            double bm = 0.0, v = 0.0;
            for (int b = 0; b < IHI__BATCHES; b++)
                bm += bsum[b][i] / (double)per / IHI__BATCHES;
            double c1 = 0.0, x[IHI__BATCHES];
            for (int b = 0; b < IHI__BATCHES; b++) {
                x[b] = bsum[b][i] / (double)per - bm;
                v += x[b] * x[b];
            }
            for (int b = 1; b < IHI__BATCHES; b++)
                c1 += x[b] * x[b - 1];
            /* batches that still correlate (the ice force remembers the channel over about a
             * hull length) understate the spread: inflate by the AR(1) factor (1 + rho)/(1 - rho)
             * of the batch means' lag-1 correlation, rho in [0, 0.9] */
            double rho = v > 0.0 ? ihi__clampd(c1 / v, 0.0, 0.9) : 0.0;
            v /= (double)(IHI__BATCHES - 1);
            out->ci95[i] = IHI__T975_9 * sqrt(v / IHI__BATCHES * (1.0 + rho) / (1.0 - rho));
        }
    }
    return IHI_OK;
}
