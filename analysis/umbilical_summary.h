/* umbilical_summary: everything summary.json's umbilical block, the
 * `glidesim umbilical` table and the report say about a cable record, in one
 * struct: end-tension statistics at the step rate, slack and snap events,
 * the most probable maximum of the top tension for a sea state, rainflow
 * fatigue of the top tension with a T-N curve, and the tightest bend. */
#ifndef GS_UMBILICAL_SUMMARY_H
#define GS_UMBILICAL_SUMMARY_H

#include <stddef.h>

#include "cable_events.h"
#include "cable_record.h"
#include "extremes.h"
#include "rainflow.h"
#include "tn_fatigue.h"

typedef struct gs_umbilical_settings {
    gs_tn_curve tn;                  /* zero fields: the documented defaults */
    gs_cable_events_settings events; /* zero: defaults */
    double extreme_duration_s;       /* 0 -> 3 h (10800 s) */
    double bending_stiffness_n_m2;   /* > 0: the minimum bend radius is reported */
} gs_umbilical_settings;

typedef struct gs_tension_stats {
    double mean_n, std_n, min_n, max_n;
} gs_tension_stats;

typedef struct gs_umbilical_summary {
    int n_nodes;
    double length_m;
    double duration_s; /* of the step record */
    gs_tension_stats top, bottom;
    gs_cable_events events;
    gs_extreme_estimate extreme_top; /* mpm over extreme_duration_s */
    double extreme_duration_s;
    /* fatigue of the top tension */
    gs_tn_curve tn; /* resolved */
    size_t n_cycles;
    gs_rainflow_cycle *cycles; /* malloc'd */
    double damage;             /* over the record */
    double damage_per_hour;
    double years_to_failure; /* infinite when no damage */
    /* bend, when EI > 0 and the cable has interior nodes */
    int has_bend;
    double min_bend_radius_m, min_bend_t_s;
    int min_bend_node;
} gs_umbilical_summary;

/* Returns 0, or -1 when out of memory. A record without steps gives a
 * summary of zeros (n_nodes 0). */
int gs_umbilical_summarise(const gs_cable_record *r, const gs_umbilical_settings *s, gs_umbilical_summary *out);
void gs_umbilical_summary_free(gs_umbilical_summary *u);

#endif
