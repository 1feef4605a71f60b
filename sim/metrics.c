/* metrics: the paper's statistics from a record; see metrics.h. Standard
 * deviations are population ones (divide by n), over the output samples. */
#include "metrics.h"

#include <math.h>
#include <string.h>

#include "constants.h"

typedef struct acc2 {
    double n, sum, sum2;
} acc2;

static void acc_add(acc2 *a, double x)
{
    a->n += 1.0;
    a->sum += x;
    a->sum2 += x * x;
}

static double acc_mean(const acc2 *a) { return a->n > 0 ? a->sum / a->n : NAN; }

static double acc_std(const acc2 *a)
{
    if (a->n <= 0) return NAN;
    double m = a->sum / a->n, v = a->sum2 / a->n - m * m;
    return v > 0.0 ? sqrt(v) : 0.0;
}

static void body_moments(const gs_record *rec, int sg, double t0, double t1, int last, gs_moments *m, int *count)
{
    acc2 u = {0}, v = {0}, r = {0};
    for (size_t i = 0; i < rec->n; i++) {
        const gs_sample *s = &rec->samples[i];
        if (s->t_s < t0 - 1e-9 || (last ? s->t_s > t1 + 1e-9 : s->t_s >= t1 - 1e-9)) continue;
        const gs_body_state *b = sg ? &s->sg : &s->sf;
        acc_add(&u, b->u_m_s);
        acc_add(&v, b->v_m_s);
        acc_add(&r, b->r_rad_s);
    }
    m->u_mean_m_s = acc_mean(&u);
    m->u_std_m_s = acc_std(&u);
    m->v_mean_m_s = acc_mean(&v);
    m->v_std_m_s = acc_std(&v);
    m->r_mean_rad_s = acc_mean(&r);
    m->r_std_rad_s = acc_std(&r);
    *count = (int)u.n;
}

static void phase_stats(const gs_record *rec, const gs_sim_desc *d, gs_metrics *o)
{
    const gs_control_desc *c = &d->control;
    int n = c->schedule_len > 0 ? c->schedule_len : 1;
    o->n_phases = 0;
    for (int i = 0; i < n && o->n_phases < GS_PHASES_MAX; i++) {
        double t0 = c->schedule_len > 0 ? c->schedule[i].t_s : 0.0;
        double t1 = i + 1 < c->schedule_len ? c->schedule[i + 1].t_s : d->duration_s;
        if (t0 < 0.0) t0 = 0.0;
        if (t1 > d->duration_s) t1 = d->duration_s;
        if (t1 <= t0) continue;
        gs_phase_stats *p = &o->phases[o->n_phases++];
        p->t_start_s = t0;
        p->t_end_s = t1;
        p->rudder_rad = c->schedule_len > 0 ? c->schedule[i].rudder_rad : 0.0;
        int last = i + 1 >= n, cnt;
        body_moments(rec, 0, t0, t1, last, &p->sf, &cnt);
        body_moments(rec, 1, t0, t1, last, &p->sg, &p->samples);
    }
}

static double wrap(double a)
{
    double w = remainder(a, 2.0 * GS_PI);
    return w;
}

void gs_metrics_compute(const gs_record *rec, const gs_sim_desc *d, gs_metrics *o)
{
    memset(o, 0, sizeof *o);
    if (d->control.mode == GS_CONTROL_SCHEDULE) phase_stats(rec, d, o);
    acc2 esf = {0}, esg = {0}, eta = {0}, usg = {0}, usf = {0}, ssf = {0}, ssg = {0};
    for (size_t i = 0; i < rec->n; i++) {
        const gs_sample *s = &rec->samples[i];
        acc_add(&eta, s->wave_elevation_ref_m);
        acc_add(&usg, s->sg.u_m_s);
        acc_add(&usf, s->sf.u_m_s);
        if (d->control.mode == GS_CONTROL_HEADING_PID) {
            double ef = fabs(wrap(d->control.heading_target_rad - s->sf.heading_rad));
            double eg = fabs(wrap(d->control.heading_target_rad - s->sg.heading_rad));
            acc_add(&esf, ef);
            acc_add(&esg, eg);
            if (s->t_s >= GS_METRICS_SETTLE_S - 1e-9) {
                acc_add(&ssf, ef);
                acc_add(&ssg, eg);
            }
        }
    }
    if (d->control.mode == GS_CONTROL_HEADING_PID) {
        o->has_heading = 1;
        o->heading_target_rad = d->control.heading_target_rad;
        o->sf_mae_rad = acc_mean(&esf);
        o->sg_mae_rad = acc_mean(&esg);
        o->sf_mae_settled_rad = acc_mean(&ssf);
        o->sg_mae_settled_rad = acc_mean(&ssg);
    }
    const gs_step_stats *st = &rec->steps;
    o->rudder_mv_rad = st->control_updates > 0 ? st->rudder_abs_change_sum_rad / st->control_updates : 0.0;
    o->tension_mean_n = st->steps > 0 ? st->tension_sum_n / st->steps : NAN;
    o->tension_max_n = st->tension_max_n;
    o->slack_fraction = st->steps > 0 ? (double)st->slack_steps / st->steps : NAN;
    o->hs_realised_m = 4.0 * acc_std(&eta);
    o->hs_target_m = d->sea.hs_m;
    o->sg_speed_mean_m_s = acc_mean(&usg);
    o->sg_speed_std_m_s = acc_std(&usg);
    o->sf_speed_mean_m_s = acc_mean(&usf);
}
