/* test_scene_load: a valid scene becomes the gs_sim_desc it describes:
 * defaults, degrees to radians at the edge, the three control modes, and
 * --set overrides of numbers, lists and nested keys. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "../scene/scene.h"
#include "../sim/constants.h"
#include "scene_test_util.h"

#define PI 3.14159265358979323846

static void near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) fail_msg("%s: %.17g, expected %.17g", what, got, want);
}
#define assert_double_equal(a, b, tol) near((a), (b), (tol), #a)

static const char MINIMAL[] = "sim:\n  duration_s: 10\n";

static void test_defaults(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    assert_int_equal(scene_test_load(&sc, "defaults", MINIMAL, NULL, 0, &err), 0);
    assert_string_equal(sc.name, "defaults");
    assert_true(sc.sim.duration_s == 10.0);
    assert_true(sc.sim.dt_s == 0.01); /* the sim's default */
    assert_true(sc.sim.output_period_s == 0.1);
    assert_true(sc.sim.seed == 1);       /* the scene's default seed */
    assert_true(sc.sim.sea.hs_m == 0.0); /* calm */
    assert_int_equal(sc.sim.control.mode, GS_CONTROL_SCHEDULE);
    assert_int_equal(sc.sim.control.schedule_len, 0);
    /* The paper vehicle (Table 2 numbers, independent of the YAML path). */
    assert_true(sc.sim.vehicle.sf.body.mass_kg == 60.0);
    assert_true(sc.sim.vehicle.sg.body.mass_kg == 41.0);
    assert_true(sc.sim.vehicle.umbilical.length_m == 7.0);
    assert_true(sc.sim.vehicle.sg.foil_polar.n > 10);
    assert_int_equal(sc.render.width, 0); /* zero = renderer default */
    gs_render_settings r = gs_render_settings_resolve(&sc.render);
    assert_int_equal(r.width, 1280);
    assert_int_equal(r.height, 720);
    assert_string_equal(r.camera, "follow");
    gs_scene_free(&sc);
}

static void test_degrees_to_radians(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    const char *text = "sim: {duration_s: 5, initial_heading_deg: 30}\n"
                       "sea: {hs_m: 1.25, peak_frequency_rad_s: 0.84, direction_deg: 90}\n"
                       "current: {speed_m_s: 0.1, direction_deg: -45}\n"
                       "control: {heading_target_deg: 20, rudder_max_deg: 40, rudder_rate_max_deg_s: 10}\n"
                       "vehicle: {glider: {foil_stop_deg: 18}}\n";
    assert_int_equal(scene_test_load(&sc, "degrees", text, NULL, 0, &err), 0);
    assert_double_equal(sc.sim.initial_heading_rad, PI / 6, 1e-15);
    assert_double_equal(sc.sim.sea.direction_rad, PI / 2, 1e-15);
    assert_double_equal(sc.sim.current.direction_rad, -PI / 4, 1e-15);
    assert_int_equal(sc.sim.control.mode, GS_CONTROL_HEADING_PID);
    assert_double_equal(sc.sim.control.heading_target_rad, PI / 9, 1e-15);
    assert_double_equal(sc.sim.control.rudder_max_rad, 2 * PI / 9, 1e-15);
    assert_double_equal(sc.sim.control.rudder_rate_max_rad_s, PI / 18, 1e-15);
    assert_double_equal(sc.sim.vehicle.sg.foil_stop_rad, PI / 10, 1e-15);
    /* Non-angle fields pass through unscaled. */
    assert_true(sc.sim.sea.hs_m == 1.25);
    assert_true(sc.sim.sea.peak_frequency_rad_s == 0.84);
    assert_true(sc.sim.current.speed_m_s == 0.1);
    gs_scene_free(&sc);
}

