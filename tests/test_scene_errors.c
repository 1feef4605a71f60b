/* test_scene_errors: every class of bad scene input is rejected with the
 * file, the line (libyaml's mark, 1-based), the key path and a message that
 * says what is wrong; --set errors say "--set" instead of file:line. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "../scene/scene.h"
#include "scene_test_util.h"

typedef struct bad_case {
    const char *name;
    const char *text;
    const char *set;        /* one --set, or NULL */
    int line;               /* expected line; 0 = none / --set */
    const char *key;        /* expected key ("" = none) */
    const char *message;    /* substring of the message */
} bad_case;

#define OK_SIM "sim:\n  duration_s: 10\n"

static const bad_case CASES[] = {
    /* unknown key, with a suggestion */
    {"unknown_key", OK_SIM "sea:\n  hs_mm: 1\n", NULL, 4, "sea.hs_mm", "did you mean sea.hs_m?"},
    {"unknown_section", OK_SIM "wind:\n  speed_m_s: 3\n", NULL, 3, "wind", "unknown key"},
    {"unknown_in_other_section", OK_SIM "sea:\n  speed_m_s: 0.1\n", NULL, 4, "sea.speed_m_s",
     "did you mean current.speed_m_s?"},
    {"unknown_vehicle_key", OK_SIM "vehicle:\n  glider:\n    mass: 3\n", NULL, 5, "vehicle.glider.mass",
     "did you mean vehicle.glider.mass_kg?"},
    /* wrong type */
    {"string_for_number", OK_SIM "sea:\n  hs_m: high\n", NULL, 4, "sea.hs_m", "expected a number, got 'high'"},
    {"quoted_number", OK_SIM "sea:\n  hs_m: \"1.5\"\n", NULL, 4, "sea.hs_m", "expected a number, got a quoted"},
    {"list_for_number", "sim:\n  duration_s: [1, 2]\n", NULL, 2, "sim.duration_s", "expected a number, got a list"},
    {"float_for_int", OK_SIM "sea:\n  components: 12.5\n", NULL, 4, "sea.components", "expected an integer"},
    {"bad_bool", OK_SIM "sea:\n  diffraction: maybe\n", NULL, 4, "sea.diffraction", "expected true or false"},
    {"bad_choice", OK_SIM "render:\n  camera: drone\n", NULL, 4, "render.camera",
     "must be one of follow|side|top|underwater"},
    {"section_is_scalar", OK_SIM "sea: 3\n", NULL, 3, "sea", "expected a section"},
    {"negative_seed", "sim:\n  duration_s: 10\n  seed: -1\n", NULL, 3, "sim.seed", "non-negative integer"},
    /* missing required value */
    {"missing_duration", "sim:\n  dt_s: 0.01\n", NULL, 1, "sim.duration_s", "missing required value"},
    {"missing_sim", "sea:\n  hs_m: 0\n", NULL, 0, "sim.duration_s", "missing required value"},
    {"empty_value", "sim:\n  duration_s:\n", NULL, 2, "sim.duration_s", "got nothing"},
    {"hs_without_peak", OK_SIM "sea:\n  hs_m: 1\n", NULL, 4, "sea.hs_m", "needs sea.peak_frequency_rad_s"},
    /* out of range */
    {"negative_hs", OK_SIM "sea:\n  hs_m: -0.5\n  peak_period_s: 7\n", NULL, 4, "sea.hs_m", "must be in [0, 20]"},
    {"dt_zero", "sim:\n  duration_s: 10\n  dt_s: 0\n", NULL, 3, "sim.dt_s", "must be in (0, 0.1]"},
    {"dt_negative", "sim:\n  duration_s: 10\n  dt_s: -0.01\n", NULL, 3, "sim.dt_s", "must be in (0, 0.1]"},
    {"dt_too_big", "sim:\n  duration_s: 10\n  dt_s: 0.2\n", NULL, 3, "sim.dt_s", "got 0.2"},
    {"components_zero", OK_SIM "sea:\n  components: 0\n", NULL, 4, "sea.components", "must be in [1, 4096]"},
    {"components_big", OK_SIM "sea:\n  components: 5000\n", NULL, 4, "sea.components", "got 5000"},
    {"odd_width", OK_SIM "render:\n  width: 641\n", NULL, 4, "render.width", "must be even"},
    {"fps_zero", OK_SIM "render:\n  fps: 0\n", NULL, 4, "render.fps", "must be in (0"},
    {"output_period", "sim:\n  duration_s: 10\n  output_period_s: 0.015\n", NULL, 3, "sim.output_period_s",
     "whole multiple of sim.dt_s"},
    {"schedule_order", "sim: {duration_s: 10}\ncontrol:\n  schedule:\n    - [0, 20]\n    - [0, -50]\n", NULL, 5,
     "control.schedule[1]", "times must increase"},
    {"schedule_pair", "sim: {duration_s: 10}\ncontrol:\n  schedule: [[0, 20, 3]]\n", NULL, 3,
     "control.schedule[0]", "expected a pair"},
    {"vehicle_negative_mass", OK_SIM "vehicle:\n  float:\n    mass_kg: -60\n", NULL, 5, "vehicle.float.mass_kg",
     "must be in (0"},
    /* non-finite numbers, YAML and C spellings */
    {"nan_yaml", OK_SIM "sea:\n  hs_m: .nan\n", NULL, 4, "sea.hs_m", "finite"},
    {"inf_yaml", "sim:\n  duration_s: .inf\n", NULL, 2, "sim.duration_s", "finite"},
    {"nan_c", OK_SIM "current:\n  speed_m_s: nan\n", NULL, 4, "current.speed_m_s", "finite"},
    {"inf_c", OK_SIM "current:\n  speed_m_s: -inf\n", NULL, 4, "current.speed_m_s", "finite"},
    {"overflow", OK_SIM "current:\n  speed_m_s: 1e999\n", NULL, 4, "current.speed_m_s", "finite"},
    /* YAML syntax error: the unclosed flow list starts on line 3 */
    {"syntax", OK_SIM "sea: {hs_m: [1, 2\n", NULL, 4, "", "YAML syntax error"},
    {"duplicate_key", "sim:\n  duration_s: 10\n  duration_s: 20\n", NULL, 3, "sim.duration_s", "duplicate key"},
    /* mutually exclusive keys: the error names the second one */
    {"both_peaks", OK_SIM "sea:\n  hs_m: 1\n  peak_frequency_rad_s: 0.84\n  peak_period_s: 7.48\n", NULL, 6,
     "sea.peak_period_s", "not both"},
    {"two_control_modes", OK_SIM "control:\n  rudder_deg: 10\n  heading_target_deg: 20\n", NULL, 5,
     "control.heading_target_deg", "only one of"},
    /* --set errors */
    {"set_unknown", OK_SIM, "sea.hs_mm=1", 0, "sea.hs_mm", "unknown key"},
    {"set_type", OK_SIM, "sim.duration_s=long", 0, "sim.duration_s", "expected a number"},
    {"set_range", OK_SIM, "sea.components=0", 0, "sea.components", "must be in [1, 4096]"},
    {"set_through_scalar", OK_SIM, "sim.duration_s.x=1", 0, "sim.duration_s.x", "not a section"},
    {"set_syntax", OK_SIM, "control.schedule=[[0,1]", 0, "control.schedule", "YAML syntax error"},
    {"set_no_key", OK_SIM, "=3", 0, "", "expected key.path=value"},
    /* a --set that conflicts with the file is reported at the --set */
    {"set_conflict", OK_SIM "sea:\n  hs_m: 1\n  peak_period_s: 7\n", "sea.peak_frequency_rad_s=0.8", 0,
     "sea.peak_frequency_rad_s", "not both"},
    {"set_mode_conflict", OK_SIM "control:\n  schedule: [[0, 5]]\n", "control.rudder_deg=3", 0, "control.rudder_deg",
     "control.schedule is given too"},
    /* a scene that is not a map */
    {"list_scene", "- 1\n- 2\n", NULL, 1, "", "a scene must be a map"},
};

