/// @file manoeuvre.h
/// Standard manoeuvres with their metrics (IMO MSC.137(76) definitions),
/// autopilots, and trajectory recording. A run starts from the ship's current
/// state and leaves the ship in its final state. Nothing is allocated per step.
#ifndef IHI_MANOEUVRE_H
#define IHI_MANOEUVRE_H

#include "common.h"
#include "ship.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Manoeuvre kinds.
enum {
    IHI_MANOEUVRE_STRAIGHT = 0,  ///< rudder amidships for max_time
    IHI_MANOEUVRE_TURNING = 1,   ///< rudder_angle held until heading_change
    IHI_MANOEUVRE_ZIGZAG = 2,    ///< Kempf: +-rudder_angle switched at +-heading_change
    IHI_MANOEUVRE_SPIRAL = 3,    ///< Dieudonne: each spiral_rudder held spiral_hold_time
    IHI_MANOEUVRE_PULLOUT = 4,   ///< rudder_angle for pullout_hold_time, then 0 for as long
    IHI_MANOEUVRE_SCHEDULE = 5,  ///< piecewise-constant rudder (and rps) orders in time
    IHI_MANOEUVRE_HEADING = 6,   ///< PID heading autopilot to heading_order
    IHI_MANOEUVRE_TRACK = 7,     ///< line-of-sight track following through waypoints
    IHI_MANOEUVRE_STEADY = 8     ///< straight until the speed settles (h-v curves); see steady_window
};

/// Bits of ihi_run_result.valid: which metrics the run determined.
enum {
    IHI_METRIC_ADVANCE = 1,    ///< advance, transfer, time_to_90
    IHI_METRIC_TACTICAL = 2,   ///< tactical_diameter, time_to_180
    IHI_METRIC_STEADY = 4,     ///< steady_diameter, steady_speed, steady_yaw_rate
    IHI_METRIC_OVERSHOOT1 = 8,
    IHI_METRIC_OVERSHOOT2 = 16,
    IHI_METRIC_SPIRAL_LOOP = 32,
    IHI_METRIC_PULLOUT = 64,
    IHI_METRIC_TRACK_END = 128, ///< the last waypoint was reached
    IHI_METRIC_STEADY_SPEED = 256 ///< steady_speed of a STEADY run (0 if it stalled)
};

/// Called after the start state and after every accepted step. Return 0 to
/// continue, > 0 to stop the run early (status IHI_OK, result.stopped = 1),
/// < 0 to abort (IHI_ERR_CALLBACK). The running simulation cannot be changed
/// from here: the ship's setters, steps and runs, and steps and commits in the
/// run's ice field, return IHI_ERR_BUSY. Reads and queries of both are
/// allowed. Destroying the ship or the field here stops the run with
/// IHI_ERR_CALLBACK (they are freed when the run returns); changing the
/// caller's run def changes nothing (the run works on a copy).
typedef int32_t (*ihi_observer_fn)(const ihi_ship *ship, const ihi_state *state, void *user_data);

