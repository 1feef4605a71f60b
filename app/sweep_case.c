/* sweep_case: one case of a sweep run into its own run folder,
 * DIR/cases/<id>, through run_dir (locked, written into a private staging
 * folder, swapped in whole): exactly the files `glidesim run` leaves
 * (timeseries.csv and summary.json, or timeseries.partial.csv when it
 * diverged) plus case.json (status, message, wall time). case.json marks a
 * finished case; a killed case leaves none, so it is run again. */
#define _POSIX_C_SOURCE 200809L
#include "sweep_case.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "../scene/json_write.h"
#include "../sim/metrics.h"
#include "atomic_file.h"
#include "run_outputs.h"
#include "run_umbilical.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* case.json in rd's staging folder. */
static int write_record(const gs_run_dir *rd, const gs_sweep_case *k, int ok, const char *message, double wall_s,
                        gs_error *err)
{
    char path[1400];
    gs_atomic_file af;
    if (gs_atomic_open(&af, gs_run_dir_path(rd, "case.json", path, sizeof path), err)) return -1;
    char host[64] = "";
    gethostname(host, sizeof host - 1);
    gs_json j;
    gs_json_init(&j, af.f, 0);
    gs_json_object_begin(&j);
    gs_json_member_string(&j, "case_id", k->id);
    gs_json_member_string(&j, "status", ok ? "ok" : "failed");
    gs_json_key(&j, "message");
    if (message)
        gs_json_string(&j, message);
    else
        gs_json_null(&j);
    gs_json_member_uint64(&j, "seed", k->seed);
    gs_json_key(&j, "overrides");
    gs_json_array_begin(&j);
    for (int i = 0; i < k->nsets; i++) gs_json_string(&j, k->sets[i]);
    gs_json_array_end(&j);
    /* run-to-run: read only into timing.csv, never into results.csv */
    gs_json_member_number(&j, "wall_s", wall_s);
    gs_json_member_string(&j, "host", host);
    gs_json_object_end(&j);
    fputc('\n', af.f);
    if (gs_atomic_commit(&af, err)) {
        gs_atomic_abort(&af);
        return -1;
    }
    return 0;
}

/* Simulates the case into the run folder rd; *message gets the reason it
 * failed. -1 the case failed, -2 its outputs could not be written. */
static int simulate(const char *base_scene, const gs_sweep_case *k, const gs_run_dir *rd, char *message, size_t size)
{
    gs_error err;
    memset(&err, 0, sizeof err);
    gs_scene sc;
    if (gs_scene_load(&sc, base_scene, (const char *const *)k->sets, k->nsets, &err)) {
        gs_error_format(&err, message, (int)size);
        return -1;
    }
    /* a case that is to write umbilical.nc without its writer: found before
     * simulating, and not the case's fault (-2) */
    if (gs_run_umbilical_writes_nc(&sc) && gs_run_umbilical_load("sweep")) {
        snprintf(message, size, "umbilical.nc: the netcdf module (glidesim-netcdf.so) is not installed");
        gs_scene_free(&sc);
        return -2;
    }
    gs_sim *sim = gs_sim_make(&sc.sim, &err);
    if (!sim) {
        gs_error_format(&err, message, (int)size);
        gs_scene_free(&sc);
        return -1;
    }
    gs_record rec;
    gs_record_init(&rec);
    int rc = 0;
    if (gs_sim_run(sim, &rec, NULL, NULL, &err)) {
        gs_error_format(&err, message, (int)size);
        gs_run_outputs_write_partial(rd, &rec, 1);
        rc = -1;
    } else {
        gs_metrics m;
        gs_metrics_compute(&rec, gs_sim_get_desc(sim), &m);
        if (gs_run_outputs_write(rd, &sc, &rec, &m, &err)) {
            gs_error_format(&err, message, (int)size);
            rc = -2; /* could not write: not the case's fault */
        }
    }
    gs_record_free(&rec);
    gs_sim_free(sim);
    gs_scene_free(&sc);
    return rc;
}

int gs_sweep_case_run(const char *dir, const char *base_scene, const gs_sweep_case *k, gs_error *err)
{
    char final[1200];
    snprintf(final, sizeof final, "%s/cases/%s", dir, k->id);
    gs_run_dir *rd = gs_run_dir_open(final, "sweep", err);
    if (!rd) return -1;
    double t0 = now_s();
    char message[1200] = "";
    int rc = simulate(base_scene, k, rd, message, sizeof message);
    if (rc == -2) {
        gs_run_dir_abort(rd);
        return gs_error_set(err, GS_ERR_IO, final, 0, NULL, "%s", message);
    }
    if (write_record(rd, k, rc == 0, rc ? message : NULL, now_s() - t0, err) || gs_run_dir_commit(rd, err)) {
        gs_run_dir_abort(rd);
        return -1;
    }
    return rc == 0 ? 0 : 1;
}

int gs_sweep_case_record_crash(const char *dir, const gs_sweep_case *k, const char *message, gs_error *err)
{
    char final[1200];
    snprintf(final, sizeof final, "%s/cases/%s", dir, k->id);
    gs_run_dir *rd = gs_run_dir_open(final, "sweep", err);
    if (!rd) return -1;
    if (write_record(rd, k, 0, message, NAN, err) || gs_run_dir_commit(rd, err)) {
        gs_run_dir_abort(rd);
        return -1;
    }
    return 0;
}
