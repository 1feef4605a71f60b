/* sweep_cases: a gs_sweep expanded into its case list (see sweep.h), each
 * case's seed, the check that every case's scene loads, and cases.csv. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../scene/keys.h"
#include "../scene/scene.h"
#include "../sim/constants.h"
#include "sweep.h"

/* Seeds stay below 2^53 so that they survive a trip through a float64
 * column (pandas, MATLAB). */
#define SEED_MASK ((UINT64_C(1) << 53) - 1)

static uint64_t fnv1a(uint64_t h, const char *s)
{
    for (; *s; s++) {
        h ^= (unsigned char)*s;
        h *= UINT64_C(0x100000001b3);
    }
    return h;
}

/* splitmix64's finaliser: every input bit reaches every output bit. */
static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

uint64_t gs_sweep_case_seed(const gs_sweep *sw, int nvaried, const char *const *keys, char *const *values,
                            int replicate)
{
    if (sw->seed_list) return sw->seed_list[replicate];
    uint64_t h = UINT64_C(0xcbf29ce484222325);
    for (int i = 0; i < nvaried; i++) {
        h = fnv1a(h, keys[i]);
        h = fnv1a(h, "=");
        h = fnv1a(h, values[i]);
        h = fnv1a(h, "\n");
    }
    char rep[32];
    snprintf(rep, sizeof rep, "#%d", replicate);
    h = fnv1a(h, rep);
    return mix64(h ^ mix64(sw->seed + UINT64_C(0x9e3779b97f4a7c15))) & SEED_MASK;
}

static char *xstrdup(const char *s)
{
    char *d = strdup(s);
    if (!d) abort();
    return d;
}

static char *number_text(double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.12g", v);
    return xstrdup(buf);
}

static char *set_text(const char *key, const char *value)
{
    size_t n = strlen(key) + strlen(value) + 2;
    char *s = malloc(n);
    if (!s) abort();
    snprintf(s, n, "%s=%s", key, value);
    return s;
}

void gs_sweep_base_scene(const gs_sweep *sw, char *out, size_t size)
{
    gs_path_relative_to(sw->origin, sw->base_path, out, size);
}

/* The product of the axes' lengths, the bins and the seeds. Counted in
 * double: three axes of a million points overflow any integer (each factor
 * is at most 10^6, so the double is exact up to the limit). */
static int count_cases(const gs_sweep *sw, long long *total, gs_error *err)
{
    double n = sw->nseeds;
    for (int a = 0; a < sw->naxes; a++) n *= sw->axes[a].npoints;
    if (sw->scatter.present) n *= sw->scatter.nbins;
    if (n > 1e15)
        return gs_error_set(err, GS_ERR_INPUT, sw->origin, 0, NULL, "%.3g cases: more than the %d a sweep may have", n,
                            GS_SWEEP_MAX_CASES);
    if (n > GS_SWEEP_MAX_CASES)
        return gs_error_set(err, GS_ERR_INPUT, sw->origin, 0, NULL, "%.0f cases: more than the %d a sweep may have", n,
                            GS_SWEEP_MAX_CASES);
    *total = (long long)n;
    return 0;
}

static void fill_case(const gs_sweep *sw, const gs_sweep_cases *out, gs_sweep_case *c, long long index)
{
    c->index = (int)index;
    snprintf(c->id, sizeof c->id, "%04d", c->index);
    /* mixed radix, the seeds fastest, then the bins, then the axes last to first */
    long long rest = index;
    c->replicate = (int)(rest % sw->nseeds);
    rest /= sw->nseeds;
    c->bin = -1;
    if (sw->scatter.present) {
        c->bin = (int)(rest % sw->scatter.nbins);
        rest /= sw->scatter.nbins;
    }
    int *point = calloc((size_t)(sw->naxes ? sw->naxes : 1), sizeof *point);
    if (!point) abort();
    for (int a = sw->naxes - 1; a >= 0; a--) {
        point[a] = (int)(rest % sw->axes[a].npoints);
        rest /= sw->axes[a].npoints;
    }
    c->nvaried = out->nvaried;
    c->varied_keys = out->varied_keys;
    c->varied_values = calloc((size_t)out->nvaried + 1, sizeof *c->varied_values);
    c->varied_nodes = calloc((size_t)out->nvaried + 1, sizeof *c->varied_nodes);
    if (!c->varied_values || !c->varied_nodes) abort();
    int v = 0;
    for (int a = 0; a < sw->naxes; a++) {
        const gs_sweep_axis *ax = &sw->axes[a];
        for (int k = 0; k < ax->nkeys; k++, v++) {
            c->varied_values[v] = xstrdup(ax->values[point[a] * ax->nkeys + k]);
            c->varied_nodes[v] = ax->value_nodes[point[a] * ax->nkeys + k];
        }
    }
    free(point);
    if (c->bin >= 0) {
        const gs_sweep_bin *b = &sw->scatter.bins[c->bin];
        c->weight = b->weight;
        c->varied_values[v] = number_text(b->hs_m);
        c->varied_nodes[v++] = b->node;
        int freq = !strcmp(sw->scatter.period_key, "sea.peak_frequency_rad_s");
        c->varied_values[v] = number_text(freq ? 2 * GS_PI / b->period_s : b->period_s);
        c->varied_nodes[v++] = b->node;
    }
    c->seed = gs_sweep_case_seed(sw, c->nvaried, c->varied_keys, c->varied_values, c->replicate);
    c->nsets = sw->nsets + c->nvaried + 1;
    c->sets = calloc((size_t)c->nsets, sizeof *c->sets);
    if (!c->sets) abort();
    int s = 0;
    for (int i = 0; i < sw->nsets; i++) c->sets[s++] = set_text(sw->sets[i].key, sw->sets[i].value);
    for (int i = 0; i < c->nvaried; i++) c->sets[s++] = set_text(c->varied_keys[i], c->varied_values[i]);
    char seed[32];
    snprintf(seed, sizeof seed, "%llu", (unsigned long long)c->seed);
    c->sets[s++] = set_text("sim.seed", seed);
}

