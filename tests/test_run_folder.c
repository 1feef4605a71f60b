/* test_run_folder: one run per output folder, with real processes.
 * Two `glidesim run`s started together into one folder: exactly one wins,
 * the other is refused at once with exit 2 naming the holder's pid, and the
 * folder holds the winner's CSV and summary (row counts agree). SIGINT and
 * SIGTERM during a run: exit 130 / 143, the earlier complete run's bytes
 * untouched, no staging folder left. SIGKILL: the earlier run untouched,
 * and the staging folder it leaves is removed by the next run. A folder
 * holding files glidesim did not write is refused and left alone. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "cli_test_util.h"

#define SCENE "scenes/paper/turning_B.yaml"

static long count_lines(const char *s)
{
    long n = 0;
    for (; *s; s++) n += *s == '\n';
    return n;
}

/* The "samples" count summary.json gives. */
static long summary_samples(const char *json)
{
    const char *p = strstr(json, "\"samples\":");
    assert_non_null(p);
    return strtol(p + strlen("\"samples\":"), NULL, 10);
}

static void complete_run(const char *dir, const char *duration)
{
    const char *args[] = {"run", SCENE, "--set", duration, "-o", dir, "-q", NULL};
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
}

static void test_concurrent_runs_one_wins(void **state)
{
    (void)state;
    char dir[1024], log_a[1100], log_b[1100];
    cli_fresh_dir("concurrent_runs", dir, sizeof dir);
    snprintf(log_a, sizeof log_a, "%s.a.err", dir);
    snprintf(log_b, sizeof log_b, "%s.b.err", dir);
    /* two different runs (duration differs) started at the same moment */
    const char *a[] = {"run", SCENE, "--set", "sim.duration_s=300", "-o", dir, "-q", NULL};
    const char *b[] = {"run", SCENE, "--set", "sim.duration_s=250", "-o", dir, "-q", NULL};
    pid_t pa = cli_spawn(a, log_a), pb = cli_spawn(b, log_b);
    int sa = cli_wait(pa), sb = cli_wait(pb);
    char *ea = cli_read_file(log_a, NULL), *eb = cli_read_file(log_b, NULL);
    if (!((sa == 0 && sb == 2) || (sa == 2 && sb == 0)))
        fail_msg("exit statuses %d and %d; stderr:\n%s\n%s", sa, sb, ea, eb);
    const char *loser_err = sa == 2 ? ea : eb;
    pid_t winner = sa == 0 ? pa : pb;
    char pid_txt[64];
    snprintf(pid_txt, sizeof pid_txt, "pid %ld", (long)winner);
    if (!strstr(loser_err, "in use") || !strstr(loser_err, pid_txt)) fail_msg("refusal says: %s", loser_err);
    /* the folder holds the winner's run, CSV and summary agreeing */
    char *csv = cli_read_in(dir, "timeseries.csv", NULL), *sum = cli_read_in(dir, "summary.json", NULL);
    long rows = count_lines(csv) - 1;
    assert_int_equal(rows, summary_samples(sum));
    assert_int_equal(rows, sa == 0 ? 3001 : 2501);
    assert_int_equal(cli_staging_left(dir), 0);
    free(csv);
    free(sum);
    free(ea);
    free(eb);
    unlink(log_a);
    unlink(log_b);
}

/* A run started while another holds the folder is refused before it does
 * anything, and the holder finishes unharmed. */
static void test_second_run_refused_while_first_runs(void **state)
{
    (void)state;
    char dir[1024], log_a[1100], lock[1100];
    cli_fresh_dir("busy_folder", dir, sizeof dir);
    snprintf(log_a, sizeof log_a, "%s.a.err", dir);
    snprintf(lock, sizeof lock, "%s/.glidesim.lock", dir);
    const char *a[] = {"run", SCENE, "--set", "sim.duration_s=400", "-o", dir, "-q", NULL};
    pid_t pa = cli_spawn(a, log_a);
    char holder[64];
    snprintf(holder, sizeof holder, "pid %ld", (long)pa);
    assert_int_equal(cli_wait_for_file(lock, holder, 20.0), 0);
    const char *b[] = {"run", SCENE, "--set", "sim.duration_s=2", "-o", dir, "-q", NULL};
    cli_result r = cli_run(NULL, b);
    cli_expect_status(&r, 2);
    assert_non_null(strstr(r.err, holder));
    assert_non_null(strstr(r.err, dir));
    cli_result_free(&r);
    assert_int_equal(cli_wait(pa), 0);
    char *sum = cli_read_in(dir, "summary.json", NULL);
    assert_int_equal(summary_samples(sum), 4001);
    free(sum);
    unlink(log_a);
}

