/* test_cli_sweep: `glidesim sweep` as a user runs it, on a tiny sweep (8
 * cases of a few simulated seconds). results.csv and results.nc are
 * byte-identical with -j1, -j2 and four shards merged, and results.nc read
 * back with netCDF-C holds results.csv cell for cell; a sweep interrupted by SIGINT or killed by
 * SIGKILL and run again gives the same table and leaves the cases that had
 * finished untouched (their file times); a diverging case is recorded with
 * its message while the rest finish, and the exit status says so; bad sweep
 * files exit 2 naming file:line:key and write nothing. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <cmocka.h>

#include "cli_test_util.h"
#include "sweep_nc_check.h"

#define TINY   "tests/data/sweep_tiny.yaml"
#define N_TINY 8
#define BASE   "base: " GLIDESIM_SOURCE_DIR "/scenes/sweeps/base_B_straight.yaml\n"

/* The two folders' results.nc hold the same bytes. */
static void expect_same_nc(const char *a, const char *b)
{
    size_t la, lb;
    char *x = cli_read_in(a, "results.nc", &la), *y = cli_read_in(b, "results.nc", &lb);
    if (!x || !y) fail_msg("no results.nc in %s or %s", a, b);
    if (la != lb || memcmp(x, y, la)) fail_msg("%s/results.nc and %s/results.nc differ (%zu, %zu bytes)", a, b, la, lb);
    free(x);
    free(y);
}

static void run_expect(const char *const *args, int status)
{
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, status);
    cli_result_free(&r);
}

/* The reference: the whole tiny sweep on one process, into REF_DIR. */
static char REF_DIR[1024];
static char *reference_results(void)
{
    char *dir = REF_DIR;
    cli_fresh_dir("sweep_ref", dir, sizeof REF_DIR);
    const char *args[] = {"sweep", TINY, "-o", dir, "-j", "1", "-q", NULL};
    run_expect(args, 0);
    return cli_read_in(dir, "results.csv", NULL);
}

static void test_jobs_and_shards_identical(void **state)
{
    (void)state;
    char *ref = reference_results();
    /* the fixed columns, in order */
    const char *head = "case_id,control.rudder_deg,seed,status,hs_realised_m,sg_speed_mean_m_s,";
    assert_true(!strncmp(ref, head, strlen(head)));
    assert_non_null(strstr(ref, ",slack_fraction,"));
    assert_non_null(strstr(ref, ",tension_max_n,"));
    int rows = 0;
    for (const char *p = ref; *p; p++) rows += *p == '\n';
    assert_int_equal(rows, N_TINY + 1);

    char dir[1024];
    cli_fresh_dir("sweep_j2", dir, sizeof dir);
    const char *j2[] = {"sweep", TINY, "-o", dir, "-j", "2", "-q", NULL};
    run_expect(j2, 0);
    char *got = cli_read_in(dir, "results.csv", NULL);
    assert_string_equal(got, ref);
    free(got);
    expect_same_nc(dir, REF_DIR);

    /* the sweep figures read the folder: a scatter of it, and no polar
     * without a wave-direction axis */
    char png[1200];
    snprintf(png, sizeof png, "%s/scatter.png", dir);
    const char *scatter[] = {"plot", dir, "--figure", "sweep-scatter", "-o", png, NULL};
    run_expect(scatter, 0);
    assert_true(cli_path_exists(png));
    snprintf(png, sizeof png, "%s/polar.png", dir);
    const char *polar[] = {"plot", dir, "--figure", "speed-polar", "-o", png, NULL};
    cli_result pr = cli_run(NULL, polar);
    cli_expect_status(&pr, 2);
    assert_non_null(strstr(pr.err, "sea.direction_deg"));
    cli_result_free(&pr);
    assert_false(cli_path_exists(png));

    cli_fresh_dir("sweep_shards", dir, sizeof dir);
    static const char *const SHARDS[] = {"3/4", "1/4", "4/4", "2/4"};
    for (int k = 0; k < 4; k++) {
        const char *args[] = {"sweep", TINY, "-o", dir, "--shard", SHARDS[k], "-j", "1", "-q", NULL};
        run_expect(args, 0);
        char path[1200];
        snprintf(path, sizeof path, "%s/results.csv", dir);
        assert_int_equal(cli_path_exists(path), k == 3); /* written once the last shard is done */
    }
    char results[1200];
    snprintf(results, sizeof results, "%s/results.csv", dir);
    unlink(results);
    const char *merge[] = {"sweep", "merge", dir, "-q", NULL};
    run_expect(merge, 0);
    got = cli_read_in(dir, "results.csv", NULL);
    assert_string_equal(got, ref);
    free(got);
    expect_same_nc(dir, REF_DIR);
    free(ref);
}

