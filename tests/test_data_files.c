/* test_data_files: data files named by a scene cannot hang or crash a run
 * (issue 12, classes 1 and 2). /dev/zero and a FIFO as sea.rao_file or the
 * foil polar are refused at once, at the scene line and key that named
 * them; a NUL byte is an error at its line; an oversized file is refused
 * by its size; the readers refuse devices when called directly. A WAMIT
 * file with absurd (1e200) yaw coefficients makes the run diverge: it must
 * stop with "diverged" naming the time and the quantity, not index a table
 * with a non-finite heading. The deterministic sin/exp take NaN and huge
 * arguments without undefined casts. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cmocka.h>

#include "../scene/scene.h"
#include "../sim/constants.h"
#include "../sim/detmath.h"
#include "../sim/polar.h"
#include "../sim/rao.h"
#include "../sim/rao_data.h"
#include "../sim/sim.h"
#include "scene_test_util.h"

#define OK_SIM "sim:\n  duration_s: 10\n"

static const char *fifo_path(void)
{
    static char path[1200];
    snprintf(path, sizeof path, "%s/test_data_files.fifo", scene_test_dir_real());
    unlink(path);
    assert_int_equal(mkfifo(path, 0666), 0);
    return path;
}

static void expect_load_error(const char *name, const char *text, int line, const char *key, const char *needle)
{
    gs_scene sc;
    gs_error err;
    memset(&err, 0, sizeof err);
    if (scene_test_load(&sc, name, text, NULL, 0, &err) == 0) {
        gs_scene_free(&sc);
        fail_msg("%s: loaded, expected an error", name);
    }
    char buf[1600];
    gs_error_format(&err, buf, sizeof buf);
    if (err.kind != GS_ERR_INPUT || err.line != line || strcmp(err.key, key) || !strstr(buf, needle))
        fail_msg("%s: got '%s' (line %d, key %s)", name, buf, err.line, err.key);
}

static void test_devices_named_in_scene(void **state)
{
    (void)state;
    alarm(20); /* a hang is a failure, not a stuck CI */
    expect_load_error("rao_dev_zero", OK_SIM "sea:\n  hs_m: 0\n  rao_file: /dev/zero\n", 5, "sea.rao_file",
                      "character device, not a regular file");
    char text[1600];
    const char *fifo = fifo_path();
    snprintf(text, sizeof text, OK_SIM "sea:\n  hs_m: 0\n  rao_file: %s\n", fifo);
    expect_load_error("rao_fifo", text, 5, "sea.rao_file", "FIFO");
    snprintf(text, sizeof text, OK_SIM "vehicle:\n  glider:\n    foil_polar_file: %s\n", fifo);
    expect_load_error("polar_fifo", text, 5, "vehicle.glider.foil_polar_file", "FIFO");
    expect_load_error("polar_dev_zero", OK_SIM "vehicle:\n  glider:\n    foil_polar_file: /dev/zero\n", 5,
                      "vehicle.glider.foil_polar_file", "character device");
    unlink(fifo);
    alarm(0);
}

/* The readers defend themselves too (a path checked, then swapped). */
static void test_readers_refuse_devices(void **state)
{
    (void)state;
    alarm(20);
    gs_rao_data d;
    gs_error err;
    assert_int_equal(gs_rao_data_load_wamit(&d, "/dev/zero", 1.0, &err), -1);
    assert_non_null(strstr(err.message, "character device"));
    const char *fifo = fifo_path();
    gs_polar p;
    assert_int_equal(gs_polar_load_csv(&p, fifo, &err), -1);
    assert_non_null(strstr(err.message, "FIFO"));
    assert_int_equal(gs_rao_data_load_wamit(&d, fifo, 1.0, &err), -1);
    unlink(fifo);
    alarm(0);
}

static const char *write_bytes(const char *name, const char *bytes, size_t n)
{
    static char path[1200];
    snprintf(path, sizeof path, "%s/%s", scene_test_dir_real(), name);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(bytes, 1, n, f), n);
    fclose(f);
    return path;
}

static void test_nul_byte_is_an_error_at_its_line(void **state)
{
    (void)state;
    static const char wamit[] = "6.0 0 3 1 0 1 0\n6.0 0 4 1 0 1 0\n6.0 0 5 1\0 0 1 0\n";
    gs_rao_data d;
    gs_error err;
    const char *path = write_bytes("nul.3", wamit, sizeof wamit - 1);
    assert_int_equal(gs_rao_data_load_wamit(&d, path, 1.0, &err), -1);
    assert_int_equal(err.line, 3);
    assert_string_equal(err.key, "sea.rao_file");
    assert_non_null(strstr(err.message, "NUL"));
    static const char polar[] = "alpha_deg,cl,cd\n\0\n0,0,0.01\n";
    gs_polar p;
    path = write_bytes("nul.csv", polar, sizeof polar - 1);
    assert_int_equal(gs_polar_load_csv(&p, path, &err), -1);
    assert_int_equal(err.line, 2);
    assert_non_null(strstr(err.message, "NUL"));
}

