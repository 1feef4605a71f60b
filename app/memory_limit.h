/* memory_limit: the memory this process may use — the smallest of the
 * machine's physical memory, the address-space and data limits (ulimit -v,
 * -d) and the cgroup v2 memory.max (a Slurm job's --mem, a container) — and
 * the check that refuses a run whose record would not fit, before it starts. */
#ifndef GS_MEMORY_LIMIT_H
#define GS_MEMORY_LIMIT_H

#include <stddef.h>

struct gs_scene;

/* Bytes allowed, and what sets them ("physical memory", "ulimit -v",
 * "cgroup memory.max", "GLIDESIM_MEMORY_LIMIT_MB") into why. The
 * environment variable GLIDESIM_MEMORY_LIMIT_MB, if set, lowers it. */
double gs_memory_limit_bytes(char *why, size_t why_size);

/* 0 if the scene's run fits; else prints "glidesim: SCENE: sim.duration_s:
 * ... needs X GB, more than the Y GB ..." and returns 2. */
int gs_memory_check_scene(const struct gs_scene *sc);

#endif
