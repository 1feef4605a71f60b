/* test_scene_json: the resolved scene as JSON is valid JSON (checked by
 * Python's parser, not ours), keeps the YAML's key names and file units
 * (degrees come back as the degrees written), shows defaults filled in, and
 * writes NaN/inf as null and strings escaped; the control block holds only
 * what the chosen mode uses. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../scene/json_write.h"
#include "../scene/scene.h"
#include "../sim/control.h"
#include "scene_test_util.h"

/* Runs a Python check on a JSON file; the script sees the parsed object as d. */
static int python_check(const char *json_path, const char *asserts)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "python3 -c 'import json,sys,math\nd=json.load(open(sys.argv[1]))\n%s' '%s'", asserts,
             json_path);
    return system(cmd);
}

static void test_scene_json_roundtrip(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    const char *text = "sim: {duration_s: 20, seed: 7, initial_heading_deg: 30}\n"
                       "sea: {hs_m: 1.25, peak_frequency_rad_s: 0.84, direction_deg: 90, second_order: mean}\n"
                       "current: {speed_m_s: 0.1, direction_deg: 45}\n"
                       "control: {schedule: [[0, 20], [100, -50]]}\n"
                       "render: {camera: top, width: 640}\n";
    int rc = scene_test_load(&sc, "json \"quoted\"", text, NULL, 0, &err);
    if (rc) fail_msg("%s:%d: %s: %s", err.file, err.line, err.key, err.message);
    char path[1024];
    snprintf(path, sizeof path, "%s/scene_tests/scene.json", GS_TEST_BINARY_DIR);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    gs_scene_write_json(&sc, f, 0);
    fputc('\n', f);
    fclose(f);
    gs_scene_free(&sc);
    assert_int_equal(python_check(path, "assert d[\"name\"] == \"json \\\"quoted\\\"\", d[\"name\"]\n"
                                        "assert d[\"sim\"][\"seed\"] == 7\n"
                                        "assert d[\"sim\"][\"dt_s\"] == 0.01\n"
                                        "assert d[\"sim\"][\"initial_heading_deg\"] == 30\n"
                                        "assert d[\"sea\"][\"direction_deg\"] == 90\n"
                                        "assert d[\"sea\"][\"second_order\"] == \"mean\"\n"
                                        "assert d[\"sea\"][\"first_order\"] is True\n"
                                        "assert d[\"current\"][\"direction_deg\"] == 45\n"
                                        "assert d[\"control\"][\"mode\"] == \"schedule\"\n"
                                        "assert d[\"control\"][\"schedule\"] == [[0, 20], [100, -50]]\n"
                                        "assert d[\"render\"][\"camera\"] == \"top\"\n"
                                        "assert d[\"render\"][\"width\"] == 640\n"
                                        "assert d[\"render\"][\"height\"] == 720\n"
                                        "assert d[\"vehicle\"][\"float\"][\"mass_kg\"] == 60\n"
                                        "assert d[\"vehicle\"][\"glider\"][\"rudder_area_m2\"] == 0.035\n"),
                     0);
}

/* Loads text and writes its resolved scene to <name>.json; returns the path. */
static const char *write_scene_json(const char *name, const char *text)
{
    static char path[1024];
    gs_scene sc;
    gs_error err;
    if (scene_test_load(&sc, name, text, NULL, 0, &err))
        fail_msg("%s:%d: %s: %s", err.file, err.line, err.key, err.message);
    snprintf(path, sizeof path, "%s/scene_tests/%s.json", GS_TEST_BINARY_DIR, name);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    gs_scene_write_json(&sc, f, 2);
    fputc('\n', f);
    fclose(f);
    gs_scene_free(&sc);
    return path;
}

/* A schedule run has no PID: its keys are null, not 0 (which would read as
 * settings). A heading run shows the gains the controller used. */
