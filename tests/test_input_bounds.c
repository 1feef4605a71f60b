/* test_input_bounds: hostile YAML is refused before libyaml parses it
 * (nesting, entry count, size, NUL bytes, endless files), libyaml's reader
 * errors carry the right line, and a run whose record would not fit in the
 * memory allowed is refused before it starts, with both figures. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <cmocka.h>

#include "../scene/scene.h"
#include "../scene/yaml_bounds.h"
#include "../sim/record.h"
#include "../sim/run_memory.h"
#include "cli_test_util.h"
#include "scene_test_util.h"

static char *repeat(const char *head, const char *unit, int n, const char *tail)
{
    size_t len = strlen(head) + strlen(unit) * (size_t)n + strlen(tail) + 1;
    char *s = malloc(len);
    assert_non_null(s);
    strcpy(s, head);
    char *p = s + strlen(head);
    for (int i = 0; i < n; i++) p = stpcpy(p, unit);
    strcpy(p, tail);
    return s;
}

static void expect_refused(const char *name, const char *text, const char *message, int line)
{
    gs_scene sc;
    gs_error err;
    assert_int_equal(scene_test_load(&sc, name, text, NULL, 0, &err), -1);
    if (!strstr(err.message, message)) fail_msg("%s: got '%s', expected '%s'", name, err.message, message);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    if (line >= 0) assert_int_equal(err.line, line);
}

/* 100,000 open brackets: libyaml took most of a minute on these. */
static void test_deep_flow_nesting(void **state)
{
    (void)state;
    char *text = repeat("sim: {duration_s: 10}\nsea: ", "[", 100000, "\n");
    expect_refused("deep_flow", text, "nested more than 64 levels", 2);
    free(text);
}

static void test_deep_block_nesting(void **state)
{
    (void)state;
    /* 100 levels of "a:" each indented one more space */
    char *text = malloc(100 * 110);
    char *p = stpcpy(text, "sim: {duration_s: 10}\n");
    for (int i = 0; i < 100; i++) {
        for (int k = 0; k < i; k++) *p++ = ' ';
        p = stpcpy(p, "a:\n");
    }
    expect_refused("deep_block", text, "nested more than 64 levels", 2 + 64);
    free(text);
    text = repeat("sim: {duration_s: 10}\n", "- ", 200, "x\n");
    expect_refused("deep_dashes", text, "nested more than 64 levels", 2);
    free(text);
}

/* Within the limits, nesting reaches the tree's own semantic check. */
static void test_moderate_nesting_reaches_tree(void **state)
{
    (void)state;
    char *text = repeat("sim: {duration_s: 10}\nsea: ", "[", 40, "\n");
    gs_scene sc;
    gs_error err;
    assert_int_equal(scene_test_load(&sc, "moderate", text, NULL, 0, &err), -1);
    assert_null(strstr(err.message, "nested more than 64"));
    free(text);
}

static void test_long_list(void **state)
{
    (void)state;
    char *text = repeat("sim: {duration_s: 10}\ncontrol:\n  schedule: [", "0,", 150000, "0]\n");
    expect_refused("long_list", text, "more than 100000 YAML entries", 3);
    free(text);
}

static void test_size_limit_and_endless_file(void **state)
{
    (void)state;
    char *text = repeat("sim: {duration_s: 10}\n", "# padding padding padding padding padding padding\n", 25000, "");
    assert_true(strlen(text) > (size_t)GS_YAML_MAX_BYTES);
    expect_refused("big", text, "larger than 1024 KiB", 0);
    free(text);
    /* A character device ends after the bound instead of being read forever. */
    gs_scene sc;
    gs_error err = {0};
    assert_int_equal(gs_scene_load(&sc, "/dev/zero", NULL, 0, &err), -1);
    assert_non_null(strstr(err.message, "larger than 1024 KiB"));
}

static void test_nul_and_bad_utf8_lines(void **state)
{
    (void)state;
    const char *path = scene_test_write_file("nul.yaml", "sim:\n  duration_s: 10\n");
    FILE *f = fopen(path, "ab");
    fputs("sea:\n  hs_m: 1", f);
    fputc('\0', f);
    fputs("\n", f);
    fclose(f);
    gs_scene sc;
    gs_error err = {0};
    assert_int_equal(gs_scene_load(&sc, path, NULL, 0, &err), -1);
    assert_non_null(strstr(err.message, "NUL byte"));
    assert_int_equal(err.line, 4);
    /* An invalid UTF-8 byte on line 4: libyaml's reader error has only an offset. */
    expect_refused("utf8", "sim:\n  duration_s: 10\nsea:\n  hs_m: \xff\n", "invalid", 4);
}

