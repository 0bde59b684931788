/* The manoeuvre runner: orders, step loop, recording, metrics. */
#include <math.h>
#include <string.h>

#include "manoeuvres.h"
#include "ice_forces/ice_internal.h"
#include "motion_solver/ship_internal.h"

/* Call the observer with the ship held by the run as a reader (the observer may read and
 * query it; its setters, steps and runs are IHI_ERR_BUSY) and the run's ice field frozen (the
 * observer may query it, read its distances, edges and stats; its steps and commits are
 * IHI_ERR_BUSY). A ship or field the observer destroyed stops the run: they are freed when it
 * returns. */
static int32_t call_observer(ihi_ship *s, const ihi_run_def *d, int *stop)
{
    if (d->ice)
        atomic_fetch_add_explicit(&d->ice->frozen, 1, memory_order_relaxed);
    ihi__downgrade(&s->h);
    int32_t o = d->observer(s, &s->st, d->user_data);
    ihi__upgrade(&s->h);
    if (d->ice)
        atomic_fetch_sub_explicit(&d->ice->frozen, 1, memory_order_relaxed);
    if (ihi__orphaned(&s->h, 1) || (d->ice && ihi__orphaned(&d->ice->h, 1)))
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_CALLBACK,
                         "the observer destroyed the run's %s at t = %g s: the run stopped",
                         ihi__orphaned(&s->h, 1) ? "ship" : "ice field", s->st.t);
    if (o < 0)
        return ihi__fail(s->err, sizeof s->err, IHI_ERR_CALLBACK,
                         "the observer returned %d at t = %g s", (int)o, s->st.t);
    *stop = o > 0;
    return IHI_OK;
}

void ihi_run_def_init(ihi_run_def *d, int32_t kind)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->struct_size = (uint32_t)sizeof *d;
    d->kind = kind;
    d->dt = 0.05;
    d->max_time = 3600.0;
    d->rudder_angle = ihi__deg(kind == IHI_MANOEUVRE_ZIGZAG ? 20.0 : 35.0);
    d->heading_change = kind == IHI_MANOEUVRE_ZIGZAG ? ihi__deg(20.0) : 3.0 * IHI__PI;
    d->executes = 4;
    d->spiral_hold_time = 300.0;
    d->pullout_hold_time = 300.0;
    d->stride = 1;
    d->kp = 1.0;
    d->kd = 10.0;
    d->steady_window = 60.0;
}

static int32_t check_angle(const ihi_ship *s, char *m, size_t c, const char *what, double a)
{
    TRY(ihi__check_finite(m, c, what, a));
    double lim = ihi__ship_steer_limit(s);
    if (fabs(a) > lim)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "%s %g rad exceeds the steering limit %g rad",
                         what, a, lim);
    return IHI_OK;
}

static const ihi__field run_fields[] = {
    IHI__FIELD(ihi_run_def, dt),
    IHI__FIELD(ihi_run_def, max_time),
    IHI__FIELD_IN(ihi_run_def, approach_time, 0.0, 1e9),
    IHI__FIELD_IN(ihi_run_def, rudder_angle, -IHI__PI, IHI__PI),
    IHI__FIELD_IN(ihi_run_def, heading_change, -1e12, 1e12),
    IHI__FIELD_IN(ihi_run_def, spiral_hold_time, 0.0, 1e9),
    IHI__FIELD_IN(ihi_run_def, pullout_hold_time, 0.0, 1e9),
    IHI__FIELD_IN(ihi_run_def, heading_order, -1e6, 1e6),
    IHI__FIELD_IN(ihi_run_def, kp, -1e6, 1e6),
    IHI__FIELD_IN(ihi_run_def, ki, -1e6, 1e6),
    IHI__FIELD_IN(ihi_run_def, kd, -1e6, 1e6),
    IHI__FIELD_IN(ihi_run_def, lookahead, 0.0, 1e6),
    IHI__FIELD_IN(ihi_run_def, acceptance_radius, 0.0, 1e6),
    IHI__FIELD_IN(ihi_run_def, steady_window, 0.0, 1e9),
};

static int32_t run_def_check(const ihi_ship *s, const ihi_run_def *d, char *m, size_t c);

int32_t ihi_run_def_check(const ihi_ship *s, const ihi_run_def *d, char *m, size_t c)
{
    ihi__begin();
    return ihi__end(__func__, NULL, run_def_check(s, d, m, c));
}