static void test_schedule_and_constant_rudder(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    assert_int_equal(scene_test_load(&sc, "schedule",
                                     "sim: {duration_s: 200}\ncontrol:\n  schedule: [[0, 20], [100, -50]]\n", NULL, 0,
                                     &err),
                     0);
    assert_int_equal(sc.sim.control.mode, GS_CONTROL_SCHEDULE);
    assert_int_equal(sc.sim.control.schedule_len, 2);
    assert_true(sc.sim.control.schedule[0].t_s == 0.0);
    assert_double_equal(sc.sim.control.schedule[0].rudder_rad, 20 * PI / 180, 1e-15);
    assert_true(sc.sim.control.schedule[1].t_s == 100.0);
    assert_double_equal(sc.sim.control.schedule[1].rudder_rad, -50 * PI / 180, 1e-15);
    gs_scene_free(&sc);

    /* Block-style lists are the same thing. */
    assert_int_equal(scene_test_load(&sc, "schedule_block",
                                     "sim: {duration_s: 200}\ncontrol:\n  schedule:\n    - [0, 5]\n"
                                     "    - [10.5, -5]\n    - [20, 0]\n",
                                     NULL, 0, &err),
                     0);
    assert_int_equal(sc.sim.control.schedule_len, 3);
    assert_true(sc.sim.control.schedule[1].t_s == 10.5);
    gs_scene_free(&sc);

    /* rudder_deg is a one-entry schedule from t = 0. */
    assert_int_equal(
        scene_test_load(&sc, "rudder", "sim: {duration_s: 1}\ncontrol: {rudder_deg: -7.5}\n", NULL, 0, &err), 0);
    assert_int_equal(sc.sim.control.mode, GS_CONTROL_SCHEDULE);
    assert_int_equal(sc.sim.control.schedule_len, 1);
    assert_true(sc.sim.control.schedule[0].t_s == 0.0);
    assert_double_equal(sc.sim.control.schedule[0].rudder_rad, -7.5 * PI / 180, 1e-15);
    gs_scene_free(&sc);
}

static void test_set_overrides(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    const char *sets[] = {
        "sim.duration_s=20",                 /* number over a file value */
        "control.schedule=[[0,10],[5,-10]]", /* a YAML list */
        "vehicle.glider.foil_stop_deg=20",   /* nested, section absent in the file */
        "sea.hs_m=1.25",                     /* section absent in the file */
        "sea.peak_period_s=7.48",
        "render.camera=top",
        "sim.seed=42",
        "sim.seed=43", /* later wins */
    };
    assert_int_equal(scene_test_load(&sc, "sets", "sim: {duration_s: 100}\n", sets, 8, &err), 0);
    assert_true(sc.sim.duration_s == 20.0);
    assert_int_equal(sc.sim.control.schedule_len, 2);
    assert_true(sc.sim.control.schedule[1].t_s == 5.0);
    assert_double_equal(sc.sim.control.schedule[1].rudder_rad, -10 * PI / 180, 1e-15);
    assert_double_equal(sc.sim.vehicle.sg.foil_stop_rad, 20 * PI / 180, 1e-15);
    assert_true(sc.sim.sea.hs_m == 1.25);
    assert_true(sc.sim.sea.peak_period_s == 7.48);
    assert_string_equal(sc.render.camera, "top");
    assert_true(sc.sim.seed == 43);
    /* An override leaves the other fields of its section alone. */
    assert_true(sc.sim.vehicle.sg.body.mass_kg == 41.0);
    gs_scene_free(&sc);

    /* The tension colour bar: 0 means the documented 1000 N; a value is kept. */
    const char *set_tmax[] = {"render.tension_max_n=5000"};
    assert_int_equal(scene_test_load(&sc, "tmax", MINIMAL, set_tmax, 1, &err), 0);
    assert_true(sc.render.tension_max_n == 5000.0);
    gs_scene_free(&sc);
    assert_int_equal(scene_test_load(&sc, "tmax0", MINIMAL, NULL, 0, &err), 0);
    assert_true(gs_render_settings_resolve(&sc.render).tension_max_n == 1000.0);
    gs_scene_free(&sc);

    /* A whole section as a YAML map. */
    const char *set_map[] = {"current={speed_m_s: 0.2, direction_deg: 90}"};
    assert_int_equal(scene_test_load(&sc, "set_map", MINIMAL, set_map, 1, &err), 0);
    assert_true(sc.sim.current.speed_m_s == 0.2);
    assert_double_equal(sc.sim.current.direction_rad, PI / 2, 1e-15);
    gs_scene_free(&sc);
}