static void test_oversized_file_refused_by_size(void **state)
{
    (void)state;
    char path[1200];
    snprintf(path, sizeof path, "%s/huge.3", scene_test_dir_real());
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(ftruncate(fileno(f), 65L * 1024 * 1024), 0); /* sparse: no disk used */
    fclose(f);
    gs_rao_data d;
    gs_error err;
    assert_int_equal(gs_rao_data_load_wamit(&d, path, 1.0, &err), -1);
    assert_non_null(strstr(err.message, "over the limit"));
    unlink(path);
}

/* A WAMIT file for the surface float with yaw moments of 1e200 N m per
 * metre of wave: the first step's heading is no longer finite. */
static void test_absurd_wamit_diverges_cleanly(void **state)
{
    (void)state;
    char path[1200];
    snprintf(path, sizeof path, "%s/absurd_yaw.3", scene_test_dir_real());
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    for (int ip = 0; ip < 40; ip++)
        for (int ih = 0; ih < 360; ih += 30)
            for (int mode = 1; mode <= 6; mode++) {
                double re = mode == 6 ? 1e200 : mode == 3 ? 1.0 : 0.0;
                fprintf(f, "%g %d %d %g 0 %g 0\n", 1.0 + 0.5 * ip, ih, mode, re, re);
            }
    fclose(f);
    char text[1600];
    snprintf(text, sizeof text, OK_SIM "sea:\n  hs_m: 1.25\n  peak_frequency_rad_s: 0.84\n  rao_file: %s\n", path);
    gs_scene sc;
    gs_error err;
    memset(&err, 0, sizeof err);
    if (scene_test_load(&sc, "absurd_yaw", text, NULL, 0, &err)) fail_msg("%s", err.message);
    gs_sim *sim = gs_sim_make(&sc.sim, &err);
    assert_non_null(sim);
    gs_record rec;
    gs_record_init(&rec);
    assert_int_equal(gs_sim_run(sim, &rec, NULL, NULL, &err), -1);
    assert_int_equal(err.kind, GS_ERR_DIVERGED);
    assert_non_null(strstr(err.message, "diverged at t = "));
    assert_true(err.key[0] != '\0'); /* the quantity */
    gs_record_free(&rec);
    gs_sim_free(sim);
    gs_scene_free(&sc);
    unlink(path);
}

/* The heading row and weight for any relative heading: always a row of the
 * table and a weight in [0, 1). A tiny negative heading (-1e-17 rad) used
 * to wrap to u == n_head exactly and give weight n_head to row 1, a
 * one-step force spike; NaN and 1e300 used to cast out of int range. */
static void test_rao_heading_index_guarded(void **state)
{
    (void)state;
    gs_rao_table t;
    memset(&t, 0, sizeof t);
    t.n_head = 72;
    t.d_head_rad = 2.0 * GS_PI / 72;
    const double betas[] = {-1e-17, -0.0, 0.0, 1e-17, -1e-300, 2.0 * GS_PI, -2.0 * GS_PI, 1e300, -1e300, NAN, INFINITY};
    for (size_t i = 0; i < sizeof betas / sizeof betas[0]; i++) {
        int h0 = -1, h1 = -1;
        double w1 = -1;
        gs_rao_head_weights(&t, betas[i], &h0, &h1, &w1);
        if (h0 < 0 || h0 >= 72 || h1 < 0 || h1 >= 72 || !(w1 >= 0.0 && w1 < 1.0))
            fail_msg("beta %g: rows %d, %d, weight %g", betas[i], h0, h1, w1);
    }
    /* and in range it interpolates: 2.5 rows along */
    int h0, h1;
    double w1;
    gs_rao_head_weights(&t, 2.5 * t.d_head_rad, &h0, &h1, &w1);
    assert_int_equal(h0, 2);
    assert_int_equal(h1, 3);
    assert_true(fabs(w1 - 0.5) < 1e-12);
}

static void test_detmath_takes_any_argument(void **state)
{
    (void)state;
    assert_true(isnan(gs_sin(NAN)));
    assert_true(isnan(gs_cos(INFINITY)));
    assert_true(isnan(gs_exp(NAN)));
    /* beyond int range the reduction is meaningless but must stay defined */
    double s, c;
    gs_sincos(1e15, &s, &c);
    assert_true(fabs(s) <= 1.0 && fabs(c) <= 1.0);
    /* and within it, the quadrant logic is unchanged: sin(k pi/2 + 0.1) */
    for (int k = -8; k <= 8; k++) {
        double want[4] = {sin(0.1), cos(0.1), -sin(0.1), -cos(0.1)};
        assert_true(fabs(gs_sin(k * (GS_PI / 2) + 0.1) - want[((k % 4) + 4) % 4]) < 1e-14);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_devices_named_in_scene),           cmocka_unit_test(test_readers_refuse_devices),
        cmocka_unit_test(test_nul_byte_is_an_error_at_its_line), cmocka_unit_test(test_oversized_file_refused_by_size),
        cmocka_unit_test(test_absurd_wamit_diverges_cleanly),    cmocka_unit_test(test_rao_heading_index_guarded),
        cmocka_unit_test(test_detmath_takes_any_argument),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
