/* test_scene_errors: every class of bad scene input is rejected with the
 * file, the line (libyaml's mark, 1-based), the key path and a message that
 * says what is wrong; --set errors say "--set" instead of file:line. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "../scene/scene.h"
#include "scene_test_util.h"

typedef struct bad_case {
    const char *name;
    const char *text;
    const char *set;     /* one --set, or NULL; the error is at it when line is 0 */
    int line;            /* expected line; 0 = none / --set */
    const char *key;     /* expected key ("" = none) */
    const char *message; /* substring of the message */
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
    {"string_for_number", OK_SIM "sea:\n  hs_m: high\n", NULL, 4, "sea.hs_m",
     "expected a number, got the string 'high'"},
    {"quoted_number", OK_SIM "sea:\n  hs_m: \"1.5\"\n", NULL, 4, "sea.hs_m",
     "got the quoted string '1.5' (write it without quotes)"},
    {"list_for_number", "sim:\n  duration_s: [1, 2]\n", NULL, 2, "sim.duration_s",
     "expected a number, got a sequence (a list)"},
    {"float_for_int", OK_SIM "sea:\n  components: 12.5\n", NULL, 4, "sea.components",
     "expected an integer, got the number 12.5"},
    {"bad_bool", OK_SIM "sea:\n  diffraction: maybe\n", NULL, 4, "sea.diffraction",
     "expected true or false, got the string 'maybe'"},
    {"bad_choice", OK_SIM "render:\n  camera: drone\n", NULL, 4, "render.camera",
     "must be one of follow|side|top|underwater|umbilical"},
    {"section_is_scalar", OK_SIM "sea: 3\n", NULL, 3, "sea", "expected a section of keys, got the number 3"},
    /* the YAML type is named as YAML has it: a number is not "a string" */
    {"schedule_number", "sim: {duration_s: 10}\ncontrol:\n  schedule: 20\n", NULL, 3, "control.schedule",
     "expected a list of [t_s, rudder_deg] pairs, got the number 20"},
    {"schedule_map", "sim: {duration_s: 10}\ncontrol:\n  schedule: {t: 0}\n", NULL, 3, "control.schedule",
     "got a mapping"},
    {"schedule_bool", "sim: {duration_s: 10}\ncontrol:\n  schedule: true\n", NULL, 3, "control.schedule",
     "got the boolean true"},
    {"schedule_string", "sim: {duration_s: 10}\ncontrol:\n  schedule: left\n", NULL, 3, "control.schedule",
     "got the string 'left'"},
    {"schedule_entry_number", "sim: {duration_s: 10}\ncontrol:\n  schedule: [5]\n", NULL, 3, "control.schedule[0]",
     "expected a pair [t_s, rudder_deg], got the number 5"},
    {"list_for_section", OK_SIM "render: [1, 2]\n", NULL, 3, "render", "got a sequence (a list)"},
    {"camera_number", OK_SIM "render:\n  camera: 3\n", NULL, 4, "render.camera", "must be one of"},
    {"umbilical_nc_bad", OK_SIM "output:\n  umbilical_nc: sometimes\n", NULL, 4, "output.umbilical_nc",
     "must be one of"},
    {"set_umbilical_nc_bad", OK_SIM, "output.umbilical_nc=yes", 0, "output.umbilical_nc", "must be one of"},
    {"set_number_for_section", OK_SIM, "sim=5", 0, "sim", "expected a section of keys, got the number 5"},
    {"set_schedule_number", OK_SIM, "control.schedule=20", 0, "control.schedule", "got the number 20"},
    {"negative_seed", "sim:\n  duration_s: 10\n  seed: -1\n", NULL, 3, "sim.seed", "non-negative integer"},
    /* missing required value */
    {"missing_duration", "sim:\n  dt_s: 0.01\n", NULL, 1, "sim.duration_s", "missing required value"},
    {"missing_sim", "sea:\n  hs_m: 0\n", NULL, 0, "sim.duration_s", "missing required value"},
    {"empty_value", "sim:\n  duration_s:\n", NULL, 2, "sim.duration_s", "got nothing"},
    {"hs_without_peak", OK_SIM "sea:\n  hs_m: 1\n", NULL, 4, "sea.hs_m", "needs sea.peak_frequency_rad_s"},
    /* out of range */
    {"negative_hs", OK_SIM "sea:\n  hs_m: -0.5\n  peak_period_s: 7\n", NULL, 4, "sea.hs_m", "must be in [0, 20]"},
    {"dt_zero", "sim:\n  duration_s: 10\n  dt_s: 0\n", NULL, 3, "sim.dt_s", "must be in [1e-6, 0.1]"},
    {"dt_negative", "sim:\n  duration_s: 10\n  dt_s: -0.01\n", NULL, 3, "sim.dt_s", "must be in [1e-6, 0.1]"},
    {"dt_too_big", "sim:\n  duration_s: 10\n  dt_s: 0.2\n", NULL, 3, "sim.dt_s", "got 0.2"},
    {"components_zero", OK_SIM "sea:\n  components: 0\n", NULL, 4, "sea.components", "must be in [1, 4096]"},
    {"components_big", OK_SIM "sea:\n  components: 5000\n", NULL, 4, "sea.components", "got 5000"},
    {"odd_width", OK_SIM "render:\n  width: 641\n", NULL, 4, "render.width", "must be even"},
    {"fps_zero", OK_SIM "render:\n  fps: 0\n", NULL, 4, "render.fps", "must be in (0"},
    /* the video needs whole frames per second (frames = duration x fps) */
    {"fps_fraction", OK_SIM "render:\n  width: 640\n  fps: 30.5\n", NULL, 5, "render.fps",
     "must be a whole number of frames per second"},
    {"set_fps_fraction", OK_SIM "render:\n  fps: 30\n", "render.fps=29.97", 0, "render.fps", "got 29.97"},
    /* the rendered span lies inside the run */
    {"end_after_run", OK_SIM "render:\n  end_s: 12\n", NULL, 4, "render.end_s",
     "after the end of the run (sim.duration_s = 10 s)"},
    {"set_end_after_run", OK_SIM, "render.end_s=10.5", 0, "render.end_s", "after the end of the run"},
    {"start_after_end", OK_SIM "render:\n  start_s: 6\n  end_s: 4\n", NULL, 5, "render.end_s",
     "render.start_s (6 s) must be before render.end_s (4 s)"},
    {"start_equals_end", OK_SIM "render:\n  end_s: 4\n  start_s: 4\n", NULL, 5, "render.start_s", "must be before"},
    {"start_negative", OK_SIM "render:\n  start_s: -1\n", NULL, 4, "render.start_s", "must be in [0, 1e6]"},
    {"end_zero", OK_SIM "render:\n  end_s: 0\n", NULL, 4, "render.end_s", "must be in (0, 1e6]"},
    {"start_at_run_end", OK_SIM "render:\n  start_s: 10\n", NULL, 4, "render.start_s", "nothing to render"},
    {"set_duration_below_end", "sim:\n  duration_s: 100\nrender:\n  end_s: 50\n", "sim.duration_s=20", 4,
     "render.end_s", "(sim.duration_s = 20 s)"},
    {"output_period", "sim:\n  duration_s: 10\n  output_period_s: 0.015\n", NULL, 3, "sim.output_period_s",
     "whole multiple of sim.dt_s"},
    {"schedule_order", "sim: {duration_s: 10}\ncontrol:\n  schedule:\n    - [0, 20]\n    - [0, -50]\n", NULL, 5,
     "control.schedule[1]", "times must increase"},
    {"schedule_pair", "sim: {duration_s: 10}\ncontrol:\n  schedule: [[0, 20, 3]]\n", NULL, 3, "control.schedule[0]",
     "expected a pair [t_s, rudder_deg], got a sequence of 3 items"},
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
    /* a check of a key the user did not write goes to the key they wrote */
    {"derived_water_depth", OK_SIM, "vehicle.umbilical.length_m=500", 0, "vehicle.umbilical.length_m",
     "current.water_depth_m, not given, defaults from this value: must exceed"},
    {"derived_output_period", "sim:\n  duration_s: 10\n  dt_s: 0.03\n", NULL, 3, "sim.dt_s",
     "sim.output_period_s, not given, defaults from this value"},
    {"dt_tiny", OK_SIM, "sim.dt_s=1e-9", 0, "sim.dt_s", "must be in [1e-6, 0.1], got 1e-09"},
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
    if (strcmp(err.key, c->key))
        return print_error("%s: key '%s', expected '%s': %s\n", c->name, err.key, c->key, where), 1;
    if (!strstr(err.message, c->message))
        return print_error("%s: message '%s' lacks '%s'\n", c->name, err.message, c->message), 1;
    if (c->set && c->line == 0) {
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
}

