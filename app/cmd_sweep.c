/* cmd_sweep: `glidesim sweep SWEEP.yaml -o DIR [-j N] [--shard K/N]` and
 * `glidesim sweep merge DIR`. The sweep file is read and every case's scene
 * checked before anything is written; then DIR/cases.csv, then the cases
 * not yet finished are run, each in its own forked process (a crash or a
 * blow-up in one case cannot take the others down, and the simulator's
 * state is never shared), at most N at a time. When every case of the sweep
 * is finished the tables are merged (results.csv, results.nc, timing.csv,
 * and for a scatter diagram climate.json). See docs/sweeps.md. */
#define _DEFAULT_SOURCE
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "../sweep/sweep.h"
#include "../sweep/sweep_results.h"
#include "atomic_file.h"
#include "cli_common.h"
#include "interrupt.h"
#include "commands.h"
#include "progress.h"
#include "run_dir.h"
#include "run_umbilical.h"
#include "sweep_case.h"
#include "sweep_dir.h"
#include "sweep_results_nc.h"

static const char USAGE[] =
    "usage: glidesim sweep SWEEP.yaml [-o DIR] [-j N] [--shard K/N] [--retry-failed] [--check] [-q]\n"
    "       glidesim sweep merge DIR [-q]\n\n"
    "Runs every case of a sweep file (a base scene, axes over scene keys, seeds,\n"
    "or a scatter diagram of sea states; see docs/sweeps.md) and collects them.\n\n"
    "options:\n"
    "  -o, --output DIR      sweep folder (default out/<sweep name>; created with parents)\n"
    "  -j, --jobs N          cases run at once, each in its own process\n"
    "                        (default: SLURM_CPUS_PER_TASK if set, else all cores)\n"
    "  --shard K/N           run only the K-th of N slices (K = 1..N; case i is in\n"
    "                        slice i mod N + 1). Under a Slurm job array the slice is\n"
    "                        SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of\n"
    "                        SLURM_ARRAY_TASK_COUNT unless --shard is given\n"
    "  --retry-failed        run failed cases again (they are kept otherwise)\n"
    "  --check               only read the sweep file and check every case's scene;\n"
    "                        print the number of cases, write nothing\n"
    "  -q, --quiet           no progress output\n"
    "  -h, --help            this help\n\n"
    "DIR/cases.csv (case_id, every varied key, seed, weight) is written first; each\n"
    "case's run outputs appear in DIR/cases/<id>/ only once complete. Run the same\n"
    "command again after an interruption: finished cases are kept, the rest run.\n"
    "When every case is finished: DIR/results.csv (one row per case), the same as\n"
    "NetCDF in DIR/results.nc, DIR/timing.csv\n"
    "(wall times) and, for a scatter diagram, DIR/climate.json and a printed table.\n"
    "`glidesim sweep merge DIR` does that step alone (after the shards of a cluster\n"
    "job). results.csv is byte-identical however the cases were run.\n\n"
    "exit status: 0 all cases ran, 1 some case failed (each is in results.csv with its\n"
    "message) or could not be written, 2 bad input (sweep file, a case's scene,\n"
    "command line), 130/143 interrupted by SIGINT/SIGTERM (run again to\n"
    "continue)\n";

typedef struct sweep_opts {
    const char *sweep_path, *out_dir;
    int jobs, shard_k, shard_n, retry_failed, quiet, merge, check;
} sweep_opts;

static int usage_error(const char *what, const char *arg)
{
    fprintf(stderr, "glidesim sweep: %s%s%s (see glidesim sweep --help)\n", what, arg ? " " : "", arg ? arg : "");
    return 2;
}

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (!s[0] || *end || v < lo || v > hi) return -1;
    *out = (int)v;
    return 0;
}

static int parse_shard(const char *s, int *k, int *n)
{
    char a[32];
    const char *slash = strchr(s, '/');
    if (!slash || (size_t)(slash - s) >= sizeof a) return -1;
    memcpy(a, s, (size_t)(slash - s));
    a[slash - s] = '\0';
    if (parse_int(slash + 1, 1, 1000000, n) || parse_int(a, 1, *n, k)) return -1;
    return 0;
}

