/* run_outputs: see run_outputs.h. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "output_csv.h"
#include "output_summary.h"
#include "run_outputs.h"
#include "run_umbilical.h"

/* Opens name in the staging folder; errors name the final path, the one
 * the user knows. */
static int open_output(const gs_run_dir *rd, const char *name, gs_atomic_file *af, gs_error *err)
{
    char path[1400];
    if (gs_atomic_open(af, gs_run_dir_path(rd, name, path, sizeof path), err) == 0) return 0;
    gs_run_dir_final_path(rd, name, err->file, sizeof err->file);
    return -1;
}

static int commit_output(const gs_run_dir *rd, const char *name, gs_atomic_file *af, int failed, gs_error *err)
{
    if (!failed && gs_atomic_commit(af, err) == 0) return 0;
    /* The writer's last failing write left its reason in errno (ENOSPC on
     * a full disk, EFBIG past a file size limit); say it. */
    int e = errno;
    if (failed) gs_error_set(err, GS_ERR_IO, "", 0, NULL, "cannot write: %s", e ? strerror(e) : "write error");
    gs_atomic_abort(af);
    gs_run_dir_final_path(rd, name, err->file, sizeof err->file);
    return -1;
}

int gs_run_outputs_write(const gs_run_dir *rd, const gs_scene *sc, const gs_record *rec, const gs_metrics *m,
                         gs_error *err)
{
    return gs_run_outputs_write_render(rd, sc, rec, m, NULL, err);
}

int gs_run_outputs_write_render(const gs_run_dir *rd, const gs_scene *sc, const gs_record *rec, const gs_metrics *m,
                                const gs_summary_render *render, gs_error *err)
{
    gs_atomic_file af;
    if (open_output(rd, "timeseries.csv", &af, err)) return -1;
    if (commit_output(rd, "timeseries.csv", &af, gs_output_csv_write(af.f, rec) != 0, err)) return -1;
    /* umbilical.nc and the cable inspection for summary.json */
    gs_umbilical_summary u;
    char nc[1400];
    if (gs_run_umbilical_write(gs_run_dir_path(rd, "umbilical.nc", nc, sizeof nc), sc, &rec->cable, &u, err)) {
        gs_run_dir_final_path(rd, "umbilical.nc", err->file, sizeof err->file);
        return -1;
    }
    int rc = open_output(rd, "summary.json", &af, err);
    if (rc == 0)
        rc =
            commit_output(rd, "summary.json", &af,
                          gs_output_summary_write_render(af.f, sc, m, rec->n, u.n_nodes ? &u : NULL, render) != 0, err);
    gs_umbilical_summary_free(&u);
    return rc;
}

int gs_run_outputs_write_partial(const gs_run_dir *rd, const gs_record *rec, int quiet)
{
    if (rec->n == 0) return -1;
    gs_atomic_file af;
    gs_error err;
    if (open_output(rd, "timeseries.partial.csv", &af, &err)) return -1;
    if (commit_output(rd, "timeseries.partial.csv", &af, gs_output_csv_write(af.f, rec) != 0, &err)) return -1;
    char path[1400];
    if (!quiet)
        fprintf(stderr, "glidesim: the rows up to t = %g s are in %s\n", rec->samples[rec->n - 1].t_s,
                gs_run_dir_final_path(rd, "timeseries.partial.csv", path, sizeof path));
    return 0;
}
