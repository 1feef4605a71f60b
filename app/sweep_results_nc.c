/* sweep_results_nc: see sweep_results_nc.h. A varied key is a float64
 * variable when every case's value is a number, else a string variable
 * holding the YAML text results.csv has. */
#define _POSIX_C_SOURCE 200809L
#include "sweep_results_nc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "sweep_dir.h"

const char *gs_sweep_key_units(const char *key)
{
    /* longest suffix first: "_m_s" before "_s" */
    static const char *const SUFFIX[][2] = {
        {"_rad_s", "rad s-1"}, {"_deg_s", "degree s-1"},
        {"_m_s", "m s-1"},     {"_n_m2", "N m2"},
        {"_kg_m3", "kg m-3"},  {"_deg", "degree"},
        {"_rad", "rad"},       {"_kg", "kg"},
        {"_m", "m"},           {"_s", "s"},
        {"_n", "N"},           {"_hz", "Hz"},
    };
    size_t n = strlen(key);
    for (size_t i = 0; i < sizeof SUFFIX / sizeof SUFFIX[0]; i++) {
        size_t k = strlen(SUFFIX[i][0]);
        if (n > k && !strcmp(key + n - k, SUFFIX[i][0])) return SUFFIX[i][1];
    }
    return NULL;
}

static int all_numbers(const gs_sweep_cases *c, int v, double *out)
{
    for (int r = 0; r < c->n; r++) {
        const char *s = c->cases[r].varied_values[v];
        char *end;
        out[r] = strtod(s, &end);
        if (end == s || *end || !isfinite(out[r])) return 0;
    }
    return 1;
}

typedef struct nc_build {
    gs_nc_col cols[64 + 16];
    int ncols;
    char long_names[64][200];
    double *numbers[64 + 16]; /* owned arrays */
    int nnumbers;
    const char **status, **message, **ids;
    const char ***strings; /* per varied key: owned array of pointers */
    uint64_t *seeds;
} nc_build;

static double *numbers(nc_build *b, size_t n)
{
    double *d = calloc(n + 1, sizeof *d);
    if (!d) abort();
    b->numbers[b->nnumbers++] = d;
    return d;
}

static gs_nc_col *add(nc_build *b, const char *name, const char *units, const char *long_name, gs_nc_col_kind kind)
{
    gs_nc_col *col = &b->cols[b->ncols++];
    memset(col, 0, sizeof *col);
    col->name = name;
    col->units = units;
    col->long_name = long_name;
    col->kind = kind;
    return col;
}

static void build(nc_build *b, const gs_sweep_cases *c, const gs_sweep_outcomes *o)
{
    size_t n = (size_t)c->n;
    b->ids = calloc(n, sizeof *b->ids);
    b->status = calloc(n, sizeof *b->status);
    b->message = calloc(n, sizeof *b->message);
    b->seeds = calloc(n, sizeof *b->seeds);
    b->strings = calloc((size_t)c->nvaried + 1, sizeof *b->strings);
    if (!b->ids || !b->status || !b->message || !b->seeds || !b->strings) abort();
    for (size_t r = 0; r < n; r++) {
        const gs_sweep_outcome *oc = &o->o[r];
        b->ids[r] = c->cases[r].id;
        b->seeds[r] = c->cases[r].seed;
        b->status[r] = oc->state == GS_CASE_OK ? "ok" : oc->state == GS_CASE_FAILED ? "failed" : "missing";
        b->message[r] = oc->state == GS_CASE_FAILED ? oc->message : "";
    }
    add(b, "case_id", NULL, "case id: its index in the sweep's expansion, and its folder cases/<case_id>",
        GS_NC_COL_STRING)
        ->s = b->ids;
    for (int v = 0; v < c->nvaried && v < 64; v++) {
        const char *key = c->varied_keys[v];
        snprintf(b->long_names[v], sizeof b->long_names[v], "scene key %s, as the sweep varies it", key);
        double *d = numbers(b, n);
        if (all_numbers(c, v, d)) {
            add(b, key, gs_sweep_key_units(key), b->long_names[v], GS_NC_COL_DOUBLE)->d = d;
        } else {
            b->strings[v] = calloc(n, sizeof **b->strings);
            if (!b->strings[v]) abort();
            for (size_t r = 0; r < n; r++) b->strings[v][r] = c->cases[r].varied_values[v];
            add(b, key, NULL, b->long_names[v], GS_NC_COL_STRING)->s = b->strings[v];
        }
    }
    add(b, "seed", NULL, "the case's sim.seed", GS_NC_COL_UINT64)->u = b->seeds;
    if (c->has_weight) {
        double *d = numbers(b, n);
        for (size_t r = 0; r < n; r++) d[r] = c->cases[r].weight;
        add(b, "weight", "1", "occurrence weight of the case's scatter bin (the bins sum to 1)", GS_NC_COL_DOUBLE)->d =
            d;
    }
    add(b, "status", NULL, "ok, or failed (see message)", GS_NC_COL_STRING)->s = b->status;
    for (int i = 0; i < GS_SWEEP_NCOLUMNS; i++) {
        if (!o->has_column[i]) continue;
        double *d = numbers(b, n);
        for (size_t r = 0; r < n; r++) d[r] = o->o[r].values[i];
        add(b, GS_SWEEP_COLUMNS[i].name, GS_SWEEP_COLUMNS[i].units, GS_SWEEP_COLUMNS[i].long_name, GS_NC_COL_DOUBLE)
            ->d = d;
    }
    add(b, "message", NULL, "why the case failed (empty when ok)", GS_NC_COL_STRING)->s = b->message;
}