/* results.nc read back with netCDF-C holds results.csv, cell for cell,
 * with the units the key names and column names give. */
static void test_results_nc_reads_back(void **state)
{
    (void)state;
    if (!REF_DIR[0]) free(reference_results());
    assert_int_equal(sweep_nc_check(REF_DIR), N_TINY);
    static const char *const UNITS[][2] = {
        {"control.rudder_deg", "degree"}, {"sg_speed_mean_m_s", "m s-1"}, {"tension_max_n", "N"},
        {"slack_fraction", "1"},          {"hs_realised_m", "m"},         {"case_id", ""},
    };
    for (size_t i = 0; i < sizeof UNITS / sizeof UNITS[0]; i++) {
        char u[64];
        sweep_nc_units(REF_DIR, UNITS[i][0], u, sizeof u);
        if (strcmp(u, UNITS[i][1])) fail_msg("%s: units '%s', expected '%s'", UNITS[i][0], u, UNITS[i][1]);
    }
}

static double mtime_of(const char *path)
{
    struct stat st;
    if (stat(path, &st)) return -1;
    return (double)st.st_mtim.tv_sec + 1e-9 * (double)st.st_mtim.tv_nsec;
}

static void case_json_mtimes(const char *dir, double *mtimes, int n)
{
    for (int i = 0; i < n; i++) {
        char path[1200];
        snprintf(path, sizeof path, "%s/cases/%04d/case.json", dir, i);
        mtimes[i] = mtime_of(path);
        assert_true(mtimes[i] >= 0);
    }
}

static int finished_cases(const char *dir, double *mtimes)
{
    int n = 0;
    for (int i = 0; i < N_TINY; i++) {
        char path[1200];
        snprintf(path, sizeof path, "%s/cases/%04d/summary.json", dir, i);
        mtimes[i] = mtime_of(path);
        n += mtimes[i] >= 0;
    }
    return n;
}

static void sleep_ms(int ms)
{
    struct timespec ts = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

/* Starts the slow variant of the tiny sweep, waits for some cases to
 * finish, sends sig, then runs it again to completion. */
static void interrupt_and_resume(int sig, const char *name)
{
    static char *ref; /* one reference for both signals */
    static char ref_dir[1024];
    if (!ref) {
        char *dir = ref_dir;
        cli_fresh_dir("sweep_slow_ref", dir, sizeof ref_dir);
        const char *args[] = {"sweep", "tests/data/sweep_slow.yaml", "-o", dir, "-j", "2", "-q", NULL};
        run_expect(args, 0);
        ref = cli_read_in(dir, "results.csv", NULL);
    }
    char dir[1024];
    cli_fresh_dir(name, dir, sizeof dir);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        const char *exe = getenv("GLIDESIM");
        execl(exe, exe, "sweep", "tests/data/sweep_slow.yaml", "-o", dir, "-j", "2", "-q", (char *)NULL);
        _exit(127);
    }
    double mt[N_TINY];
    int waited = 0;
    while (finished_cases(dir, mt) < 2 && waited < 60000) {
        sleep_ms(20);
        waited += 20;
    }
    assert_true(finished_cases(dir, mt) < N_TINY); /* still in the middle */
    kill(pid, sig);
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    if (sig == SIGINT) {
        assert_true(WIFEXITED(status));
        assert_int_equal(WEXITSTATUS(status), 130);
    } else {
        assert_true(WIFSIGNALED(status));
    }
    sleep_ms(200); /* the killed sweep's case processes die with it */
    char path[1200];
    snprintf(path, sizeof path, "%s/results.csv", dir);
    assert_false(cli_path_exists(path)); /* nothing that looks complete */
    int done = finished_cases(dir, mt);
    assert_true(done >= 2 && done < N_TINY);

    const char *args[] = {"sweep", "tests/data/sweep_slow.yaml", "-o", dir, "-j", "2", "-q", NULL};
    run_expect(args, 0);
    char *got = cli_read_in(dir, "results.csv", NULL);
    assert_string_equal(got, ref);
    expect_same_nc(dir, ref_dir);
    double after[N_TINY];
    assert_int_equal(finished_cases(dir, after), N_TINY);
    for (int i = 0; i < N_TINY; i++)
        if (mt[i] >= 0) assert_true(after[i] == mt[i]); /* not redone */
    /* no staging folders left */
    snprintf(path, sizeof path, "%s/cases", dir);
    assert_int_equal(cli_dir_count(path), N_TINY);
    free(got);
}