int gs_sweep_expand(const gs_sweep *sw, gs_sweep_cases *out, gs_error *err)
{
    memset(out, 0, sizeof *out);
    long long total = 0;
    if (count_cases(sw, &total, err)) return -1;
    int nv = 0;
    for (int a = 0; a < sw->naxes; a++) nv += sw->axes[a].nkeys;
    if (sw->scatter.present) nv += 2;
    out->nvaried = nv;
    out->varied_keys = calloc((size_t)nv + 1, sizeof *out->varied_keys);
    if (!out->varied_keys) abort();
    int v = 0;
    for (int a = 0; a < sw->naxes; a++)
        for (int k = 0; k < sw->axes[a].nkeys; k++) out->varied_keys[v++] = sw->axes[a].keys[k];
    if (sw->scatter.present) {
        out->varied_keys[v++] = sw->scatter.hs_key;
        out->varied_keys[v++] = sw->scatter.period_key;
        out->has_weight = 1;
    }
    out->n = (int)total;
    out->cases = calloc((size_t)total, sizeof *out->cases);
    if (!out->cases) abort();
    for (long long i = 0; i < total; i++) fill_case(sw, out, &out->cases[i], i);
    /* ids sort as numbers: wider than 4 digits only when needed */
    if (total > 10000) /* at most GS_SWEEP_MAX_CASES: 6 digits */
        for (long long i = 0; i < total; i++)
            snprintf(out->cases[i].id, sizeof out->cases[i].id, total > 100000 ? "%06d" : "%05d", (int)i);
    return 0;
}

void gs_sweep_cases_free(gs_sweep_cases *c)
{
    for (int i = 0; i < c->n; i++) {
        gs_sweep_case *k = &c->cases[i];
        for (int v = 0; v < k->nvaried; v++) free(k->varied_values[v]);
        for (int s = 0; s < k->nsets; s++) free(k->sets[s]);
        free(k->varied_values);
        free(k->varied_nodes);
        free(k->sets);
    }
    free(c->cases);
    free(c->varied_keys);
    memset(c, 0, sizeof *c);
}

/* The sweep file node that gave a case the value of key (NULL if none). */
static const gs_ynode *source_of(const gs_sweep *sw, const gs_sweep_case *c, const char *key)
{
    for (int v = 0; v < c->nvaried; v++)
        if (!strcmp(c->varied_keys[v], key)) return c->varied_nodes[v];
    for (int i = 0; i < sw->nsets; i++)
        if (!strcmp(sw->sets[i].key, key)) return sw->sets[i].node;
    return NULL;
}

int gs_sweep_check(const gs_sweep *sw, const gs_sweep_cases *c, gs_error *err)
{
    char base[1024];
    gs_sweep_base_scene(sw, base, sizeof base);
    for (int i = 0; i < c->n; i++) {
        const gs_sweep_case *k = &c->cases[i];
        gs_scene sc;
        gs_error e;
        memset(&e, 0, sizeof e);
        if (gs_scene_load(&sc, base, (const char *const *)k->sets, k->nsets, &e) == 0) {
            gs_scene_free(&sc);
            continue;
        }
        /* an override's error is the sweep file's: point at the value */
        const gs_ynode *at = !strcmp(e.file, "--set") ? source_of(sw, k, e.key) : NULL;
        if (!at && !strcmp(e.file, "--set")) at = sw->tree;
        if (at) {
            char msg[sizeof e.message + 64];
            snprintf(msg, sizeof msg, "%s (case %s)", e.message, k->id);
            return gs_error_set(err, GS_ERR_INPUT, at->origin, at->line, e.key, "%s", msg);
        }
        /* an error in the base scene itself */
        *err = e;
        return -1;
    }
    return 0;
}

char *gs_sweep_cases_csv(const gs_sweep_cases *c, size_t *len_out)
{
    char *buf = NULL;
    size_t len = 0, cap = 0;
    gs_csv_append(&buf, &len, &cap, "case_id");
    for (int v = 0; v < c->nvaried; v++) {
        gs_csv_append(&buf, &len, &cap, ",");
        gs_csv_field(&buf, &len, &cap, c->varied_keys[v]);
    }
    gs_csv_append(&buf, &len, &cap, c->has_weight ? ",seed,weight\n" : ",seed\n");
    for (int i = 0; i < c->n; i++) {
        const gs_sweep_case *k = &c->cases[i];
        gs_csv_append(&buf, &len, &cap, k->id);
        for (int v = 0; v < k->nvaried; v++) {
            gs_csv_append(&buf, &len, &cap, ",");
            gs_csv_field(&buf, &len, &cap, k->varied_values[v]);
        }
        char tail[80];
        if (c->has_weight)
            snprintf(tail, sizeof tail, ",%llu,%.12g\n", (unsigned long long)k->seed, k->weight);
        else
            snprintf(tail, sizeof tail, ",%llu\n", (unsigned long long)k->seed);
        gs_csv_append(&buf, &len, &cap, tail);
    }
    if (len_out) *len_out = len;
    return buf;
}
