/* umbilical_summary: see umbilical_summary.h. */
#include "umbilical_summary.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static gs_tension_stats stats(const double *x, size_t n)
{
    gs_tension_stats s = {0, 0, 0, 0};
    if (n == 0) return s;
    s.min_n = s.max_n = x[0];
    double sum = 0;
    for (size_t i = 0; i < n; i++) {
        sum += x[i];
        if (x[i] < s.min_n) s.min_n = x[i];
        if (x[i] > s.max_n) s.max_n = x[i];
    }
    s.mean_n = sum / (double)n;
    double v = 0;
    for (size_t i = 0; i < n; i++) v += (x[i] - s.mean_n) * (x[i] - s.mean_n);
    s.std_n = sqrt(v / (double)n);
    return s;
}

int gs_umbilical_summarise(const gs_cable_record *r, const gs_umbilical_settings *s, gs_umbilical_summary *out)
{
    static const gs_umbilical_settings zero;
    if (!s) s = &zero;
    memset(out, 0, sizeof *out);
    out->extreme_duration_s = s->extreme_duration_s > 0 ? s->extreme_duration_s : 10800.0;
    out->years_to_failure = INFINITY;
    out->min_bend_radius_m = INFINITY;
    out->min_bend_node = -1;
    out->min_bend_t_s = NAN;
    out->extreme_top.mpm = NAN;
    size_t n = r->n_steps;
    if (n == 0 || r->n_nodes < 2) return 0;
    out->n_nodes = r->n_nodes;
    out->length_m = r->length_m;
    /* the first step ends at dt, so the record spans n steps of dt */
    double dt = n > 1 ? (r->step_t_s[n - 1] - r->step_t_s[0]) / (double)(n - 1) : r->step_t_s[0];
    out->duration_s = dt * (double)n;
    out->top = stats(r->tension_top_n, n);
    out->bottom = stats(r->tension_bottom_n, n);
    if (gs_cable_events_find(r, &s->events, &out->events)) return -1;
    /* too few peaks leave the MPM NaN; that is an answer, not an error */
    gs_extremes_estimate(r->tension_top_n, n, dt, out->extreme_duration_s, &out->extreme_top);
    if (gs_rainflow_count(r->tension_top_n, n, &out->cycles, &out->n_cycles)) {
        gs_umbilical_summary_free(out);
        return -1;
    }
    out->tn = gs_tn_curve_resolve(&s->tn, out->top.mean_n);
    out->damage = gs_tn_damage(&out->tn, out->cycles, out->n_cycles);
    out->damage_per_hour = out->damage / (out->duration_s / 3600.0);
    if (out->damage_per_hour > 0) out->years_to_failure = 1.0 / (out->damage_per_hour * GS_HOURS_PER_YEAR);
    if (s->bending_stiffness_n_m2 > 0 && r->n_nodes >= 3) {
        out->has_bend = 1;
        out->min_bend_radius_m = gs_cable_min_bend_radius(r, &out->min_bend_t_s, &out->min_bend_node);
    }
    return 0;
}

void gs_umbilical_summary_free(gs_umbilical_summary *u)
{
    gs_cable_events_free(&u->events);
    free(u->cycles);
    u->cycles = NULL;
    u->n_cycles = 0;
}