static void test_shipped_scenes(void **state)
{
    (void)state;
    static const char *const names[] = {"turning_A", "turning_B", "turning_C", "turning_D",     "heading_A",
                                        "heading_B", "heading_C", "heading_D", "longitudinal_A"};
    for (int i = 0; i < 9; i++) {
        char path[256];
        snprintf(path, sizeof path, "scenes/paper/%s.yaml", names[i]);
        gs_scene sc;
        gs_error err;
        memset(&err, 0, sizeof err);
        int rc = gs_scene_load(&sc, path, NULL, 0, &err);
        if (rc) fail_msg("%s: %s:%d: %s: %s", path, err.file, err.line, err.key, err.message);
        assert_string_equal(sc.name, names[i]);
        /* Paper Table 5 and section 3: 200 s, RK4 at 0.01 s, seed 1, gamma 3.3. */
        assert_true(sc.sim.duration_s == 200.0);
        assert_true(sc.sim.dt_s == 0.01);
        assert_true(sc.sim.seed == 1);
        assert_true(sc.sim.sea.gamma == 3.3);
        assert_int_equal(sc.sim.sea.components, 128);
        char cond = names[i][strlen(names[i]) - 1];
        assert_true(sc.sim.sea.hs_m == (cond == 'A' ? 0.5 : 1.25));
        assert_true(sc.sim.sea.peak_frequency_rad_s == (cond == 'A' ? 1.0 : 0.84));
        /* Head seas: waves travel toward 180 deg, the vehicle starts at 0 (docs/model.md). */
        assert_double_equal(sc.sim.sea.direction_rad, PI, 1e-15);
        assert_true(sc.sim.initial_heading_rad == 0.0);
        assert_true(sc.sim.current.speed_m_s == (cond == 'C' || cond == 'D' ? 0.1 : 0.0));
        if (cond == 'D')
            assert_double_equal(sc.sim.current.direction_rad, PI / 2, 1e-15);
        else
            assert_true(sc.sim.current.direction_rad == 0.0);
        if (names[i][0] == 'h') {
            assert_int_equal(sc.sim.control.mode, GS_CONTROL_HEADING_PID);
            assert_double_equal(sc.sim.control.heading_target_rad, 20 * PI / 180, 1e-15);
        } else if (names[i][0] == 't') {
            assert_int_equal(sc.sim.control.schedule_len, 2);
            assert_true(sc.sim.control.schedule[1].t_s == 100.0);
        } else {
            assert_int_equal(sc.sim.control.schedule_len, 1);
            assert_true(sc.sim.control.schedule[0].rudder_rad == 0.0);
        }
        gs_scene_free(&sc);
    }
    gs_scene sc;
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_scene_load(&sc, "scenes/demo.yaml", NULL, 0, &err), 0);
    assert_true(sc.sim.duration_s == 60.0);
    assert_int_equal(sc.render.width, 1280);
    assert_int_equal(sc.render.height, 720);
    assert_true(sc.render.fps == 30.0);
    assert_string_equal(sc.render.camera, "follow");
    assert_int_equal(sc.render.video, 1);
    assert_int_equal(sc.render.png_every, 30);
    gs_scene_free(&sc);
}

static void test_paths_relative_to_scene(void **state)
{
    (void)state;
    /* A vehicle file next to the scene, naming a polar next to itself. */
    scene_test_write("rel_vehicle", "glider:\n  mass_kg: 50\n  foil_polar_file: rel_polar.csv\n");
    char polar[1024];
    snprintf(polar, sizeof polar, "%s/scene_tests/rel_polar.csv", GS_TEST_BINARY_DIR);
    FILE *f = fopen(polar, "wb");
    assert_non_null(f);
    fputs("# test polar\nalpha_deg,cl,cd\n0,0,0.01\n90,0,1.2\n180,0,0.01\n", f);
    fclose(f);
    gs_scene sc;
    gs_error err;
    int rc =
        scene_test_load(&sc, "rel_scene", "sim: {duration_s: 1}\nvehicle: {file: rel_vehicle.yaml}\n", NULL, 0, &err);
    if (rc) fail_msg("%s:%d: %s: %s", err.file, err.line, err.key, err.message);
    assert_true(sc.sim.vehicle.sg.body.mass_kg == 50.0);
    assert_true(sc.sim.vehicle.sf.body.mass_kg == 60.0); /* not in the file: paper value */
    assert_int_equal(sc.sim.vehicle.sg.foil_polar.n, 3);
    assert_non_null(strstr(sc.polar_file, "scene_tests/rel_polar.csv"));
    gs_scene_free(&sc);
}

/* The example in docs/scenes.md is a scene that loads, so the docs cannot
 * drift from the loader unnoticed. */
