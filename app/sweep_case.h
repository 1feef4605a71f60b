/* sweep_case: running one sweep case into DIR/cases/<id>/, whole or not at
 * all (see sweep_case.c). case.json holds id, status, message (null when
 * ok), seed, overrides, wall time and host. */
#ifndef GS_SWEEP_CASE_H
#define GS_SWEEP_CASE_H

#include "../scene/scene.h"
#include "../sweep/sweep.h"

/* Runs case k of a sweep whose base scene is base_scene. Returns 0 (the
 * case ran), 1 (the case failed: diverged or bad value; its folder records
 * why) or -1 with err (the folder could not be written; nothing left). */
int gs_sweep_case_run(const char *dir, const char *base_scene, const gs_sweep_case *k, gs_error *err);

/* Records case k as failed with message, for a case process that died
 * without recording it (a crash): DIR/cases/<id>/case.json alone. */
int gs_sweep_case_record_crash(const char *dir, const gs_sweep_case *k, const char *message, gs_error *err);

#endif
