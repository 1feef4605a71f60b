/* run_dir: one run per output folder, appearing whole or not at all.
 *
 * A command that writes a run folder DIR (run, render, report, one case of
 * a sweep) opens it before any long work: the folder is created, locked
 * (DIR/.glidesim.lock, flock; a second writer is refused at once, naming the
 * holder's pid, host and command), and a private staging folder is made
 * beside it (PARENT/.NAME.glidesim-staging.PID). Every file of the run is
 * written into the staging folder (gs_run_dir_path); at the end the staging
 * folder is swapped with DIR in one rename (renameat2 RENAME_EXCHANGE, or
 * two renames where the file system lacks it) and the earlier run is
 * deleted. Until then DIR still holds the earlier complete run, untouched;
 * gs_run_dir_abort (failure, interruption) removes the staging folder and
 * leaves DIR as it was. A staging folder left by a killed process is
 * removed by the next writer of DIR.
 *
 * Because the swap replaces the whole folder, DIR must be new, empty, or a
 * glidesim run folder: a folder holding other files is refused (so that
 * `-o ~` cannot delete a home directory).
 *
 * Typical use (a sweep does the same for each case folder):
 *     if (gs_run_dir_check_name(video, scene_path, 0, "render.video_file", &err)) -> exit 2
 *     gs_run_dir *rd = gs_run_dir_open(dir, "render", &err);   -> exit 2 on failure
 *     gs_run_dir_path(rd, "timeseries.csv", path, sizeof path); write path ...
 *     gs_run_dir_commit(rd, &err) or gs_run_dir_abort(rd);      (both free rd) */
#ifndef GS_RUN_DIR_H
#define GS_RUN_DIR_H

#include <stddef.h>

#include "../sim/error.h"

typedef struct gs_run_dir gs_run_dir;

/* Whether name is one of the files a run writes itself (timeseries.csv,
 * summary.json, frames, ...): an output name given by the user must not be
 * one of them. */
int gs_run_dir_is_reserved(const char *name);

/* Checks an output file name given by the user (e.g. render.video_file):
 * a plain file name inside the folder (no '/', not "." or "..", not hidden,
 * printable, at most 200 bytes) and not one of the run's own files. On
 * failure fills err (GS_ERR_INPUT, naming file, line and key) and returns -1. */
int gs_run_dir_check_name(const char *name, const char *file, int line, const char *key, gs_error *err);

/* Creates and locks DIR and makes its staging folder. command ("run",
 * "render", ...) is recorded in the lock for a refused second writer's
 * message. NULL with err (kind GS_ERR_INPUT: unusable folder, folder in use,
 * folder holding other files) on failure; nothing in DIR is changed then. */
gs_run_dir *gs_run_dir_open(const char *dir, const char *command, gs_error *err);

/* The path of name inside the staging folder (where the run writes it).
 * Returns buf. */
const char *gs_run_dir_path(const gs_run_dir *rd, const char *name, char *buf, size_t size);
/* The path name will have once committed (DIR/name, as the user gave DIR):
 * for messages, and for the one file written straight into DIR beside the
 * earlier run, a partial video (see docs/reliability.md). Returns buf. */
const char *gs_run_dir_final_path(const gs_run_dir *rd, const char *name, char *buf, size_t size);
/* The folder as the user gave it. */
const char *gs_run_dir_name(const gs_run_dir *rd);

/* Swaps the staging folder in as DIR, deletes the earlier run, releases the
 * lock and frees rd. 0, or -1 with err (GS_ERR_IO) and DIR unchanged. */
int gs_run_dir_commit(gs_run_dir *rd, gs_error *err);
/* Removes the staging folder, releases the lock and frees rd; DIR keeps
 * the earlier run. NULL is fine. */
void gs_run_dir_abort(gs_run_dir *rd);

/* rm -r path (no symlinks followed). 0 or -1. */
int gs_remove_tree(const char *path);

#endif
