/* test_cli_umbilical: `glidesim umbilical` on run folders made up here: the
 * table shows each run's numbers side by side, --json gives the blocks back
 * as valid JSON, and a folder without a summary or without the cable
 * inspection is an input error naming the file. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "cli_test_util.h"

static void write_summary(const char *dir, const char *umbilical)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "{\"program\": \"glidesim\", \"seed\": 1, \"umbilical\": %s}\n", umbilical);
    fclose(f);
}

#define BLOCK(snaps, peak)                                                                                             \
    "{\"tension_mean_n\": 287, \"tension_max_n\": 4035, \"slack_fraction\": 0.488, \"nodes\": 2, \"length_m\": 7,"     \
    " \"record_duration_s\": 20, \"tension_top_mean_n\": 287.5, \"tension_top_std_n\": 500.25,"                       \
    " \"tension_top_max_n\": " #peak ", \"tension_bottom_max_n\": 4000, \"slack_fraction_steps\": 0.488,"             \
    " \"slack_event_count\": 7, \"slack_longest_s\": 1.25, \"slack_start_segment_counts\": [7],"                      \
    " \"snap_count\": " #snaps ", \"snap_threshold_n\": 575,"                                                         \
    " \"snap_events\": [{\"t_s\": 3.2, \"peak_n\": " #peak ", \"rise_time_s\": 0.04, \"segment\": 0,"                 \
    " \"arc_length_m\": 3.5}], \"mpm_3h_n\": 9876.5, \"peak_weibull_shape\": 1.3, \"fatigue_tn_m\": 4.09,"            \
    " \"fatigue_tn_k\": 1500, \"fatigue_break_load_n\": 21200, \"fatigue_damage_per_hour\": 2.5e-06,"                 \
    " \"fatigue_years_to_failure\": 45.6, \"min_bend_radius_m\": null}"

static void test_table_and_json(void **state)
{
    (void)state;
    char a[1024], b[1024];
    cli_fresh_dir("umbilical_a", a, sizeof a);
    cli_fresh_dir("umbilical_b", b, sizeof b);
    write_summary(a, BLOCK(3, 4035.5));
    write_summary(b, BLOCK(0, 612.5));
    const char *args[] = {"umbilical", a, b, NULL};
    cli_result r = cli_run(NULL, args);
    cli_expect_status(&r, 0);
    assert_non_null(strstr(r.out, "umbilical_a"));
    assert_non_null(strstr(r.out, "umbilical_b"));
    assert_non_null(strstr(r.out, "4035.5"));
    assert_non_null(strstr(r.out, "612.5"));
    assert_non_null(strstr(r.out, "9876.5"));
    assert_non_null(strstr(r.out, "2.500e-06"));
    assert_non_null(strstr(r.out, "48.8")); /* slack % */
    assert_non_null(strstr(r.out, "3.50"));  /* where slack starts: the spring's middle */
    cli_result_free(&r);
    const char *jargs[] = {"umbilical", "--json", a, b, NULL};
    r = cli_run(NULL, jargs);
    cli_expect_status(&r, 0);
    char path[1200];
    snprintf(path, sizeof path, "%s/out.json", a);
    FILE *f = fopen(path, "w");
    fputs(r.out, f);
    fclose(f);
    char cmd[1400];
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d)==2; "
             "assert d[0][\"umbilical\"][\"snap_count\"]==3; assert d[1][\"umbilical\"][\"tension_top_max_n\"]==612.5; "
             "assert d[0][\"umbilical\"][\"min_bend_radius_m\"] is None' '%s'",
             path);
    assert_int_equal(system(cmd), 0);
    cli_result_free(&r);
}

static void test_errors(void **state)
{
    (void)state;
    char a[1024];
    cli_fresh_dir("umbilical_bad", a, sizeof a);
    const char *none[] = {"umbilical", NULL};
    cli_result r = cli_run(NULL, none);
    cli_expect_status(&r, 2);
    cli_result_free(&r);
    const char *missing[] = {"umbilical", a, NULL};
    r = cli_run(NULL, missing);
    cli_expect_status(&r, 2);
    assert_non_null(strstr(r.err, "summary.json"));
    cli_result_free(&r);
    write_summary(a, "{\"tension_mean_n\": 1, \"tension_max_n\": 2, \"slack_fraction\": 0}");
    r = cli_run(NULL, missing);
    cli_expect_status(&r, 2);
    assert_non_null(strstr(r.err, "no cable inspection"));
    cli_result_free(&r);
    const char *opt[] = {"umbilical", "--csv", a, NULL};
    r = cli_run(NULL, opt);
    cli_expect_status(&r, 2);
    assert_non_null(strstr(r.err, "--csv"));
    cli_result_free(&r);
    const char *help[] = {"umbilical", "--help", NULL};
    r = cli_run(NULL, help);
    cli_expect_status(&r, 0);
    assert_non_null(strstr(r.out, "usage: glidesim umbilical"));
    cli_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_and_json),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
