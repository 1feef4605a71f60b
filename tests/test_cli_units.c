/* test_cli_units: the pieces of app/ that commands share: option parsing,
 * atomic outputs and mkdir -p, the CSV row format (degrees, nan) and the
 * progress lines. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmocka.h>

#include "../app/atomic_file.h"
#include "../app/cli_common.h"
#include "../app/output_csv.h"
#include "../app/progress.h"
#include "../sim/constants.h"

static const char *frames_value;
static int flag_value;

static const gs_cli_option EXTRA[] = {
    {"--frames", "N", "frames to render", &frames_value, NULL},
    {"--flag", NULL, "a flag", NULL, &flag_value},
    {NULL, NULL, NULL, NULL, NULL},
};
static const gs_cli_desc DESC = {.command = "test", .summary = "a test command", .options = EXTRA};

static void test_parse_ok(void **state)
{
    (void)state;
    char *argv[] = {"test", "--set",    "a.b=1", "scene.yaml", "-o",    "dir", "--set=c.d=[1, 2]",
                    "-q",   "--frames", "12",    "--flag",     "--set", "e=-3"};
    gs_cli cli;
    frames_value = NULL;
    flag_value = 0;
    assert_int_equal(gs_cli_parse(&cli, &DESC, 13, argv), GS_CLI_OK);
    assert_string_equal(cli.scene_path, "scene.yaml");
    assert_string_equal(cli.out_dir, "dir");
    assert_int_equal(cli.nsets, 3);
    assert_string_equal(cli.sets[0], "a.b=1");
    assert_string_equal(cli.sets[1], "c.d=[1, 2]");
    assert_string_equal(cli.sets[2], "e=-3"); /* a value starting with '-' is still a value */
    assert_int_equal(cli.quiet, 1);
    assert_string_equal(frames_value, "12");
    assert_int_equal(flag_value, 1);
    char buf[256];
    gs_cli_output_dir(&cli, "x", buf, sizeof buf);
    assert_string_equal(buf, "dir");
    gs_cli_free(&cli);

    char *argv2[] = {"test", "--output=o2", "--", "-odd-name.yaml"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 4, argv2), GS_CLI_OK);
    assert_string_equal(cli.scene_path, "-odd-name.yaml");
    assert_string_equal(cli.out_dir, "o2");
    gs_cli_free(&cli);

    char *argv3[] = {"test", "s.yaml"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 2, argv3), GS_CLI_OK);
    assert_null(cli.out_dir);
    gs_cli_output_dir(&cli, "turning_B", buf, sizeof buf);
    assert_string_equal(buf, "out/turning_B");
    gs_cli_free(&cli);
}

static void test_parse_errors(void **state)
{
    (void)state;
    gs_cli cli;
    char *two[] = {"test", "a.yaml", "b.yaml"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 3, two), GS_CLI_ERROR);
    char *none[] = {"test", "-q"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 2, none), GS_CLI_ERROR);
    char *no_eq[] = {"test", "a.yaml", "--set", "sea.hs_m"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 4, no_eq), GS_CLI_ERROR);
    char *no_dir[] = {"test", "a.yaml", "-o"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 3, no_dir), GS_CLI_ERROR);
    char *unknown[] = {"test", "a.yaml", "--nope"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 3, unknown), GS_CLI_ERROR);
    char *flag_value_given[] = {"test", "a.yaml", "--flag=1"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 3, flag_value_given), GS_CLI_ERROR);
    char *missing_value[] = {"test", "a.yaml", "--frames"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 3, missing_value), GS_CLI_ERROR);
    char *help[] = {"test", "--help"};
    assert_int_equal(gs_cli_parse(&cli, &DESC, 2, help), GS_CLI_DONE);
}

