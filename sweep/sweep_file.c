/* sweep_file: reading a sweep file into a gs_sweep (see sweep.h). The YAML
 * becomes a ytree (so every value keeps its line), and each section is
 * checked here: unknown keys, empty axes, duplicate keys or bins, weights
 * that sum to neither 1 nor 100 %. Whether a key is a scene key, and whether
 * its values are in range, is gs_sweep_check's job (it loads the scenes). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../scene/keys.h"
#include "../scene/yaml_bounds.h"
#include "sweep.h"

const char *const GS_SWEEP_MONTH_NAMES[GS_SWEEP_MONTHS] = {"january",   "february", "march",    "april",
                                                           "may",       "june",     "july",     "august",
                                                           "september", "october",  "november", "december"};

/* Weights may be fractions (sum 1) or percentages (sum 100), written to a
 * table's precision: the paper's Table 4 sums to 99.92 %. */
#define WEIGHT_SUM_TOLERANCE 0.01

static int fail_at(gs_error *err, const gs_ynode *n, const char *key, const char *msg)
{
    return gs_key_error(err, n, key, "%s", msg);
}

/* The line of map's key name (a block list's own line is its first item's). */
static int key_line(const gs_ynode *map, const char *name)
{
    for (int i = 0; i < map->n; i++)
        if (!strcmp(map->keys[i], name)) return map->key_lines[i];
    return map->line;
}

/* Grows a string buffer; aborts the program on out-of-memory (a sweep file
 * is small). */
void gs_csv_append(char **buf, size_t *len, size_t *cap, const char *s)
{
    size_t n = strlen(s);
    if (*len + n + 1 > *cap) {
        size_t c = *cap ? *cap : 256;
        while (*len + n + 1 > c) c *= 2;
        char *b = realloc(*buf, c);
        if (!b) abort();
        *buf = b;
        *cap = c;
    }
    memcpy(*buf + *len, s, n + 1);
    *len += n;
}

void gs_csv_field(char **buf, size_t *len, size_t *cap, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        gs_csv_append(buf, len, cap, s);
        return;
    }
    gs_csv_append(buf, len, cap, "\"");
    for (const char *p = s; *p; p++) {
        char c[3] = {*p, 0, 0};
        if (*p == '"') c[1] = '"';
        gs_csv_append(buf, len, cap, c);
    }
    gs_csv_append(buf, len, cap, "\"");
}

/* A node written back as one line of flow YAML, so that it can be given to
 * the scene loader as a --set value: 20, "text", [[0, 20], [100, -50]]. */
static void flow_yaml(const gs_ynode *n, char **buf, size_t *len, size_t *cap)
{
    if (n->kind == GS_YNODE_SCALAR) {
        if (!n->quoted) {
            gs_csv_append(buf, len, cap, n->text);
            return;
        }
        gs_csv_append(buf, len, cap, "\"");
        for (const char *p = n->text; *p; p++) {
            char c[3] = {*p, 0, 0};
            if (*p == '"' || *p == '\\') {
                c[0] = '\\';
                c[1] = *p;
            }
            gs_csv_append(buf, len, cap, c);
        }
        gs_csv_append(buf, len, cap, "\"");
        return;
    }
    int map = n->kind == GS_YNODE_MAP;
    gs_csv_append(buf, len, cap, map ? "{" : "[");
    for (int i = 0; i < n->n; i++) {
        if (i) gs_csv_append(buf, len, cap, ", ");
        if (map) {
            gs_csv_append(buf, len, cap, n->keys[i]);
            gs_csv_append(buf, len, cap, ": ");
        }
        flow_yaml(n->items[i], buf, len, cap);
    }
    gs_csv_append(buf, len, cap, map ? "}" : "]");
}

static char *node_text(const gs_ynode *n)
{
    char *buf = NULL;
    size_t len = 0, cap = 0;
    flow_yaml(n, &buf, &len, &cap);
    if (!buf) buf = strdup("");
    return buf;
}

