/* run_outputs: the two files a finished run leaves in its folder,
 * DIR/timeseries.csv and DIR/summary.json, written by `glidesim run` and
 * `glidesim render` alike (so the two commands give the same bytes). Both
 * appear together or not at all. */
#ifndef GS_RUN_OUTPUTS_H
#define GS_RUN_OUTPUTS_H

#include "../scene/scene.h"
#include "../sim/error.h"
#include "../sim/metrics.h"
#include "../sim/record.h"

/* Writes both under temporary names and renames them when both are
 * complete, and removes a timeseries.partial.csv left by an earlier run.
 * 0, or -1 with err (kind GS_ERR_IO) and neither file changed. */
int gs_run_outputs_write(const char *dir, const gs_scene *sc, const gs_record *rec, const gs_metrics *m, gs_error *err);

/* What a diverged run got through, as DIR/timeseries.partial.csv — a name no
 * reader mistakes for a finished run — after removing an earlier run's
 * timeseries.csv and summary.json; says where on stderr unless quiet.
 * Nothing is written for an empty record or when writing fails. */
void gs_run_outputs_write_partial(const char *dir, const gs_record *rec, int quiet);

#endif
