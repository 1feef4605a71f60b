/* atomic_file: outputs that appear whole or not at all. A file is written
 * under a temporary name in its own folder, flushed to disk (fsync) and
 * renamed over the final name only when complete, so a crash or a failed
 * run never leaves a truncated timeseries.csv that looks finished. */
#ifndef GS_ATOMIC_FILE_H
#define GS_ATOMIC_FILE_H

#include <stdio.h>

#include "../sim/error.h"

typedef struct gs_atomic_file {
    FILE *f;             /* write here */
    char path[1024];     /* final name */
    char tmp_path[1040]; /* "<path>.tmp-XXXXXX" */
} gs_atomic_file;

/* Creates the temporary file. Returns 0 or -1 with err (kind GS_ERR_IO). */
int gs_atomic_open(gs_atomic_file *af, const char *path, gs_error *err);
/* Flushes, fsyncs, closes and renames; on failure removes the temporary. */
int gs_atomic_commit(gs_atomic_file *af, gs_error *err);
/* Closes and removes the temporary (safe after a failed commit, or twice). */
void gs_atomic_abort(gs_atomic_file *af);

/* mkdir -p: creates path and its missing parents. */
int gs_make_dirs(const char *path, gs_error *err);

#endif
