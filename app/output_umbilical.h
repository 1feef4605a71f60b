/* output_umbilical: summary.json's "umbilical" object — the tension
 * statistics the paper comparison has always had (tension_mean_n,
 * tension_max_n, slack_fraction) followed by the cable inspection of
 * analysis/umbilical_summary.h: end-tension statistics, slack and snap
 * events, the 3-h most probable maximum, T-N fatigue and the tightest bend.
 * docs/scenes.md lists every key. */
#ifndef GS_OUTPUT_UMBILICAL_H
#define GS_OUTPUT_UMBILICAL_H

#include <stdio.h>

#include "../analysis/umbilical_summary.h"

typedef struct gs_umbilical_legacy {
    double tension_mean_n, tension_max_n, slack_fraction; /* gs_metrics' */
} gs_umbilical_legacy;

/* Writes the object (from its '{' to its '}') to f, as the value of a key
 * on a line indented by indent columns; u may be NULL (a run without a cable
 * record: the legacy keys only). */
void gs_output_umbilical_write_json(FILE *f, int indent, const gs_umbilical_legacy *legacy,
                                    const gs_umbilical_summary *u);

#endif