/* Slurm's job array, when the command runs inside one. */
static int shard_from_slurm(sweep_opts *o)
{
    const char *id = getenv("SLURM_ARRAY_TASK_ID"), *count = getenv("SLURM_ARRAY_TASK_COUNT");
    const char *min = getenv("SLURM_ARRAY_TASK_MIN");
    if (!id || !count) return 0;
    int i, n, lo = 0;
    if (parse_int(id, 0, 100000000, &i) || parse_int(count, 1, 1000000, &n) ||
        (min && parse_int(min, 0, 100000000, &lo)) || i - lo >= n || i < lo)
        return usage_error("cannot read the shard from SLURM_ARRAY_TASK_ID / _MIN / _COUNT =", id);
    o->shard_k = i - lo + 1;
    o->shard_n = n;
    return 0;
}

static int parse_args(int argc, char **argv, sweep_opts *o)
{
    memset(o, 0, sizeof *o);
    int i = 1;
    if (argc > 1 && !strcmp(argv[1], "merge")) {
        o->merge = 1;
        i = 2;
    }
    const char *jobs = NULL, *shard = NULL;
    for (; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(USAGE, stdout);
            return 1;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o->quiet = 1;
        } else if (!o->merge && (!strcmp(a, "-o") || !strcmp(a, "--output"))) {
            if (++i >= argc || !argv[i][0]) return usage_error(a, "needs a folder");
            o->out_dir = argv[i];
        } else if (!o->merge && (!strcmp(a, "-j") || !strcmp(a, "--jobs"))) {
            if (++i >= argc) return usage_error(a, "needs a number");
            jobs = argv[i];
        } else if (!o->merge && !strncmp(a, "-j", 2) && a[2]) {
            jobs = a + 2;
        } else if (!o->merge && !strcmp(a, "--shard")) {
            if (++i >= argc) return usage_error(a, "needs K/N");
            shard = argv[i];
        } else if (!o->merge && !strcmp(a, "--retry-failed")) {
            o->retry_failed = 1;
        } else if (!o->merge && !strcmp(a, "--check")) {
            o->check = 1;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option", a);
        } else if (!o->sweep_path) {
            o->sweep_path = a;
        } else {
            return usage_error("unexpected argument", a);
        }
    }
    if (!o->sweep_path) return usage_error(o->merge ? "missing DIR (a sweep folder)" : "missing SWEEP.yaml", NULL);
    if (jobs && parse_int(jobs, 1, 4096, &o->jobs)) return usage_error("-j expects a number of processes, got", jobs);
    if (shard && parse_shard(shard, &o->shard_k, &o->shard_n))
        return usage_error("--shard expects K/N with 1 <= K <= N, got", shard);
    if (!shard && !o->merge && shard_from_slurm(o)) return 2;
    if (!o->jobs) {
        const char *cpus = getenv("SLURM_CPUS_PER_TASK");
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        if (!cpus || parse_int(cpus, 1, 4096, &o->jobs)) o->jobs = n > 0 ? (int)n : 1;
    }
    return 0;
}

static int in_shard(const sweep_opts *o, int index) { return o->shard_n == 0 || index % o->shard_n == o->shard_k - 1; }

/* Staging folders of this shard's cases left by a killed sweep
 * (DIR/cases/.<id>.glidesim-staging.PID, app/run_dir.c). A case killed
 * between its swap and the removal of the folder it replaced leaves one
 * beside a finished case, which no later run of that case would clear. The
 * caller holds this shard's lock, and the case processes of a killed sweep
 * die with it (and hold the lock until they do), so none is in use. */
static void remove_stale_staging(const char *dir, const sweep_opts *o, int ncases)
{
    char cases[1100];
    snprintf(cases, sizeof cases, "%s/cases", dir);
    DIR *d = opendir(cases);
    if (!d) return;
    struct dirent *e;
    while ((e = readdir(d))) {
        const char *tag = strstr(e->d_name, ".glidesim-staging.");
        if (e->d_name[0] != '.' || !tag || tag == e->d_name) continue;
        char *end;
        long i = strtol(e->d_name + 1, &end, 10);
        if (end != tag || i < 0 || i >= ncases || !in_shard(o, (int)i)) continue;
        char path[1400];
        snprintf(path, sizeof path, "%s/%s", cases, e->d_name);
        gs_remove_tree(path);
    }
    closedir(d);
}