static void test_sigint_then_resume(void **state)
{
    (void)state;
    interrupt_and_resume(SIGINT, "sweep_sigint");
}

static void test_sigkill_then_resume(void **state)
{
    (void)state;
    interrupt_and_resume(SIGKILL, "sweep_sigkill");
}

static void test_failing_case_recorded(void **state)
{
    (void)state;
    char dir[1024];
    cli_fresh_dir("sweep_fail", dir, sizeof dir);
    const char *args[] = {"sweep", "tests/data/sweep_diverges.yaml", "-o", dir, "-j", "2", NULL};
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 1);
    assert_non_null(strstr(r.err, "case 0001 failed"));
    assert_non_null(strstr(r.err, "diverged"));
    cli_result_free(&r);
    char *res = cli_read_in(dir, "results.csv", NULL);
    /* the cases either side ran; the failing one has its message */
    assert_non_null(strstr(res, "\n0000,1.25,0.84,"));
    assert_non_null(strstr(res, "\n0002,0.5,1,"));
    const char *row = strstr(res, "\n0001,20,3,");
    assert_non_null(row);
    assert_non_null(strstr(row, ",failed,"));
    assert_non_null(strstr(row, "diverged at t = "));
    int ok = 0;
    for (const char *p = res; (p = strstr(p, ",ok,")); p++) ok++;
    assert_int_equal(ok, 2);
    char path[1200];
    snprintf(path, sizeof path, "%s/cases/0001/timeseries.partial.csv", dir);
    assert_true(cli_path_exists(path));
    /* the failed case's status and message in results.nc too */
    assert_int_equal(sweep_nc_check(dir), 3);

    /* run again: the failed case is kept like a finished one; with
     * --retry-failed it alone runs again (and fails the same way) */
    double before[3], after[3];
    case_json_mtimes(dir, before, 3);
    sleep_ms(20);
    r = cli_run(NULL, args);
    cli_expect_status(&r, 1);
    assert_non_null(strstr(r.err, "0 to run"));
    cli_result_free(&r);
    case_json_mtimes(dir, after, 3);
    for (int i = 0; i < 3; i++) assert_true(after[i] == before[i]);
    const char *retry[] = {"sweep", "tests/data/sweep_diverges.yaml", "-o", dir, "-j", "2", "--retry-failed", NULL};
    r = cli_run(NULL, retry);
    cli_expect_status(&r, 1);
    assert_non_null(strstr(r.err, "2 already finished, 1 to run"));
    assert_non_null(strstr(r.err, "case 0001 failed"));
    cli_result_free(&r);
    case_json_mtimes(dir, after, 3);
    assert_true(after[0] == before[0] && after[2] == before[2]);
    assert_true(after[1] > before[1]);
    char *again = cli_read_in(dir, "results.csv", NULL);
    assert_string_equal(again, res);
    free(again);
    free(res);
}

/* climate.json comes only from a scatter sweep with no other axis: with
 * an axis beside the bins the weights no longer describe the cases. */