static void test_control_json_by_mode(void **state)
{
    (void)state;
    static const char *const PID_NULL =
        "c = d[\"control\"]\n"
        "for k in (\"heading_target_deg\", \"kp\", \"ki\", \"kd\", \"rudder_max_deg\",\n"
        "          \"rudder_rate_max_deg_s\", \"sample_period_s\"):\n"
        "    assert k in c and c[k] is None, (k, c)\n";
    char check[2048];
    const char *p =
        write_scene_json("ctl_schedule", "sim: {duration_s: 10}\ncontrol: {schedule: [[0, 20], [5, -50]]}\n");
    snprintf(check, sizeof check,
             "%sassert c[\"mode\"] == \"schedule\"\nassert c[\"schedule\"] == [[0, 20], [5, -50]]\n", PID_NULL);
    assert_int_equal(python_check(p, check), 0);

    /* Constant rudder is a one-entry schedule; no control at all, an empty one. */
    p = write_scene_json("ctl_constant", "sim: {duration_s: 10}\ncontrol: {rudder_deg: 7}\n");
    snprintf(check, sizeof check, "%sassert c[\"schedule\"] == [[0, 7]]\n", PID_NULL);
    assert_int_equal(python_check(p, check), 0);
    p = write_scene_json("ctl_none", "sim: {duration_s: 10}\n");
    snprintf(check, sizeof check, "%sassert c[\"schedule\"] == []\n", PID_NULL);
    assert_int_equal(python_check(p, check), 0);

    /* No gains given: the calibrated defaults, as the sim resolves them (its
     * function, not the writer's), and the documented limits 50 deg, 30 deg/s,
     * sample period = dt. */
    gs_control_desc want;
    memset(&want, 0, sizeof want);
    want.mode = GS_CONTROL_HEADING_PID;
    want = gs_control_desc_resolve(&want, 0.01);
    assert_true(want.kp > 0 && want.ki > 0 && want.kd > 0);
    p = write_scene_json("ctl_heading", "sim: {duration_s: 10}\ncontrol: {heading_target_deg: 20}\n");
    snprintf(check, sizeof check,
             "c = d[\"control\"]\nassert c[\"mode\"] == \"heading_pid\" and c[\"schedule\"] is None\n"
             "assert c[\"heading_target_deg\"] == 20\n"
             "assert (c[\"kp\"], c[\"ki\"], c[\"kd\"]) == (%.17g, %.17g, %.17g), c\n"
             "assert c[\"rudder_max_deg\"] == 50 and c[\"rudder_rate_max_deg_s\"] == 30\n"
             "assert c[\"sample_period_s\"] == 0.01\n",
             want.kp, want.ki, want.kd);
    assert_int_equal(python_check(p, check), 0);

    /* Giving one gain uses 0 for the others (docs/scenes.md). */
    p = write_scene_json("ctl_heading_kp", "sim: {duration_s: 10}\ncontrol: {heading_target_deg: -30, kp: 2.5}\n");
    assert_int_equal(python_check(p, "c = d[\"control\"]\nassert c[\"heading_target_deg\"] == -30\n"
                                     "assert (c[\"kp\"], c[\"ki\"], c[\"kd\"]) == (2.5, 0, 0), c\n"),
                     0);
}

static void test_writer_nonfinite_and_escapes(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/scene_tests/writer.json", GS_TEST_BINARY_DIR);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    gs_json j;
    gs_json_init(&j, f, 0);
    gs_json_object_begin(&j);
    gs_json_key(&j, "nan");
    gs_json_number(&j, NAN);
    gs_json_key(&j, "inf");
    gs_json_number(&j, -INFINITY);
    gs_json_key(&j, "text");
    gs_json_string(&j, "tab\there \"q\" back\\slash\nnew\x01");
    /* a Latin-1 file name (0xe9), a lone continuation byte and a surrogate
     * encoded in UTF-8 are not UTF-8: U+FFFD each; real UTF-8 passes */
    gs_json_key(&j, "latin1");
    gs_json_string(&j, "sc\xe9ne \x80 \xed\xa0\x80 caf\xc3\xa9");
    gs_json_key(&j, "empty_list");
    gs_json_array_begin(&j);
    gs_json_array_end(&j);
    gs_json_key(&j, "list");
    gs_json_array_begin(&j);
    gs_json_number(&j, 0.1);
    gs_json_uint64(&j, UINT64_MAX);
    gs_json_bool(&j, 0);
    gs_json_null(&j);
    gs_json_array_end(&j);
    gs_json_object_end(&j);
    fclose(f);
    assert_int_equal(python_check(path, "assert d[\"nan\"] is None and d[\"inf\"] is None\n"
                                        "assert d[\"text\"] == \"tab\\there \\\"q\\\" back\\\\slash\\nnew\\x01\"\n"
                                        "assert d[\"latin1\"] == \"sc\\ufffdne \\ufffd \\ufffd\\ufffd\\ufffd "
                                        "caf\\u00e9\"\n"
                                        "assert d[\"empty_list\"] == []\n"
                                        "assert d[\"list\"] == [0.1, 2**64 - 1, False, None]\n"),
                     0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_json_roundtrip),
        cmocka_unit_test(test_control_json_by_mode),
        cmocka_unit_test(test_writer_nonfinite_and_escapes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
