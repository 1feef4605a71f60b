/* sweep_results: what the finished cases of a sweep folder say, gathered
 * into results.csv (one row per case, fixed columns), timing.csv (wall
 * times, apart because they differ run to run) and, for a scatter diagram,
 * the occurrence-weighted climate summary (climate.json and a printed
 * table). Everything is read back from DIR/cases/<id>/ (summary.json and
 * case.json), so the tables do not depend on how, where or in how many
 * pieces the cases ran. */
#ifndef GS_SWEEP_RESULTS_H
#define GS_SWEEP_RESULTS_H

#include <stdio.h>

#include "sweep.h"

enum { GS_CASE_MISSING = 0, GS_CASE_OK = 1, GS_CASE_FAILED = 2 };

/* The result columns after status, in order, with where summary.json
 * keeps each value. Optional ones appear only when some case has them. */
typedef struct gs_sweep_column {
    const char *name;      /* results.csv header */
    const char *json_path; /* "umbilical.tension_max_n" */
    int optional;
    const char *units;     /* UDUNITS, for results.nc */
    const char *long_name; /* for results.nc */
} gs_sweep_column;

extern const gs_sweep_column GS_SWEEP_COLUMNS[];
extern const int GS_SWEEP_NCOLUMNS;

typedef struct gs_sweep_outcome {
    int state;
    char message[600]; /* failed cases: why */
    double *values;    /* GS_SWEEP_NCOLUMNS, NaN when absent */
    double duration_s; /* simulated time of the case */
    double wall_s;     /* NaN when unknown */
    char host[64];
} gs_sweep_outcome;

typedef struct gs_sweep_outcomes {
    int n;
    gs_sweep_outcome *o;
    int *has_column; /* per column: some case has it */
    int missing, failed;
    const char *first_missing; /* id */
} gs_sweep_outcomes;

/* Reads DIR/cases/<id>/ of every case. A case folder that cannot be read is
 * an error; a case not yet run is counted in missing. */
int gs_sweep_outcomes_read(const gs_sweep_cases *c, const char *dir, gs_sweep_outcomes *out, gs_error *err);
void gs_sweep_outcomes_free(gs_sweep_outcomes *o);

/* results.csv / timing.csv text (malloc'd). */
char *gs_sweep_results_csv(const gs_sweep_cases *c, const gs_sweep_outcomes *o, size_t *len);
char *gs_sweep_timing_csv(const gs_sweep_cases *c, const gs_sweep_outcomes *o, size_t *len);

/* The occurrence-weighted summary of a scatter sweep. Per bin the mean over
 * its finished seeds; expectations weight the bins that have a finished case
 * and renormalise by the weight they cover (weight_covered says how much). */
typedef struct gs_climate_month {
    double expected_sg_speed_m_s, probability_below, expected_slack_fraction;
} gs_climate_month;

typedef struct gs_climate {
    int nbins, cases_ok, cases_failed;
    double weight_covered;
    double speed_threshold_m_s;
    double expected_sg_speed_m_s;
    double probability_below; /* P(a case's mean SG speed < threshold) */
    double expected_slack_fraction;
    double expected_tension_max_n;
    double snap_loads_per_day;    /* NaN without snap_count */
    double annual_fatigue_damage; /* NaN without fatigue_damage_per_hour */
    double *bin_speed_m_s;        /* per bin: mean over seeds (NaN none finished) */
    double *bin_speed_spread_m_s; /* std between its seeds */
    double *bin_slack_fraction;
    double *bin_tension_max_n; /* mean of its seeds' maximum tension */
    int *bin_cases_ok;
    int has_months;
    gs_climate_month months[GS_SWEEP_MONTHS];
} gs_climate;

int gs_climate_compute(const gs_sweep *sw, const gs_sweep_cases *c, const gs_sweep_outcomes *o, gs_climate *out);
void gs_climate_free(gs_climate *cl);
void gs_climate_write_json(const gs_sweep *sw, const gs_climate *cl, FILE *f);
/* Adds the bin edges [lo, hi] to list (n entries, sorted by lo then hi,
 * room for one more) unless there; returns the new count. The rows and
 * columns of the Hs x period tables. */
int gs_sweep_edges_insert(double (*list)[2], int n, double lo, double hi);

/* The Hs x period table of mean speeds and weights, and the expectations. */
void gs_climate_print(const gs_sweep *sw, const gs_climate *cl, FILE *f);

#endif
