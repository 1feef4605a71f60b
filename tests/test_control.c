/* test_control: the rudder schedule is piecewise constant; the PID obeys
 * its saturation and rate limit and steers toward the target the short way
 * round. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "constants.h"
#include "control.h"

static void test_schedule(void **state)
{
    (void)state;
    gs_control_desc d = {.schedule_len = 2, .schedule = {{0.0, 20 * GS_DEG}, {100.0, -50 * GS_DEG}}};
    assert_true(gs_schedule_rudder(&d, 0.0) == 20 * GS_DEG);
    assert_true(gs_schedule_rudder(&d, 99.99) == 20 * GS_DEG);
    assert_true(gs_schedule_rudder(&d, 100.0) == -50 * GS_DEG);
    assert_true(gs_schedule_rudder(&d, 150.0) == -50 * GS_DEG);
}

static void test_pid_limits_and_direction(void **state)
{
    (void)state;
    gs_control_desc in = {
        .mode = GS_CONTROL_HEADING_PID, .heading_target_rad = 20 * GS_DEG, .kp = 10.0, .ki = 1.0, .kd = 0.0};
    gs_control_desc d = gs_control_desc_resolve(&in, 0.01);
    assert_int_equal(gs_control_desc_check(&d, NULL), 0);
    gs_controller c;
    gs_controller_init(&c, &d);
    double prev = c.rudder_rad;
    for (int i = 0; i < 1000; i++) {
        double r = gs_controller_update(&c, i * 0.01, 0.01, 0.0, 0.0);
        assert_true(fabs(r - prev) <= d.rudder_rate_max_rad_s * 0.01 + 1e-12);
        assert_true(fabs(r) <= d.rudder_max_rad + 1e-12);
        prev = r;
    }
    assert_true(fabs(prev - d.rudder_max_rad) < 1e-12); /* saturated toward the target */
    assert_true(c.integral * d.ki <= d.rudder_max_rad + 1e-12);
    /* target 20 deg from heading 350 deg: turn right (positive), not 330 deg left */
    gs_controller_init(&c, &d);
    double r = 0.0;
    for (int i = 0; i < 100; i++) r = gs_controller_update(&c, i * 0.01, 0.01, 350 * GS_DEG, 0.0);
    assert_true(r > 0.0);
    assert_true(fabs(gs_wrap_pi(3 * GS_PI) - GS_PI) < 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_schedule),
        cmocka_unit_test(test_pid_limits_and_direction),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