static int32_t run_def_check(const ihi_ship *s, const ihi_run_def *d, char *m, size_t c)
{
    if (m && c)
        m[0] = '\0';
    if (!s || !d)
        return ihi__fail(m, c, IHI_ERR_NULL, "ship and def must be non-NULL");
    if (d->struct_size != sizeof *d)
        return ihi__fail(m, c, IHI_ERR_STRUCT_SIZE,
                         "run def struct_size is %u, expected %u: call ihi_run_def_init()",
                         (unsigned)d->struct_size, (unsigned)sizeof *d);
    if (d->kind < IHI_MANOEUVRE_STRAIGHT || d->kind > IHI_MANOEUVRE_STEADY)
        return ihi__fail(m, c, IHI_ERR_INVALID_KIND, "manoeuvre kind %d is not known",
                         (int)d->kind);
    TRY(ihi__check_fields(m, c, d, run_fields, IHI__COUNT(run_fields)));
    TRY(ihi__check_positive(m, c, "dt", d->dt));
    if (d->dt > s->max_dt)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "dt %g s exceeds the ship's max_dt %g s",
                         d->dt, s->max_dt);
    TRY(ihi__check_positive(m, c, "max_time", d->max_time));
    if (d->max_time / d->dt > 2.0e9)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "max_time / dt is more than 2e9 steps");
    TRY(ihi__check_nonneg(m, c, "approach_time", d->approach_time));
    if (d->buffer && d->capacity < 0)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "capacity must be >= 0");
    if (d->stride < 1)
        return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "stride must be >= 1, got %d",
                         (int)d->stride);
    int needs_rudder = d->kind != IHI_MANOEUVRE_STRAIGHT && d->kind != IHI_MANOEUVRE_STEADY;
    if (d->kind == IHI_MANOEUVRE_STEADY)
        TRY(ihi__check_positive(m, c, "steady_window", d->steady_window));
    if (needs_rudder && s->def.rudder.count == 0 && s->def.azimuth_count == 0)
        return ihi__fail(m, c, IHI_ERR_UNSUPPORTED,
                         "this manoeuvre needs a rudder or azimuthing units to steer with");
    switch (d->kind) {
    case IHI_MANOEUVRE_TURNING:
    case IHI_MANOEUVRE_PULLOUT:
        TRY(check_angle(s, m, c, "rudder_angle", d->rudder_angle));
        if (d->rudder_angle == 0.0)
            return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "rudder_angle must not be 0");
        if (d->kind == IHI_MANOEUVRE_TURNING)
            TRY(ihi__check_positive(m, c, "heading_change", d->heading_change));
        else
            TRY(ihi__check_positive(m, c, "pullout_hold_time", d->pullout_hold_time));
        break;
    case IHI_MANOEUVRE_ZIGZAG:
        TRY(check_angle(s, m, c, "rudder_angle", d->rudder_angle));
        if (d->rudder_angle == 0.0)
            return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "rudder_angle must not be 0");
        TRY(ihi__check_range(m, c, "heading_change", d->heading_change, 0.0, IHI__PI, 1, 1));
        if (d->executes < 2)
            return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE, "executes must be >= 2, got %d",
                             (int)d->executes);
        break;
    case IHI_MANOEUVRE_SPIRAL:
        if (!d->spiral_rudder)
            return ihi__fail(m, c, IHI_ERR_NULL, "spiral_rudder is NULL");
        if (d->spiral_count < 2)
            return ihi__fail(m, c, IHI_ERR_TOO_FEW, "spiral_count must be >= 2");
        for (int32_t i = 0; i < d->spiral_count; i++)
            TRY(check_angle(s, m, c, "spiral_rudder[i]", d->spiral_rudder[i]));
        TRY(ihi__check_positive(m, c, "spiral_hold_time", d->spiral_hold_time));
        break;
    case IHI_MANOEUVRE_SCHEDULE:
        if (!d->schedule_time || !d->schedule_rudder)
            return ihi__fail(m, c, IHI_ERR_NULL, "schedule_time and schedule_rudder are required");
        if (d->schedule_count < 1)
            return ihi__fail(m, c, IHI_ERR_TOO_FEW, "schedule_count must be >= 1");
        for (int32_t i = 0; i < d->schedule_count; i++) {
            TRY(ihi__check_nonneg(m, c, "schedule_time[i]", d->schedule_time[i]));
            if (i > 0 && !(d->schedule_time[i] > d->schedule_time[i - 1]))
                return ihi__fail(m, c, IHI_ERR_NOT_MONOTONIC,
                                 "schedule_time must increase strictly (row %d)", (int)i);
            TRY(check_angle(s, m, c, "schedule_rudder[i]", d->schedule_rudder[i]));
            if (d->schedule_rps) {
                TRY(ihi__check_finite(m, c, "schedule_rps[i]", d->schedule_rps[i]));
                if (fabs(d->schedule_rps[i]) > s->def.propeller.max_rps)
                    return ihi__fail(m, c, IHI_ERR_OUT_OF_RANGE,
                                     "schedule_rps[%d] = %g exceeds max_rps", (int)i,
                                     d->schedule_rps[i]);
            }
        }
        break;
    case IHI_MANOEUVRE_HEADING:
    case IHI_MANOEUVRE_TRACK:
        TRY(ihi__check_nonneg(m, c, "kp", d->kp));
        TRY(ihi__check_nonneg(m, c, "ki", d->ki));
        TRY(ihi__check_nonneg(m, c, "kd", d->kd));
        if (d->kind != IHI_MANOEUVRE_HEADING) {
            if (!d->waypoints_x || !d->waypoints_y)
                return ihi__fail(m, c, IHI_ERR_NULL, "waypoints are required");
            if (d->waypoint_count < 2)
                return ihi__fail(m, c, IHI_ERR_TOO_FEW, "waypoint_count must be >= 2");
            for (int32_t i = 0; i < d->waypoint_count; i++) {
                TRY(ihi__check_finite(m, c, "waypoints_x[i]", d->waypoints_x[i]));
                TRY(ihi__check_finite(m, c, "waypoints_y[i]", d->waypoints_y[i]));
                if (i > 0 && d->waypoints_x[i] == d->waypoints_x[i - 1] &&
                    d->waypoints_y[i] == d->waypoints_y[i - 1])
                    return ihi__fail(m, c, IHI_ERR_INCONSISTENT,
                                     "waypoints %d and %d coincide", (int)i - 1, (int)i);
            }
            TRY(ihi__check_positive(m, c, "lookahead", d->lookahead));
            TRY(ihi__check_positive(m, c, "acceptance_radius", d->acceptance_radius));
        }
        break;
    default:
        break;
    }
    return IHI_OK;
}

