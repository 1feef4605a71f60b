/* test_rao_length_scale: sea.rao_length_scale_m applies WAMIT's ULEN
 * convention to a .3 file read through the scene: a heave force of
 * nondimensional 1 is rho g a ULEN^2, a yaw moment of 1 is rho g a ULEN^3
 * (WAMIT User Manual, "definitions of nondimensional quantities"). With
 * ULEN = 2 the table holds 4 and 8 times the ULEN = 1 values. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "../scene/scene.h"
#include "../sim/constants.h"
#include "../sim/rao.h"
#include "scene_test_util.h"

/* Heave Re 1 and yaw Re 1 at every period and heading, the rest 0. */
static void write_wamit(void)
{
    char text[16384];
    size_t n = 0;
    for (int ip = 0; ip < 3; ip++)
        for (int ih = 0; ih < 360; ih += 90)
            for (int mode = 1; mode <= 6; mode++) {
                double re = (mode == 3 || mode == 6) ? 1.0 : 0.0;
                n += (size_t)snprintf(text + n, sizeof text - n, "%g %d %d %g 0 %g 0\n", 4.0 + 3.0 * ip, ih, mode, re,
                                      re);
            }
    scene_test_write_file("ulen.3", text);
}

static void load_table(const char *scale, gs_scene *sc, gs_rao_table *t, gs_wave_field *wf)
{
    char text[512];
    snprintf(text, sizeof text,
             "sim: {duration_s: 10}\nsea:\n  hs_m: 1\n  peak_frequency_rad_s: 1\n  components: 8\n"
             "  rao_file: ulen.3\n%s",
             scale);
    gs_error err;
    assert_int_equal(scene_test_load(sc, "ulen", text, NULL, 0, &err), 0);
    assert_int_equal(gs_wave_field_make(wf, &sc->sim.sea, sc->sim.seed, &err), 0);
    assert_int_equal(gs_rao_table_make_wamit(t, wf, &sc->rao, &err), 0);
}

static void test_ulen_scales_forces_and_moments(void **state)
{
    (void)state;
    write_wamit();
    gs_scene s1, s2;
    gs_rao_table t1, t2;
    gs_wave_field w1, w2;
    load_table("", &s1, &t1, &w1);
    assert_true(s1.rao_length_scale_m == 1.0); /* the default, as summary.json shows it */
    load_table("  rao_length_scale_m: 2\n", &s2, &t2, &w2);
    assert_true(s2.rao_length_scale_m == 2.0);
    for (int i = 0; i < w1.n; i++) {
        size_t heave = (size_t)GS_MODE_HEAVE * (size_t)t1.n_comp + (size_t)i;
        size_t yaw = (size_t)GS_MODE_YAW * (size_t)t1.n_comp + (size_t)i;
        double rga = GS_RHO_KG_M3 * GS_G_M_S2 * w1.amp_m[i];
        assert_true(fabs(fabs(t1.re[heave]) - rga) < 1e-9 * rga);          /* ULEN 1: rho g a */
        assert_true(fabs(t2.re[heave] - 4.0 * t1.re[heave]) < 1e-9 * rga); /* ULEN^2 */
        assert_true(fabs(t2.re[yaw] - 8.0 * t1.re[yaw]) < 1e-9 * rga);     /* ULEN^3 */
        assert_true(fabs(t1.re[yaw]) > 0.5 * rga);
    }
    gs_rao_table_free(&t1);
    gs_rao_table_free(&t2);
    gs_wave_field_free(&w1);
    gs_wave_field_free(&w2);
    gs_scene_free(&s1);
    gs_scene_free(&s2);
}

static void test_ulen_range(void **state)
{
    (void)state;
    gs_scene sc;
    gs_error err;
    assert_int_equal(
        scene_test_load(&sc, "ulen_bad", "sim: {duration_s: 10}\nsea:\n  rao_length_scale_m: 0\n", NULL, 0, &err), -1);
    assert_string_equal(err.key, "sea.rao_length_scale_m");
    assert_int_equal(err.line, 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ulen_scales_forces_and_moments),
        cmocka_unit_test(test_ulen_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
