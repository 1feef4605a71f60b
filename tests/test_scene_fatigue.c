/* test_scene_fatigue: the fatigue: section — defaults resolved (API RP 2SK
 * wire rope m, K from the run, 21.2 kN), given values kept, and every bad
 * form (negative m or K, m without K, an empty section) rejected with file,
 * line and key. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "../scene/scene.h"
#include "scene_test_util.h"

#define OK_SIM "sim:\n  duration_s: 10\n"

static void test_defaults_and_values(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    assert_int_equal(scene_test_load(&sc, "fatigue_none", OK_SIM, NULL, 0, &err), 0);
    assert_true(sc.fatigue.tn_m == 4.09);
    assert_true(isnan(sc.fatigue.tn_k));
    assert_true(sc.fatigue.break_load_n == 21.2e3);
    gs_scene_free(&sc);
    assert_int_equal(scene_test_load(&sc, "fatigue_given",
                                     OK_SIM "fatigue:\n  tn_m: 3\n  tn_k: 1000\n  break_load_n: 50000\n", NULL, 0,
                                     &err),
                     0);
    assert_true(sc.fatigue.tn_m == 3 && sc.fatigue.tn_k == 1000 && sc.fatigue.break_load_n == 50000);
    gs_scene_free(&sc);
    /* the break load alone keeps the default curve */
    assert_int_equal(scene_test_load(&sc, "fatigue_mbl", OK_SIM "fatigue:\n  break_load_n: 40000\n", NULL, 0, &err), 0);
    assert_true(sc.fatigue.tn_m == 4.09 && isnan(sc.fatigue.tn_k) && sc.fatigue.break_load_n == 40000);
    gs_scene_free(&sc);
    const char *sets[] = {"fatigue.tn_m=5.05", "fatigue.tn_k=1778"};
    assert_int_equal(scene_test_load(&sc, "fatigue_set", OK_SIM, sets, 2, &err), 0);
    assert_true(sc.fatigue.tn_m == 5.05 && sc.fatigue.tn_k == 1778);
    gs_scene_free(&sc);
}

typedef struct bad_case {
    const char *name, *text;
    int line;
    const char *key, *message;
} bad_case;

static const bad_case CASES[] = {
    {"fatigue_neg_m", OK_SIM "fatigue:\n  tn_m: -3\n  tn_k: 1000\n", 4, "fatigue.tn_m", "must be in (0, 20]"},
    {"fatigue_neg_k", OK_SIM "fatigue:\n  tn_m: 3\n  tn_k: -1000\n", 5, "fatigue.tn_k", "must be in (0,"},
    {"fatigue_zero_mbl", OK_SIM "fatigue:\n  break_load_n: 0\n", 4, "fatigue.break_load_n", "must be in (0,"},
    {"fatigue_m_only", OK_SIM "fatigue:\n  tn_m: 3\n", 4, "fatigue.tn_m", "fatigue.tn_k is missing"},
    {"fatigue_k_only", OK_SIM "fatigue:\n  tn_k: 300\n", 4, "fatigue.tn_k", "fatigue.tn_m is missing"},
    {"fatigue_empty", OK_SIM "fatigue: {}\n", 3, "fatigue", "needs its keys"},
    {"fatigue_unknown", OK_SIM "fatigue:\n  tn_mm: 3\n", 4, "fatigue.tn_mm", "did you mean fatigue.tn_m?"},
};

static void test_bad(void **state)
{
    (void)state;
    int failed = 0;
    for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++) {
        const bad_case *c = &CASES[i];
        gs_scene sc;
        gs_error err;
        memset(&err, 0, sizeof err);
        if (scene_test_load(&sc, c->name, c->text, NULL, 0, &err) == 0) {
            print_error("%s: loaded\n", c->name);
            gs_scene_free(&sc);
            failed++;
            continue;
        }
        char msg[1400];
        gs_error_format(&err, msg, (int)sizeof msg);
        if (err.kind != GS_ERR_INPUT || err.line != c->line || strcmp(err.key, c->key) ||
            !strstr(err.message, c->message) || !strstr(err.file, c->name)) {
            print_error("%s: got '%s' (line %d, key %s)\n", c->name, msg, err.line, err.key);
            failed++;
        }
    }
    assert_int_equal(failed, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_and_values),
        cmocka_unit_test(test_bad),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
