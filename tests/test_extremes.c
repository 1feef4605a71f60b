/* test_extremes: the Weibull fit and most probable maximum on data with
 * known answers — synthetic Rayleigh samples (shape 2, scale sqrt(2) sigma,
 * MPM of N peaks sigma sqrt(2 ln N)), synthetic Weibull samples of another
 * shape, and the peak picker on a made-up series. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <cmocka.h>

#include "extremes.h"

#define PI 3.14159265358979323846

/* uniform (0, 1), xorshift64 */
static double uniform(uint64_t *s)
{
    *s ^= *s << 13, *s ^= *s >> 7, *s ^= *s << 17;
    return ((double)(*s >> 11) + 0.5) / 9007199254740992.0;
}

static void test_rayleigh_fit_and_mpm(void **state)
{
    (void)state;
    enum { N = 20000 };
    const double sigma = 150.0;
    double *y = malloc(N * sizeof *y);
    uint64_t s = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < N; i++) y[i] = sigma * sqrt(-2.0 * log(uniform(&s)));
    gs_weibull w;
    assert_int_equal(gs_weibull_fit(y, N, &w), 0);
    assert_int_equal(w.n, N);
    /* MLE scatter at n = 20000: shape about 0.8 % / sqrt(...) -> well within 2 % */
    assert_true(fabs(w.shape - 2.0) < 0.04);
    assert_true(fabs(w.scale / (sqrt(2.0) * sigma) - 1.0) < 0.01);
    /* the MPM of 1000 (3-h-like) peaks: sigma sqrt(2 ln 1000) = 3.717 sigma */
    double mpm = gs_weibull_mpm(&w, 1000.0);
    assert_true(fabs(mpm / (sigma * sqrt(2.0 * log(1000.0))) - 1.0) < 0.02);
    /* the exact Rayleigh parameters give the closed form to rounding */
    gs_weibull exact = {2.0, sqrt(2.0) * sigma, 0};
    assert_true(fabs(gs_weibull_mpm(&exact, 1000.0) - sigma * sqrt(2.0 * log(1000.0))) < 1e-9);
    assert_true(fabs(gs_weibull_exceedance(&exact, gs_weibull_mpm(&exact, 1000.0)) - 1e-3) < 1e-15);
    free(y);
}

static void test_weibull_other_shape(void **state)
{
    (void)state;
    enum { N = 20000 };
    const double k = 1.3, lambda = 800.0;
    double *y = malloc(N * sizeof *y);
    uint64_t s = 12345;
    for (int i = 0; i < N; i++) y[i] = lambda * pow(-log(uniform(&s)), 1.0 / k);
    gs_weibull w;
    assert_int_equal(gs_weibull_fit(y, N, &w), 0);
    assert_true(fabs(w.shape / k - 1.0) < 0.02);
    assert_true(fabs(w.scale / lambda - 1.0) < 0.02);
    free(y);
}

static void test_fit_refuses_too_little(void **state)
{
    (void)state;
    gs_weibull w;
    const double two[] = {1.0, 2.0};
    assert_int_equal(gs_weibull_fit(two, 2, &w), -1);
    const double same[] = {3.0, 3.0, 3.0, 3.0};
    assert_int_equal(gs_weibull_fit(same, 4, &w), -1);
    const double neg[] = {-1.0, 0.0, 2.0, -5.0};
    assert_int_equal(gs_weibull_fit(neg, 4, &w), -1);
}

/* One peak per cycle between up-crossings of the level; the incomplete
 * cycles at the ends are left out. */
static void test_peaks(void **state)
{
    (void)state;
    const double x[] = {0, 1, 5, 2, -1, 3, 4, 3.5, -2, 7, 6, 1, -3, 2};
    double pk[14];
    size_t idx[14];
    size_t n = gs_extremes_peaks(x, 14, 0.0, pk, idx);
    /* up-crossings at 1, 5, 9, 13: complete cycles [1,5), [5,9), [9,13) */
    assert_int_equal(n, 3);
    assert_true(pk[0] == 5 && idx[0] == 2);
    assert_true(pk[1] == 4 && idx[1] == 6);
    assert_true(pk[2] == 7 && idx[2] == 9);
}

/* A narrow-band Gaussian process (random-phase sum around one frequency):
 * its peaks are Rayleigh, so the fitted MPM over 3 h is sigma sqrt(2 ln N)
 * with N the 3-h number of cycles, within the sampling scatter. */
static void test_narrow_band_process(void **state)
{
    (void)state;
    enum { M = 40, N = 200000 };
    const double dt = 0.05, w0 = 1.0, sigma = 100.0;
    double amp[M], om[M], ph[M];
    uint64_t s = 777;
    for (int j = 0; j < M; j++) {
        om[j] = w0 * (0.9 + 0.2 * (j + 0.5) / M);
        ph[j] = 2 * PI * uniform(&s);
        amp[j] = sigma * sqrt(2.0 / M);
    }
    double *x = malloc(N * sizeof *x);
    for (int i = 0; i < N; i++) {
        double v = 500.0;
        for (int j = 0; j < M; j++) v += amp[j] * cos(om[j] * i * dt + ph[j]);
        x[i] = v;
    }
    gs_extreme_estimate e;
    assert_int_equal(gs_extremes_estimate(x, N, dt, 10800.0, &e), 0);
    assert_true(fabs(e.mean - 500.0) < 5.0);
    /* about one peak per period 2 pi / w0 */
    assert_true(fabs(e.peak_rate_hz / (w0 / (2 * PI)) - 1.0) < 0.03);
    assert_true(fabs(e.fit.shape - 2.0) < 0.15);
    double n3h = 10800.0 * w0 / (2 * PI);
    double expect = 500.0 + sigma * sqrt(2.0 * log(n3h));
    assert_true(fabs(e.mpm / expect - 1.0) < 0.05);
    free(x);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rayleigh_fit_and_mpm),   cmocka_unit_test(test_weibull_other_shape),
        cmocka_unit_test(test_fit_refuses_too_little), cmocka_unit_test(test_peaks),
        cmocka_unit_test(test_narrow_band_process),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
