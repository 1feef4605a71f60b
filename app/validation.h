/* validation: the paper's scenes run over several seeds and set beside the
 * paper's numbers (Li, Gu & Zhu 2025: Sec. 3.2.1's 0.161 m/s, Table 6,
 * Table 7). Used by `glidesim validate`, by `glidesim report` and by the
 * validation test; docs/validation.md holds its output. */
#ifndef GS_VALIDATION_H
#define GS_VALIDATION_H

#include <stdio.h>

#include "../sim/error.h"

#define GS_VAL_CONDITIONS 4 /* A, B, C, D */
#define GS_VAL_PHASES     2 /* rudder +20, then -50 */
#define GS_VAL_SEEDS_MAX  64

/* mean over seeds and the spread (standard deviation) between seeds */
typedef struct gs_val_stat {
    double mean, spread;
} gs_val_stat;

typedef struct gs_val_turning {
    double rudder_deg;
    gs_val_stat u_mean, u_std, r_mean, r_std, v_mean, v_std; /* SG; SI (r in rad/s) */
    gs_val_stat radius_m;                                    /* u_mean / r_mean */
} gs_val_turning;

typedef struct gs_val_heading {
    gs_val_stat sf_mae_deg, sg_mae_deg, mv_deg;
    gs_val_stat sf_mae_settled_deg, sg_mae_settled_deg; /* t >= 30 s */
} gs_val_heading;

typedef struct gs_validation {
    int seeds;
    gs_val_stat longitudinal_u; /* SG mean surge speed, condition A, rudder 0 */
    gs_val_stat longitudinal_slack;
    gs_val_turning turning[GS_VAL_CONDITIONS][GS_VAL_PHASES];
    gs_val_stat centroid_north_m[GS_VAL_CONDITIONS], centroid_east_m[GS_VAL_CONDITIONS];
    gs_val_stat turning_slack[GS_VAL_CONDITIONS], turning_tmax_n[GS_VAL_CONDITIONS];
    gs_val_heading heading[GS_VAL_CONDITIONS];
    gs_val_stat hs_realised[GS_VAL_CONDITIONS];
} gs_validation;

/* The paper's values (Table 6 yaw rates read as rad/s, physics notes). */
typedef struct gs_paper_turning {
    double u_mean, u_std, r_mean, r_std, v_mean, v_std;
} gs_paper_turning;
extern const gs_paper_turning GS_PAPER_TABLE6[GS_VAL_CONDITIONS][GS_VAL_PHASES];
extern const double GS_PAPER_TABLE7[GS_VAL_CONDITIONS][3]; /* SF MAE, SG MAE, MV (deg) */
extern const double GS_PAPER_LONGITUDINAL_U;               /* 0.161 m/s */

/* Progress: done of total runs, what runs now. Called before each run and
 * during it (at the simulation's progress rate); a nonzero return stops the
 * validation (a signal: see interrupt.h), which then fails. */
typedef int (*gs_val_progress_fn)(void *user, int done, int total, const char *what);

/* Runs scene_dir/{longitudinal_A, turning_A..D, heading_A..D}.yaml with seeds
 * 1..seeds. Returns 0 or -1 with err. */
int gs_validation_run(gs_validation *v, const char *scene_dir, int seeds, gs_val_progress_fn progress, void *user,
                      gs_error *err);

/* The comparison as Markdown tables (the body of docs/validation.md). */
void gs_validation_write_markdown(const gs_validation *v, FILE *f);

#endif
