/* test_spectrum: the paper's JONSWAP form integrates to Hs (4 sqrt(m0) = Hs
 * within 1 %), peaks at the requested frequency, and reproduces the peak
 * densities of physics notes (a). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "spectrum.h"

static double m0(double hs, double wp)
{
    double s = 0.0, dw = 1e-4;
    for (double w = dw / 2; w < 10.0; w += dw) s += gs_jonswap_density(w, hs, wp, 3.3) * dw;
    return s;
}

static void test_integral_gives_hs(void **state)
{
    (void)state;
    assert_true(fabs(4.0 * sqrt(m0(0.5, 1.0)) / 0.5 - 1.0) < 0.01);
    assert_true(fabs(4.0 * sqrt(m0(1.25, 0.84)) / 1.25 - 1.0) < 0.01);
}

static void test_peak_location_and_value(void **state)
{
    (void)state;
    double best = 0.0, wbest = 0.0;
    for (double w = 0.5; w < 2.0; w += 1e-4) {
        double s = gs_jonswap_density(w, 0.5, 1.0, 3.3);
        if (s > best) {
            best = s;
            wbest = w;
        }
    }
    assert_true(fabs(wbest - 1.0) < 0.01);
    assert_true(fabs(best - 0.04851) / 0.04851 < 0.01); /* physics notes (a) table */
    assert_true(fabs(gs_jonswap_density(0.84, 1.25, 0.84, 3.3) - 0.3609) / 0.3609 < 0.01);
    assert_true(fabs(gs_jonswap_t1_s(1.0) - 5.2422) < 1e-3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_integral_gives_hs),
        cmocka_unit_test(test_peak_location_and_value),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
