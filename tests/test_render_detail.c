/* test_render_detail: the short-wave detail layer (render/sea_detail.c)
 * without GL. Its mean-square slope over a tile equals the JONSWAP tail's
 * theoretical value (integral of k^2 S over the band) within 10 %, for two
 * sea states; it starts above the simulated components' highest frequency;
 * the waves obey deep-water dispersion on the tile's lattice; the tiles are
 * periodic; the same seed gives the same bits and another seed other waves;
 * a calm sea has no detail. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "../render/sea_detail.h"
#include "../sim/constants.h"

static void make_field(gs_wave_field *wf, double hs, double wp)
{
    gs_sea_desc sd = {.hs_m = hs, .peak_frequency_rad_s = wp, .spreading_s = 4.0, .direction_rad = 0.7};
    gs_error err;
    memset(&err, 0, sizeof err);
    assert_int_equal(gs_wave_field_make(wf, &sd, 11, &err), 0);
}

/* Mean of (d eta/d east)^2 + (d eta/d north)^2 over the texels of a tile. */
static double tile_mss(const gs_sea_detail *d, int i, double t)
{
    int n = d->tile[i].n;
    float *s = malloc(sizeof(float) * 2 * (size_t)n * (size_t)n);
    gs_sea_detail_slopes(d, i, t, s);
    double sum = 0.0;
    for (int k = 0; k < n * n; k++) sum += (double)s[2 * k] * s[2 * k] + (double)s[2 * k + 1] * s[2 * k + 1];
    free(s);
    return sum / (n * n);
}

static void check_sea(double hs, double wp)
{
    gs_wave_field wf;
    make_field(&wf, hs, wp);
    gs_sea_detail d;
    assert_int_equal(gs_sea_detail_make(&d, &wf, 11, 64), 0);
    assert_int_equal(d.ntiles, GS_DETAIL_TILES);
    double wmax = 0.0;
    for (int i = 0; i < wf.n; i++) wmax = wf.omega_rad_s[i] > wmax ? wf.omega_rad_s[i] : wmax;
    assert_true(d.omega_lo_rad_s >= wmax);
    double mss = tile_mss(&d, 0, 3.0) + tile_mss(&d, 1, 3.0);
    double theory = gs_sea_detail_theory_mss(&wf, d.omega_lo_rad_s, d.omega_hi_rad_s);
    assert_true(theory > 0.0);
    assert_true(fabs(mss / theory - 1.0) < 0.10);
    gs_sea_detail_free(&d);
    gs_wave_field_free(&wf);
}

static void test_slope_statistics_match_the_tail(void **state)
{
    (void)state;
    check_sea(0.5, 1.0);   /* condition A of the paper */
    check_sea(1.25, 0.84); /* condition B */
}

static void test_dispersion_and_lattice(void **state)
{
    (void)state;
    gs_wave_field wf;
    make_field(&wf, 1.25, 0.84);
    gs_sea_detail d;
    assert_int_equal(gs_sea_detail_make(&d, &wf, 11, 32), 0);
    for (int t = 0; t < d.ntiles; t++) {
        const gs_sea_detail_tile *tl = &d.tile[t];
        double dk = 2.0 * GS_PI / tl->length_m;
        assert_true(tl->ncomp > 40);
        for (int i = 0; i < tl->ncomp; i++) {
            double k = hypot(tl->kx[i], tl->ky[i]);
            assert_true(fabs((tl->omega_rad_s[i] * tl->omega_rad_s[i]) - (GS_G_M_S2 * k)) < 1e-9);
            assert_true(fabs((tl->kx[i] / dk) - (round(tl->kx[i] / dk))) < 1e-9);
            assert_true(fabs((tl->ky[i] / dk) - (round(tl->ky[i] / dk))) < 1e-9);
        }
    }
    gs_sea_detail_free(&d);
    gs_wave_field_free(&wf);
}

static void test_seeded_and_calm(void **state)
{
    (void)state;
    gs_wave_field wf;
    make_field(&wf, 1.25, 0.84);
    gs_sea_detail a, b, c;
    assert_int_equal(gs_sea_detail_make(&a, &wf, 11, 32), 0);
    assert_int_equal(gs_sea_detail_make(&b, &wf, 11, 32), 0);
    assert_int_equal(gs_sea_detail_make(&c, &wf, 12, 32), 0);
    float sa[2 * 32 * 32], sb[2 * 32 * 32], sc[2 * 32 * 32];
    gs_sea_detail_slopes(&a, 1, 2.5, sa);
    gs_sea_detail_slopes(&b, 1, 2.5, sb);
    gs_sea_detail_slopes(&c, 1, 2.5, sc);
    assert_memory_equal(sa, sb, sizeof sa);
    assert_memory_not_equal(sa, sc, sizeof sa);
    gs_sea_detail_free(&a);
    gs_sea_detail_free(&b);
    gs_sea_detail_free(&c);
    gs_wave_field_free(&wf);
    gs_wave_field calm;
    make_field(&calm, 0.0, 0.84);
    gs_sea_detail d;
    assert_int_equal(gs_sea_detail_make(&d, &calm, 11, 32), 0);
    assert_int_equal(d.ntiles, 0);
    gs_wave_field_free(&calm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_slope_statistics_match_the_tail),
        cmocka_unit_test(test_dispersion_and_lattice),
        cmocka_unit_test(test_seeded_and_calm),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
