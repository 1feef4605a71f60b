/* test_umbilical: the paper's spring cable — no force when slack (it cannot
 * push), k * stretch along the cable when taut, equal and opposite on the
 * two ends, and torsion moments of the paper's signs. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "umbilical.h"

static gs_umbilical make(void)
{
    gs_vehicle v = gs_vehicle_paper();
    gs_umbilical u;
    assert_int_equal(gs_umbilical_make(&u, &v.umbilical, NULL), 0);
    return u;
}

static void test_slack_gives_zero(void **state)
{
    (void)state;
    gs_umbilical u = make();
    gs_body_state sf = {0}, sg = {.down_m = 6.5, .north_m = 1.0, .heading_rad = 0.7};
    gs_umbilical_forces f;
    gs_umbilical_eval(&u, &sf, &sg, &f);
    assert_true(f.tension_n == 0.0);
    for (int i = 0; i < 3; i++) assert_true(f.f_sf_ned[i] == 0.0 && f.f_sg_ned[i] == 0.0);
    assert_true(f.n_sf_nm == 0.0 && f.n_sg_nm == 0.0);
}

static void test_taut_spring(void **state)
{
    (void)state;
    gs_umbilical u = make();
    /* 3-4-5 geometry scaled to 7.001 m: stretch 1 mm */
    double L = 7.001;
    gs_body_state sf = {0}, sg = {.north_m = 0.6 * L, .down_m = 0.8 * L, .heading_rad = 0.3};
    gs_umbilical_forces f;
    gs_umbilical_eval(&u, &sf, &sg, &f);
    assert_true(fabs(f.tension_n - 5e5 * 0.001) < 1e-6);
    assert_true(fabs(f.f_sf_ned[0] - 0.6 * f.tension_n) < 1e-9);
    assert_true(fabs(f.f_sf_ned[2] - 0.8 * f.tension_n) < 1e-9);
    for (int i = 0; i < 3; i++) assert_true(fabs(f.f_sf_ned[i] + f.f_sg_ned[i]) < 1e-12);
    /* torsion: float pulled toward the glider's heading, glider back */
    assert_true(f.n_sf_nm > 0.0 && f.n_sg_nm < 0.0);
    assert_true(fabs(f.n_sf_nm - f.tension_n * 0.16 * sin(0.3)) < 1e-9);
    assert_true(fabs(f.n_sg_nm + f.tension_n * 0.27 * sin(0.3)) < 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_slack_gives_zero),
        cmocka_unit_test(test_taut_spring),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
