/* test_render_sea: the rendered sea is the simulation's sea. The separable
 * evaluation on the nested levels must equal gs_wave_field_elevation (the function the
 * float's forcing uses) to 1e-9 m wherever the grid resolves the waves, its
 * slopes must match the batch evaluator, the result must not depend on
 * the number of threads, and the levels must join without cracks. No
 * OpenGL here. */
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

/* Every component kept whole at this vertex (the fade factor is 1). */
static int node_resolved(const gs_sea_mesh *m, const gs_wave_field *wf, int v)
{
    double n, e;
    gs_sea_mesh_vertex(m, v, &n, &e);
    double sn = gs_sea_mesh_fade_spacing(m, n - m->centre_north_m),
           se = gs_sea_mesh_fade_spacing(m, e - m->centre_east_m);
    for (int i = 0; i < wf->n; i++) {
        double k = hypot(wf->kx[i], wf->ky[i]);
        if (gs_sea_mesh_fade(k, sn) != 1.0 || gs_sea_mesh_fade(k, se) != 1.0) return 0;
    }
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
    double worst = 0.0, worst_slope = 0.0, nearest = 1e9;
    for (int v = 0; v < m.vertex_count; v++) {
        if (!gs_sea_mesh_vertex_used(&m, v) || !node_resolved(&m, &wf, v)) continue;
        double x, y;
        gs_sea_mesh_vertex(&m, v, &x, &y);
        double eta = gs_wave_field_elevation(&wf, x, y, t), dx, dy, e2;
        gs_wave_field_surface_batch(&wf, 1, &x, &y, t, &e2, &dx, &dy);
        worst = fmax(worst, fabs(m.eta_m[v] - eta));
        worst_slope = fmax(worst_slope, fmax(fabs(m.deta_dn[v] - dx), fabs(m.deta_de[v] - dy)));
        nearest = fmin(nearest, hypot(x - cn, y - ce));
        checked++;
    }
    /* the resolved region is the neighbourhood of the vehicle: some
     * hundreds of nodes within a few metres, the float among them */
    assert_true(checked > 100);
    assert_true(nearest < 0.25);
    assert_true(worst < 1e-9);
    assert_true(worst_slope < 1e-9);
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
    gs_sea_mesh_desc da = {.level_cells = 16, .threads = 1}, db = {.level_cells = 16, .threads = 3};
    assert_int_equal(gs_sea_mesh_make(&a, &da), 0);
    assert_int_equal(gs_sea_mesh_make(&b, &db), 0);
    assert_int_equal(gs_sea_mesh_update(&a, &wf, 5.0, 6.0, 3.0), 0);
    assert_int_equal(gs_sea_mesh_update(&b, &wf, 5.0, 6.0, 3.0), 0);
    size_t nn = (size_t)a.vertex_count * sizeof(double);
    assert_memory_equal(a.eta_m, b.eta_m, nn);
    assert_memory_equal(a.deta_dn, b.deta_dn, nn);
    assert_memory_equal(a.deta_de, b.deta_de, nn);
    assert_int_equal(a.index_count, b.index_count);
    assert_memory_equal(a.indices, b.indices, sizeof(unsigned) * (size_t)a.index_count);
    gs_sea_mesh_free(&a);
    gs_sea_mesh_free(&b);
    gs_wave_field_free(&wf);
}

static int cmp_edge(const void *pa, const void *pb)
{
    const unsigned long long *a = pa, *b = pb;
    return *a < *b ? -1 : *a > *b;
}

/* The levels as a surface: watertight (every edge in exactly two
 * triangles except the outer rim of the coarsest level, 4 m edges), no
 * triangle uses a vertex under a finer level or has zero area, every node
 * sits on its level's world lattice, and the fade's reference spacing is at
 * least the spacing of the level a node is in (so nothing aliases). Checked
 * for several centres, since the holes sit at different offsets. */