static const char *test_dir(const char *name, char *buf, size_t size)
{
    snprintf(buf, size, "%s/cli_units_%s", GS_TEST_BINARY_DIR, name);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", buf);
    assert_int_equal(system(cmd), 0);
    return buf;
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

static void test_atomic_file(void **state)
{
    (void)state;
    char dir[1024], path[1100];
    test_dir("atomic", dir, sizeof dir);
    gs_error err;
    snprintf(path, sizeof path, "%s/deep/er/out.txt", dir);
    /* Folder missing: an I/O error naming the file. */
    assert_int_equal(gs_atomic_open(&(gs_atomic_file){0}, path, &err), -1);
    assert_int_equal(err.kind, GS_ERR_IO);
    assert_string_equal(err.file, path);

    snprintf(path, sizeof path, "%s/deep/er", dir);
    assert_int_equal(gs_make_dirs(path, &err), 0);
    assert_int_equal(gs_make_dirs(path, &err), 0); /* exists already: fine */
    snprintf(path, sizeof path, "%s/deep/er/out.txt", dir);

    gs_atomic_file af;
    assert_int_equal(gs_atomic_open(&af, path, &err), 0);
    fputs("hello\n", af.f);
    assert_false(exists(path)); /* not there until committed */
    assert_true(exists(af.tmp_path));
    assert_int_equal(gs_atomic_commit(&af, &err), 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    char line[32] = "";
    assert_non_null(fgets(line, sizeof line, f));
    fclose(f);
    assert_string_equal(line, "hello\n");

    /* Abort leaves the old file alone and removes the temporary. */
    assert_int_equal(gs_atomic_open(&af, path, &err), 0);
    char tmp[1100];
    snprintf(tmp, sizeof tmp, "%s", af.tmp_path);
    fputs("half-written", af.f);
    gs_atomic_abort(&af);
    gs_atomic_abort(&af); /* twice is harmless */
    assert_false(exists(tmp));
    f = fopen(path, "rb");
    assert_non_null(fgets(line, sizeof line, f));
    fclose(f);
    assert_string_equal(line, "hello\n");

    /* A file where a folder should be. */
    snprintf(path, sizeof path, "%s/deep/er/out.txt/sub", dir);
    assert_int_equal(gs_make_dirs(path, &err), -1);
}

static void test_csv_rows(void **state)
{
    (void)state;
    gs_sample s[2];
    memset(s, 0, sizeof s);
    s[0].t_s = 0;
    s[0].sf.heading_rad = GS_PI / 2; /* 90 deg */
    s[0].sf.r_rad_s = GS_PI / 180;   /* 1 deg/s */
    s[0].sg.down_m = 7.25;
    s[0].rudder_rad = -GS_PI / 4; /* -45 deg */
    s[0].tension_n = 239;
    s[0].heading_target_rad = NAN;
    s[1].t_s = 0.1;
    s[1].sg.u_m_s = 1.0 / 3.0;      /* 9 significant digits */
    s[1].heading_target_rad = -NAN; /* sign bit set: still "nan" */
    s[1].foil_aoa_rad = GS_PI;
    gs_record rec = {.n = 2, .cap = 2, .samples = s};
    char buf[4096] = "";
    FILE *f = fmemopen(buf, sizeof buf - 1, "w");
    assert_non_null(f);
    assert_int_equal(gs_output_csv_write(f, &rec), 0);
    fclose(f);
    char *l1 = strchr(buf, '\n') + 1;
    char *l2 = strchr(l1, '\n') + 1;
    assert_true(!strncmp(l1, "0,0,0,0,90,0,0,0,1,0,0,7.25,0,0,0,0,0,-45,0,239,0,0,0,0,nan\n", (size_t)(l2 - l1)));
    assert_string_equal(l2, "0.1,0,0,0,0,0,0,0,0,0,0,0,0,0.333333333,0,0,0,0,0,0,0,180,0,0,nan\n");
}

static void test_progress_lines(void **state)
{
    (void)state;
    char buf[2048] = "";
    FILE *f = fmemopen(buf, sizeof buf - 1, "w");
    gs_progress_desc d = {
        .label = "run x", .unit = "s", .total = 10, .stream = f, .force_plain = 1, .line_period_s = 1e-9};
    gs_progress p = gs_progress_make(&d);
    gs_progress_update(&p, 5);
    gs_progress_finish(&p, 1);
    fclose(f);
    assert_non_null(strstr(buf, "run x: 5/10 s (50%)"));
    assert_non_null(strstr(buf, "run x: done, 10 s in "));
    assert_null(strchr(buf, '\r')); /* plain mode: no bar redraws */

    char quiet_buf[256] = "";
    f = fmemopen(quiet_buf, sizeof quiet_buf - 1, "w");
    gs_progress_desc q = {.label = "q", .total = 1, .quiet = 1, .stream = f, .line_period_s = 1e-9};
    p = gs_progress_make(&q);
    gs_progress_update(&p, 0.5);
    gs_progress_finish(&p, 0);
    fclose(f);
    assert_string_equal(quiet_buf, "");

    char t[32];
    gs_progress_format_duration(3.25, t, sizeof t);
    assert_string_equal(t, "3.2s");
    gs_progress_format_duration(65, t, sizeof t);
    assert_string_equal(t, "1m05s");
    gs_progress_format_duration(7260, t, sizeof t);
    assert_string_equal(t, "2h01m");
    gs_progress_format_duration(NAN, t, sizeof t);
    assert_string_equal(t, "?");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parse_ok), cmocka_unit_test(test_parse_errors),   cmocka_unit_test(test_atomic_file),
        cmocka_unit_test(test_csv_rows), cmocka_unit_test(test_progress_lines),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
