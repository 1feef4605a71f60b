/* test_sweep_bounds: sweep files at the edges the fuzzer and a hostile user
 * reach: lists as long as the YAML bounds allow (the repeat checks compared
 * every pair and took minutes), more cases than any integer holds (the
 * count overflowed, wrapping 2^64 cases to 0), a range step finer than the
 * values are written with (cases that were silently the same), and an
 * endless file (/dev/zero grew memory forever). */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../sweep/sweep.h"

/* A growing text buffer. */
typedef struct text {
    char *s;
    size_t len, cap;
} text;

static void add(text *t, const char *fmt, long v)
{
    char piece[128];
    int n = snprintf(piece, sizeof piece, fmt, v);
    assert_true(n > 0 && (size_t)n < sizeof piece);
    gs_csv_append(&t->s, &t->len, &t->cap, piece);
}

static void expect_parse_error(const char *s, int line, const char *key, const char *message)
{
    gs_sweep sw;
    gs_error err;
    memset(&err, 0, sizeof err);
    if (gs_sweep_parse(&sw, s, strlen(s), "t.yaml", &err) == 0) {
        gs_sweep_free(&sw);
        fail_msg("expected '%s'", message);
    }
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_string_equal(err.file, "t.yaml");
    if (!strstr(err.message, message)) fail_msg("got '%s', expected '%s'", err.message, message);
    assert_int_equal(err.line, line);
    assert_string_equal(err.key, key);
}

#define LONG_LIST 60000

/* 60,000 values, one a line; entry N repeats entry 7 and entry N + 1
 * entry 3: the error is at entry N, the first entry equal to an earlier
 * one, whatever the sort order of the values. */
static void test_long_axis_repeat_found_at_its_line(void **state)
{
    (void)state;
    text t = {0};
    add(&t, "base: b.yaml\naxes:\n  - key: sea.hs_m\n    values:\n", 0);
    for (long i = 0; i < LONG_LIST; i++) add(&t, "      - %ld\n", LONG_LIST - i);
    add(&t, "      - %ld\n", LONG_LIST - 7);
    add(&t, "      - %ld\n", LONG_LIST - 3);
    expect_parse_error(t.s, 5 + LONG_LIST, "sea.hs_m", "this value is listed twice on the axis");
    free(t.s);
}

static void test_long_seed_list_repeat_found_at_its_line(void **state)
{
    (void)state;
    text t = {0};
    add(&t, "base: b.yaml\nseeds:\n", 0);
    for (long i = 0; i < LONG_LIST; i++) add(&t, "  - %ld\n", 1000000 + i);
    add(&t, "  - %ld\n", 1000000 + LONG_LIST - 1);
    add(&t, "  - %ld\n", 1000000);
    expect_parse_error(t.s, 3 + LONG_LIST, "seeds", "this seed is listed twice");
    free(t.s);
}

/* 64 axes of 2 values: 2^64 cases. */
static void test_case_count_beyond_any_integer_refused(void **state)
{
    (void)state;
    text t = {0};
    add(&t, "base: b.yaml\naxes:\n", 0);
    for (long a = 0; a < 64; a++) add(&t, "  - {key: k.a%ld, values: [0, 1]}\n", a);
    gs_sweep sw;
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_sweep_parse(&sw, t.s, t.len, "t.yaml", &err), 0);
    gs_sweep_cases c;
    assert_int_equal(gs_sweep_expand(&sw, &c, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    if (!strstr(err.message, "1.84e+19 cases: more than the 1000000 a sweep may have"))
        fail_msg("got '%s'", err.message);
    gs_sweep_free(&sw);
    free(t.s);

    /* just over the limit: the count is given exactly */
    static const char over[] = "base: b.yaml\nseeds: 2\naxes:\n  - key: k.a\n    range: [0, 500000, 1]\n";
    assert_int_equal(gs_sweep_parse(&sw, over, strlen(over), "t.yaml", &err), 0);
    assert_int_equal(gs_sweep_expand(&sw, &c, &err), -1);
    if (!strstr(err.message, "1000002 cases: more than")) fail_msg("got '%s'", err.message);
    gs_sweep_free(&sw);
}

/* A step of 1e-15 from 1: every point is written "1", so the cases would
 * all be the same scene. */
static void test_range_step_below_the_written_precision(void **state)
{
    (void)state;
    expect_parse_error("base: b.yaml\naxes:\n  - key: control.rudder_deg\n    range: [1, 1.0000000000001, 1e-15]\n", 4,
                       "control.rudder_deg", "range: the step is too small for the values: two points are both 1 ");
    /* 12 digits still resolve a step of 1e-11 at 1 */
    static const char fine[] = "base: b.yaml\naxes:\n  - key: k.a\n    range: [1, 1.0000000001, 1e-11]\n";
    gs_sweep sw;
    gs_error err;
    assert_int_equal(gs_sweep_parse(&sw, fine, strlen(fine), "t.yaml", &err), 0);
    assert_int_equal(sw.axes[0].npoints, 11);
    assert_string_equal(sw.axes[0].values[10], "1.0000000001");
    gs_sweep_free(&sw);
}

static void test_endless_file_ends(void **state)
{
    (void)state;
    gs_sweep sw;
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_sweep_load(&sw, "/dev/zero", &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_string_equal(err.file, "/dev/zero");
    if (!strstr(err.message, "larger than 1024 KiB")) fail_msg("got '%s'", err.message);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_axis_repeat_found_at_its_line),
        cmocka_unit_test(test_long_seed_list_repeat_found_at_its_line),
        cmocka_unit_test(test_case_count_beyond_any_integer_refused),
        cmocka_unit_test(test_range_step_below_the_written_precision),
        cmocka_unit_test(test_endless_file_ends),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
