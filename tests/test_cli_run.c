/* test_cli_run: `glidesim run` as a user runs it. A short turning_B gives
 * exit 0, the exact CSV header, duration/output_period + 1 rows, the
 * scheduled rudder in every row and a valid summary.json; the same seed
 * gives byte-identical files and another seed different ones; outputs
 * replace old ones whole. (Failures: test_cli_errors.c.) */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "cli_test_util.h"

/* Runs a short turning_B (duration as "sim.duration_s=N") into dir, with
 * one more --set if extra_set is not NULL. */
static cli_result run_short(const char *dir, const char *duration, const char *extra_set)
{
    const char *args[] = {"run",     "scenes/paper/turning_B.yaml", "--set",   duration, "-o", dir,
                          "--quiet", extra_set ? "--set" : NULL,    extra_set, NULL};
    return cli_run(NULL, args);
}

static int python_check(const char *json_path, const char *asserts)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "python3 -c 'import json,sys\nd=json.load(open(sys.argv[1]))\n%s' '%s'", asserts,
             json_path);
    return system(cmd);
}

static void test_run_short_scene(void **state)
{
    (void)state;
    char dir[1024];
    cli_fresh_dir("short", dir, sizeof dir);
    cli_result r = run_short(dir, "sim.duration_s=20", NULL);
    cli_expect_status(&r, 0);
    assert_string_equal(r.err, ""); /* --quiet */
    cli_result_free(&r);
    assert_int_equal(cli_dir_count(dir),
                     2); /* CSV, summary (spring: no umbilical.nc): no temporary files left behind */

    char *csv = cli_read_in(dir, "timeseries.csv", NULL);
    size_t hlen = strlen(CLI_CSV_HEADER);
    assert_true(!strncmp(csv, CLI_CSV_HEADER, hlen) && csv[hlen] == '\n');
    /* 20 s at the default 10 Hz, both ends included: 201 rows. */
    int rows = 0;
    double last_t = -1;
    for (char *line = strchr(csv, '\n') + 1; *line; line = strchr(line, '\n') + 1) {
        rows++;
        int commas = 0;
        char *end = strchr(line, '\n');
        assert_non_null(end);
        for (char *p = line; p < end; p++) commas += *p == ',';
        assert_int_equal(commas, 24);
        double t = strtod(line, NULL);
        assert_true(fabs(t - 0.1 * (rows - 1)) < 1e-9);
        last_t = t;
        /* Column 18 is rudder_deg: the schedule holds +20 until t = 100 s. */
        char *p = line;
        for (int c = 0; c < 17; c++) p = strchr(p, ',') + 1;
        assert_true(strtod(p, NULL) == 20.0);
        /* No heading control: the last column is nan. */
        assert_true(end - line > 4 && !strncmp(end - 4, ",nan", 4));
    }
    assert_int_equal(rows, 201);
    assert_true(last_t == 20.0);
    free(csv);

    char json[1200];
    snprintf(json, sizeof json, "%s/summary.json", dir);
    assert_int_equal(python_check(json, "assert d[\"program\"] == \"glidesim\"\n"
                                        "assert d[\"seed\"] == 1\n"
                                        "assert d[\"hs_target_m\"] == 1.25\n"
                                        "assert 0.5 < d[\"hs_realised_m\"] < 2.5\n"
                                        "assert d[\"scene\"][\"sim\"][\"duration_s\"] == 20\n"
                                        "assert d[\"scene\"][\"control\"][\"schedule\"] == [[0, 20], [100, -50]]\n"
                                        "assert len(d[\"phases\"]) == 1 and d[\"phases\"][0][\"rudder_deg\"] == 20\n"
                                        "assert set(d[\"phases\"][0][\"sg\"]) == {\"u_mean_m_s\", \"u_std_m_s\", "
                                        "\"v_mean_m_s\", \"v_std_m_s\", \"r_mean_deg_s\", \"r_std_deg_s\"}\n"
                                        "assert d[\"heading\"] is None\n"
                                        "u = d[\"umbilical\"]\n"
                                        "assert u[\"tension_max_n\"] >= u[\"tension_mean_n\"] >= 0\n"
                                        "assert 0 <= u[\"slack_fraction\"] <= 1\n"
                                        "assert \"sg_speed_mean_m_s\" in d and \"sf_speed_mean_m_s\" in d\n"),
                     0);
}

static void test_same_seed_same_bytes(void **state)
{
    (void)state;
    char a[1024], b[1024], c[1024];
    cli_fresh_dir("seed_a", a, sizeof a);
    cli_fresh_dir("seed_b", b, sizeof b);
    cli_fresh_dir("seed_c", c, sizeof c);
    cli_result r = run_short(a, "sim.duration_s=10", NULL);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    r = run_short(b, "sim.duration_s=10", NULL);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    r = run_short(c, "sim.duration_s=10", "sim.seed=2");
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    size_t la, lb, lc;
    char *csv_a = cli_read_in(a, "timeseries.csv", &la), *csv_b = cli_read_in(b, "timeseries.csv", &lb);
    char *csv_c = cli_read_in(c, "timeseries.csv", &lc);
    assert_true(la == lb && !memcmp(csv_a, csv_b, la));
    assert_false(la == lc && !memcmp(csv_a, csv_c, la));
    char *js_a = cli_read_in(a, "summary.json", &la), *js_b = cli_read_in(b, "summary.json", &lb);
    /* The summaries name their own folder nowhere, so they match too. */
    assert_true(la == lb && !memcmp(js_a, js_b, la));
    free(csv_a), free(csv_b), free(csv_c), free(js_a), free(js_b);
}

static void test_default_output_dir(void **state)
{
    (void)state;
    char cwd[1024], dir[1024], scene[1200], csv[1300];
    assert_non_null(getcwd(cwd, sizeof cwd));
    cli_fresh_dir("default_dir", dir, sizeof dir);
    snprintf(scene, sizeof scene, "%s/scenes/paper/turning_B.yaml", cwd);
    const char *args[] = {"run", scene, "--set", "sim.duration_s=1", "-q", NULL};
    cli_result r = cli_run(dir, args);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    snprintf(csv, sizeof csv, "%s/out/turning_B/timeseries.csv", dir);
    assert_true(cli_path_exists(csv));
}

static void test_replaces_old_outputs(void **state)
{
    (void)state;
    char dir[1024], path[1100];
    cli_fresh_dir("replace", dir, sizeof dir);
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs("old\n", f);
    fclose(f);
    /* an earlier run's umbilical.nc does not outlive a spring run, which
     * writes none: it would describe another run */
    snprintf(path, sizeof path, "%s/umbilical.nc", dir);
    f = fopen(path, "wb");
    assert_non_null(f);
    fputs("old\n", f);
    fclose(f);
    cli_result r = run_short(dir, "sim.duration_s=1", NULL);
    cli_expect_status(&r, 0);
    cli_result_free(&r);
    char *csv = cli_read_in(dir, "timeseries.csv", NULL);
    assert_true(!strncmp(csv, "t_s,", 4));
    free(csv);
    assert_false(cli_path_exists(path));
    assert_int_equal(cli_dir_count(dir), 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_run_short_scene),
        cmocka_unit_test(test_same_seed_same_bytes),
        cmocka_unit_test(test_default_output_dir),
        cmocka_unit_test(test_replaces_old_outputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
