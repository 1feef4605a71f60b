/* test_rk4: fourth order — on the harmonic oscillator (exact solution
 * cos t), halving the step cuts the error by about 2^4 = 16. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "rk4.h"

static void oscillator(void *ctx, double t, const double *y, double *dydt)
{
    (void)ctx;
    (void)t;
    dydt[0] = y[1];
    dydt[1] = -y[0];
}

static double error_at_10(double dt)
{
    double y[2] = {1.0, 0.0};
    int n = (int)(10.0 / dt + 0.5);
    for (int i = 0; i < n; i++) gs_rk4_step(2, i * dt, dt, y, oscillator, NULL);
    return fabs(y[0] - cos(10.0));
}

static void test_fourth_order(void **state)
{
    (void)state;
    double e1 = error_at_10(0.1), e2 = error_at_10(0.05), e3 = error_at_10(0.025);
    assert_true(e1 / e2 > 14.0 && e1 / e2 < 18.0);
    assert_true(e2 / e3 > 14.0 && e2 / e3 < 18.0);
}

static void decay_t(void *ctx, double t, const double *y, double *dydt)
{
    (void)ctx;
    dydt[0] = -t * y[0]; /* explicit time dependence: y = exp(-t^2/2) */
}

static void test_time_dependent(void **state)
{
    (void)state;
    double y = 1.0, dt = 0.01;
    for (int i = 0; i < 300; i++) gs_rk4_step(1, i * dt, dt, &y, decay_t, NULL);
    assert_true(fabs(y - exp(-4.5)) < 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fourth_order),
        cmocka_unit_test(test_time_dependent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