/* Linear interpolation of a threshold crossing between two samples. */
typedef struct sample {
    double t, x, y, h; /* h: signed heading change */
} sample;

static sample cross(sample a, sample b, double th)
{
    double f = (b.h != a.h) ? (th - a.h) / (b.h - a.h) : 1.0;
    sample s = {a.t + f * (b.t - a.t), a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), th};
    return s;
}

typedef struct runner {
    ihi_ship *s;
    const ihi_run_def *d;
    ihi_run_result *res;
    double t0;          /* run start */
    int executed;
    double ex, ey, epsi; /* execute origin */
    double side;        /* +1 starboard, -1 port */
    sample prev;
    int turn_mark;      /* next turning threshold index */
    double p360x, p360y;
    /* zig-zag */
    int reversals;
    double zz_sign;     /* sign of the current rudder order relative to side */
    double t_rev, peak, t_peak;
    int zz_done;
    double speed_integral;
    int32_t rec_count;
} runner;

static void record(runner *R, int force)
{
    const ihi_run_def *d = R->d;
    if (!d->buffer)
        return;
    /* the start state is sample 0; then every stride-th step */
    if (force)
        R->rec_count = 0;
    else if ((++R->rec_count % d->stride) != 0)
        return;
    if (R->res->samples < d->capacity)
        d->buffer[R->res->samples++] = R->s->st;
    else
        R->res->samples_dropped++;
}

static void execute(runner *R)
{
    ihi_ship *s = R->s;
    const ihi_run_def *d = R->d;
    R->executed = 1;
    R->res->t_execute = s->st.t;
    R->ex = s->st.x0, R->ey = s->st.y0, R->epsi = s->st.psi;
    R->side = d->rudder_angle < 0.0 ? -1.0 : 1.0;
    R->prev = (sample){s->st.t, s->st.x0, s->st.y0, 0.0};
    if (d->kind == IHI_MANOEUVRE_TURNING || d->kind == IHI_MANOEUVRE_ZIGZAG ||
        d->kind == IHI_MANOEUVRE_PULLOUT)
        ihi__ship_steer(s, d->rudder_angle);
    R->zz_sign = 1.0;
}

