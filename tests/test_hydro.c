/* test_hydro: foil polar symmetry, foil thrust on both strokes, rudder
 * signs as the paper's Table 6. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "constants.h"
#include "foil.h"
#include "rudder.h"

static void test_polar_symmetry(void **state)
{
    (void)state;
    gs_vehicle v = gs_vehicle_paper();
    const gs_polar *p = &v.sg.foil_polar;
    for (double a = 0.0; a <= GS_PI; a += 0.0137) {
        double cl1, cd1, cl2, cd2;
        gs_polar_eval(p, a, &cl1, &cd1);
        gs_polar_eval(p, -a, &cl2, &cd2);
        assert_true(cl1 == -cl2 && cd1 == cd2);
    }
    double cl, cd;
    gs_polar_eval(p, 0.0, &cl, &cd);
    assert_true(cl == 0.0 && fabs(cd - 0.0103) < 1e-12);
    gs_polar_eval(p, 5.5 * GS_DEG, &cl, &cd); /* halfway between table rows */
    assert_true(fabs(cl - 0.605) < 1e-12);
    gs_polar_eval(p, 2.0 * GS_PI + 4.0 * GS_DEG, &cl, &cd); /* wraps */
    assert_true(fabs(cl - 0.44) < 1e-9);
}

static void test_foil_thrust_both_strokes(void **state)
{
    (void)state;
    gs_vehicle v = gs_vehicle_paper();
    gs_foil_result up, down, level;
    /* steep flow (45 deg > stop): the foil sits on its stop and lifts forward */
    gs_foil_forces(&v.sg, 0.2, -0.2, &up);
    gs_foil_forces(&v.sg, 0.2, 0.2, &down);
    assert_true(up.fx_n > 0.0 && down.fx_n > 0.0);
    assert_true(fabs(up.fx_n - down.fx_n) < 1e-12); /* mirror symmetric */
    assert_true(up.fz_n > 0.0 && down.fz_n < 0.0);  /* resists heave */
    assert_true(up.pitch_rad > 0.0 && down.pitch_rad < 0.0);
    assert_true(fabs(up.pitch_rad - v.sg.foil_stop_rad) < 1e-12);
    assert_true(fabs(up.aoa_rad - (45.0 * GS_DEG - v.sg.foil_stop_rad)) < 1e-12);
    /* shallow flow: foil weathervanes, no lift, only drag */
    gs_foil_forces(&v.sg, 0.3, 0.01, &level);
    assert_true(level.aoa_rad == 0.0 && level.fx_n < 0.0);
}

static void test_rudder_signs(void **state)
{
    (void)state;
    gs_vehicle v = gs_vehicle_paper();
    double tau[4] = {0};
    gs_rudder_add_forces(&v.sg, 0.3, 20.0 * GS_DEG, tau);
    assert_true(tau[3] > 0.0); /* positive rudder: heading increases */
    assert_true(tau[1] < 0.0); /* stern pushed to port */
    assert_true(tau[0] < 0.0); /* drag */
    double tau2[4] = {0};
    gs_rudder_add_forces(&v.sg, 0.3, -20.0 * GS_DEG, tau2);
    assert_true(fabs(tau2[3] + tau[3]) < 1e-12 && fabs(tau2[1] + tau[1]) < 1e-12);
    double lift = 0.5 * 1025 * 0.09 * 0.035 * v.sg.rudder_lift_slope_per_rad * 20 * GS_DEG;
    assert_true(fabs(tau[3] - lift * 0.9) < 1e-9 && fabs(tau[1] + lift) < 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_polar_symmetry),
        cmocka_unit_test(test_foil_thrust_both_strokes),
        cmocka_unit_test(test_rudder_signs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
