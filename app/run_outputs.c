/* run_outputs: see run_outputs.h. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "atomic_file.h"
#include "output_csv.h"
#include "output_summary.h"
#include "run_outputs.h"

int gs_run_outputs_write(const char *dir, const gs_scene *sc, const gs_record *rec, const gs_metrics *m, gs_error *err)
{
    char path[1100];
    gs_atomic_file csv, summary;
    memset(&csv, 0, sizeof csv);
    memset(&summary, 0, sizeof summary);
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    if (gs_atomic_open(&csv, path, err)) return -1;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    if (gs_atomic_open(&summary, path, err)) {
        gs_atomic_abort(&csv);
        return -1;
    }
    if (gs_output_csv_write(csv.f, rec)) {
        gs_error_set(err, GS_ERR_IO, csv.path, 0, NULL, "write error");
        goto fail;
    }
    if (gs_output_summary_write(summary.f, sc, m, rec->n)) {
        gs_error_set(err, GS_ERR_IO, summary.path, 0, NULL, "write error");
        goto fail;
    }
    if (gs_atomic_commit(&csv, err)) goto fail;
    if (gs_atomic_commit(&summary, err)) {
        unlink(csv.path); /* a CSV without its summary would look like a finished run */
        goto fail;
    }
    /* a folder holds one run: an earlier diverged run's rows go */
    snprintf(path, sizeof path, "%s/timeseries.partial.csv", dir);
    unlink(path);
    return 0;
fail:
    gs_atomic_abort(&csv);
    gs_atomic_abort(&summary);
    return -1;
}

void gs_run_outputs_write_partial(const char *dir, const gs_record *rec, int quiet)
{
    if (rec->n == 0) return;
    char path[1100];
    snprintf(path, sizeof path, "%s/timeseries.partial.csv", dir);
    gs_atomic_file af;
    gs_error err;
    /* a folder holds one run: an earlier finished run's files go, so that
     * nothing here looks like the result of this one */
    char old[1100];
    snprintf(old, sizeof old, "%s/timeseries.csv", dir);
    unlink(old);
    snprintf(old, sizeof old, "%s/summary.json", dir);
    unlink(old);
    if (gs_atomic_open(&af, path, &err)) return;
    if (gs_output_csv_write(af.f, rec) || gs_atomic_commit(&af, &err)) {
        gs_atomic_abort(&af);
        return;
    }
    if (!quiet) fprintf(stderr, "glidesim: the rows up to t = %g s are in %s\n", rec->samples[rec->n - 1].t_s, path);
}