/* Prints what is wrong with one case; returns 1 if it failed. */
static int check_case(const bad_case *c)
{
    gs_scene sc;
    gs_error err;
    const char *sets[1] = {c->set};
    int rc = scene_test_load(&sc, c->name, c->text, sets, c->set ? 1 : 0, &err);
    if (rc == 0) {
        print_error("%s: loaded, expected an error\n", c->name);
        gs_scene_free(&sc);
        return 1;
    }
    char where[1100];
    gs_error_format(&err, where, (int)sizeof where);
    if (err.kind != GS_ERR_INPUT) return print_error("%s: kind %d: %s\n", c->name, (int)err.kind, where), 1;
    if (err.line != c->line) return print_error("%s: line %d, expected %d: %s\n", c->name, err.line, c->line, where), 1;
    if (strcmp(err.key, c->key)) return print_error("%s: key '%s', expected '%s': %s\n", c->name, err.key, c->key, where), 1;
    if (!strstr(err.message, c->message))
        return print_error("%s: message '%s' lacks '%s'\n", c->name, err.message, c->message), 1;
    if (c->set) {
        if (strcmp(err.file, "--set")) return print_error("%s: file '%s', expected --set\n", c->name, err.file), 1;
    } else if (!strstr(err.file, c->name)) {
        return print_error("%s: file '%s' is not the scene\n", c->name, err.file), 1;
    }
    return 0;
}

