/* cmd_run: `glidesim run SCENE`: load and check the scene, simulate it, and
 * write DIR/timeseries.csv, DIR/summary.json (and DIR/umbilical.nc when the
 * scene's output.umbilical_nc asks for it). Order matters for the
 * promises in the help text: nothing is created before the scene is valid,
 * and the two outputs appear only once both are completely written. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>

#include "../scene/scene.h"
#include "../sim/constants.h"
#include "../sim/metrics.h"
#include "../sim/sim.h"
#include "cli_common.h"
#include "commands.h"
#include "interrupt.h"
#include "output_csv.h"
#include "progress.h"
#include "run_dir.h"
#include "run_outputs.h"
#include "run_umbilical.h"

static const gs_cli_desc RUN_CLI = {
    .command = "run",
    .summary = "Simulates SCENE (a scene .yaml, see docs/scenes.md) and writes\n"
               "DIR/timeseries.csv (one row per output sample) and DIR/summary.json\n"
               "(the resolved scene, Hs, per-phase and heading statistics, tension),\n"
               "and DIR/umbilical.nc (the cable record, NetCDF) for the lumped cable, or\n"
               "for the spring with --set output.umbilical_nc=always.",
    .details = "Nothing is written when the scene is invalid. DIR holds one run: it is locked\n"
               "(a second run or render into it is refused, exit 2), the outputs are written\n"
               "to a private staging folder and swapped in whole at the end, so DIR holds\n"
               "either the earlier run or this one. A run that diverges prints the time and\n"
               "the quantity, leaves the rows it has as DIR/timeseries.partial.csv (no\n"
               "summary.json) and exits 1. SIGINT/SIGTERM stop it at once, leave DIR as it\n"
               "was and exit 130/143. Same scene and seed: identical bytes.\n"
               "See docs/reliability.md.",
};

static int on_progress(void *user, double t_s, double duration_s)
{
    (void)duration_s;
    gs_progress_update((gs_progress *)user, t_s);
    return gs_interrupted(); /* nonzero stops the run */
}

/* The few numbers one looks at first; the rest is in summary.json. */
static void print_headline(const gs_scene *sc, const gs_metrics *m)
{
    fprintf(stderr,
            "%s: Hs %.2f m (target %.2f), mean surge speed SG %.3f m/s, SF %.3f m/s, "
            "tension mean %.0f N, max %.0f N, slack %.1f%%\n",
            sc->name, m->hs_realised_m, m->hs_target_m, m->sg_speed_mean_m_s, m->sf_speed_mean_m_s, m->tension_mean_n,
            m->tension_max_n, 100.0 * m->slack_fraction);
    if (m->has_heading)
        fprintf(stderr, "%s: heading MAE SG %.2f deg, SF %.2f deg, rudder MV %.3f deg\n", sc->name,
                m->sg_mae_rad / GS_DEG, m->sf_mae_rad / GS_DEG, m->rudder_mv_rad / GS_DEG);
}

static int simulate(const gs_cli *cli, gs_scene *sc, const char *dir)
{
    gs_error err;
    memset(&err, 0, sizeof err);
    /* a run that writes umbilical.nc and cannot: say so now rather than
     * after the simulation (docs/install.md); one that does not never maps
     * netCDF and HDF5 */
    if (gs_run_umbilical_writes_nc(sc) && gs_run_umbilical_load("run")) return 2;
    gs_sim *sim = gs_sim_make(&sc->sim, &err);
    if (!sim) {
        gs_cli_print_error(&err);
        return gs_cli_exit_status(&err);
    }
    /* Opened now, before the run, so an unwritable or busy DIR is found in
     * a second rather than after an hour of simulation: bad input, exit 2. */
    gs_interrupt_install(); /* first: a signal from now on leaves nothing behind */
    gs_run_dir *rd = gs_run_dir_open(dir, "run", &err);
    if (!rd) {
        gs_cli_print_error(&err);
        gs_sim_free(sim);
        return 2;
    }
    char label[200];
    snprintf(label, sizeof label, "run %s", sc->name);
    gs_progress_desc pd = {.label = label, .unit = "s", .total = sc->sim.duration_s, .quiet = cli->quiet};
    gs_progress prog = gs_progress_make(&pd);
    gs_record rec;
    gs_record_init(&rec);
    int status = 0;
    if (gs_sim_run(sim, &rec, on_progress, &prog, &err)) {
        gs_progress_finish(&prog, 0);
        if (gs_interrupted()) {
            gs_run_dir_abort(rd);
            char at[64];
            snprintf(at, sizeof at, "t = %g s", rec.n ? rec.samples[rec.n - 1].t_s : 0.0);
            gs_interrupt_report(dir, at);
            status = gs_interrupt_exit_status();
        } else {
            gs_cli_print_error(&err);
            status = gs_cli_exit_status(&err);
            /* a diverged run's rows replace the earlier run they would contradict */
            if (err.kind == GS_ERR_DIVERGED && gs_run_outputs_write_partial(rd, &rec, cli->quiet) == 0) {
                if (gs_run_dir_commit(rd, &err)) gs_cli_print_error(&err);
            } else {
                gs_run_dir_abort(rd);
            }
        }
    } else {
        gs_progress_finish(&prog, 1);
        gs_metrics m;
        gs_metrics_compute(&rec, gs_sim_get_desc(sim), &m);
        int rc = gs_run_outputs_write(rd, sc, &rec, &m, &err);
        if (rc)
            gs_run_dir_abort(rd);
        else
            rc = gs_run_dir_commit(rd, &err);
        if (rc) {
            gs_cli_print_error(&err);
            status = 1;
        } else if (!cli->quiet) {
            if (rec.cable.n_nodes >= 2 && gs_run_umbilical_writes_nc(sc))
                fprintf(stderr, "glidesim: wrote %s/timeseries.csv (%zu rows), %s/summary.json and %s/umbilical.nc\n",
                        dir, rec.n, dir, dir);
            else
                fprintf(stderr, "glidesim: wrote %s/timeseries.csv (%zu rows) and %s/summary.json\n", dir, rec.n, dir);
            print_headline(sc, &m);
        }
    }
    gs_record_free(&rec);
    gs_sim_free(sim);
    return status;
}

int gs_cmd_run(int argc, char **argv)
{
    gs_cli cli;
    int rc = gs_cli_parse(&cli, &RUN_CLI, argc, argv);
    if (rc == GS_CLI_DONE) return 0;
    if (rc != GS_CLI_OK) return 2;

    gs_scene sc;
    if (gs_cli_load_scene(&cli, &sc)) {
        gs_cli_free(&cli);
        return 2;
    }
    char dir[1024];
    gs_cli_output_dir(&cli, sc.name, dir, sizeof dir);

    int status = simulate(&cli, &sc, dir);
    gs_scene_free(&sc);
    gs_cli_free(&cli);
    return status;
}
