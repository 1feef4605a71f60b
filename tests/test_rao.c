/* test_rao: the built-in Froude-Krylov box against its long-wave limits and
 * the tabulated values of physics notes (b), and the WAMIT reader's axis
 * conventions (z up, y to port, heading counter-clockwise) against physical
 * facts: a crest lifts the float; a wave travelling to port pushes it to port. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "constants.h"
#include "rao.h"

static void test_long_wave_limits(void **state)
{
    (void)state;
    gs_vehicle v = gs_vehicle_paper();
    double re[GS_MODES], im[GS_MODES], w = 0.02, k = w * w / GS_G_M_S2;
    double T = gs_vehicle_sf_static_draft_m(&v), L = 2.1, B = 0.6;
    double rho_vol_box = GS_RHO_KG_M3 * v.sf.waterplane_area_m2 * T;
    gs_rao_box(w, 0.0, &v, 0, re, im);
    assert_true(fabs(-re[GS_MODE_HEAVE] / (GS_RHO_KG_M3 * GS_G_M_S2 * v.sf.waterplane_area_m2) - 1.0) < 1e-3);
    /* surge -> rho V w^2 with V = L B T for the box walls */
    double vol = L * B * T;
    assert_true(fabs(im[GS_MODE_SURGE] / (GS_RHO_KG_M3 * vol * w * w) - 1.0) < 1e-3);
    gs_rao_box(w, 0.0, &v, 1, re, im);
    (void)rho_vol_box;
    double fac = 1.0 + v.sf.body.added_mass_surge_kg / (GS_RHO_KG_M3 * v.sf.waterplane_area_m2 * T);
    assert_true(fabs(im[GS_MODE_SURGE] / (GS_RHO_KG_M3 * vol * w * w * fac) - 1.0) < 1e-3);
    gs_rao_box(w, GS_PI / 4, &v, 0, re, im);
    double n_lim = GS_RHO_KG_M3 * vol * w * w * k * (L * L - B * B) / 24.0;
    assert_true(fabs(re[GS_MODE_YAW] / n_lim - 1.0) < 1e-3);
    gs_rao_box(w, GS_PI / 2, &v, 0, re, im);
    assert_true(fabs(im[GS_MODE_SWAY] / (GS_RHO_KG_M3 * vol * w * w) - 1.0) < 1e-3);
    assert_true(fabs(im[GS_MODE_SURGE]) < 1e-9);
}

static void test_notes_table_values(void **state)
{
    (void)state;
    /* physics notes (b) tabulate a 2.1 x 0.6 x 0.16 m box: make the static
     * draft 0.16 m by loading the float, and compare at omega = 1 rad/s */
    gs_vehicle v = gs_vehicle_paper();
    v.sg.wet_weight_n = 0.16 * GS_RHO_KG_M3 * GS_G_M_S2 * v.sf.waterplane_area_m2 - v.sf.body.mass_kg * GS_G_M_S2;
    assert_true(fabs(gs_vehicle_sf_static_draft_m(&v) - 0.16) < 1e-12);
    double re[GS_MODES], im[GS_MODES];
    gs_rao_box(1.0, 0.0, &v, 0, re, im);
    assert_true(fabs(im[GS_MODE_SURGE] - 204.6) < 0.5);
    double lb_scale = v.sf.waterplane_area_m2 / (2.1 * 0.6);
    assert_true(fabs(-re[GS_MODE_HEAVE] - 12441 * lb_scale) < 15);
    gs_rao_box(1.0, GS_PI / 2, &v, 0, re, im);
    assert_true(fabs(im[GS_MODE_SWAY] - 204.9) < 0.5);
    gs_rao_box(1.0, GS_PI / 4, &v, 0, re, im);
    assert_true(fabs(re[GS_MODE_YAW] - 3.52) < 0.02);
    gs_rao_box(3.0, 0.0, &v, 0, re, im);
    assert_true(fabs(im[GS_MODE_SURGE] - 1474) < 3);
}