static char *xstrdup(const char *s)
{
    char *d = strdup(s);
    if (!d) abort();
    return d;
}

static void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (!p) abort();
    return p;
}

/* Every key of map is one of known (NULL-terminated); else an error naming
 * it, at its line. */
static int check_keys(const gs_ynode *map, const char *section, const char *const *known, gs_error *err)
{
    for (int i = 0; i < map->n; i++) {
        int ok = 0;
        for (int k = 0; known[k]; k++) ok |= !strcmp(map->keys[i], known[k]);
        if (ok) continue;
        char list[400] = "", full[200];
        for (int k = 0; known[k]; k++) {
            if (k) strncat(list, ", ", sizeof list - strlen(list) - 1);
            strncat(list, known[k], sizeof list - strlen(list) - 1);
        }
        snprintf(full, sizeof full, "%s%s%s", section, section[0] ? "." : "", map->keys[i]);
        return gs_error_set(err, GS_ERR_INPUT, map->items[i]->origin, map->key_lines[i], full,
                            "unknown key (known here: %s)", list);
    }
    return 0;
}

static int need_kind(const gs_ynode *n, gs_ynode_kind kind, const char *key, gs_error *err)
{
    if (n->kind == kind) return 0;
    static const char *const NAMES[] = {"a single value", "a list", "a mapping (key: value pairs)"};
    return gs_key_error(err, n, key, "expected %s", NAMES[kind]);
}

static int read_number(const gs_ynode *n, const char *key, double *out, gs_error *err)
{
    if (n->kind != GS_YNODE_SCALAR) return fail_at(err, n, key, "expected a number");
    if (gs_key_number(n, key, out, err)) return -1;
    if (!isfinite(*out)) return fail_at(err, n, key, "must be a finite number");
    return 0;
}

static int read_uint64(const gs_ynode *n, const char *key, uint64_t *out, gs_error *err)
{
    if (n->kind != GS_YNODE_SCALAR || n->quoted || !n->text[0] || n->text[0] == '-')
        return fail_at(err, n, key, "expected a whole number >= 0");
    char *end;
    unsigned long long v = strtoull(n->text, &end, 10);
    if (*end) return fail_at(err, n, key, "expected a whole number >= 0");
    *out = (uint64_t)v;
    return 0;
}

/* A [lo, hi] pair with lo < hi. */
static int read_edges(const gs_ynode *n, const char *key, double *lo, double *hi, gs_error *err)
{
    if (n->kind != GS_YNODE_SEQ || n->n != 2) return fail_at(err, n, key, "expected [low, high]");
    if (read_number(n->items[0], key, lo, err) || read_number(n->items[1], key, hi, err)) return -1;
    if (!(*lo < *hi)) return fail_at(err, n, key, "the low edge must be below the high edge");
    if (*lo < 0) return fail_at(err, n, key, "edges must be >= 0");
    return 0;
}

/* Finding the first entry of a list equal to an earlier one, by sorting
 * (value, position) pairs: a list may have 100 000 entries (the YAML bound),
 * and comparing every pair took minutes. "First" is the smallest position
 * that repeats an earlier value, the entry a pairwise scan would name. */
typedef struct indexed_seed {
    uint64_t v;
    int i;
} indexed_seed;

typedef struct indexed_text {
    const char *s;
    int i;
} indexed_text;