static void check_layout(double cn, double ce)
{
    gs_sea_mesh m;
    gs_sea_mesh_desc d = {.level_cells = 16, .spacing_min_m = 0.5, .extent_m = 200.0};
    assert_int_equal(gs_sea_mesh_make(&m, &d), 0);
    gs_wave_field wf;
    gs_error err;
    gs_sea_desc sd = {.hs_m = 0.0, .peak_frequency_rad_s = 0.84};
    assert_int_equal(gs_wave_field_make(&wf, &sd, 1, &err), 0);
    assert_int_equal(gs_sea_mesh_update(&m, &wf, cn, ce, 0.0), 0);
    assert_int_equal(m.levels, 7); /* 8 x 0.5 x 2^5 = 128 < 200 <= 8 x 0.5 x 2^6 */
    int ntri = m.index_count / 3;
    unsigned long long *edges = malloc(sizeof *edges * 3 * (size_t)ntri);
    assert_non_null(edges);
    for (int t = 0; t < ntri; t++) {
        unsigned *v = m.indices + 3 * t;
        double p[3][2];
        for (int k = 0; k < 3; k++) {
            assert_true(v[k] < (unsigned)m.vertex_count);
            assert_true(gs_sea_mesh_vertex_used(&m, (int)v[k]));
            gs_sea_mesh_vertex(&m, (int)v[k], &p[k][0], &p[k][1]);
            unsigned a = v[k], b = v[(k + 1) % 3];
            edges[3 * t + k] = a < b ? (unsigned long long)a << 32 | b : (unsigned long long)b << 32 | a;
        }
        double area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
        assert_true(fabs(area) > 1e-6);
    }
    qsort(edges, 3 * (size_t)ntri, sizeof *edges, cmp_edge);
    int rim = 0;
    for (size_t i = 0; i < 3 * (size_t)ntri;) {
        size_t j = i;
        while (j < 3 * (size_t)ntri && edges[j] == edges[i]) j++;
        assert_true(j - i <= 2);
        rim += j - i == 1;
        i = j;
    }
    assert_int_equal(rim, 4 * m.m);
    free(edges);
    for (int v = 0; v < m.vertex_count; v++) {
        if (!gs_sea_mesh_vertex_used(&m, v)) continue;
        int L = v / m.level_nodes;
        double h = m.level[L].spacing_m, n, e;
        gs_sea_mesh_vertex(&m, v, &n, &e);
        assert_true(n / h == floor(n / h) && e / h == floor(e / h));
        double s = fmax(gs_sea_mesh_fade_spacing(&m, n - cn), gs_sea_mesh_fade_spacing(&m, e - ce));
        assert_true(s >= h);
    }
    gs_sea_mesh_free(&m);
    gs_wave_field_free(&wf);
}

static void test_levels_layout(void **state)
{
    (void)state;
    check_layout(0.0, 0.0);
    check_layout(0.3, -0.2);
    check_layout(123.4, -56.7);
    check_layout(-17.9, 1000.1);
}

/* A float that moves less than a level-0 cell moves no vertex: the surface
 * is sampled at the same world points (no swimming). */
static void test_vertices_fixed_in_world(void **state)
{
    (void)state;
    gs_wave_field wf = make_sea(0.0);
    gs_sea_mesh a, b;
    gs_sea_mesh_desc d = {.level_cells = 16};
    assert_int_equal(gs_sea_mesh_make(&a, &d), 0);
    assert_int_equal(gs_sea_mesh_make(&b, &d), 0);
    assert_int_equal(gs_sea_mesh_update(&a, &wf, 10.05, 20.05, 1.0), 0);
    assert_int_equal(gs_sea_mesh_update(&b, &wf, 10.2, 20.2, 1.0), 0);
    for (int v = 0; v < a.level_nodes; v++) {
        double na, ea, nb, eb;
        gs_sea_mesh_vertex(&a, v, &na, &ea);
        gs_sea_mesh_vertex(&b, v, &nb, &eb);
        assert_true(na == nb && ea == eb);
    }
    gs_sea_mesh_free(&a);
    gs_sea_mesh_free(&b);
    gs_wave_field_free(&wf);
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
    gs_sea_mesh_desc d = {.level_cells = 8};
    assert_int_equal(gs_sea_mesh_make(&m, &d), 0);
    assert_int_equal(gs_sea_mesh_update(&m, &wf, 0, 0, 10.0), 0);
    for (int i = 0; i < m.vertex_count; i++) assert_true(m.eta_m[i] == 0.0);
    gs_sea_mesh_free(&m);
    gs_wave_field_free(&wf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_crested_matches),    cmocka_unit_test(test_short_crested_matches),
        cmocka_unit_test(test_threads_bit_identical),   cmocka_unit_test(test_levels_layout),
        cmocka_unit_test(test_vertices_fixed_in_world), cmocka_unit_test(test_fade),
        cmocka_unit_test(test_calm_sea_is_flat),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