static int is_finished(const char *dir, const gs_sweep_case *k, int retry_failed)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/cases/%s/case.json", dir, k->id);
    size_t len;
    char *text = gs_sweep_read_text(path, &len);
    if (!text) return 0;
    int failed = strstr(text, "\"status\": \"failed\"") != NULL;
    free(text);
    return !(failed && retry_failed);
}

/* DIR/cases.csv: written the first time, compared every other time, so a
 * folder never mixes the cases of two different sweeps. */
static int write_case_list(const char *dir, const gs_sweep *sw, const gs_sweep_cases *c, gs_error *err)
{
    size_t len;
    char *csv = gs_sweep_cases_csv(c, &len);
    char path[1200];
    snprintf(path, sizeof path, "%s/cases.csv", dir);
    size_t old_len;
    char *old = gs_sweep_read_text(path, &old_len);
    int rc = 0;
    if (old && (old_len != len || memcmp(old, csv, len)))
        rc = gs_error_set(err, GS_ERR_INPUT, path, 0, NULL,
                          "this folder holds the cases of another sweep (its cases.csv differs from what %s "
                          "expands to); use another -o folder",
                          sw->origin);
    else if (!old)
        rc = gs_sweep_write_text(path, csv, len, err);
    free(old);
    free(csv);
    if (rc) return -1;
    /* a copy of the sweep file, so that `sweep merge DIR` needs only DIR */
    size_t slen;
    char *text = gs_sweep_read_text(sw->origin, &slen);
    if (!text) return gs_error_set(err, GS_ERR_IO, sw->origin, 0, NULL, "cannot read the sweep file again");
    snprintf(path, sizeof path, "%s/sweep.yaml", dir);
    size_t cur_len;
    char *cur = gs_sweep_read_text(path, &cur_len);
    if (!cur || cur_len != slen || memcmp(cur, text, slen)) rc = gs_sweep_write_text(path, text, slen, err);
    free(cur);
    free(text);
    return rc;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct scheduler {
    const sweep_opts *o;
    const gs_sweep_cases *c;
    const char *dir, *base;
    int *todo, ntodo, next;
    pid_t *pids; /* per running slot */
    int *slot_case;
    int running, done, failed, io_failed;
    double t0;
    int tty;
    double last_line;
    sigset_t parent_mask; /* the mask before SIGCHLD was blocked: the cases get it back */
} scheduler;

static void progress(scheduler *s, int final)
{
    if (s->o->quiet) return;
    double now = now_s(), el = now - s->t0;
    int left = s->ntodo - s->done;
    double eta = s->done > 0 ? el / s->done * left : NAN;
    char e[32], w[32];
    gs_progress_format_duration(eta, e, sizeof e);
    gs_progress_format_duration(el, w, sizeof w);
    if (!final && !s->tty && now - s->last_line < 5.0) return;
    s->last_line = now;
    fprintf(stderr, "%ssweep: %d/%d cases done, %d failed, %d running, %s elapsed, %s left%s", s->tty ? "\r" : "",
            s->done, s->ntodo, s->failed, s->running, w, final ? "0s" : e, s->tty && !final ? "   " : "\n");
    fflush(stderr);
}

/* The child: one case, then _exit (no atexit handlers of the parent's). */
static void child(scheduler *s, int ci)
{
    prctl(PR_SET_PDEATHSIG, SIGKILL); /* a killed sweep takes its cases with it */
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    if (getppid() == 1) _exit(3);
    gs_error err;
    memset(&err, 0, sizeof err);
    int rc = gs_sweep_case_run(s->dir, s->base, &s->c->cases[ci], &err);
    if (rc < 0) {
        char buf[1200];
        gs_error_format(&err, buf, (int)sizeof buf);
        fprintf(stderr, "glidesim: case %s: %s\n", s->c->cases[ci].id, buf);
        _exit(3);
    }
    _exit(rc);
}

static int spawn(scheduler *s, int slot)
{
    int ci = s->todo[s->next];
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        sigprocmask(SIG_SETMASK, &s->parent_mask, NULL);
        child(s, ci);
    }
    s->pids[slot] = pid;
    s->slot_case[slot] = ci;
    s->next++;
    s->running++;
    return 0;
}

/* A case process that died without recording its case (a crash, an
 * out-of-memory kill): the sweep records it, so it is not silently redone
 * forever. */
