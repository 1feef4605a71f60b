/* control: what sets the rudder. Either a piecewise-constant schedule of
 * rudder angles (the paper's Eq. 44) or a discrete PID on the glider heading
 * with saturation, rate limit and anti-windup. The controller runs between
 * RK4 steps (zero-order hold): the rudder is constant within a step. */
#ifndef GS_CONTROL_H
#define GS_CONTROL_H

#include "error.h"

#define GS_SCHEDULE_MAX 64

typedef enum gs_control_mode { GS_CONTROL_SCHEDULE = 0, GS_CONTROL_HEADING_PID } gs_control_mode;

typedef struct gs_rudder_step {
    double t_s;        /* from this time on ... */
    double rudder_rad; /* ... hold this angle */
} gs_rudder_step;

typedef struct gs_control_desc {
    gs_control_mode mode;
    int schedule_len;                         /* 0: rudder 0 throughout */
    gs_rudder_step schedule[GS_SCHEDULE_MAX]; /* t_s increasing */
    double heading_target_rad;
    double kp;                    /* rad of rudder per rad of heading error */
    double ki;                    /* per rad s */
    double kd;                    /* per rad/s of yaw rate (derivative on measurement) */
    double rudder_max_rad;        /* 0 -> 50 deg */
    double rudder_rate_max_rad_s; /* 0 -> 30 deg/s */
    double sample_period_s;       /* 0 -> the sim step */
} gs_control_desc;

typedef struct gs_controller {
    gs_control_desc desc;
    double integral;   /* of heading error, rad s */
    double rudder_rad; /* current command */
    double next_sample_s;
} gs_controller;

gs_control_desc gs_control_desc_resolve(const gs_control_desc *d, double dt_s);
int gs_control_desc_check(const gs_control_desc *d, gs_error *err);
void gs_controller_init(gs_controller *c, const gs_control_desc *d);
/* Rudder angle to hold over [t, t + dt), given the SG heading and yaw rate. */
double gs_controller_update(gs_controller *c, double t_s, double dt_s, double heading_rad, double yaw_rate_rad_s);
/* The scheduled angle at time t (schedule mode). */
double gs_schedule_rudder(const gs_control_desc *d, double t_s);
/* Wraps an angle to (-pi, pi]. */
double gs_wrap_pi(double a_rad);

#endif
