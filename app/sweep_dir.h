/* sweep_dir: the file-system side of a sweep folder: locks so that two
 * sweeps never work on the same cases, whole-file reads and atomic writes.
 * (Each case folder is a run folder of its own: run_dir.h.) */
#ifndef GS_SWEEP_DIR_H
#define GS_SWEEP_DIR_H

#include <stddef.h>

#include "../sim/error.h"

/* Writes buf as path, atomically (temporary name, fsync, rename). */
int gs_sweep_write_text(const char *path, const char *buf, size_t len, gs_error *err);

/* The whole file (NUL-terminated, malloc'd) or NULL when it cannot be read. */
char *gs_sweep_read_text(const char *path, size_t *len);

/* Locks DIR for this process: exclusive for a whole sweep (shard_n 0) or a
 * merge, shared for a shard plus an exclusive lock of that shard, so shards
 * of one sweep run side by side but never twice, and a whole sweep or a
 * merge never runs beside them. Locks go with the process (flock).
 * -1 with err when another process holds them. */
int gs_sweep_lock(const char *dir, int shard_k, int shard_n, gs_error *err);

#endif