/* A long run into a folder holding a finished run, stopped by sig. */
static void interrupt_run(const char *name, int sig, int expect_status)
{
    char dir[1024], log[1100], lock[1100];
    cli_fresh_dir(name, dir, sizeof dir);
    snprintf(log, sizeof log, "%s.err", dir);
    snprintf(lock, sizeof lock, "%s/.glidesim.lock", dir);
    complete_run(dir, "sim.duration_s=3");
    char *csv0 = cli_read_in(dir, "timeseries.csv", NULL), *sum0 = cli_read_in(dir, "summary.json", NULL);
    const char *a[] = {"run", SCENE, "--set", "sim.duration_s=20000", "-o", dir, NULL};
    pid_t pa = cli_spawn(a, log);
    char holder[64];
    snprintf(holder, sizeof holder, "pid %ld", (long)pa);
    assert_int_equal(cli_wait_for_file(lock, holder, 20.0), 0);
    cli_sleep(0.3); /* well into the simulation */
    kill(pa, sig);
    int st = cli_wait(pa);
    char *err = cli_read_file(log, NULL);
    if (st != expect_status) fail_msg("exit status %d, expected %d; stderr:\n%s", st, expect_status, err);
    if (expect_status < 1000) {
        assert_non_null(strstr(err, sig == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"));
        assert_int_equal(cli_staging_left(dir), 0);
    } else {
        assert_int_equal(cli_staging_left(dir), 1); /* what a kill -9 leaves ... */
    }
    /* the earlier run, byte for byte, and nothing else */
    char *csv1 = cli_read_in(dir, "timeseries.csv", NULL), *sum1 = cli_read_in(dir, "summary.json", NULL);
    assert_string_equal(csv0, csv1);
    assert_string_equal(sum0, sum1);
    assert_int_equal(cli_dir_count(dir), 2); /* CSV, summary (the spring writes no umbilical.nc) */
    if (expect_status >= 1000) {
        complete_run(dir, "sim.duration_s=2"); /* ... is cleared by the next writer */
        assert_int_equal(cli_staging_left(dir), 0);
    }
    free(csv0);
    free(sum0);
    free(csv1);
    free(sum1);
    free(err);
    unlink(log);
}

static void test_sigint_keeps_earlier_run(void **state)
{
    (void)state;
    interrupt_run("sigint_run", SIGINT, 130);
}

static void test_sigterm_keeps_earlier_run(void **state)
{
    (void)state;
    interrupt_run("sigterm_run", SIGTERM, 143);
}

static void test_sigkill_keeps_earlier_run(void **state)
{
    (void)state;
    interrupt_run("sigkill_run", SIGKILL, 1000 + SIGKILL);
}

/* The swap replaces the folder whole, so a folder with other files in it
 * (a home directory given as -o by mistake) is refused and left alone. */
static void test_foreign_folder_refused(void **state)
{
    (void)state;
    char dir[1024], note[1100];
    cli_fresh_dir("foreign", dir, sizeof dir);
    snprintf(note, sizeof note, "%s/notes.txt", dir);
    FILE *f = fopen(note, "w");
    assert_non_null(f);
    fputs("mine\n", f);
    fclose(f);
    const char *a[] = {"run", SCENE, "--set", "sim.duration_s=2", "-o", dir, "-q", NULL};
    cli_result r = cli_run(NULL, a);
    cli_expect_status(&r, 2);
    assert_non_null(strstr(r.err, "notes.txt"));
    cli_result_free(&r);
    assert_int_equal(cli_dir_count(dir), 1);
    assert_false(cli_path_exists(note) == 0);
    char lock[1100];
    snprintf(lock, sizeof lock, "%s/.glidesim.lock", dir);
    assert_false(cli_path_exists(lock));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_concurrent_runs_one_wins),  cmocka_unit_test(test_second_run_refused_while_first_runs),
        cmocka_unit_test(test_sigint_keeps_earlier_run),  cmocka_unit_test(test_sigterm_keeps_earlier_run),
        cmocka_unit_test(test_sigkill_keeps_earlier_run), cmocka_unit_test(test_foreign_folder_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