/* Loads a scene that must fail; returns the formatted error. */
static const char *load_fails(const char *name, const char *text, const char *set, gs_error *err)
{
    static char buf[1600];
    gs_scene sc;
    const char *sets[1] = {set};
    if (scene_test_load(&sc, name, text, sets, set ? 1 : 0, err) == 0) {
        gs_scene_free(&sc);
        fail_msg("%s: loaded, expected an error", name);
    }
    assert_int_equal(err->kind, GS_ERR_INPUT);
    gs_error_format(err, buf, (int)sizeof buf);
    return buf;
}

/* A file named inside a scene that cannot be opened is reported at the line
 * and key that named it, with the name as written and the path it resolved
 * to (relative to the naming file, not the working directory). */
static void test_named_file_missing(void **state)
{
    (void)state;
    gs_error err;
    char want[2400];
    const char *dir = scene_test_dir_real();

    const char *got = load_fails("rao_missing", OK_SIM "sea:\n  hs_m: 0\n  rao_file: nofile.3\n", NULL, &err);
    snprintf(want, sizeof want,
             "%s/scene_tests/rao_missing.yaml:5: sea.rao_file: cannot open WAMIT file 'nofile.3' "
             "(resolved to %s/nofile.3): No such file or directory",
             GS_TEST_BINARY_DIR, dir);
    assert_string_equal(got, want);

    got = load_fails("vehicle_missing", OK_SIM "vehicle:\n  file: nofile.yaml\n", NULL, &err);
    snprintf(want, sizeof want,
             "%s/scene_tests/vehicle_missing.yaml:4: vehicle.file: cannot open vehicle file 'nofile.yaml' "
             "(resolved to %s/nofile.yaml): No such file or directory",
             GS_TEST_BINARY_DIR, dir);
    assert_string_equal(got, want);

    /* "sub/.." is cleaned up in the resolved path when the folder exists. */
    got = load_fails("vehicle_dotdot", OK_SIM "vehicle:\n  file: ../scene_tests/nofile.yaml\n", NULL, &err);
    snprintf(want, sizeof want, "(resolved to %s/nofile.yaml)", dir);
    assert_non_null(strstr(got, want));

    /* A folder is not a vehicle file. */
    got = load_fails("vehicle_folder", OK_SIM "vehicle:\n  file: .\n", NULL, &err);
    assert_int_equal(err.line, 4);
    assert_string_equal(err.key, "vehicle.file");
    assert_non_null(strstr(got, "it is a folder"));

    /* From --set: relative to the working directory, reported at the --set. */
    got = load_fails("rao_missing_set", OK_SIM, "sea.rao_file=no/such.3", &err);
    char cwd[1024];
    assert_non_null(getcwd(cwd, sizeof cwd));
    snprintf(want, sizeof want, "--set: sea.rao_file: cannot open WAMIT file 'no/such.3' (resolved to %s/no/such.3)",
             cwd);
    assert_non_null(strstr(got, want));

    /* A polar named in a scene's vehicle: override: at that scene line. */
    got = load_fails("polar_missing_scene", OK_SIM "vehicle:\n  glider:\n    foil_polar_file: p.csv\n", NULL, &err);
    snprintf(want, sizeof want,
             "%s/scene_tests/polar_missing_scene.yaml:5: vehicle.glider.foil_polar_file: cannot open polar file "
             "'p.csv' (resolved to %s/p.csv): No such file or directory",
             GS_TEST_BINARY_DIR, dir);
    assert_string_equal(got, want);
}