static void test_climate_only_for_pure_scatter(void **state)
{
    (void)state;
    static const char *const FILES[2] = {
        BASE "set:\n  sim.duration_s: 2\nscatter:\n  period_key: sea.peak_frequency_rad_s\n  bins:\n"
             "    - {hs_m: [0.5, 1.0], period_s: [6, 8], weight: 0.25}\n"
             "    - {hs_m: [1.0, 1.5], period_s: [6, 8], weight: 0.75}\n",
        BASE "set:\n  sim.duration_s: 2\naxes:\n  - key: control.rudder_deg\n    values: [0, 10]\nscatter:\n  "
             "period_key: sea.peak_frequency_rad_s\n  bins:\n"
             "    - {hs_m: [0.5, 1.0], period_s: [6, 8], weight: 0.25}\n"
             "    - {hs_m: [1.0, 1.5], period_s: [6, 8], weight: 0.75}\n",
    };
    char dir[900];
    cli_fresh_dir("sweep_climate", dir, sizeof dir);
    for (int i = 0; i < 2; i++) {
        char file[1100], out[1000], path[1300];
        snprintf(file, sizeof file, "%s/scatter%d.yaml", dir, i);
        snprintf(out, sizeof out, "%s/out%d", dir, i);
        FILE *f = fopen(file, "w");
        assert_non_null(f);
        fputs(FILES[i], f);
        fclose(f);
        const char *args[] = {"sweep", file, "-o", out, "-j", "2", NULL};
        cli_result r = cli_run(NULL, args);
        cli_expect_status(&r, 0);
        /* the weighted table is printed only with climate.json */
        assert_int_equal(strstr(r.out, "expected SG speed") != NULL, i == 0);
        cli_result_free(&r);
        char *res = cli_read_in(out, "results.csv", NULL);
        assert_non_null(strstr(res, ",weight,"));
        free(res);
        snprintf(path, sizeof path, "%s/climate.json", out);
        assert_int_equal(cli_path_exists(path), i == 0);
        if (i == 0) {
            char *cj = cli_read_in(out, "climate.json", NULL);
            assert_non_null(strstr(cj, "\"expected_sg_speed_m_s\": "));
            assert_non_null(strstr(cj, "\"weight_covered\": 1,"));
            free(cj);
        }
    }
}

static void test_bad_sweep_files(void **state)
{
    (void)state;
    static const char *const FILES[][2] = {
        {BASE "axes:\n  - key: sea.hs_mm\n    values: [1]\n", ":4: sea.hs_mm: unknown key"},
        {BASE "axes:\n  - key: sea.hs_m\n    values: []\n", ":4: sea.hs_m: an empty axis"},
        {BASE "scatter:\n  bins:\n"
              "    - {hs_m: [0, 1], period_s: [2, 4], weight: 40}\n",
         ":3: scatter.bins: the weights sum to 40"},
        {BASE "scatter:\n  bins:\n"
              "    - {hs_m: [0, 1], period_s: [2, 4], weight: 0.5}\n"
              "    - {hs_m: [0, 1], period_s: [2, 4], weight: 0.5}\n",
         ":5: scatter.bins: this bin overlaps (or repeats)"},
    };
    char dir[1024];
    cli_fresh_dir("sweep_bad", dir, sizeof dir);
    for (size_t i = 0; i < sizeof FILES / sizeof FILES[0]; i++) {
        char file[1200], out[1200];
        snprintf(file, sizeof file, "%s/bad%zu.yaml", dir, i);
        snprintf(out, sizeof out, "%s/out%zu", dir, i);
        FILE *f = fopen(file, "w");
        assert_non_null(f);
        fputs(FILES[i][0], f);
        fclose(f);
        const char *args[] = {"sweep", file, "-o", out, NULL};
        cli_result r = cli_run(NULL, args);
        cli_expect_status(&r, 2);
        char want[1400];
        snprintf(want, sizeof want, "%s%s", file, FILES[i][1]);
        if (!strstr(r.err, want)) fail_msg("expected '%s' in: %s", want, r.err);
        cli_result_free(&r);
        assert_false(cli_path_exists(out)); /* nothing written */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_jobs_and_shards_identical),
        cmocka_unit_test(test_results_nc_reads_back),
        cmocka_unit_test(test_sigint_then_resume),
        cmocka_unit_test(test_sigkill_then_resume),
        cmocka_unit_test(test_failing_case_recorded),
        cmocka_unit_test(test_bad_sweep_files),
        cmocka_unit_test(test_climate_only_for_pure_scatter),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