static void test_docs_example(void **state)
{
    (void)state;
    FILE *f = fopen("docs/scenes.md", "rb");
    assert_non_null(f);
    static char doc[65536];
    size_t n = fread(doc, 1, sizeof doc - 1, f);
    fclose(f);
    doc[n] = '\0';
    char *start = strstr(doc, "```yaml\n");
    assert_non_null(start);
    start += 8;
    char *end = strstr(start, "```");
    assert_non_null(end);
    *end = '\0';
    gs_scene sc;
    gs_error err;
    int rc = scene_test_load(&sc, "docs_example", start, NULL, 0, &err);
    if (rc) fail_msg("docs example: line %d: %s: %s", err.line, err.key, err.message);
    assert_true(sc.sim.duration_s == 200.0);
    assert_int_equal(sc.sim.control.schedule_len, 2);
    assert_double_equal(sc.sim.vehicle.sg.foil_stop_rad, 27 * PI / 180, 1e-15);
    gs_scene_free(&sc);
}

static void write_text(const char *name, const char *text)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/scene_tests/%s", GS_TEST_BINARY_DIR, name);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void test_rao_file(void **state)
{
    (void)state;
    scene_test_write("rao_dir_marker", ""); /* makes the folder */
    write_text("tiny.3", "  6.0  180.0  1  0.5  90.0  0.0  0.5\n  6.0  180.0  3  1.2   0.0  1.2  0.0\n");
    gs_scene sc;
    gs_error err;
    int rc = scene_test_load(&sc, "rao_scene", "sim: {duration_s: 1}\nsea: {rao_file: tiny.3}\n", NULL, 0, &err);
    if (rc) fail_msg("%s:%d: %s: %s", err.file, err.line, err.key, err.message);
    assert_non_null(strstr(sc.rao_file, "scene_tests/tiny.3"));
    assert_true(sc.sim.loads.rao == &sc.rao);
    assert_int_equal(sc.rao.n, 2);
    assert_int_equal(sc.rao.mode[1], 3);
    assert_true(sc.rao.re[1] == 1.2);
    gs_scene_free(&sc);
    assert_null(sc.sim.loads.rao);

    /* A bad record is reported in the RAO file, with its line. */
    write_text("tiny_bad.3", "6.0 180.0 1 0.5 90.0 0.0 0.5\n6.0 180.0 3 oops\n");
    assert_int_equal(
        scene_test_load(&sc, "rao_bad", "sim: {duration_s: 1}\nsea: {rao_file: tiny_bad.3}\n", NULL, 0, &err), -1);
    assert_int_equal(err.kind, GS_ERR_INPUT);
    assert_non_null(strstr(err.file, "tiny_bad.3"));
    assert_int_equal(err.line, 2);
}

/* The edges of the render rules are allowed: a whole fps written with a
 * decimal point, a span that ends exactly at the end of the run, a start
 * alone (to the end of the run), an end alone (from 0). */
static void test_render_span_edges(void **state)
{
    (void)state;
    static const struct {
        const char *text;
        double fps, start, end;
    } ok[] = {
        {"sim: {duration_s: 10}\nrender: {fps: 25.0, start_s: 2.5, end_s: 10}\n", 25, 2.5, 10},
        {"sim: {duration_s: 10}\nrender: {start_s: 9.5}\n", 0, 9.5, 0},
        {"sim: {duration_s: 10}\nrender: {end_s: 0.5, fps: 2}\n", 2, 0, 0.5},
    };
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        gs_scene sc;
        gs_error err;
        if (scene_test_load(&sc, "render_span_ok", ok[i].text, NULL, 0, &err))
            fail_msg("case %zu: %s:%d: %s: %s", i, err.file, err.line, err.key, err.message);
        assert_true(sc.render.fps == ok[i].fps);
        assert_true(sc.render.start_s == ok[i].start);
        assert_true(sc.render.end_s == ok[i].end);
        gs_scene_free(&sc);
    }
    /* A --set that lengthens the run makes room for a later end. */
    const char *sets[] = {"sim.duration_s=20"};
    gs_scene sc;
    gs_error err;
    if (scene_test_load(&sc, "render_span_set", "sim: {duration_s: 10}\nrender: {end_s: 15}\n", sets, 1, &err))
        fail_msg("%s:%d: %s: %s", err.file, err.line, err.key, err.message);
    assert_true(sc.render.end_s == 15);
    gs_scene_free(&sc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_degrees_to_radians),
        cmocka_unit_test(test_schedule_and_constant_rudder),
        cmocka_unit_test(test_set_overrides),
        cmocka_unit_test(test_shipped_scenes),
        cmocka_unit_test(test_paths_relative_to_scene),
        cmocka_unit_test(test_rao_file),
        cmocka_unit_test(test_render_span_edges),
        cmocka_unit_test(test_docs_example),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