/* The shipped vehicle file copied next to a scene: its relative polar path
 * no longer leads anywhere. The error names the vehicle file, the line of
 * glider.foil_polar_file in it, and where the scene named the vehicle file. */
static void test_copied_vehicle_polar(void **state)
{
    (void)state;
    FILE *f = fopen("assets/vehicles/paper_2025.yaml", "rb");
    assert_non_null(f);
    static char text[65536];
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    /* The line of the key, counted here from the text itself. */
    const char *at = strstr(text, "foil_polar_file:");
    assert_non_null(at);
    int line = 1;
    for (const char *p = text; p < at; p++) line += *p == '\n';
    const char *value = at + strlen("foil_polar_file:");
    while (*value == ' ') value++;
    char given[512];
    snprintf(given, sizeof given, "%.*s", (int)strcspn(value, " \r\n#"), value);

    char vpath[1024];
    snprintf(vpath, sizeof vpath, "%s", scene_test_write_file("copied_vehicle.yaml", text));
    gs_error err;
    const char *got = load_fails("uses_copied_vehicle", OK_SIM "vehicle:\n  file: copied_vehicle.yaml\n", NULL, &err);
    char want[2400];
    snprintf(want, sizeof want, "%s:%d: glider.foil_polar_file: cannot open polar file '%s' (resolved to ", vpath, line,
             given);
    if (strncmp(got, want, strlen(want))) fail_msg("got  %s\nwant %s...", got, want);
    /* "../" from scene_tests is the build folder; the missing polars/ folder
     * there is spelled out without "..". */
    char build_real[1024];
    snprintf(build_real, sizeof build_real, "%s", scene_test_dir_real());
    *strrchr(build_real, '/') = '\0';
    const char *slash = strrchr(given, '/');
    snprintf(want, sizeof want, "(resolved to %s/polars%s)", build_real, slash);
    if (strncmp(given, "../polars/", 10)) fail_msg("the shipped vehicle names its polar as %s", given);
    if (!strstr(got, want)) fail_msg("got  %s\nlacks %s", got, want);
    snprintf(want, sizeof want,
             "No such file or directory ('copied_vehicle.yaml' named by vehicle.file at "
             "%s/scene_tests/uses_copied_vehicle.yaml:4)",
             GS_TEST_BINARY_DIR);
    if (!strstr(got, want)) fail_msg("got  %s\nlacks %s", got, want);
}

