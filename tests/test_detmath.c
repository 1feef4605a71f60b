/* test_detmath: the deterministic sin/cos/exp/log agree with libm to a few
 * ulp over the ranges the sea uses, and the batch forms equal the scalar ones
 * bit for bit. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "detmath.h"
#include "rng.h"

static double rel_err(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

static void test_sincos_matches_libm(void **state)
{
    (void)state;
    gs_rng r;
    gs_rng_seed(&r, 7, 0);
    double worst = 0.0;
    for (int i = 0; i < 200000; i++) {
        double x = (gs_rng_uniform(&r) - 0.5) * 2.0e4;
        double s, c;
        gs_sincos(x, &s, &c);
        worst = fmax(worst, fabs(s - sin(x)));
        worst = fmax(worst, fabs(c - cos(x)));
    }
    assert_true(worst < 4e-16);
}

static void test_exp_log_match_libm(void **state)
{
    (void)state;
    gs_rng r;
    gs_rng_seed(&r, 8, 0);
    double we = 0.0, wl = 0.0;
    for (int i = 0; i < 200000; i++) {
        double x = (gs_rng_uniform(&r) - 0.5) * 1400.0;
        we = fmax(we, rel_err(gs_exp(x), exp(x)));
        double y = exp((gs_rng_uniform(&r) - 0.5) * 1400.0);
        wl = fmax(wl, fabs(gs_log(y) - log(y)) / fmax(1.0, fabs(log(y))));
    }
    assert_true(we < 1e-15);
    assert_true(wl < 1e-15);
    assert_true(gs_exp(-800.0) == 0.0);
    assert_true(isinf(gs_exp(800.0)));
    assert_true(fabs(gs_pow(2.0, 0.5) - sqrt(2.0)) < 1e-15);
}

static void test_atan2_matches_libm(void **state)
{
    (void)state;
    gs_rng r;
    gs_rng_seed(&r, 9, 0);
    double worst = 0.0;
    for (int i = 0; i < 200000; i++) {
        double y = (gs_rng_uniform(&r) - 0.5) * 20.0, x = (gs_rng_uniform(&r) - 0.5) * 20.0;
        if (i % 7 == 0) x *= 1e-6;
        worst = fmax(worst, fabs(gs_atan2(y, x) - atan2(y, x)));
    }
    assert_true(worst < 1e-15);
    assert_true(gs_atan2(0.0, -1.0) == atan2(0.0, -1.0));
    assert_true(gs_atan2(1.0, 0.0) == atan2(1.0, 0.0));
    assert_true(gs_atan2(0.0, 0.0) == 0.0);
}

static void test_batch_equals_scalar(void **state)
{
    (void)state;
    double x[1000], s[1000], c[1000], e[1000];
    for (int i = 0; i < 1000; i++) x[i] = i * 0.731 - 300.0;
    gs_sincos_batch(1000, x, s, c);
    for (int i = 0; i < 1000; i++) {
        double si, ci;
        gs_sincos(x[i], &si, &ci);
        assert_true(si == s[i] && ci == c[i]);
    }
    for (int i = 0; i < 1000; i++) x[i] = -i * 0.05;
    gs_exp_batch(1000, x, e);
    for (int i = 0; i < 1000; i++) assert_true(e[i] == gs_exp(x[i]));
}

static void test_rng_uniform_moments(void **state)
{
    (void)state;
    gs_rng r;
    gs_rng_seed(&r, 42, 1);
    double sum = 0.0, sum2 = 0.0, nsum = 0.0, nsum2 = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; i++) {
        double u = gs_rng_uniform(&r);
        assert_true(u >= 0.0 && u < 1.0);
        sum += u;
        sum2 += u * u;
        double z = gs_rng_normal(&r);
        nsum += z;
        nsum2 += z * z;
    }
    assert_true(fabs(sum / n - 0.5) < 0.005);
    assert_true(fabs(sum2 / n - sum / n * sum / n - 1.0 / 12.0) < 0.002);
    assert_true(fabs(nsum / n) < 0.02);
    assert_true(fabs(nsum2 / n - 1.0) < 0.02);
    /* same seed, same stream: same sequence; other stream: different */
    gs_rng a, b, c;
    gs_rng_seed(&a, 5, 0);
    gs_rng_seed(&b, 5, 0);
    gs_rng_seed(&c, 5, 1);
    int differ = 0;
    for (int i = 0; i < 10; i++) {
        uint32_t x = gs_rng_u32(&a);
        assert_true(x == gs_rng_u32(&b));
        differ += x != gs_rng_u32(&c);
    }
    assert_true(differ > 5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sincos_matches_libm), cmocka_unit_test(test_exp_log_match_libm),
        cmocka_unit_test(test_atan2_matches_libm),  cmocka_unit_test(test_batch_equals_scalar),
        cmocka_unit_test(test_rng_uniform_moments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