static void record_crash(scheduler *s, int ci, int status)
{
    char msg[200];
    if (WIFSIGNALED(status))
        snprintf(msg, sizeof msg, "the case's process was ended by signal %d (%s)", WTERMSIG(status),
                 strsignal(WTERMSIG(status)));
    else
        snprintf(msg, sizeof msg, "the case's process exited with status %d without recording the case",
                 WEXITSTATUS(status));
    gs_error err;
    memset(&err, 0, sizeof err);
    if (gs_sweep_case_record_crash(s->dir, &s->c->cases[ci], msg, &err)) gs_cli_print_error(&err);
}

static void reap(scheduler *s, pid_t pid, int status)
{
    int slot = -1;
    for (int i = 0; i < s->o->jobs; i++)
        if (s->pids[i] == pid) slot = i;
    if (slot < 0) return;
    int ci = s->slot_case[slot];
    s->pids[slot] = 0;
    s->running--;
    if (gs_interrupted()) return; /* interrupted: neither done nor failed */
    s->done++;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 1) {
        s->failed++;
        return;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 3) {
        s->io_failed++; /* could not write: not recorded, redone next time */
        s->failed++;
        return;
    }
    record_crash(s, ci, status);
    s->failed++;
}

/* Stops the running cases; each leaves its staging folder, which the next
 * run of that case removes (run_dir). */
static void stop_children(scheduler *s)
{
    for (int i = 0; i < s->o->jobs; i++)
        if (s->pids[i] > 0) kill(s->pids[i], SIGTERM);
    while (s->running > 0) {
        int status;
        pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0 && errno == EINTR) continue;
        if (pid < 0) break;
        reap(s, pid, status);
    }
}

/* Waits until a case process ends (SIGCHLD, blocked since run_cases began,
 * so one that ended since the last waitpid is still pending), a SIGINT or
 * SIGTERM arrives (sigtimedwait is never restarted, whatever SA_RESTART
 * says), or at most a quarter second passes. A fixed 20 ms poll used to
 * cost a -j 1 sweep 10 ms of idle core per case on average. */
static void wait_for_child(void)
{
    sigset_t chld;
    sigemptyset(&chld);
    sigaddset(&chld, SIGCHLD);
    struct timespec ts = {0, 250000000L};
    sigtimedwait(&chld, NULL, &ts);
}

static int schedule(scheduler *s)
{
    s->t0 = now_s();
    s->tty = isatty(2);
    while ((s->next < s->ntodo || s->running > 0) && !gs_interrupted()) {
        for (int slot = 0; slot < s->o->jobs && s->next < s->ntodo && !gs_interrupted(); slot++)
            if (s->pids[slot] == 0 && spawn(s, slot)) {
                fprintf(stderr, "glidesim: cannot start a case process: %s\n", strerror(errno));
                return 1;
            }
        if (s->running == 0) break;
        int status;
        pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid > 0) {
            reap(s, pid, status);
            if (s->done < s->ntodo) progress(s, 0); /* the last line is the final one */
        } else {
            wait_for_child();
        }
    }
    if (gs_interrupted()) {
        stop_children(s);
        if (!s->o->quiet)
            fprintf(stderr,
                    "\nglidesim: sweep stopped by %s: %d cases finished this time; run the same command "
                    "again to continue (finished cases are kept)\n",
                    gs_interrupt_name(), s->done);
        return gs_interrupt_exit_status();
    }
    progress(s, 1);
    return 0;
}

/* SIGCHLD is blocked while cases run, so wait_for_child cannot miss one. */
static int run_cases(scheduler *s)
{
    gs_interrupt_install();
    sigset_t chld;
    sigemptyset(&chld);
    sigaddset(&chld, SIGCHLD);
    sigprocmask(SIG_BLOCK, &chld, &s->parent_mask);
    int rc = schedule(s);
    sigprocmask(SIG_SETMASK, &s->parent_mask, NULL);
    return rc;
}

/* The results.nc writer; NULL after a message naming the module to install. */
static const gs_netcdf_api *netcdf_writer(void) { return gs_netcdf_api_open("sweep", "results.nc is written by"); }

