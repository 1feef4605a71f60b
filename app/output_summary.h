/* output_summary: summary.json, the run's numbers for reports: program and
 * version, seed, the resolved scene, target and realised Hs, the paper's
 * per-phase statistics (Table 6) or heading metrics (Table 7), umbilical
 * tension. Degrees and deg/s as in the CSV; NaN as null. */
#ifndef GS_OUTPUT_SUMMARY_H
#define GS_OUTPUT_SUMMARY_H

#include <stdio.h>

#include "../scene/scene.h"
#include "../sim/metrics.h"
#include "output_umbilical.h"

/* u: the cable inspection for the umbilical block, or NULL (legacy keys only). */
int gs_output_summary_write(FILE *f, const gs_scene *sc, const gs_metrics *m, size_t n_samples,
                            const gs_umbilical_summary *u);

#endif