/* Turning metrics from the heading change h (positive to the turning side). */
static void turning_update(runner *R, sample cur)
{
    ihi_run_result *res = R->res;
    static const double th[4] = {0.5 * IHI__PI, IHI__PI, 2.0 * IHI__PI, 3.0 * IHI__PI};
    double c = cos(R->epsi), sn = sin(R->epsi);
    while (R->turn_mark < 4 && cur.h >= th[R->turn_mark]) {
        sample p = cross(R->prev, cur, th[R->turn_mark]);
        double dx = p.x - R->ex, dy = p.y - R->ey;
        double along = dx * c + dy * sn, lateral = R->side * (-dx * sn + dy * c);
        switch (R->turn_mark) {
        case 0:
            res->advance = along;
            res->transfer = lateral;
            res->time_to_90 = p.t - res->t_execute;
            res->valid |= IHI_METRIC_ADVANCE;
            break;
        case 1:
            res->tactical_diameter = lateral;
            res->time_to_180 = p.t - res->t_execute;
            res->valid |= IHI_METRIC_TACTICAL;
            break;
        case 2:
            R->p360x = p.x, R->p360y = p.y;
            break;
        default:
            res->steady_diameter = hypot(p.x - R->p360x, p.y - R->p360y);
            res->valid |= IHI_METRIC_STEADY;
            break;
        }
        R->turn_mark++;
    }
}

static void zigzag_update(runner *R, sample cur, double r)
{
    const ihi_run_def *d = R->d;
    ihi_run_result *res = R->res;
    ihi_ship *s = R->s;
    double psw = d->heading_change;
    /* after a reversal: track the excursion beyond the switch angle on the old side */
    if (R->reversals > 0 && !R->zz_done) {
        double exc = -R->zz_sign * cur.h; /* heading toward the side just left */
        if (exc > R->peak) {
            R->peak = exc;
            R->t_peak = cur.t;
        }
    }
    double target = R->zz_sign * cur.h; /* heading change toward the ordered side */
    if (target >= psw) {
        /* reverse the rudder */
        if (R->reversals == 1 || R->reversals == 2) {
            double os = R->peak - psw;
            if (R->reversals == 1) {
                res->overshoot1 = os, res->overshoot_time1 = R->t_peak - R->t_rev;
                res->valid |= IHI_METRIC_OVERSHOOT1;
            } else {
                res->overshoot2 = os, res->overshoot_time2 = R->t_peak - R->t_rev;
                res->valid |= IHI_METRIC_OVERSHOOT2;
            }
        }
        R->reversals++;
        if (R->reversals == 1)
            res->time_to_first_execute = cur.t - res->t_execute;
        if (R->reversals == 2)
            res->time_to_second_execute = cur.t - res->t_execute;
        R->zz_sign = -R->zz_sign;
        ihi__ship_steer(s, R->zz_sign * d->rudder_angle);
        R->t_rev = cur.t;
        R->peak = -INFINITY;
        if (R->reversals >= d->executes)
            R->zz_done = 1;
    }
    (void)r;
}

static int32_t ship_run(ihi_ship *s, const ihi_run_def *d, ihi_run_result *res);

int32_t ihi_ship_run(ihi_ship *s, const ihi_run_def *def, ihi_run_result *res)
{
    ihi__begin();
    if (!s || !def || !res)
        return ihi__end(__func__, s ? s->err : NULL,
                        ihi__fail(NULL, 0, IHI_ERR_NULL, "%s is NULL",
                                  !s ? "ship" : !def ? "def" : "result"));
    int32_t st = ihi__ship_enter(s, 1);
    if (st)
        return ihi__end(__func__, NULL, st);
    if (res->struct_size != sizeof *res)
        st = ihi__fail(NULL, 0, IHI_ERR_STRUCT_SIZE,
                       "result->struct_size is %u, expected sizeof(ihi_run_result) = %u",
                       (unsigned)res->struct_size, (unsigned)sizeof *res);
    if (st == IHI_OK)
        st = run_def_check(s, def, NULL, 0);
    if (st == IHI_OK) {
        /* the run works on its own copy: an observer that changes the caller's def (its ice
         * field, say) changes nothing in the run; the field is referenced for the run */
        ihi_run_def d = *def;
        if (d.ice)
            ihi__retain(&d.ice->h);
        st = ship_run(s, &d, res);
        if (d.ice)
            ihi__field_put(d.ice);
    }
    st = ihi__end(__func__, s->err, st);
    ihi__ship_leave(s, 1);
    return st;
}