/* 1e-308 underflows to a subnormal (strtod sets ERANGE): a finite number,
 * accepted where the range allows it. */
static void test_tiny_number_is_finite(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    assert_int_equal(scene_test_load(&sc, "tiny", "sim:\n  duration_s: 10\nsea:\n  hs_m: 1e-308\n  peak_period_s: 7\n",
                                     NULL, 0, &err),
                     0);
    assert_true(sc.sim.sea.hs_m > 0 && sc.sim.sea.hs_m < 1e-307);
    gs_scene_free(&sc);
}

/* The estimate against the record's own arithmetic: the data alone is a
 * lower bound, doubling growth at most doubles it (plus the last copy). */
static void test_memory_estimate(void **state)
{
    (void)state;
    gs_sim_desc d;
    memset(&d, 0, sizeof d);
    d.duration_s = 1e6;
    d.output_period_s = 0.01;
    d.dt_s = 0.01;
    d = gs_sim_desc_resolve(&d);
    double samples = 1e8 + 1, steps = 1e8;
    double data = samples * sizeof(gs_sample) + samples * (1 + 3 * 2 + 2) * 8.0 + steps * 4 * 8.0;
    double est = gs_run_memory_bytes(&d);
    assert_true(est >= data);
    assert_true(est <= 3 * data);
    assert_true(est > 19e9); /* the example: ~19 GB for the samples alone */
    d.duration_s = 10;
    d.output_period_s = 0.1;
    assert_true(gs_run_memory_bytes(&d) < 2e6);
}

static void test_cli_refuses_run_too_big(void **state)
{
    (void)state;
    char dir[1024], out[1100];
    cli_fresh_dir("too_big", dir, sizeof dir);
    snprintf(out, sizeof out, "%s/out", dir);
    setenv("GLIDESIM_MEMORY_LIMIT_MB", "200", 1);
    const char *args[] = {"run",   "scenes/paper/turning_A.yaml", "--set", "sim.duration_s=100000",
                          "--set", "sim.output_period_s=0.01",    "-o",    out,
                          NULL};
    cli_result r = cli_run(NULL, args);
    unsetenv("GLIDESIM_MEMORY_LIMIT_MB");
    cli_expect_status(&r, 2);
    if (!strstr(r.err, "sim.duration_s: the run would hold") || !strstr(r.err, "more than the 168 MB allowed") ||
        !strstr(r.err, "GLIDESIM_MEMORY_LIMIT_MB"))
        fail_msg("stderr: %s", r.err);
    cli_result_free(&r);
    assert_false(cli_path_exists(out));
}

/* A write that fails (here past a file-size limit, EFBIG, as ENOSPC on a
 * full disk) names the file and the reason, exit 1, not a bare "write
 * error". The shell ignores SIGXFSZ so the write fails instead of killing. */
static void test_write_failure_names_file_and_reason(void **state)
{
    (void)state;
    char dir[1024], cmd[4096], errf[1100];
    cli_fresh_dir("write_fail", dir, sizeof dir);
    snprintf(errf, sizeof errf, "%s/stderr.txt", dir);
    snprintf(cmd, sizeof cmd,
             "sh -c 'trap \"\" XFSZ; ulimit -f 16; exec \"$GLIDESIM\" run scenes/paper/turning_A.yaml "
             "--set sim.duration_s=60 -q -o %s/out' 2> %s",
             dir, errf);
    int status = system(cmd);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 1);
    char *text = cli_read_file(errf, NULL);
    assert_non_null(text);
    if (!strstr(text, "timeseries.csv") || !strstr(text, "File too large")) fail_msg("stderr: %s", text);
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deep_flow_nesting),
        cmocka_unit_test(test_deep_block_nesting),
        cmocka_unit_test(test_moderate_nesting_reaches_tree),
        cmocka_unit_test(test_long_list),
        cmocka_unit_test(test_size_limit_and_endless_file),
        cmocka_unit_test(test_nul_and_bad_utf8_lines),
        cmocka_unit_test(test_tiny_number_is_finite),
        cmocka_unit_test(test_memory_estimate),
        cmocka_unit_test(test_cli_refuses_run_too_big),
        cmocka_unit_test(test_write_failure_names_file_and_reason),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