static void build_free(nc_build *b, int nvaried)
{
    for (int i = 0; i < b->nnumbers; i++) free(b->numbers[i]);
    for (int v = 0; b->strings && v < nvaried; v++) free(b->strings[v]);
    free(b->strings);
    free(b->ids);
    free(b->status);
    free(b->message);
    free(b->seeds);
}

int gs_sweep_results_nc_write(const char *dir, const gs_sweep *sw, const gs_sweep_cases *c, const gs_sweep_outcomes *o,
                              const gs_netcdf_api *nc, gs_error *err)
{
    char path[1200];
    if (c->nvaried > 64)
        return gs_error_set(err, GS_ERR_INPUT, sw->origin, 0, NULL, "results.nc takes at most 64 varied keys");
    /* the sweep file as the folder keeps it (DIR/sweep.yaml, the same text
     * for `sweep` and `sweep merge`) */
    snprintf(path, sizeof path, "%s/sweep.yaml", dir);
    size_t len;
    char *text = gs_sweep_read_text(path, &len);
    if (!text) return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot read");
    char *resolved = NULL;
    size_t rlen = 0;
    FILE *mf = open_memstream(&resolved, &rlen);
    if (!mf) abort();
    gs_sweep_write_resolved_json(sw, mf);
    fclose(mf);
    nc_build b;
    memset(&b, 0, sizeof b);
    build(&b, c, o);
    const gs_nc_attr attrs[] = {
        {"Conventions", "CF-1.10", 0},
        {"title", "glidesim sweep results: one row per case, as results.csv", 0},
        {"source", "glidesim " GLIDESIM_VERSION, 0},
        {"glidesim_version", GLIDESIM_VERSION, 0},
        {"comment",
         "every case's resolved scene and full outputs are in cases/<case_id>/ (summary.json); columns are "
         "described in docs/sweeps.md",
         0},
        {"sweep_seed", NULL, sw->seed},
        {"sweep_file", text, 0},
        {"sweep_resolved", resolved, 0},
    };
    gs_nc_table t = {"case", (size_t)c->n, b.cols, b.ncols, attrs, (int)(sizeof attrs / sizeof attrs[0])};
    /* atomically: netCDF writes a temporary of gs_atomic_file's, which is
     * then synced and renamed */
    snprintf(path, sizeof path, "%s/results.nc", dir);
    gs_atomic_file af;
    int rc = gs_atomic_open(&af, path, err);
    if (rc == 0) {
        fclose(af.f);
        af.f = NULL;
        rc = nc->write_table(af.tmp_path, &t, err);
        if (rc == 0 && !(af.f = fopen(af.tmp_path, "rb+")))
            rc = gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot reopen the written file");
        if (rc == 0) rc = gs_atomic_commit(&af, err);
        if (rc) {
            gs_atomic_abort(&af);
            snprintf(err->file, sizeof err->file, "%.*s", (int)sizeof err->file - 1, path);
        }
    }
    build_free(&b, c->nvaried);
    free(resolved);
    free(text);
    return rc;
}