static int write_tables(const char *dir, const gs_sweep *sw, const gs_sweep_cases *c, const gs_sweep_outcomes *oc,
                        int quiet, gs_error *err)
{
    char path[1200];
    size_t len;
    char *csv = gs_sweep_results_csv(c, oc, &len);
    snprintf(path, sizeof path, "%s/results.csv", dir);
    int rc = gs_sweep_write_text(path, csv, len, err);
    free(csv);
    if (rc) return -1;
    csv = gs_sweep_timing_csv(c, oc, &len);
    snprintf(path, sizeof path, "%s/timing.csv", dir);
    rc = gs_sweep_write_text(path, csv, len, err);
    free(csv);
    if (rc) return -1;
    const gs_netcdf_api *nc = netcdf_writer();
    if (!nc) return gs_error_set(err, GS_ERR_IO, dir, 0, NULL, "results.nc not written: the netcdf module is missing");
    if (gs_sweep_results_nc_write(dir, sw, c, oc, nc, err)) return -1;
    if (!quiet)
        fprintf(stderr, "glidesim: wrote %s/results.csv and results.nc (%d cases) and %s/timing.csv\n", dir, c->n, dir);
    gs_climate cl;
    if (gs_climate_compute(sw, c, oc, &cl)) return 0;
    snprintf(path, sizeof path, "%s/climate.json", dir);
    gs_atomic_file af;
    if (gs_atomic_open(&af, path, err)) {
        gs_climate_free(&cl);
        return -1;
    }
    gs_climate_write_json(sw, &cl, af.f);
    rc = gs_atomic_commit(&af, err);
    if (rc) gs_atomic_abort(&af);
    if (!rc) gs_climate_print(sw, &cl, stdout);
    gs_climate_free(&cl);
    return rc;
}

static void list_failures(const gs_sweep_cases *c, const gs_sweep_outcomes *oc)
{
    int shown = 0;
    for (int i = 0; i < c->n && shown < 10; i++)
        if (oc->o[i].state == GS_CASE_FAILED) {
            fprintf(stderr, "glidesim: case %s failed: %s\n", c->cases[i].id, oc->o[i].message);
            shown++;
        }
    if (oc->failed > shown) fprintf(stderr, "glidesim: ... and %d more (see results.csv)\n", oc->failed - shown);
}

/* Reads every case back and, when all are finished, writes the tables. */
static int merge(const char *dir, const gs_sweep *sw, const gs_sweep_cases *c, int quiet, int require_all)
{
    gs_error err;
    memset(&err, 0, sizeof err);
    gs_sweep_outcomes oc;
    if (gs_sweep_outcomes_read(c, dir, &oc, &err)) {
        gs_cli_print_error(&err);
        return 1;
    }
    int status = 0;
    if (oc.missing) {
        if (require_all || !quiet)
            fprintf(stderr, "glidesim: %d of %d cases are not finished yet (the first is %s); %s\n", oc.missing, c->n,
                    oc.first_missing,
                    require_all ? "run the sweep (or its missing shards) first"
                                : "results.csv is written when all shards have finished (or run glidesim sweep merge)");
        status = require_all ? 1 : 0;
    } else if (write_tables(dir, sw, c, &oc, quiet, &err)) {
        gs_cli_print_error(&err);
        status = 1;
    }
    if (oc.failed) {
        list_failures(c, &oc);
        status = 1;
    }
    gs_sweep_outcomes_free(&oc);
    return status;
}

static int load_and_expand(const char *path, gs_sweep *sw, gs_sweep_cases *c, int check)
{
    gs_error err;
    memset(&err, 0, sizeof err);
    if (gs_sweep_load(sw, path, &err)) {
        gs_cli_print_error(&err);
        return 2;
    }
    if (gs_sweep_expand(sw, c, &err) || (check && gs_sweep_check(sw, c, &err))) {
        gs_cli_print_error(&err);
        gs_sweep_cases_free(c);
        gs_sweep_free(sw);
        return 2;
    }
    return 0;
}

