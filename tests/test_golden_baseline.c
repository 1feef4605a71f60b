/* test_golden_baseline: baseline.json is read with jansson; the shipped
 * baselines read back with their numbers, valid JSON that libyaml used to
 * reject (a surrogate-pair escape) reads, and out-of-range numbers are bad
 * input naming the key (they used to be cast to int unchecked and show up
 * as frame failures). */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "golden_baseline.h"
#include "scene_test_util.h"

static const char GOOD[] =
    "{\"identity\": {\"gl_renderer\": \"llvmpipe \\ud83c\\udf0a\", \"gl_version\": \"4.5\", \"mesa\": \"22.3.6\",\n"
    "  \"llvm\": \"15.0.6\", \"backend\": \"osmesa\", \"msaa\": 1, \"antialias\": \"fxaa\"},\n"
    " \"tolerance\": {\"threshold\": 0.02, \"max_diff_pixels\": 8, \"max_mean_delta\": 0.5, "
    "\"max_phash_distance\": 10},\n"
    " \"frames\": [{\"t_s\": 6, \"file\": \"frame-00.png\", \"width\": WIDTH, \"height\": 108,\n"
    "   \"exact\": \"9a2614657825ac0f05ba9657adbe3875\", \"phash\": \"6cb384d0c2dcb39c\"}]}\n";

static int load_with_width(const char *width, gs_golden_baseline *b, gs_error *err)
{
    char text[2048];
    const char *at = strstr(GOOD, "WIDTH");
    snprintf(text, sizeof text, "%.*s%s%s", (int)(at - GOOD), GOOD, width, at + 5);
    const char *path = scene_test_write_file("baseline.json", text);
    memset(err, 0, sizeof *err);
    return gs_golden_baseline_load(b, path, err);
}

static void test_shipped_baseline_reads(void **state)
{
    (void)state;
    gs_golden_baseline b;
    gs_error err = {0};
    assert_int_equal(gs_golden_baseline_load(&b, "tests/golden/follow_calm/baseline.json", &err), 0);
    assert_int_equal(b.nframes, 2);
    assert_int_equal(b.frames[0].width, 192);
    assert_int_equal(b.frames[0].height, 108);
    assert_true(b.frames[1].t_s == 6.5);
    assert_true(b.tol.threshold == 0.02);
    assert_int_equal(b.tol.max_diff_pixels, 8);
    assert_string_equal(b.id.backend, "osmesa");
}

static void test_surrogate_escape_reads(void **state)
{
    (void)state;
    gs_golden_baseline b;
    gs_error err;
    assert_int_equal(load_with_width("192", &b, &err), 0);
    assert_string_equal(b.id.gl_renderer, "llvmpipe \xf0\x9f\x8c\x8a"); /* U+1F30A */
}

static void test_out_of_range_numbers_are_bad_input(void **state)
{
    (void)state;
    const char *bad[] = {"1e300", "-5", "0", "192.5", "16385", "\"192\""};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        gs_golden_baseline b;
        gs_error err;
        if (load_with_width(bad[i], &b, &err) != -1) fail_msg("width %s accepted", bad[i]);
        assert_int_equal(err.kind, GS_ERR_INPUT);
        assert_string_equal(err.key, "width");
    }
}

static void test_invalid_json_names_line(void **state)
{
    (void)state;
    const char *path = scene_test_write_file("broken.json", "{\n  \"identity\": {\n    \"msaa\": 1,\n  }\n}\n");
    gs_golden_baseline b;
    gs_error err = {0};
    assert_int_equal(gs_golden_baseline_load(&b, path, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_int_equal(err.line, 4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_baseline_reads),
        cmocka_unit_test(test_surrogate_escape_reads),
        cmocka_unit_test(test_out_of_range_numbers_are_bad_input),
        cmocka_unit_test(test_invalid_json_names_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
