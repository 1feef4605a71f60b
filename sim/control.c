/* control: rudder schedule and heading PID; see control.h. */
#include "control.h"

#include <math.h>
#include <string.h>

#include "constants.h"

double gs_wrap_pi(double a)
{
    double w = remainder(a, 2.0 * GS_PI);
    return w <= -GS_PI ? w + 2.0 * GS_PI : w;
}

gs_control_desc gs_control_desc_resolve(const gs_control_desc *d, double dt_s)
{
    gs_control_desc r = *d;
    if (r.rudder_max_rad == 0.0) r.rudder_max_rad = 50.0 * GS_DEG;
    if (r.rudder_rate_max_rad_s == 0.0) r.rudder_rate_max_rad_s = 30.0 * GS_DEG;
    if (r.sample_period_s == 0.0) r.sample_period_s = dt_s;
    if (r.mode == GS_CONTROL_HEADING_PID && r.kp == 0.0 && r.ki == 0.0 && r.kd == 0.0) {
        /* choice: gains calibrated at condition A (docs/validation.md) */
        r.kp = 1.5;
        r.ki = 0.03;
        r.kd = 2.0;
    }
    return r;
}

int gs_control_desc_check(const gs_control_desc *d, gs_error *err)
{
    if (d->schedule_len < 0 || d->schedule_len > GS_SCHEDULE_MAX)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "control.schedule", "at most %d entries", GS_SCHEDULE_MAX);
    for (int i = 0; i < d->schedule_len; i++) {
        if (!isfinite(d->schedule[i].t_s) || !isfinite(d->schedule[i].rudder_rad))
            return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "control.schedule", "entry %d is not finite", i + 1);
        if (i > 0 && !(d->schedule[i].t_s > d->schedule[i - 1].t_s))
            return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "control.schedule", "times must increase (entry %d)",
                                i + 1);
        if (fabs(d->schedule[i].rudder_rad) > 90.0 * GS_DEG)
            return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "control.schedule", "entry %d: rudder beyond +/-90 deg",
                                i + 1);
    }
    const struct {
        const char *key;
        double v, lo, hi;
    } f[] = {
        {"control.heading_target_deg", d->heading_target_rad / GS_DEG, -360.0, 360.0},
        {"control.kp", d->kp, 0.0, 1e3},
        {"control.ki", d->ki, 0.0, 1e3},
        {"control.kd", d->kd, 0.0, 1e3},
        {"control.rudder_max_deg", d->rudder_max_rad / GS_DEG, 0.1, 90.0},
        {"control.rudder_rate_max_deg_s", d->rudder_rate_max_rad_s / GS_DEG, 0.01, 1e4},
        {"control.sample_period_s", d->sample_period_s, 1e-6, 60.0},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!isfinite(f[i].v) || f[i].v < f[i].lo || f[i].v > f[i].hi)
            return gs_error_set(err, GS_ERR_INPUT, NULL, 0, f[i].key, "must be in [%g, %g], got %.10g", f[i].lo,
                                f[i].hi, f[i].v);
    return 0;
}

void gs_controller_init(gs_controller *c, const gs_control_desc *d)
{
    memset(c, 0, sizeof *c);
    c->desc = *d;
    c->rudder_rad = d->mode == GS_CONTROL_SCHEDULE ? gs_schedule_rudder(d, 0.0) : 0.0;
    c->next_sample_s = 0.0;
}

double gs_schedule_rudder(const gs_control_desc *d, double t)
{
    double r = 0.0;
    for (int i = 0; i < d->schedule_len && d->schedule[i].t_s <= t + 1e-9; i++) r = d->schedule[i].rudder_rad;
    return r;
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

/* Discrete PID, derivative on the measured yaw rate (no kick on target
 * changes), integral clamped so that ki * integral alone never exceeds the
 * rudder limit, and integration paused while the output saturates against
 * the error (conditional-integration anti-windup). */
static double pid_update(gs_controller *c, double ts, double heading, double yaw_rate)
{
    const gs_control_desc *d = &c->desc;
    double e = gs_wrap_pi(d->heading_target_rad - heading);
    double u_unsat = d->kp * e + d->ki * c->integral - d->kd * yaw_rate;
    double u = clamp(u_unsat, -d->rudder_max_rad, d->rudder_max_rad);
    int pushing_further = (u != u_unsat) && ((e > 0.0) == (u_unsat > 0.0));
    if (!pushing_further && d->ki > 0.0) {
        c->integral += e * ts;
        double lim = d->rudder_max_rad / d->ki;
        c->integral = clamp(c->integral, -lim, lim);
    }
    return u;
}

double gs_controller_update(gs_controller *c, double t, double dt, double heading, double yaw_rate)
{
    const gs_control_desc *d = &c->desc;
    if (d->mode == GS_CONTROL_SCHEDULE) {
        c->rudder_rad = gs_schedule_rudder(d, t);
        return c->rudder_rad;
    }
    if (t + 1e-9 < c->next_sample_s) return c->rudder_rad;
    c->next_sample_s += d->sample_period_s;
    double ts = d->sample_period_s;
    double want = pid_update(c, ts, heading, yaw_rate);
    double step = d->rudder_rate_max_rad_s * (ts > dt ? ts : dt);
    c->rudder_rad += clamp(want - c->rudder_rad, -step, step);
    return c->rudder_rad;
}
