/* test_model: conservation and equilibrium checks of the coupled system —
 * in calm water nothing moves and the cable carries the glider's wet weight;
 * a current alone carries both bodies along at nearly its speed; with waves
 * the glider moves forward (it is a wave glider). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "constants.h"
#include "metrics.h"
#include "sim.h"

static gs_record run(gs_sim_desc *d, gs_metrics *m)
{
    gs_error err;
    gs_sim *s = gs_sim_make(d, &err);
    assert_non_null(s);
    gs_record r;
    gs_record_init(&r);
    assert_int_equal(gs_sim_run(s, &r, NULL, NULL, &err), 0);
    gs_metrics_compute(&r, gs_sim_get_desc(s), m);
    gs_sim_free(s);
    return r;
}

static void test_calm_water_equilibrium(void **state)
{
    (void)state;
    gs_sim_desc d = {.duration_s = 20.0, .initial_heading_rad = 0.4};
    gs_metrics m;
    gs_record r = run(&d, &m);
    const gs_sample *a = &r.samples[0], *b = &r.samples[r.n - 1];
    assert_true(fabs(b->sg.north_m - a->sg.north_m) < 1e-9 && fabs(b->sg.down_m - a->sg.down_m) < 1e-9);
    assert_true(fabs(b->sf.down_m - a->sf.down_m) < 1e-9);
    assert_true(fabs(b->sg.heading_rad - 0.4) < 1e-12);
    assert_true(fabs(m.tension_mean_n - 239.0) < 1e-6 && m.slack_fraction == 0.0);
    /* the float's draft change equals W / (rho g A_wp) */
    assert_true(fabs(a->sf.down_m - 239.0 / (GS_RHO_KG_M3 * GS_G_M_S2 * 1.166)) < 1e-12);
    gs_record_free(&r);
}

static void test_current_carries_both(void **state)
{
    (void)state;
    gs_sim_desc d = {.duration_s = 200.0, .current = {.speed_m_s = 0.2, .direction_rad = GS_PI / 2}};
    gs_metrics m;
    gs_record r = run(&d, &m);
    const gs_sample *b = &r.samples[r.n - 1];
    /* heading 0 and current toward east: the bodies drift east (sway) */
    assert_true(b->sf.v_m_s > 0.18 && b->sf.v_m_s < 0.2001);
    assert_true(b->sg.v_m_s > 0.18 && b->sg.v_m_s < 0.2001);
    assert_true(fabs(b->sg.north_m) < 0.5);
    gs_record_free(&r);
}

static void test_waves_propel(void **state)
{
    (void)state;
    gs_sim_desc d = {.duration_s = 60.0, .sea = {.hs_m = 1.25, .peak_frequency_rad_s = 0.84}};
    gs_metrics m;
    gs_record r = run(&d, &m);
    assert_true(m.sg_speed_mean_m_s > 0.1);
    assert_true(r.samples[r.n - 1].sg.north_m > 5.0);
    gs_record_free(&r);
}

/* The float is a wave follower (heave natural frequency ~8 rad/s, far above
 * the sea's 0.5-2 rad/s; physics notes (b)): its heave tracks the surface. */
static void test_float_follows_the_surface(void **state)
{
    (void)state;
    gs_sim_desc d = {.duration_s = 120.0, .sea = {.hs_m = 1.25, .peak_frequency_rad_s = 0.84}};
    gs_metrics m;
    gs_record r = run(&d, &m);
    double sxy = 0.0, sxx = 0.0, syy = 0.0, mx = 0.0, my = 0.0;
    size_t n = 0;
    for (size_t i = 200; i < r.n; i++, n++) {
        mx += -r.samples[i].sf.down_m;
        my += r.samples[i].wave_elevation_sf_m;
    }
    mx /= n;
    my /= n;
    for (size_t i = 200; i < r.n; i++) {
        double x = -r.samples[i].sf.down_m - mx, y = r.samples[i].wave_elevation_sf_m - my;
        sxy += x * y;
        sxx += x * x;
        syy += y * y;
    }
    double corr = sxy / sqrt(sxx * syy), gain = sqrt(sxx / syy);
    assert_true(corr > 0.95);
    assert_true(gain > 0.85 && gain < 1.15);
    gs_record_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_calm_water_equilibrium),
        cmocka_unit_test(test_current_carries_both),
        cmocka_unit_test(test_waves_propel),
        cmocka_unit_test(test_float_follows_the_surface),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