static int cmp_seed(const void *a, const void *b)
{
    const indexed_seed *x = a, *y = b;
    if (x->v != y->v) return x->v < y->v ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

static int cmp_text(const void *a, const void *b)
{
    const indexed_text *x = a, *y = b;
    int c = strcmp(x->s, y->s);
    return c ? c : (x->i > y->i) - (x->i < y->i);
}

static int first_repeated_seed(const uint64_t *v, int n)
{
    indexed_seed *t = xcalloc((size_t)n, sizeof *t);
    for (int i = 0; i < n; i++) t[i] = (indexed_seed){v[i], i};
    qsort(t, (size_t)n, sizeof *t, cmp_seed);
    int first = -1;
    for (int i = 1; i < n; i++)
        if (t[i].v == t[i - 1].v && (first < 0 || t[i].i < first)) first = t[i].i;
    free(t);
    return first;
}

/* s[k * stride] for k < n. */
static int first_repeated_text(char *const *s, int n, int stride)
{
    indexed_text *t = xcalloc((size_t)n, sizeof *t);
    for (int i = 0; i < n; i++) t[i] = (indexed_text){s[(size_t)i * (size_t)stride], i};
    qsort(t, (size_t)n, sizeof *t, cmp_text);
    int first = -1;
    for (int i = 1; i < n; i++)
        if (!strcmp(t[i].s, t[i - 1].s) && (first < 0 || t[i].i < first)) first = t[i].i;
    free(t);
    return first;
}

static int read_seeds(gs_sweep *sw, const gs_ynode *n, gs_error *err)
{
    if (n->kind == GS_YNODE_SCALAR) {
        uint64_t count;
        if (read_uint64(n, "seeds", &count, err)) return -1;
        if (count < 1 || count > 100000) return fail_at(err, n, "seeds", "the number of seeds must be 1 to 100000");
        sw->nseeds = (int)count;
        return 0;
    }
    if (need_kind(n, GS_YNODE_SEQ, "seeds", err)) return -1;
    if (n->n == 0) return fail_at(err, n, "seeds", "an empty list of seeds (give a count or at least one seed)");
    sw->nseeds = n->n;
    sw->seed_list = xcalloc((size_t)n->n, sizeof *sw->seed_list);
    for (int i = 0; i < n->n; i++)
        if (read_uint64(n->items[i], "seeds", &sw->seed_list[i], err)) return -1;
    int dup = first_repeated_seed(sw->seed_list, n->n);
    if (dup >= 0) return fail_at(err, n->items[dup], "seeds", "this seed is listed twice");
    return 0;
}

static int read_sets(gs_sweep *sw, const gs_ynode *n, gs_error *err)
{
    if (need_kind(n, GS_YNODE_MAP, "set", err)) return -1;
    sw->nsets = n->n;
    sw->sets = xcalloc((size_t)n->n, sizeof *sw->sets);
    for (int i = 0; i < n->n; i++) {
        sw->sets[i].key = xstrdup(n->keys[i]);
        sw->sets[i].value = node_text(n->items[i]);
        sw->sets[i].node = n->items[i];
    }
    return 0;
}

/* Numbers of a range point: short and exact where the step is ("0.3", not
 * "0.30000000000000004"). */
static char *range_value(double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.12g", v);
    if (!strcmp(buf, "-0")) snprintf(buf, sizeof buf, "0");
    return xstrdup(buf);
}

static int read_range(gs_sweep_axis *ax, const gs_ynode *n, const char *key, gs_error *err)
{
    if (n->kind != GS_YNODE_SEQ || n->n != 3) return fail_at(err, n, key, "range: expected [from, to, step]");
    double from, to, step;
    if (read_number(n->items[0], key, &from, err) || read_number(n->items[1], key, &to, err) ||
        read_number(n->items[2], key, &step, err))
        return -1;
    if (step == 0 || (to - from) * step < 0)
        return fail_at(err, n->items[2], key, "range: the step must be non-zero and lead from 'from' to 'to'");
    /* both ends included when the step divides the span (to 1e-9 of a step) */
    double count = floor((to - from) / step + 1e-9) + 1;
    if (count > GS_SWEEP_MAX_CASES) return fail_at(err, n, key, "range: too many points");
    ax->npoints = (int)count;
    ax->values = xcalloc((size_t)ax->npoints, sizeof *ax->values);
    ax->value_nodes = xcalloc((size_t)ax->npoints, sizeof *ax->value_nodes);
    for (int i = 0; i < ax->npoints; i++) {
        ax->values[i] = range_value(from + i * step);
        ax->value_nodes[i] = n;
        /* the points rise or fall, so a repeat is next to its twin */
        if (i && !strcmp(ax->values[i], ax->values[i - 1]))
            return gs_key_error(err, n->items[2], key,
                                "range: the step is too small for the values: two points are both %s (to the 12 "
                                "significant digits a value is written with)",
                                ax->values[i]);
    }
    return 0;
}

static int read_list(gs_sweep_axis *ax, int k, const gs_ynode *n, const char *key, gs_error *err)
{
    if (need_kind(n, GS_YNODE_SEQ, key, err)) return -1;
    if (n->n == 0) return fail_at(err, n, key, "an empty axis (give at least one value)");
    if (k > 0 && n->n != ax->npoints)
        return gs_key_error(err, n, key, "zipped lists must have the same length: %d values here, %d in %s", n->n,
                            ax->npoints, ax->keys[0]);
    if (k == 0) {
        ax->npoints = n->n;
        ax->values = xcalloc((size_t)n->n * (size_t)ax->nkeys, sizeof *ax->values);
        ax->value_nodes = xcalloc((size_t)n->n * (size_t)ax->nkeys, sizeof *ax->value_nodes);
    }
    for (int i = 0; i < n->n; i++) {
        ax->values[i * ax->nkeys + k] = node_text(n->items[i]);
        ax->value_nodes[i * ax->nkeys + k] = n->items[i];
    }
    int dup = ax->nkeys == 1 ? first_repeated_text(ax->values, n->n, 1) : -1;
    if (dup >= 0) return fail_at(err, n->items[dup], key, "this value is listed twice on the axis");
    return 0;
}

static int read_axis(gs_sweep_axis *ax, const gs_ynode *n, gs_error *err)
{
    if (need_kind(n, GS_YNODE_MAP, "axes", err)) return -1;
    const gs_ynode *zip = gs_ytree_get(n, "zip");
    if (zip) {
        static const char *const ZIP_KEYS[] = {"zip", NULL};
        if (check_keys(n, "axes", ZIP_KEYS, err) || need_kind(zip, GS_YNODE_MAP, "axes.zip", err)) return -1;
        if (zip->n == 0) return fail_at(err, zip, "axes.zip", "an empty zip (give key: [values] pairs)");
        ax->nkeys = zip->n;
        ax->keys = xcalloc((size_t)zip->n, sizeof *ax->keys);
        ax->key_nodes = xcalloc((size_t)zip->n, sizeof *ax->key_nodes);
        for (int k = 0; k < zip->n; k++) ax->keys[k] = xstrdup(zip->keys[k]);
        for (int k = 0; k < zip->n; k++) {
            ax->key_nodes[k] = zip->items[k];
            if (read_list(ax, k, zip->items[k], zip->keys[k], err)) return -1;
        }
        return 0;
    }
    static const char *const AXIS_KEYS[] = {"key", "values", "range", NULL};
    if (check_keys(n, "axes", AXIS_KEYS, err)) return -1;
    const gs_ynode *key = gs_ytree_get(n, "key");
    const gs_ynode *values = gs_ytree_get(n, "values");
    const gs_ynode *range = gs_ytree_get(n, "range");
    if (!key || key->kind != GS_YNODE_SCALAR || !key->text[0])
        return fail_at(err, key ? key : n, "axes.key",
                       "each axis needs key: (a scene key path, e.g. sea.hs_m) or zip:");
    if (!values == !range) return fail_at(err, n, key->text, "an axis needs values: [...] or range: [from, to, step]");
    ax->nkeys = 1;
    ax->keys = xcalloc(1, sizeof *ax->keys);
    ax->key_nodes = xcalloc(1, sizeof *ax->key_nodes);
    ax->keys[0] = xstrdup(key->text);
    ax->key_nodes[0] = key;
    return values ? read_list(ax, 0, values, key->text, err) : read_range(ax, range, key->text, err);
}

/* Is key already varied by an earlier axis, set in `set`, or the seed? */
static int check_axis_keys(const gs_sweep *sw, int a, gs_error *err)
{
    const gs_sweep_axis *ax = &sw->axes[a];
    for (int k = 0; k < ax->nkeys; k++) {
        const char *key = ax->keys[k];
        const gs_ynode *at = ax->key_nodes[k];
        if (!strcmp(key, "sim.seed")) return fail_at(err, at, key, "seeds are set with seeds:, not as an axis");
        for (int b = 0; b <= a; b++)
            for (int j = 0; j < sw->axes[b].nkeys && (b < a || j < k); j++)
                if (!strcmp(sw->axes[b].keys[j], key)) return fail_at(err, at, key, "this key is varied twice");
        for (int s = 0; s < sw->nsets; s++)
            if (!strcmp(sw->sets[s].key, key))
                return fail_at(err, at, key, "this key is both varied and fixed in set:");
    }
    return 0;
}

static int read_axes(gs_sweep *sw, const gs_ynode *n, gs_error *err)
{
    if (need_kind(n, GS_YNODE_SEQ, "axes", err)) return -1;
    sw->axes = xcalloc((size_t)n->n, sizeof *sw->axes);
    for (int a = 0; a < n->n; a++) {
        sw->naxes = a + 1;
        if (read_axis(&sw->axes[a], n->items[a], err) || check_axis_keys(sw, a, err)) return -1;
    }
    return 0;
}

static int read_month_table(gs_sweep_scatter *sc, const gs_ynode *n, gs_error *err)
{
    if (need_kind(n, GS_YNODE_MAP, "scatter.months", err)) return -1;
    const gs_ynode *bands = gs_ytree_get(n, "hs_bands_m");
    if (!bands || bands->kind != GS_YNODE_SEQ || bands->n == 0)
        return fail_at(err, bands ? bands : n, "scatter.months.hs_bands_m",
                       "needs hs_bands_m: [[low, high], ...] (one row per Hs band)");
    sc->nmonth_bands = bands->n;
    sc->month_bands_m = xcalloc((size_t)bands->n, sizeof *sc->month_bands_m);
    sc->month_weights = xcalloc((size_t)bands->n, sizeof *sc->month_weights);
    for (int b = 0; b < bands->n; b++)
        if (read_edges(bands->items[b], "scatter.months.hs_bands_m", &sc->month_bands_m[b][0], &sc->month_bands_m[b][1],
                       err))
            return -1;
    for (int i = 0; i < n->n; i++) {
        if (!strcmp(n->keys[i], "hs_bands_m")) continue;
        int m = -1;
        for (int k = 0; k < GS_SWEEP_MONTHS; k++)
            if (!strcmp(n->keys[i], GS_SWEEP_MONTH_NAMES[k])) m = k;
        char key[80];
        snprintf(key, sizeof key, "scatter.months.%s", n->keys[i]);
        if (m < 0)
            return gs_error_set(err, GS_ERR_INPUT, n->items[i]->origin, n->key_lines[i], key,
                                "unknown key (hs_bands_m or a month name: january ... december)");
        const gs_ynode *row = n->items[i];
        if (row->kind != GS_YNODE_SEQ || row->n != bands->n)
            return gs_key_error(err, row, key, "expected a list of %d weights, one per Hs band", bands->n);
        for (int b = 0; b < bands->n; b++) {
            double w;
            if (read_number(row->items[b], key, &w, err)) return -1;
            if (w < 0) return fail_at(err, row->items[b], key, "weights must be >= 0");
            sc->month_weights[b][m] = w;
        }
    }
    return 0;
}

static int read_bin(gs_sweep_scatter *sc, gs_sweep_bin *b, const gs_ynode *n, gs_error *err)
{
    static const char *const BIN_KEYS[] = {"hs_m", "period_s", "weight", "run_at", NULL};
    if (need_kind(n, GS_YNODE_MAP, "scatter.bins", err) || check_keys(n, "scatter.bins", BIN_KEYS, err)) return -1;
    const gs_ynode *hs = gs_ytree_get(n, "hs_m"), *tp = gs_ytree_get(n, "period_s"), *w = gs_ytree_get(n, "weight");
    if (!hs || !tp || !w)
        return fail_at(err, n, "scatter.bins", "each bin needs hs_m: [low, high], period_s: [low, high] and weight:");
    if (read_edges(hs, "scatter.bins.hs_m", &b->hs_lo_m, &b->hs_hi_m, err) ||
        read_edges(tp, "scatter.bins.period_s", &b->period_lo_s, &b->period_hi_s, err) ||
        read_number(w, "scatter.bins.weight", &b->weight, err))
        return -1;
    if (b->weight < 0) return fail_at(err, w, "scatter.bins.weight", "weights must be >= 0");
    if (b->period_lo_s <= 0) return fail_at(err, tp, "scatter.bins.period_s", "periods must be > 0");
    b->hs_m = 0.5 * (b->hs_lo_m + b->hs_hi_m);
    b->period_s = 0.5 * (b->period_lo_s + b->period_hi_s);
    const gs_ynode *at = gs_ytree_get(n, "run_at");
    if (at) {
        static const char *const AT_KEYS[] = {"hs_m", "period_s", NULL};
        if (need_kind(at, GS_YNODE_MAP, "scatter.bins.run_at", err) ||
            check_keys(at, "scatter.bins.run_at", AT_KEYS, err))
            return -1;
        const gs_ynode *h = gs_ytree_get(at, "hs_m"), *t = gs_ytree_get(at, "period_s");
        if (h && read_number(h, "scatter.bins.run_at.hs_m", &b->hs_m, err)) return -1;
        if (t && read_number(t, "scatter.bins.run_at.period_s", &b->period_s, err)) return -1;
        if (t && b->period_s <= 0) return fail_at(err, t, "scatter.bins.run_at.period_s", "must be > 0");
    }
    (void)sc;
    b->node = n;
    return 0;
}

static int read_scatter(gs_sweep *sw, const gs_ynode *n, gs_error *err)
{
    static const char *const SCATTER_KEYS[] = {"hs_key", "period_key", "bins", "months", "speed_threshold_m_s", NULL};
    if (need_kind(n, GS_YNODE_MAP, "scatter", err) || check_keys(n, "scatter", SCATTER_KEYS, err)) return -1;
    gs_sweep_scatter *sc = &sw->scatter;
    sc->present = 1;
    snprintf(sc->hs_key, sizeof sc->hs_key, "sea.hs_m");
    snprintf(sc->period_key, sizeof sc->period_key, "sea.peak_period_s");
    sc->speed_threshold_m_s = 0.2;
    const gs_ynode *k = gs_ytree_get(n, "hs_key");
    if (k) {
        if (k->kind != GS_YNODE_SCALAR || !k->text[0] || strlen(k->text) >= sizeof sc->hs_key)
            return fail_at(err, k, "scatter.hs_key", "expected a scene key path");
        snprintf(sc->hs_key, sizeof sc->hs_key, "%s", k->text);
    }
    k = gs_ytree_get(n, "period_key");
    if (k) {
        if (k->kind != GS_YNODE_SCALAR ||
            (strcmp(k->text, "sea.peak_period_s") && strcmp(k->text, "sea.peak_frequency_rad_s")))
            return fail_at(err, k, "scatter.period_key",
                           "must be sea.peak_period_s or sea.peak_frequency_rad_s (the period then run as 2 pi / T)");
        snprintf(sc->period_key, sizeof sc->period_key, "%s", k->text);
    }
    k = gs_ytree_get(n, "speed_threshold_m_s");
    if (k && read_number(k, "scatter.speed_threshold_m_s", &sc->speed_threshold_m_s, err)) return -1;

    const gs_ynode *bins = gs_ytree_get(n, "bins");
    if (!bins) return fail_at(err, n, "scatter.bins", "a scatter diagram needs bins:");
    if (need_kind(bins, GS_YNODE_SEQ, "scatter.bins", err)) return -1;
    if (bins->n == 0)
        return gs_error_set(err, GS_ERR_INPUT, bins->origin, key_line(n, "bins"), "scatter.bins",
                            "no bins (an empty scatter diagram)");
    sc->nbins = bins->n;
    sc->bins = xcalloc((size_t)bins->n, sizeof *sc->bins);
    double sum = 0;
    for (int i = 0; i < bins->n; i++) {
        gs_sweep_bin *b = &sc->bins[i];
        if (read_bin(sc, b, bins->items[i], err)) return -1;
        for (int j = 0; j < i; j++) {
            const gs_sweep_bin *o = &sc->bins[j];
            int overlap = b->hs_lo_m < o->hs_hi_m && o->hs_lo_m < b->hs_hi_m && b->period_lo_s < o->period_hi_s &&
                          o->period_lo_s < b->period_hi_s;
            if (overlap)
                return gs_key_error(err, b->node, "scatter.bins",
                                    "this bin overlaps (or repeats) the bin at line %d: Hs [%g, %g] m x T [%g, %g] s",
                                    o->node->line, o->hs_lo_m, o->hs_hi_m, o->period_lo_s, o->period_hi_s);
        }
        sum += b->weight;
    }
    sc->weight_sum_given = sum;
    if (!(fabs(sum - 1) <= WEIGHT_SUM_TOLERANCE || fabs(sum - 100) <= 100 * WEIGHT_SUM_TOLERANCE))
        return gs_error_set(err, GS_ERR_INPUT, bins->origin, key_line(n, "bins"), "scatter.bins",
                            "the weights sum to %.6g: expected about 1 (fractions) or about 100 (percent), within 1 %%",
                            sum);
    for (int i = 0; i < sc->nbins; i++) sc->bins[i].weight /= sum;

    const gs_ynode *months = gs_ytree_get(n, "months");
    if (months && read_month_table(sc, months, err)) return -1;
    for (int a = 0; a < sw->naxes; a++)
        for (int j = 0; j < sw->axes[a].nkeys; j++)
            if (!strcmp(sw->axes[a].keys[j], sc->hs_key) || !strcmp(sw->axes[a].keys[j], sc->period_key))
                return fail_at(err, sw->axes[a].key_nodes[j], sw->axes[a].keys[j],
                               "this key is set by the scatter diagram and cannot be an axis too");
    return 0;
}

static int parse_tree(gs_sweep *sw, const gs_ynode *root, gs_error *err)
{
    if (root->kind != GS_YNODE_MAP)
        return gs_error_set(err, GS_ERR_INPUT, sw->origin, root->line, NULL,
                            "a sweep file is a mapping with base:, axes:, seeds: ... (see docs/sweeps.md)");
    static const char *const TOP_KEYS[] = {"base", "set", "seed", "seeds", "axes", "scatter", NULL};
    if (check_keys(root, "", TOP_KEYS, err)) return -1;
    const gs_ynode *base = gs_ytree_get(root, "base");
    if (!base)
        return gs_error_set(err, GS_ERR_INPUT, sw->origin, root->line, "base",
                            "missing required value (the base scene file)");
    if (base->kind != GS_YNODE_SCALAR || !base->text[0] || strlen(base->text) >= sizeof sw->base_path)
        return fail_at(err, base, "base", "expected a scene file path");
    snprintf(sw->base_path, sizeof sw->base_path, "%s", base->text);
    sw->seed = 1;
    sw->nseeds = 1;
    const gs_ynode *n;
    if ((n = gs_ytree_get(root, "seed")) && read_uint64(n, "seed", &sw->seed, err)) return -1;
    if ((n = gs_ytree_get(root, "seeds")) && read_seeds(sw, n, err)) return -1;
    if ((n = gs_ytree_get(root, "set")) && read_sets(sw, n, err)) return -1;
    for (int i = 0; i < sw->nsets; i++)
        if (!strcmp(sw->sets[i].key, "sim.seed"))
            return fail_at(err, sw->sets[i].node, "set.sim.seed", "seeds are set with seeds: and seed:, not in set:");
    if ((n = gs_ytree_get(root, "axes")) && read_axes(sw, n, err)) return -1;
    if ((n = gs_ytree_get(root, "scatter")) && read_scatter(sw, n, err)) return -1;
    return 0;
}

int gs_sweep_parse(gs_sweep *sw, const char *text, size_t len, const char *origin, gs_error *err)
{
    memset(sw, 0, sizeof *sw);
    snprintf(sw->origin, sizeof sw->origin, "%s", origin);
    gs_path_stem(origin, sw->name, sizeof sw->name);
    if (memchr(text, '\0', len))
        return gs_error_set(err, GS_ERR_INPUT, origin, 0, NULL, "not a text file (it holds a NUL byte)");
    char *copy = xcalloc(len + 1, 1);
    memcpy(copy, text, len);
    sw->tree = gs_ytree_parse(copy, origin, err);
    free(copy);
    if (!sw->tree) return -1;
    if (parse_tree(sw, sw->tree, err)) {
        gs_sweep_free(sw);
        return -1;
    }
    return 0;
}

int gs_sweep_load(gs_sweep *sw, const char *path, gs_error *err)
{
    memset(sw, 0, sizeof *sw);
    FILE *f = fopen(path, "rb");
    if (!f) return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot open the sweep file: %s", strerror(errno));
    /* At most GS_YAML_MAX_BYTES + 1 bytes are read, so that a device or an
     * endless pipe given as the sweep file ends (it grew memory forever). */
    char *buf = xcalloc((size_t)GS_YAML_MAX_BYTES + 1, 1);
    size_t len = fread(buf, 1, (size_t)GS_YAML_MAX_BYTES + 1, f);
    int bad = ferror(f);
    fclose(f);
    int rc;
    if (bad)
        rc = gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot read the sweep file");
    else if (len > (size_t)GS_YAML_MAX_BYTES)
        rc = gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "larger than %ld KiB; a sweep file is a few KiB",
                          GS_YAML_MAX_BYTES / 1024);
    else
        rc = gs_sweep_parse(sw, buf, len, path, err);
    free(buf);
    return rc;
}

void gs_sweep_free(gs_sweep *sw)
{
    for (int i = 0; i < sw->nsets; i++) {
        free(sw->sets[i].key);
        free(sw->sets[i].value);
    }
    free(sw->sets);
    for (int a = 0; a < sw->naxes; a++) {
        gs_sweep_axis *ax = &sw->axes[a];
        for (int k = 0; k < ax->nkeys; k++) free(ax->keys ? ax->keys[k] : NULL);
        if (ax->values)
            for (int i = 0; i < ax->npoints * ax->nkeys; i++) free(ax->values[i]);
        free(ax->keys);
        free(ax->key_nodes);
        free(ax->values);
        free(ax->value_nodes);
    }
    free(sw->axes);
    free(sw->scatter.bins);
    free(sw->scatter.month_bands_m);
    free(sw->scatter.month_weights);
    free(sw->seed_list);
    gs_ytree_free(sw->tree);
    memset(sw, 0, sizeof *sw);
}
