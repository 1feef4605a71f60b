/* run_memory: how much memory a run's record will need, from its desc
 * alone, so that a run too big for the machine is refused before it starts
 * (with the figure) instead of failing hours in. The record keeps every
 * output sample and cable frame and four numbers per integration step; the
 * arrays grow by doubling, so up to twice the final size is reserved and a
 * realloc briefly holds old and new blocks. */
#ifndef GS_RUN_MEMORY_H
#define GS_RUN_MEMORY_H

#include "sim.h"

/* Peak bytes of the record of a run of the resolved desc d (the sim's own
 * fixed-size state, a few MB at most, is not included). */
double gs_run_memory_bytes(const gs_sim_desc *d);

#endif
