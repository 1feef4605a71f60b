/* sweep: a sweep file (YAML) read into a plain struct, and its expansion
 * into a deterministic list of cases. A sweep is a base scene plus axes over
 * scene keys (lists, ranges, zipped lists), seeds, and optionally a scatter
 * diagram (Hs x period bins with occurrence weights). Every case is the base
 * scene with a list of "key=value" overrides, exactly as --set gives them, so
 * a case is checked like any scene. The format is in docs/sweeps.md. Nothing
 * here runs a simulation or writes a file. */
#ifndef GS_SWEEP_H
#define GS_SWEEP_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "../scene/ytree.h"
#include "../sim/error.h"

#define GS_SWEEP_MAX_CASES 1000000
#define GS_SWEEP_MONTHS    12

/* One override: key path and its value as YAML text (flow style). */
typedef struct gs_sweep_set {
    char *key;
    char *value;
    const gs_ynode *node; /* where it came from (in gs_sweep.tree), for errors */
} gs_sweep_set;

/* An axis: one or more keys varied together (a zip has several, a list or
 * a range one), npoints values each. */
typedef struct gs_sweep_axis {
    int nkeys, npoints;
    char **keys;
    const gs_ynode **key_nodes;
    char **values;                /* [point * nkeys + key] */
    const gs_ynode **value_nodes; /* same layout; NULL for range points */
} gs_sweep_axis;

typedef struct gs_sweep_bin {
    double hs_lo_m, hs_hi_m;
    double period_lo_s, period_hi_s;
    double hs_m, period_s; /* where the bin is run: its centre unless the file gives run_at */
    double weight;         /* normalised: all bins sum to 1 */
    const gs_ynode *node;
} gs_sweep_bin;

typedef struct gs_sweep_scatter {
    int present;
    char hs_key[64];     /* "sea.hs_m" */
    char period_key[64]; /* "sea.peak_period_s" or "sea.peak_frequency_rad_s" */
    int nbins;
    gs_sweep_bin *bins;
    double weight_sum_given; /* as written (100 for percent) */
    double speed_threshold_m_s;
    /* Optional monthly occurrence of each Hs band (the paper's Table 3):
     * nmonth_bands rows of Hs edges, a weight per month. */
    int nmonth_bands;
    double (*month_bands_m)[2];
    double (*month_weights)[GS_SWEEP_MONTHS]; /* [band][month], as given */
} gs_sweep_scatter;

typedef struct gs_sweep {
    char origin[512];     /* the file as given */
    char name[128];       /* file name without .yaml */
    char base_path[1024]; /* base scene, relative to the sweep file's folder */
    uint64_t seed;        /* the sweep seed (default 1) */
    int nseeds;           /* replicates per point */
    uint64_t *seed_list;  /* NULL: derived from seed and the case; else nseeds given seeds */
    int nsets;            /* fixed overrides for every case */
    gs_sweep_set *sets;
    int naxes;
    gs_sweep_axis *axes;
    gs_sweep_scatter scatter;
    gs_ynode *tree; /* owns every node the fields point at */
} gs_sweep;

/* "january" ... "december": the keys of a scatter's months table. */
extern const char *const GS_SWEEP_MONTH_NAMES[GS_SWEEP_MONTHS];

/* Parses a sweep file from text[0..len) (need not be NUL-terminated);
 * origin names it in messages and is the folder the base path is relative
 * to. On error returns -1 with err naming file, line and key (kind
 * GS_ERR_INPUT). Checks the sweep's own structure only; gs_sweep_check
 * loads every case's scene. */
int gs_sweep_parse(gs_sweep *sw, const char *text, size_t len, const char *origin, gs_error *err);
int gs_sweep_load(gs_sweep *sw, const char *path, gs_error *err);
void gs_sweep_free(gs_sweep *sw);

/* One case: index in the expansion order, its id ("0007", the folder name),
 * the overrides (fixed sets, then the varied keys, then sim.seed), the
 * varied values alone, its seed and weight (scatter; else 0). */
typedef struct gs_sweep_case {
    int index;
    char id[16];
    int replicate;
    int bin; /* scatter bin, -1 if none */
    uint64_t seed;
    double weight;
    int nvaried;
    const char **varied_keys; /* point into the sweep */
    char **varied_values;     /* owned */
    const gs_ynode **varied_nodes;
    int nsets;   /* every override including sim.seed */
    char **sets; /* "key=value", owned */
} gs_sweep_case;

typedef struct gs_sweep_cases {
    int n;
    gs_sweep_case *cases;
    int nvaried; /* columns: the same keys, in the same order, for every case */
    const char **varied_keys;
    int has_weight;
} gs_sweep_cases;

/* Expands the sweep: axes in file order (the first varies slowest), then
 * the scatter bins, then the seeds. Deterministic; ids are the index padded
 * to at least 4 digits. */
int gs_sweep_expand(const gs_sweep *sw, gs_sweep_cases *out, gs_error *err);
void gs_sweep_cases_free(gs_sweep_cases *c);

/* The seed of replicate r of a point whose varied values are given: with
 * a seed list its r-th entry, else a hash of the sweep seed, the varied
 * keys and values and r (so it depends on what the case is, not on where it
 * runs or on its place in the list). */
uint64_t gs_sweep_case_seed(const gs_sweep *sw, int nvaried, const char *const *keys, char *const *values,
                            int replicate);

/* The base scene's path as a scene loader wants it (relative to the sweep
 * file's folder). */
void gs_sweep_base_scene(const gs_sweep *sw, char *out, size_t size);

/* Loads every case's scene (base + overrides) and reports the first that
 * does not load, at the sweep file line of the value that broke it. */
int gs_sweep_check(const gs_sweep *sw, const gs_sweep_cases *c, gs_error *err);

/* The sweep as resolved (defaults filled in, weights normalised, the run
 * point of each bin) as JSON, with no path but the base as written. */
void gs_sweep_write_resolved_json(const gs_sweep *sw, FILE *f);

/* cases.csv: case_id, every varied key, seed, weight (scatter). Malloc'd. */
char *gs_sweep_cases_csv(const gs_sweep_cases *c, size_t *len);

/* Appends a CSV field (quoted when it holds a comma, quote or newline). */
void gs_csv_field(char **buf, size_t *len, size_t *cap, const char *s);
void gs_csv_append(char **buf, size_t *len, size_t *cap, const char *s);

#endif
