/* test_key_docs: docs/scenes.md documents exactly the keys the loader knows,
 * with the ranges it enforces (scene/key_docs.h); a drifted range, an
 * undocumented key and a documented key that does not exist are each found,
 * and --update repairs a drifted range. The range texts are checked against
 * hand-written expectations of the docs' notation. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../scene/key_docs.h"
#include "../scene/scene.h"
#include "scene_test_util.h"

/* The shipped docs match the tables: this is the test that fails when a key
 * is added or a range changed without the docs. */
static void test_shipped_docs_match(void **state)
{
    (void)state;
    char report[8192] = "";
    FILE *r = fmemopen(report, sizeof report - 1, "w");
    int problems = gs_key_docs_check("docs/scenes.md", 0, r);
    fclose(r);
    if (problems) fprintf(stderr, "%s", report);
    assert_int_equal(problems, 0);
}

static void test_number_text(void **state)
{
    (void)state;
    char b[64];
    const struct {
        double v;
        const char *text;
    } cases[] = {{0.1, "0.1"}, {360, "360"}, {12000, "12000"}, {16384, "16384"}, {1e4, "1e4"},
                 {1e6, "1e6"}, {2e5, "2e5"}, {1e-5, "1e-5"},   {0, "0"},         {1e20, "1e20"}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        gs_key_number_text(cases[i].v, 0, b, sizeof b);
        assert_string_equal(b, cases[i].text);
    }
    gs_key_number_text(-360, 0, b, sizeof b);
    assert_string_equal(b, "-360");
    gs_key_number_text(-360, 1, b, sizeof b);
    assert_string_equal(b, "\u2212"
                           "360");
}

static void test_range_text(void **state)
{
    (void)state;
    char b[128];
    static const char *const choices[] = {"a", "b", NULL};
    gs_key_spec open_lo = {"x", GS_KEY_NUMBER, 0, 0, 0, 0, 0.1, GS_KEY_MIN_OPEN, NULL};
    gs_key_range_text(&open_lo, b, sizeof b);
    assert_string_equal(b, "(0, 0.1]");
    gs_key_spec even = {"x", GS_KEY_INT, 0, 0, 0, 2, 16384, GS_KEY_EVEN, NULL};
    gs_key_range_text(&even, b, sizeof b);
    assert_string_equal(b, "[2, 16384], even");
    gs_key_spec neg = {"x", GS_KEY_NUMBER, 0, 0, 0, -90, 90, GS_KEY_MAX_OPEN, NULL};
    gs_key_range_text(&neg, b, sizeof b);
    assert_string_equal(b, "[\u2212"
                           "90, 90)");
    gs_key_spec en = {"x", GS_KEY_ENUM, 0, 0, 0, 0, 0, 0, choices};
    gs_key_range_text(&en, b, sizeof b);
    assert_string_equal(b, "`a`, `b`");
    gs_key_spec none = {"x", GS_KEY_NUMBER, 0, 0, 0, 0, 0, 0, NULL};
    gs_key_range_text(&none, b, sizeof b);
    assert_string_equal(b, "");
}

/* The loader's message writes the ends the way the docs do. */
static void test_message_matches_docs_notation(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err = {0};
    const char *sets[] = {"render.start_s=-1"};
    assert_int_not_equal(scene_test_load(&sc, "docs_note", "sim:\n  duration_s: 10\n", sets, 1, &err), 0);
    assert_non_null(strstr(err.message, "must be in [0, 1e6], got -1"));
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    static char buf[1 << 17];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return buf;
}

static int check_text(const char *text, int update, char *report, size_t rsize)
{
    const char *path = scene_test_write_file("key_docs.md", text);
    FILE *r = fmemopen(report, rsize - 1, "w");
    memset(report, 0, rsize);
    int problems = gs_key_docs_check(path, update, r);
    fclose(r);
    return problems;
}

/* docs/scenes.md with the first `from` replaced by `to`. */
static char *docs_with(const char *from, const char *to)
{
    char *docs = strdup(slurp("docs/scenes.md"));
    char *at = strstr(docs, from);
    assert_non_null(at);
    size_t n = strlen(docs) - strlen(from) + strlen(to) + 1;
    char *out = malloc(n);
    snprintf(out, n, "%.*s%s%s", (int)(at - docs), docs, to, at + strlen(from));
    free(docs);
    return out;
}

static void test_drift_found_and_updated(void **state)
{
    (void)state;
    char report[8192];
    char *text = docs_with("| 0 (calm water) | [0, 20] |", "| 0 (calm water) | [0, 30] |");
    assert_int_equal(check_text(text, 0, report, sizeof report), 1);
    assert_non_null(strstr(report, "sea.hs_m: Range says '[0, 30]', the loader checks '[0, 20]'"));
    assert_int_equal(check_text(text, 1, report, sizeof report), 0);
    free(text);
}

static void test_update_rewrites_file(void **state)
{
    (void)state;
    char report[8192];
    /* A wrong interval with a rule after it: the rule is kept. */
    char *text = docs_with("| (0, 3600], a whole multiple", "| [1, 2], a whole multiple");
    const char *path = scene_test_write_file("key_docs_up.md", text);
    FILE *r = fmemopen(report, sizeof report - 1, "w");
    assert_int_equal(gs_key_docs_check(path, 1, r), 0);
    fclose(r);
    const char *after = slurp(path);
    assert_non_null(strstr(after, "| (0, 3600], a whole multiple of `dt_s` |"));
    r = fmemopen(report, sizeof report - 1, "w");
    assert_int_equal(gs_key_docs_check(path, 0, r), 0);
    fclose(r);
    free(text);
}

static void test_missing_and_unknown_keys(void **state)
{
    (void)state;
    char report[8192];
    char *text = docs_with("| `gamma` |", "| `gama` |");
    assert_int_equal(check_text(text, 0, report, sizeof report), 2);
    assert_non_null(strstr(report, "sea.gama: documented, but no such key"));
    assert_non_null(strstr(report, "sea.gamma: not documented"));
    free(text);
    /* A rule the table does not have is drift too. */
    text = docs_with("| [1, 4096] |", "| [1, 4096], even |");
    assert_int_equal(check_text(text, 0, report, sizeof report), 1);
    free(text);
    /* Both float: and glider: rows of the shared table are checked. */
    text = docs_with("| `length_m` | m | (0, 100] |", "| `length_m` | m | (0, 50] |");
    assert_int_equal(check_text(text, 0, report, sizeof report), 2);
    assert_non_null(strstr(report, "vehicle.float.length_m"));
    assert_non_null(strstr(report, "vehicle.glider.length_m"));
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_docs_match),
        cmocka_unit_test(test_number_text),
        cmocka_unit_test(test_range_text),
        cmocka_unit_test(test_message_matches_docs_notation),
        cmocka_unit_test(test_drift_found_and_updated),
        cmocka_unit_test(test_update_rewrites_file),
        cmocka_unit_test(test_missing_and_unknown_keys),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
