/* metrics: the paper's statistics computed from a record: per rudder phase
 * mean/std of u, v, r for both bodies (Table 6), heading MAE and rudder MV
 * (Table 7), umbilical tension statistics, and the realised Hs of the sea. */
#ifndef GS_METRICS_H
#define GS_METRICS_H

#include "record.h"
#include "sim.h"

#define GS_PHASES_MAX GS_SCHEDULE_MAX
/* Heading MAE is also given without the initial turn onto the target: the
 * vehicle starts at rest with little rudder authority, and the first ~10-30 s
 * dominate a whole-run MAE (physics notes (j)). */
#define GS_METRICS_SETTLE_S 30.0

typedef struct gs_moments {
    double u_mean_m_s, u_std_m_s;
    double v_mean_m_s, v_std_m_s;
    double r_mean_rad_s, r_std_rad_s;
} gs_moments;

typedef struct gs_phase_stats {
    double t_start_s, t_end_s;
    double rudder_rad;
    int samples;
    gs_moments sf, sg;
} gs_phase_stats;

typedef struct gs_metrics {
    int n_phases; /* schedule mode only */
    gs_phase_stats phases[GS_PHASES_MAX];
    int has_heading; /* heading-PID mode */
    double heading_target_rad;
    double sf_mae_rad, sg_mae_rad;                 /* over the whole run */
    double sf_mae_settled_rad, sg_mae_settled_rad; /* from GS_METRICS_SETTLE_S on */
    double rudder_mv_rad;                          /* mean |delta_k - delta_k-1| per control sample */
    double tension_mean_n, tension_max_n, slack_fraction;
    double hs_realised_m; /* 4 sigma of the elevation at the origin */
    double hs_target_m;
    double sg_speed_mean_m_s; /* mean surge speed over the whole run */
    double sg_speed_std_m_s;  /* its standard deviation over the output samples */
    double sf_speed_mean_m_s;
} gs_metrics;

void gs_metrics_compute(const gs_record *rec, const gs_sim_desc *desc, gs_metrics *out);

#endif