static void test_wamit_conventions(void **state)
{
    (void)state;
    const char *path = "test_rao_tmp.3";
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    /* nondimensional (ULEN 1): heave Re = 1.0 (a crest lifts), sway at heading
     * 90 deg (travelling to port in WAMIT axes): leads by 90 deg toward +y (port) */
    for (int ip = 0; ip < 3; ip++) {
        double per = 4.0 + 2.0 * ip;
        for (int ih = 0; ih <= 180; ih += 90)
            for (int mode = 1; mode <= 6; mode++) {
                double re = 0.0, im = 0.0;
                if (mode == 3) re = 1.0;
                if (mode == 2) im = sin(ih * GS_DEG);
                fprintf(f, "%g %d %d %g %g %g %g\n", per, ih, mode, hypot(re, im), atan2(im, re) / GS_DEG, re, im);
            }
    }
    fclose(f);
    gs_rao_data d;
    gs_error err;
    assert_int_equal(gs_rao_data_load_wamit(&d, path, 1.0, &err), 0);
    gs_sea_desc sd = {.hs_m = 1.0, .peak_frequency_rad_s = 1.0, .components = 8};
    gs_wave_field wf;
    assert_int_equal(gs_wave_field_make(&wf, &sd, 1, &err), 0);
    gs_rao_table t;
    assert_int_equal(gs_rao_table_make_wamit(&t, &wf, &d, &err), 0);
    int h_port = t.n_head * 3 / 4; /* glidesim heading 270 deg = travelling to port */
    int h_stbd = t.n_head / 4;
    for (int i = 0; i < wf.n; i++) {
        size_t base_p = ((size_t)h_port * GS_MODES) * (size_t)t.n_comp + (size_t)i;
        size_t base_s = ((size_t)h_stbd * GS_MODES) * (size_t)t.n_comp + (size_t)i;
        double rg = GS_RHO_KG_M3 * GS_G_M_S2 * wf.amp_m[i];                             /* the table holds a_i H */
        assert_true(fabs(t.re[base_p + (size_t)GS_MODE_HEAVE * t.n_comp] + rg) < 1e-6); /* z down: -rho g */
        assert_true(fabs(t.im[base_p + (size_t)GS_MODE_SWAY * t.n_comp] + rg) < 1e-6);  /* toward port: -y */
        assert_true(fabs(t.im[base_s + (size_t)GS_MODE_SWAY * t.n_comp] - rg) < 1e-6);  /* mirrored: +y */
    }
    gs_rao_table_free(&t);
    gs_wave_field_free(&wf);
    gs_rao_data_free(&d);
    remove(path);
}

static void test_wamit_bad_file(void **state)
{
    (void)state;
    const char *path = "test_rao_bad.3";
    FILE *f = fopen(path, "w");
    fprintf(f, "6.0 0 3 1 0 1 0\n6.0 0 x 1 0 1 0\n");
    fclose(f);
    gs_rao_data d;
    gs_error err;
    assert_int_equal(gs_rao_data_load_wamit(&d, path, 1.0, &err), -1);
    assert_int_equal(err.line, 2);
    assert_string_equal(err.key, "sea.rao_file");
    remove(path);
    assert_int_equal(gs_rao_data_load_wamit(&d, "no/such/file.3", 1.0, &err), -1);
}

/* A 2,000-character line is an error at its own line, and does not shift
 * the numbering (it used to be read as two lines). */
static void test_wamit_long_line(void **state)
{
    (void)state;
    const char *path = "test_rao_long.3";
    FILE *f = fopen(path, "w");
    fprintf(f, "6.0 0 3 1 0 1 0\n6.0 0 3 1 0 1 0");
    for (int i = 0; i < 2000; i++) fputc(' ', f);
    fprintf(f, "\n");
    fclose(f);
    gs_rao_data d;
    gs_error err;
    assert_int_equal(gs_rao_data_load_wamit(&d, path, 1.0, &err), -1);
    assert_int_equal(err.line, 2);
    assert_non_null(strstr(err.message, "longer than 1023"));
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_wave_limits),  cmocka_unit_test(test_notes_table_values),
        cmocka_unit_test(test_wamit_conventions), cmocka_unit_test(test_wamit_long_line),
        cmocka_unit_test(test_wamit_bad_file),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
