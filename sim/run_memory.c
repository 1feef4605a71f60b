/* run_memory: see run_memory.h. */
#include "run_memory.h"

#include <math.h>

#include "record.h"
#include "umbilical.h"

/* An array grown by doubling from `first` to hold n items: its final
 * capacity, plus the previous one during the last realloc. */
static double doubling_peak(double n, double first)
{
    if (n <= 0) return 0;
    double cap = first;
    while (cap < n) cap *= 2;
    return cap + cap / 2;
}

double gs_run_memory_bytes(const gs_sim_desc *d)
{
    if (!(d->dt_s > 0) || !(d->output_period_s > 0) || !(d->duration_s > 0)) return 0;
    double samples = floor(d->duration_s / d->output_period_s + 0.5) + 1;
    double steps = floor(d->duration_s / d->dt_s + 0.5);
    /* The cable model decides its node count (2 for the paper's spring). */
    int nodes = 2;
    gs_umbilical u;
    if (gs_umbilical_make(&u, &d->vehicle.umbilical, NULL) == 0) {
        nodes = u.n_nodes;
        gs_umbilical_free(&u);
    }
    double frame_doubles = 1.0 + 3.0 * nodes + 2.0 * (nodes - 1);
    return doubling_peak(samples, 1024) * (double)sizeof(gs_sample) +
           doubling_peak(samples, 256) * frame_doubles * sizeof(double) +
           doubling_peak(steps, 4096) * 4.0 * sizeof(double);
}
