/* sweep_json: the sweep as resolved (defaults filled in, weights
 * normalised, each bin's run point), as JSON: what results.nc records of
 * the sweep beside the file's own text. It holds no path but the base as
 * written, so `sweep` and `sweep merge` write the same text. */
#include <stdio.h>

#include "../scene/json_write.h"
#include "sweep.h"

static void number_pair(gs_json *j, const char *key, double a, double b)
{
    gs_json_key(j, key);
    gs_json_array_begin_inline(j);
    gs_json_number(j, a);
    gs_json_number(j, b);
    gs_json_array_end(j);
}

static void write_axes(gs_json *j, const gs_sweep *sw)
{
    gs_json_key(j, "axes");
    gs_json_array_begin(j);
    for (int a = 0; a < sw->naxes; a++) {
        const gs_sweep_axis *ax = &sw->axes[a];
        gs_json_object_begin(j);
        gs_json_key(j, "keys");
        gs_json_array_begin_inline(j);
        for (int k = 0; k < ax->nkeys; k++) gs_json_string(j, ax->keys[k]);
        gs_json_array_end(j);
        gs_json_key(j, "points"); /* per point, the YAML text of each key's value */
        gs_json_array_begin(j);
        for (int p = 0; p < ax->npoints; p++) {
            gs_json_array_begin_inline(j);
            for (int k = 0; k < ax->nkeys; k++) gs_json_string(j, ax->values[p * ax->nkeys + k]);
            gs_json_array_end(j);
        }
        gs_json_array_end(j);
        gs_json_object_end(j);
    }
    gs_json_array_end(j);
}

static void write_scatter(gs_json *j, const gs_sweep_scatter *sc)
{
    gs_json_key(j, "scatter");
    if (!sc->present) {
        gs_json_null(j);
        return;
    }
    gs_json_object_begin(j);
    gs_json_member_string(j, "hs_key", sc->hs_key);
    gs_json_member_string(j, "period_key", sc->period_key);
    gs_json_member_number(j, "speed_threshold_m_s", sc->speed_threshold_m_s);
    gs_json_key(j, "bins");
    gs_json_array_begin(j);
    for (int b = 0; b < sc->nbins; b++) {
        const gs_sweep_bin *bin = &sc->bins[b];
        gs_json_object_begin(j);
        number_pair(j, "hs_m", bin->hs_lo_m, bin->hs_hi_m);
        number_pair(j, "period_s", bin->period_lo_s, bin->period_hi_s);
        number_pair(j, "run_at_hs_m_period_s", bin->hs_m, bin->period_s);
        gs_json_member_number(j, "weight", bin->weight);
        gs_json_object_end(j);
    }
    gs_json_array_end(j);
    gs_json_object_end(j);
}

void gs_sweep_write_resolved_json(const gs_sweep *sw, FILE *f)
{
    gs_json j;
    gs_json_init(&j, f, 0);
    gs_json_object_begin(&j);
    gs_json_member_string(&j, "base", sw->base_path);
    gs_json_member_uint64(&j, "seed", sw->seed);
    gs_json_member_int(&j, "seeds", sw->nseeds);
    gs_json_key(&j, "seed_list");
    if (sw->seed_list) {
        gs_json_array_begin_inline(&j);
        for (int i = 0; i < sw->nseeds; i++) gs_json_uint64(&j, sw->seed_list[i]);
        gs_json_array_end(&j);
    } else {
        gs_json_null(&j);
    }
    gs_json_key(&j, "set");
    gs_json_object_begin(&j);
    for (int i = 0; i < sw->nsets; i++) {
        gs_json_key(&j, sw->sets[i].key);
        gs_json_string(&j, sw->sets[i].value);
    }
    gs_json_object_end(&j);
    write_axes(&j, sw);
    write_scatter(&j, &sw->scatter);
    gs_json_object_end(&j);
    fputc('\n', f);
}