static int32_t ship_run(ihi_ship *s, const ihi_run_def *d, ihi_run_result *res)
{
    memset(res, 0, sizeof *res);
    res->struct_size = (uint32_t)sizeof *res;

    runner R;
    memset(&R, 0, sizeof R);
    R.s = s, R.d = d, R.res = res, R.t0 = s->st.t;
    ihi__pid pid = {d->kp, d->ki, d->kd, 0.0, ihi__ship_steer_limit(s)};
    ihi__los los = {d->waypoints_x, d->waypoints_y, d->waypoint_count, 0, d->lookahead,
                    d->acceptance_radius, 0};
    int32_t spiral_i = 0, sched_i = 0, pull_phase = 0;
    double phase_t = 0.0, r_acc = 0.0, r_n = 0.0;
    int32_t st = IHI_OK;

    if (d->kind == IHI_MANOEUVRE_STRAIGHT || d->kind == IHI_MANOEUVRE_STEADY ||
        d->approach_time > 0.0)
        ihi__ship_steer(s, 0.0);
    double win_sum = 0.0, win_t0 = s->st.t, win_prev = -1.0;
    record(&R, 1);
    if (d->observer) {
        int stop = 0;
        TRY(call_observer(s, d, &stop));
        if (stop) {
            res->stopped = 1;
            return IHI_OK;
        }
    }
    if (d->approach_time <= 0.0)
        execute(&R);

    double t_end = R.t0 + d->max_time;
    while (s->st.t < t_end - 0.5 * d->dt) {
        double trun = s->st.t - R.t0;
        if (!R.executed && trun >= d->approach_time - 1e-9)
            execute(&R);
        if (R.executed) {
            double texe = s->st.t - res->t_execute;
            switch (d->kind) {
            case IHI_MANOEUVRE_SPIRAL:
                if (texe >= (spiral_i + 1) * d->spiral_hold_time - 1e-9) {
                    if (d->spiral_yaw_rate && spiral_i < d->spiral_count)
                        d->spiral_yaw_rate[spiral_i] = r_n > 0 ? r_acc / r_n : s->st.r;
                    spiral_i++;
                    r_acc = r_n = 0.0;
                }
                if (spiral_i >= d->spiral_count) {
                    res->completed = 1;
                    goto finish;
                }
                ihi__ship_steer(s, d->spiral_rudder[spiral_i]);
                break;
            case IHI_MANOEUVRE_PULLOUT:
                if (pull_phase == 0 && texe >= d->pullout_hold_time - 1e-9) {
                    res->pullout_yaw_rate = r_n > 0 ? r_acc / r_n : s->st.r;
                    ihi__ship_steer(s, 0.0);
                    pull_phase = 1;
                    phase_t = texe;
                    r_acc = r_n = 0.0;
                }
                if (pull_phase == 1 && texe - phase_t >= d->pullout_hold_time - 1e-9) {
                    res->pullout_residual_yaw_rate = r_n > 0 ? r_acc / r_n : s->st.r;
                    res->valid |= IHI_METRIC_PULLOUT;
                    res->completed = 1;
                    goto finish;
                }
                break;
            case IHI_MANOEUVRE_SCHEDULE:
                while (sched_i < d->schedule_count && texe >= d->schedule_time[sched_i] - 1e-9) {
                    ihi__ship_steer(s, d->schedule_rudder[sched_i]);
                    if (d->schedule_rps) {
                        s->prop_mode = IHI_PROPULSION_RPS;
                        s->prop_value = d->schedule_rps[sched_i];
                    }
                    sched_i++;
                }
                break;
            case IHI_MANOEUVRE_HEADING: {
                double e = ihi__wrap_pi(d->heading_order - s->st.psi);
                ihi__ship_steer(s, ihi__pid_rudder(&pid, e, s->st.r, d->dt));
                break;
            }
            case IHI_MANOEUVRE_TRACK: {
                double xte;
                double want = ihi__los_heading(&los, s->st.x0, s->st.y0, &xte);
                res->final_cross_track = xte;
                if (fabs(xte) > res->max_cross_track)
                    res->max_cross_track = fabs(xte);
                if (los.done) {
                    res->valid |= IHI_METRIC_TRACK_END;
                    res->completed = 1;
                    goto finish;
                }
                double e = ihi__wrap_pi(want - s->st.psi);
                ihi__ship_steer(s, ihi__pid_rudder(&pid, e, s->st.r, d->dt));
                break;
            }
            default:
                break;
            }
        }

        st = ihi__ship_step(s, d->ice, d->dt);
        if (st)
            break;
        res->steps++;
        res->mean_speed += hypot(s->st.u, s->st.v) * d->dt;
        /* steady averages over the last 20 % of a hold */
        double texe = s->st.t - res->t_execute;
        if (R.executed && d->kind == IHI_MANOEUVRE_SPIRAL &&
            texe - spiral_i * d->spiral_hold_time >= 0.8 * d->spiral_hold_time)
            r_acc += s->st.r, r_n += 1.0;
        if (R.executed && d->kind == IHI_MANOEUVRE_PULLOUT &&
            texe - (pull_phase ? phase_t : 0.0) >= 0.8 * d->pullout_hold_time)
            r_acc += s->st.r, r_n += 1.0;
        if (d->kind == IHI_MANOEUVRE_STEADY) {
            /* windows of mean speed: settled when two in a row agree within 1 %, stalled below
             * 0.05 m/s */
            win_sum += hypot(s->st.u, s->st.v) * d->dt;
            if (s->st.t - win_t0 >= d->steady_window - 1e-9) {
                double mean = win_sum / (s->st.t - win_t0);
                win_sum = 0.0, win_t0 = s->st.t;
                if (mean < 0.05 || (win_prev >= 0.0 && fabs(mean - win_prev) < 0.01 * mean)) {
                    res->steady_speed = mean < 0.05 ? 0.0 : mean;
                    res->valid |= IHI_METRIC_STEADY_SPEED;
                    res->completed = 1;
                    record(&R, 0);
                    goto finish;
                }
                win_prev = mean;
            }
        }
        if (R.executed) {
            sample cur = {s->st.t, s->st.x0, s->st.y0, R.side * (s->st.psi - R.epsi)};
            if (d->kind == IHI_MANOEUVRE_TURNING) {
                turning_update(&R, cur);
                if (cur.h >= d->heading_change) {
                    R.prev = cur;
                    record(&R, 0);
                    res->completed = 1;
                    goto finish;
                }
            } else if (d->kind == IHI_MANOEUVRE_ZIGZAG) {
                zigzag_update(&R, cur, s->st.r);
                /* end once the heading turns back after the last reversal */
                if (R.zz_done && R.zz_sign * R.side * s->st.r > 0.0) {
                    R.prev = cur;
                    record(&R, 0);
                    res->completed = 1;
                    goto finish;
                }
            }
            R.prev = cur;
        }
        record(&R, 0);
        if (d->observer) {
            int stop = 0;
            st = call_observer(s, d, &stop);
            if (st)
                break;
            if (stop) {
                res->stopped = 1;
                break;
            }
        }
    }
finish:
    if (d->kind == IHI_MANOEUVRE_TURNING && R.executed) {
        res->steady_speed = hypot(s->st.u, s->st.v);
        res->steady_yaw_rate = s->st.r;
        /* only a turn that got round (heading_change reached) and still moves has a steady
         * state: one that stalled or ran out of time reports its last speed and yaw rate,
         * without the valid bit */
        if (!(res->valid & IHI_METRIC_STEADY) && res->completed && res->steady_speed >= 0.05 &&
            fabs(s->st.r) > 1e-9 && R.turn_mark >= 2) {
            res->steady_diameter = 2.0 * res->steady_speed / fabs(s->st.r);
            res->valid |= IHI_METRIC_STEADY;
        }
    }
    if (d->kind == IHI_MANOEUVRE_SPIRAL && d->spiral_yaw_rate && spiral_i >= d->spiral_count) {
        /* loop width: spread of the rudder angles at which r crosses zero on each monotone sweep */
        double lo = INFINITY, hi = -INFINITY;
        for (int32_t i = 1; i < d->spiral_count; i++) {
            double r0 = d->spiral_yaw_rate[i - 1], r1 = d->spiral_yaw_rate[i];
            if ((r0 > 0.0) != (r1 > 0.0) && r1 != r0) {
                double dz = d->spiral_rudder[i - 1] +
                            (d->spiral_rudder[i] - d->spiral_rudder[i - 1]) * r0 / (r0 - r1);
                lo = fmin(lo, dz), hi = fmax(hi, dz);
            }
        }
        if (hi >= lo) {
            res->spiral_loop_width = hi - lo;
            res->valid |= IHI_METRIC_SPIRAL_LOOP;
        }
    }
    double elapsed = s->st.t - R.t0;
    res->mean_speed = elapsed > 0.0 ? res->mean_speed / elapsed : hypot(s->st.u, s->st.v);
    return st;
}