static int cmd_merge(const sweep_opts *o)
{
    const char *dir = o->sweep_path;
    char path[1200];
    snprintf(path, sizeof path, "%s/sweep.yaml", dir);
    gs_sweep sw;
    gs_sweep_cases c;
    int rc = load_and_expand(path, &sw, &c, 0);
    if (rc) return rc;
    if (!netcdf_writer()) rc = 2;
    gs_error err;
    memset(&err, 0, sizeof err);
    /* the folder's case list must be the one its sweep file expands to */
    size_t len, old_len;
    char *csv = gs_sweep_cases_csv(&c, &len);
    snprintf(path, sizeof path, "%s/cases.csv", dir);
    char *old = gs_sweep_read_text(path, &old_len);
    if (!rc && (!old || old_len != len || memcmp(old, csv, len))) {
        fprintf(stderr, "glidesim: %s: %s\n", path,
                old ? "differs from what the folder's sweep.yaml expands to (edited by hand?)" : "cannot be read");
        rc = 2;
    }
    free(old);
    free(csv);
    if (!rc && gs_sweep_lock(dir, 0, 0, &err)) {
        gs_cli_print_error(&err);
        rc = 1;
    }
    if (!rc) rc = merge(dir, &sw, &c, o->quiet, 1);
    gs_sweep_cases_free(&c);
    gs_sweep_free(&sw);
    return rc;
}

static int cmd_run(const sweep_opts *o)
{
    gs_sweep sw;
    gs_sweep_cases c;
    int rc = load_and_expand(o->sweep_path, &sw, &c, 1);
    if (rc) return rc;
    if (o->check) {
        printf("%s: %d cases, every scene loads\n", o->sweep_path, c.n);
        gs_sweep_cases_free(&c);
        gs_sweep_free(&sw);
        return 0;
    }
    /* results.nc (and a case's umbilical.nc) need the netcdf module: found
     * missing now, not after hours of cases; loaded here, the case
     * processes inherit it */
    if (!netcdf_writer()) {
        gs_sweep_cases_free(&c);
        gs_sweep_free(&sw);
        return 2;
    }
    char dir[1024];
    if (o->out_dir)
        snprintf(dir, sizeof dir, "%s", o->out_dir);
    else
        snprintf(dir, sizeof dir, "out/%s", sw.name);
    gs_error err;
    memset(&err, 0, sizeof err);
    char cases_dir[1100];
    snprintf(cases_dir, sizeof cases_dir, "%s/cases", dir);
    if (gs_make_dirs(cases_dir, &err)) {
        gs_cli_print_error(&err);
        rc = 2;
    } else if (gs_sweep_lock(dir, o->shard_k, o->shard_n, &err) || write_case_list(dir, &sw, &c, &err)) {
        gs_cli_print_error(&err);
        rc = gs_cli_exit_status(&err);
    }
    if (rc) goto out;
    remove_stale_staging(dir, o, c.n);

    scheduler s;
    memset(&s, 0, sizeof s);
    s.o = o;
    s.c = &c;
    s.dir = dir;
    char base[1024];
    gs_sweep_base_scene(&sw, base, sizeof base);
    s.base = base;
    s.todo = calloc((size_t)c.n + 1, sizeof *s.todo);
    s.pids = calloc((size_t)o->jobs, sizeof *s.pids);
    s.slot_case = calloc((size_t)o->jobs, sizeof *s.slot_case);
    if (!s.todo || !s.pids || !s.slot_case) abort();
    int mine = 0;
    for (int i = 0; i < c.n; i++) {
        if (!in_shard(o, i)) continue;
        mine++;
        if (!is_finished(dir, &c.cases[i], o->retry_failed)) s.todo[s.ntodo++] = i;
    }
    if (!o->quiet) {
        fprintf(stderr, "glidesim: sweep %s: %d cases", sw.name, c.n);
        if (o->shard_n) fprintf(stderr, ", shard %d/%d has %d", o->shard_k, o->shard_n, mine);
        fprintf(stderr, "; %d already finished, %d to run on %d processes -> %s\n", mine - s.ntodo, s.ntodo, o->jobs,
                dir);
    }
    rc = run_cases(&s);
    if (rc == 0) {
        rc = merge(dir, &sw, &c, o->quiet, 0);
        if (s.io_failed) rc = 1;
    }
    free(s.todo);
    free(s.pids);
    free(s.slot_case);
out:
    gs_sweep_cases_free(&c);
    gs_sweep_free(&sw);
    return rc;
}

int gs_cmd_sweep(int argc, char **argv)
{
    sweep_opts o;
    int rc = parse_args(argc, argv, &o);
    if (rc == 1) return 0;
    if (rc) return rc;
    return o.merge ? cmd_merge(&o) : cmd_run(&o);
}
