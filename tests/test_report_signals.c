/* test_report_signals: SIGINT and SIGTERM sent to a real `glidesim report`
 * (a real process, real signals). Once during the scene runs, once during
 * the validation runs that follow the figures: the report stops within
 * seconds with exit 130 / 143 and says where, its staging folder is gone,
 * and the folder still holds the earlier report, byte for byte and nothing
 * else (no new figures beside an old index.html). Before, report did not
 * catch signals and died with them. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <cmocka.h>

#include "cli_test_util.h"

#define EARLIER "<!doctype html><title>the earlier report</title>\n"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Starts a report into a folder holding an earlier one (a run folder: the
 * lock file and its page), waits for `wait_for` on its stderr, sends sig. */
static void interrupt_report(const char *name, const char *wait_for, int sig, int expect_status, const char *expect_at)
{
    char dir[1024], log[1100], path[1100];
    cli_fresh_dir(name, dir, sizeof dir);
    snprintf(log, sizeof log, "%s.err", dir);
    snprintf(path, sizeof path, "%s/.glidesim.lock", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fclose(f);
    snprintf(path, sizeof path, "%s/index.html", dir);
    f = fopen(path, "w");
    assert_non_null(f);
    fputs(EARLIER, f);
    fclose(f);

    const char *args[] = {"report", "-o", dir, "--seeds", "2", NULL};
    pid_t pid = cli_spawn(args, log);
    if (cli_wait_for_file(log, wait_for, 300.0)) {
        kill(pid, SIGKILL);
        cli_wait(pid);
        fail_msg("'%s' never appeared on stderr", wait_for);
    }
    double sent = now_s();
    kill(pid, sig);
    int st = cli_wait(pid);
    double took = now_s() - sent;
    char *err = cli_read_file(log, NULL);
    if (st != expect_status) fail_msg("exit status %d, expected %d; stderr:\n%s", st, expect_status, err);
    char said[200];
    snprintf(said, sizeof said, "stopped by %s at %s", sig == SIGINT ? "SIGINT" : "SIGTERM", expect_at);
    if (!strstr(err, said)) fail_msg("expected '%s' on stderr:\n%s", said, err);
    /* at the next simulation step: a run is about a second, the rest of
     * the report many */
    if (took > 10.0) fail_msg("took %.1f s to stop", took);
    assert_int_equal(cli_staging_left(dir), 0);
    assert_int_equal(cli_dir_count(dir), 1); /* index.html; the lock is not counted */
    char *page = cli_read_in(dir, "index.html", NULL);
    assert_string_equal(page, EARLIER);
    free(page);
    free(err);
    unlink(log);
}

static void test_sigint_during_the_runs(void **state)
{
    (void)state;
    interrupt_report("report_sigint", "report: run 1/11 longitudinal_A: done", SIGINT, 130, "run 2 of 11");
}

static void test_sigterm_during_the_validation(void **state)
{
    (void)state;
    interrupt_report("report_sigterm", "report: figures: done", SIGTERM, 143, "validation run ");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sigint_during_the_runs),
        cmocka_unit_test(test_sigterm_during_the_validation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
