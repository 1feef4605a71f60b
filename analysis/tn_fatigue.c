/* tn_fatigue: see tn_fatigue.h. */
#include "tn_fatigue.h"

#include <math.h>

#include "detmath.h"

gs_tn_curve gs_tn_curve_resolve(const gs_tn_curve *c, double mean_tension_n)
{
    gs_tn_curve o = *c;
    if (!(o.break_load_n > 0)) o.break_load_n = GS_TN_DEFAULT_BREAK_LOAD_N;
    if (!(o.m > 0)) o.m = GS_TN_WIRE_ROPE_M;
    if (!(o.k > 0)) {
        double lm = mean_tension_n > 0 ? mean_tension_n / o.break_load_n : 0.0;
        o.k = gs_exp((GS_TN_WIRE_ROPE_LOGK_0 + GS_TN_WIRE_ROPE_LOGK_LM * lm) * 2.302585092994046);
    }
    return o;
}

double gs_tn_cycles_to_failure(const gs_tn_curve *c, double range_n)
{
    double r = range_n / c->break_load_n;
    if (!(r > 0)) return INFINITY;
    return c->k / gs_pow(r, c->m);
}

double gs_tn_damage(const gs_tn_curve *c, const gs_rainflow_cycle *cycles, size_t n)
{
    double d = 0;
    for (size_t i = 0; i < n; i++) {
        double r = cycles[i].range / c->break_load_n;
        if (r > 0) d += cycles[i].count * gs_pow(r, c->m);
    }
    return d / c->k;
}
