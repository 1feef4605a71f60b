/* rainflow: cycle counting of a load history by the three-point rainflow
 * method of ASTM E1049-85 (reapproved 2017), section 5.4.4: the history is
 * reduced to its reversals (turning points), and ranges are taken off a
 * stack as full cycles when enclosed by a larger one, as half cycles when
 * they contain the starting point; what is left at the end counts as half
 * cycles. */
#ifndef GS_RAINFLOW_H
#define GS_RAINFLOW_H

#include <stddef.h>

typedef struct gs_rainflow_cycle {
    double range; /* |peak - valley|, in the unit of the history */
    double mean;  /* (peak + valley) / 2 */
    double count; /* 1.0 or 0.5 */
} gs_rainflow_cycle;

/* The reversals of x[0..n): the first and last points and every point where
 * the slope changes sign (runs of equal values count once). Writes them into
 * out (which may be x itself; room for n) and returns how many. */
size_t gs_rainflow_reversals(const double *x, size_t n, double *out);

/* Counts the cycles of x[0..n). *cycles is malloc'd (free it); *n_cycles
 * may be 0. Returns 0, or -1 when out of memory (*cycles NULL). */
int gs_rainflow_count(const double *x, size_t n, gs_rainflow_cycle **cycles, size_t *n_cycles);

/* Total cycles (sum of counts) with range in [lo, hi): for histograms. */
double gs_rainflow_cycles_in(const gs_rainflow_cycle *c, size_t n, double lo, double hi);

#endif
