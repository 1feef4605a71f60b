/* test_render_sea: the rendered sea is the simulation's sea. The separable
 * grid evaluation must equal gs_wave_field_elevation (the function the
 * float's forcing uses) to 1e-9 m wherever the grid resolves the waves, its
 * slopes must match the batch evaluator, and the result must not depend on
 * the number of threads. No OpenGL here. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../render/sea_mesh.h"
#include "../sim/wave_field.h"

static gs_wave_field make_sea(double spreading)
{
    gs_wave_field wf;
    gs_error err;
    memset(&err, 0, sizeof err);
    /* condition B of the paper: Hs 1.25 m, peak 0.84 rad/s */
    gs_sea_desc sd = {.hs_m = 1.25, .peak_frequency_rad_s = 0.84, .direction_rad = 0.4, .spreading_s = spreading};
    assert_int_equal(gs_wave_field_make(&wf, &sd, 11, &err), 0);
    return wf;
}

static int node_resolved(const gs_sea_mesh *m, const gs_wave_field *wf, int row, int col)
{
    for (int i = 0; i < wf->n; i++)
        if (gs_sea_mesh_fade(wf->kx[i], m->spacing_m[row]) != 1.0 ||
            gs_sea_mesh_fade(wf->ky[i], m->spacing_m[col]) != 1.0)
            return 0;
    return 1;
}

static void check_against_wave_field(double spreading)
{
    gs_wave_field wf = make_sea(spreading);
    gs_sea_mesh m;
    gs_sea_mesh_desc d = {0};
    assert_int_equal(gs_sea_mesh_make(&m, &d), 0);
    double cn = 123.4, ce = -56.7, t = 37.25;
    assert_int_equal(gs_sea_mesh_update(&m, &wf, cn, ce, t), 0);
    int checked = 0;
    double worst = 0.0, worst_slope = 0.0;
    for (int row = 0; row < m.n; row++)
        for (int col = 0; col < m.n; col++) {
            if (!node_resolved(&m, &wf, row, col)) continue;
            double x = gs_sea_mesh_node_north(&m, row), y = gs_sea_mesh_node_east(&m, col);
            double eta = gs_wave_field_elevation(&wf, x, y, t), dx, dy, e2;
            gs_wave_field_surface_batch(&wf, 1, &x, &y, t, &e2, &dx, &dy);
            size_t v = (size_t)row * (size_t)m.n + (size_t)col;
            worst = fmax(worst, fabs(m.eta_m[v] - eta));
            worst_slope = fmax(worst_slope, fmax(fabs(m.deta_dn[v] - dx), fabs(m.deta_de[v] - dy)));
            checked++;
        }
    /* the resolved region is the neighbourhood of the vehicle: some
     * hundreds of nodes within about 10 m */
    assert_true(checked > 100);
    assert_true(worst < 1e-9);
    assert_true(worst_slope < 1e-9);
    /* the centre node is the float's position */
    size_t c = (size_t)(m.n / 2) * (size_t)m.n + (size_t)(m.n / 2);
    assert_true(fabs(m.eta_m[c] - gs_wave_field_elevation(&wf, cn, ce, t)) < 1e-9);
    gs_sea_mesh_free(&m);
    gs_wave_field_free(&wf);
}

static void test_long_crested_matches(void **state)
{
    (void)state;
    check_against_wave_field(0.0);
}

static void test_short_crested_matches(void **state)
{
    (void)state;
    check_against_wave_field(10.0);
}

static void test_threads_bit_identical(void **state)
{
    (void)state;
    gs_wave_field wf = make_sea(4.0);
    gs_sea_mesh a, b;
    gs_sea_mesh_desc da = {.nodes = 61, .threads = 1}, db = {.nodes = 61, .threads = 2};
    assert_int_equal(gs_sea_mesh_make(&a, &da), 0);
    assert_int_equal(gs_sea_mesh_make(&b, &db), 0);
    assert_int_equal(gs_sea_mesh_update(&a, &wf, 5.0, 6.0, 3.0), 0);
    assert_int_equal(gs_sea_mesh_update(&b, &wf, 5.0, 6.0, 3.0), 0);
    size_t nn = (size_t)a.n * (size_t)a.n * sizeof(double);
    assert_memory_equal(a.eta_m, b.eta_m, nn);
    assert_memory_equal(a.deta_dn, b.deta_dn, nn);
    assert_memory_equal(a.deta_de, b.deta_de, nn);
    gs_sea_mesh_free(&a);
    gs_sea_mesh_free(&b);
    gs_wave_field_free(&wf);
}

/* Grid shape: symmetric, strictly increasing, finest spacing at the centre,
 * reaching the requested extent (a geometric series). */
static void test_grid_layout(void **state)
{
    (void)state;
    gs_sea_mesh m;
    gs_sea_mesh_desc d = {.nodes = 101, .spacing_min_m = 0.5, .extent_m = 1000.0};
    assert_int_equal(gs_sea_mesh_make(&m, &d), 0);
    assert_int_equal(m.n, 101);
    assert_true(m.offset_m[50] == 0.0);
    assert_true(fabs(m.offset_m[51] - 0.5) < 1e-12);
    assert_true(fabs(m.offset_m[100] - 1000.0) < 1e-6 * 1000.0);
    for (int i = 0; i < 100; i++) {
        assert_true(m.offset_m[i + 1] > m.offset_m[i]);
        assert_true(m.offset_m[i] == -m.offset_m[100 - i]);
    }
    assert_int_equal(m.index_count, 6 * 100 * 100);
    gs_sea_mesh_free(&m);
}

static void test_fade(void **state)
{
    (void)state;
    assert_true(gs_sea_mesh_fade(0.0, 100.0) == 1.0);
    assert_true(gs_sea_mesh_fade(1.0, 0.5) == 1.0);  /* 12 nodes per wavelength */
    assert_true(gs_sea_mesh_fade(-1.0, 2.0) == 0.0); /* 3 nodes per wavelength */
    double mid = gs_sea_mesh_fade(1.0, 1.1);
    assert_true(mid > 0.0 && mid < 1.0);
}

static void test_calm_sea_is_flat(void **state)
{
    (void)state;
    gs_wave_field wf;
    gs_error err;
    gs_sea_desc sd = {.hs_m = 0.0, .peak_frequency_rad_s = 0.84};
    assert_int_equal(gs_wave_field_make(&wf, &sd, 1, &err), 0);
    gs_sea_mesh m;
    gs_sea_mesh_desc d = {.nodes = 21};
    assert_int_equal(gs_sea_mesh_make(&m, &d), 0);
    assert_int_equal(gs_sea_mesh_update(&m, &wf, 0, 0, 10.0), 0);
    for (int i = 0; i < m.n * m.n; i++) assert_true(m.eta_m[i] == 0.0);
    gs_sea_mesh_free(&m);
    gs_wave_field_free(&wf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_crested_matches),
        cmocka_unit_test(test_short_crested_matches),
        cmocka_unit_test(test_threads_bit_identical),
        cmocka_unit_test(test_grid_layout),
        cmocka_unit_test(test_fade),
        cmocka_unit_test(test_calm_sea_is_flat),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
