/* tn_fatigue: fatigue damage of a tension history with a T-N curve
 *     N(R) = K / R^m,   R = tension range / reference (minimum) break load,
 * the form API RP 2SK and DNV-OS-E301 use for mooring lines, and the
 * Palmgren-Miner sum D = sum n_i / N(R_i) over rainflow-counted ranges.
 * The default curve is API RP 2SK's for six/multi-strand wire rope,
 * m = 4.09, log10 K = 3.20 - 2.79 Lm with Lm the mean tension over the
 * break load (the umbilical's load-bearing core is a 6x7 steel wire rope,
 * Li, Gu & Zhu 2025, sec. 1); docs/model.md gives the sources. */
#ifndef GS_TN_FATIGUE_H
#define GS_TN_FATIGUE_H

#include <stddef.h>

#include "rainflow.h"

/* API RP 2SK six/multi-strand wire rope */
#define GS_TN_WIRE_ROPE_M       4.09
#define GS_TN_WIRE_ROPE_LOGK_0  3.20
#define GS_TN_WIRE_ROPE_LOGK_LM (-2.79)
/* reference break load when the scene gives none: a 6 mm 6x7 fibre-core
 * rope of grade 1770, API Spec 9A / ISO 10425, Table C.1 */
#define GS_TN_DEFAULT_BREAK_LOAD_N 21.2e3

typedef struct gs_tn_curve {
    double m;            /* slope; 0 -> GS_TN_WIRE_ROPE_M */
    double k;            /* intercept K; 0 -> API RP 2SK wire rope at the record's Lm */
    double break_load_n; /* 0 -> GS_TN_DEFAULT_BREAK_LOAD_N */
} gs_tn_curve;

/* The curve with its defaults filled in; mean_tension_n sets Lm for the
 * default K. */
gs_tn_curve gs_tn_curve_resolve(const gs_tn_curve *c, double mean_tension_n);

/* Cycles to failure at tension range range_n (N = K / R^m; infinite at 0). */
double gs_tn_cycles_to_failure(const gs_tn_curve *c, double range_n);

/* Miner's sum of cycles (ranges in N) against the resolved curve c. */
double gs_tn_damage(const gs_tn_curve *c, const gs_rainflow_cycle *cycles, size_t n);

#define GS_HOURS_PER_YEAR 8766.0 /* 365.25 days */

#endif
