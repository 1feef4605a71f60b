/* rainflow: see rainflow.h. */
#include "rainflow.h"

#include <stdlib.h>

size_t gs_rainflow_reversals(const double *x, size_t n, double *out)
{
    if (n == 0) return 0;
    size_t m = 0;
    out[m++] = x[0];
    for (size_t i = 1; i < n; i++) {
        double v = x[i];
        if (v == out[m - 1]) continue; /* a plateau is one point */
        if (m >= 2 && (out[m - 1] - out[m - 2]) * (v - out[m - 1]) > 0) {
            out[m - 1] = v; /* still rising (or falling): extend */
            continue;
        }
        out[m++] = v;
    }
    return m;
}

static double absd(double v) { return v < 0 ? -v : v; }

static void emit(gs_rainflow_cycle *c, size_t *k, double a, double b, double count)
{
    c[*k].range = absd(a - b);
    c[*k].mean = 0.5 * (a + b);
    c[*k].count = count;
    (*k)++;
}

int gs_rainflow_count(const double *x, size_t n, gs_rainflow_cycle **cycles, size_t *n_cycles)
{
    *cycles = NULL;
    *n_cycles = 0;
    double *rev = malloc((n ? n : 1) * sizeof *rev);
    double *stack = malloc((n ? n : 1) * sizeof *stack);
    /* each reversal ends at most one counted range */
    gs_rainflow_cycle *c = malloc((n ? n : 1) * sizeof *c);
    if (!rev || !stack || !c) {
        free(rev);
        free(stack);
        free(c);
        return -1;
    }
    size_t m = gs_rainflow_reversals(x, n, rev);
    size_t top = 0, k = 0, start = 0; /* stack is stack[start .. top) */
    for (size_t i = 0; i < m; i++) {
        stack[top++] = rev[i];
        while (top - start >= 3) {
            double X = absd(stack[top - 1] - stack[top - 2]);
            double Y = absd(stack[top - 2] - stack[top - 3]);
            if (X < Y) break;
            if (top - start == 3) {
                /* Y contains the starting point: half a cycle, and the
                 * starting point goes */
                emit(c, &k, stack[start], stack[start + 1], 0.5);
                start++;
            } else {
                emit(c, &k, stack[top - 2], stack[top - 3], 1.0);
                stack[top - 3] = stack[top - 1];
                top -= 2;
            }
        }
    }
    for (size_t j = start; j + 1 < top; j++) emit(c, &k, stack[j], stack[j + 1], 0.5);
    free(rev);
    free(stack);
    *cycles = c;
    *n_cycles = k;
    return 0;
}

double gs_rainflow_cycles_in(const gs_rainflow_cycle *c, size_t n, double lo, double hi)
{
    double s = 0;
    for (size_t i = 0; i < n; i++)
        if (c[i].range >= lo && c[i].range < hi) s += c[i].count;
    return s;
}