typedef struct ihi_run_def {
    uint32_t struct_size;     ///< set by ihi_run_def_init()
    int32_t kind;             ///< IHI_MANOEUVRE_*
    double dt;                ///< time step, s (> 0, <= the ship's max_dt)
    double max_time;          ///< the run stops at this time after its start, s (> 0)
    double approach_time;     ///< straight running before the execute, s (>= 0)
    double rudder_angle;      ///< turning, pull-out: angle (+ starboard); zig-zag: amplitude, sign = first side
    double heading_change;    ///< zig-zag switch angle (> 0); turning: stop after this change (> 0)
    int32_t executes;         ///< zig-zag: rudder reversals before the run ends (>= 2)
    const double *spiral_rudder;   ///< spiral: rudder angles in order (rad)
    int32_t spiral_count;
    double spiral_hold_time;       ///< s per angle
    double *spiral_yaw_rate;       ///< out: steady r per angle (caller array of spiral_count), may be NULL
    double pullout_hold_time;      ///< s
    const double *schedule_time;   ///< schedule: times after the start, s, strictly increasing
    const double *schedule_rudder; ///< rudder orders, rad
    const double *schedule_rps;    ///< rps orders (NULL: propulsion unchanged)
    int32_t schedule_count;
    double heading_order;     ///< heading autopilot set point, rad
    double kp, ki, kd;        ///< PID gains: rad per rad, rad per rad s, rad s per rad
    const double *waypoints_x, *waypoints_y; ///< track: earth-fixed waypoints, m
    int32_t waypoint_count;   ///< >= 2
    double lookahead;         ///< line-of-sight distance, m (> 0)
    double acceptance_radius; ///< switch to the next leg within this distance, m (> 0)
    double steady_window;     ///< STEADY: averaging window, s (> 0); the run ends when two windows'
                              ///< mean speeds differ by less than 1 % (or the ship stalls below 0.05 m/s)
    ihi_state *buffer;        ///< optional trajectory buffer
    int32_t capacity;         ///< its capacity (samples)
    int32_t stride;           ///< record every stride-th step (>= 1)
    ihi_observer_fn observer; ///< optional
    void *user_data;
    ihi_ice_field *ice;       ///< optional ice field (borrowed for the run); NULL = open water
} ihi_run_def;

typedef struct ihi_run_result {
    uint32_t struct_size;       ///< caller sets sizeof(ihi_run_result)
    int32_t steps;              ///< accepted steps
    int32_t samples;            ///< states written to the buffer
    int32_t samples_dropped;    ///< states that did not fit in the buffer
    int32_t stopped;            ///< 1 if the observer stopped the run
    int32_t completed;          ///< 1 if the manoeuvre reached its end criterion before max_time
    int32_t valid;              ///< IHI_METRIC_* bits
    double t_execute;           ///< time of the execute, s
    double advance, transfer;   ///< at 90 deg heading change, m (transfer > 0 to the turning side)
    double tactical_diameter;   ///< transfer at 180 deg, m
    double steady_diameter;     ///< distance between the positions at 360 and 540 deg, or 2 U / |r| at the end, m
    double steady_speed;        ///< m/s at the end of the turn, or of a STEADY run
    double steady_yaw_rate;     ///< rad/s at the end of the turn
    double time_to_90, time_to_180; ///< s after the execute
    double overshoot1, overshoot2;  ///< zig-zag overshoot angles, rad
    double overshoot_time1, overshoot_time2; ///< from the reversal to the extreme heading, s
    double time_to_first_execute;   ///< zig-zag: execute to first rudder reversal, s
    double time_to_second_execute;  ///< execute to the second reversal, s
    double spiral_loop_width;       ///< rudder range of the hysteresis loop, rad
    double pullout_yaw_rate;        ///< steady r before the pull-out, rad/s
    double pullout_residual_yaw_rate; ///< r at the end of the pull-out, rad/s
    double mean_speed;              ///< time average of U over the run, m/s
    double max_cross_track;         ///< track autopilot: largest |cross-track error|, m
    double final_cross_track;       ///< at the end, m
} ihi_run_result;

/// Fill *def with defaults for `kind`: dt 0.05 s, max_time 3600 s, turning 35 deg to
/// 540 deg, zig-zag 20/20 with 4 reversals, stride 1, PID 1.0/0.0/10.0,
/// lookahead 0 (must be set for the track autopilot).
IHI_API void ihi_run_def_init(ihi_run_def *def, int32_t kind);

/// Validate a run def for this ship; message as ihi_hull_def_check().
IHI_API int32_t ihi_run_def_check(const ihi_ship *ship, const ihi_run_def *def, char *msg,
                                  size_t capacity);

/// Run the manoeuvre. On a failed step the run stops with that status, the
/// ship in the last good state and *result filled up to there.
IHI_API int32_t ihi_ship_run(ihi_ship *ship, const ihi_run_def *def, ihi_run_result *result);

#ifdef __cplusplus
}
#endif
#endif
