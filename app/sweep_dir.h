/* sweep_dir: the file-system side of a sweep folder: locks so that two
 * sweeps never work on the same cases, folders swapped in whole, stale
 * staging folders of killed runs, whole-file reads and atomic writes. */
#ifndef GS_SWEEP_DIR_H
#define GS_SWEEP_DIR_H

#include <stddef.h>

#include "../sim/error.h"

/* rm -rf path (no error if it does not exist). */
void gs_sweep_remove_tree(const char *path);

/* Renames the finished folder staging to final, replacing a final folder
 * that is there (an earlier failed attempt of the case). */
int gs_sweep_dir_install(const char *staging, const char *final, gs_error *err);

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

/* Removes DIR/cases/.<id>.tmp-* folders left by killed runs, for the ids
 * that mine() accepts (the caller holds their lock). */
void gs_sweep_remove_stale(const char *dir, int (*mine)(const char *id, void *user), void *user);

#endif
