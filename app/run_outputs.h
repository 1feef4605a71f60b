/* run_outputs: the files a finished run leaves in its folder,
 * timeseries.csv, summary.json and (with a cable record) umbilical.nc, written by `glidesim run` and
 * `glidesim render` alike (so the two commands give the same bytes), into
 * the run folder's staging area (run_dir.h): they appear, with everything
 * else of the run, when the folder is committed. */
#ifndef GS_RUN_OUTPUTS_H
#define GS_RUN_OUTPUTS_H

#include "../scene/scene.h"
#include "../sim/error.h"
#include "../sim/metrics.h"
#include "../sim/record.h"
#include "output_summary.h"
#include "run_dir.h"

/* 0, or -1 with err (kind GS_ERR_IO, naming the final path). */
int gs_run_outputs_write(const gs_run_dir *rd, const gs_scene *sc, const gs_record *rec, const gs_metrics *m,
                         gs_error *err);

/* The same for `glidesim render`, with the renderer block in summary.json. */
int gs_run_outputs_write_render(const gs_run_dir *rd, const gs_scene *sc, const gs_record *rec, const gs_metrics *m,
                                const gs_summary_render *render, gs_error *err);

/* What a diverged run got through, as timeseries.partial.csv — a name no
 * reader mistakes for a finished run (there is no summary.json); says where
 * on stderr unless quiet. Returns 0 when written (the caller then commits
 * the folder, replacing the earlier run it would contradict), -1 for an
 * empty record or when writing fails. */
int gs_run_outputs_write_partial(const gs_run_dir *rd, const gs_record *rec, int quiet);

#endif