static void test_bad_inputs(void **state)
{
    (void)state;
    int failed = 0;
    for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++) failed += check_case(&CASES[i]);
    assert_int_equal(failed, 0);
}

static void test_unreadable_files(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_scene_load(&sc, "no/such/scene.yaml", NULL, 0, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_string_equal(err.file, "no/such/scene.yaml");
    assert_non_null(strstr(err.message, "cannot read"));

    /* A folder is not a scene. */
    assert_int_equal(gs_scene_load(&sc, "scenes", NULL, 0, &err), -1);
    assert_string_equal(err.file, "scenes");
    assert_non_null(strstr(err.message, "folder"));

    /* A vehicle file that does not exist is named relative to the scene. */
    assert_int_equal(scene_test_load(&sc, "missing_vehicle", OK_SIM "vehicle:\n  file: nope.yaml\n", NULL, 0,
                                     &err), -1);
    assert_non_null(strstr(err.file, "scene_tests/nope.yaml"));
    assert_non_null(strstr(err.message, "cannot read"));

    /* An error inside the vehicle file points into that file. */
    scene_test_write("bad_vehicle", "float:\n  mass_kg: 60\n  beam_m: wide\n");
    assert_int_equal(scene_test_load(&sc, "uses_bad_vehicle", OK_SIM "vehicle: {file: bad_vehicle.yaml}\n", NULL,
                                     0, &err), -1);
    assert_non_null(strstr(err.file, "bad_vehicle.yaml"));
    assert_int_equal(err.line, 3);
    assert_string_equal(err.key, "float.beam_m");
}

static void test_error_format(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    assert_int_equal(scene_test_load(&sc, "fmt", OK_SIM "sea:\n  hs_m: -1\n", NULL, 0, &err), -1);
    char buf[1200], expect[1200];
    gs_error_format(&err, buf, (int)sizeof buf);
    snprintf(expect, sizeof expect, "%s/scene_tests/fmt.yaml:4: sea.hs_m: must be in [0, 20], got -1",
             GS_TEST_BINARY_DIR);
    assert_string_equal(buf, expect);

    const char *sets[] = {"sea.hs_m=-1"};
    assert_int_equal(scene_test_load(&sc, "fmt_set", OK_SIM, sets, 1, &err), -1);
    gs_error_format(&err, buf, (int)sizeof buf);
    assert_string_equal(buf, "--set: sea.hs_m: must be in [0, 20], got -1");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_unreadable_files),
        cmocka_unit_test(test_error_format),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