/* An error inside a named file points into that file (its line) and says
 * where it was named; for a polar in a vehicle file, both links. */
static void test_named_file_inside_errors(void **state)
{
    (void)state;
    gs_error err;
    char want[2400];
    const char *scene_dir = GS_TEST_BINARY_DIR "/scene_tests";

    scene_test_write_file("bad.3", "1.0 0 3 0.5 0 0.5 0\n2.0 0 3 abc\n");
    const char *got = load_fails("named_rao_bad", OK_SIM "sea:\n  rao_file: bad.3\n", NULL, &err);
    snprintf(want, sizeof want,
             "%s/bad.3:2: sea.rao_file: expected 7 numbers: PER BETA I Mod Pha Re Im "
             "('bad.3' named by sea.rao_file at %s/named_rao_bad.yaml:4)",
             scene_dir, scene_dir);
    assert_string_equal(got, want);

    scene_test_write("bad_vehicle", "float:\n  mass_kg: 60\n  beam_m: wide\n");
    got = load_fails("uses_bad_vehicle", OK_SIM "vehicle: {file: bad_vehicle.yaml}\n", NULL, &err);
    snprintf(want, sizeof want,
             "%s/bad_vehicle.yaml:3: float.beam_m: expected a number, got the string 'wide' "
             "('bad_vehicle.yaml' named by vehicle.file at %s/uses_bad_vehicle.yaml:3)",
             scene_dir, scene_dir);
    assert_string_equal(got, want);

    scene_test_write_file("bad_polar.csv", "alpha,cl,cd\n0,0,0.01\n");
    scene_test_write("polar_vehicle", "glider:\n  foil_count: 6\n  foil_polar_file: bad_polar.csv\n");
    got = load_fails("uses_polar_vehicle", OK_SIM "vehicle:\n  file: polar_vehicle.yaml\n", NULL, &err);
    snprintf(want, sizeof want,
             "%s/bad_polar.csv:1: header must be 'alpha_deg,cl,cd' "
             "('bad_polar.csv' named by glider.foil_polar_file at %s/polar_vehicle.yaml:3; "
             "'polar_vehicle.yaml' named by vehicle.file at %s/uses_polar_vehicle.yaml:4)",
             scene_dir, scene_dir, scene_dir);
    assert_string_equal(got, want);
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
        cmocka_unit_test(test_named_file_missing),
        cmocka_unit_test(test_copied_vehicle_polar),
        cmocka_unit_test(test_named_file_inside_errors),
        cmocka_unit_test(test_error_format),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
