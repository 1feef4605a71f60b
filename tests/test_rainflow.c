/* test_rainflow: the three-point rainflow count against ASTM E1049-85's own
 * example (Fig. 6 / sec. 5.4.4: reversals -2 1 -3 5 -1 3 -4 4 -2 give
 * ranges 3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5 cycles), a sequence counted
 * by hand, and properties that must hold for any history. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <cmocka.h>

#include "rainflow.h"

/* cycles with range in [r - 1e-9, r + 1e-9) */
static double at(const gs_rainflow_cycle *c, size_t n, double r)
{
    return gs_rainflow_cycles_in(c, n, r - 1e-9, r + 1e-9);
}

static double total(const gs_rainflow_cycle *c, size_t n) { return gs_rainflow_cycles_in(c, n, 0, INFINITY); }

static void test_astm_example(void **state)
{
    (void)state;
    const double x[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
    gs_rainflow_cycle *c;
    size_t n;
    assert_int_equal(gs_rainflow_count(x, 9, &c, &n), 0);
    assert_true(at(c, n, 3) == 0.5);
    assert_true(at(c, n, 4) == 1.5);
    assert_true(at(c, n, 6) == 0.5);
    assert_true(at(c, n, 8) == 1.0);
    assert_true(at(c, n, 9) == 0.5);
    assert_true(total(c, n) == 4.0);
    /* the full cycle of range 4 is -1..3, mean 1 */
    int found = 0;
    for (size_t i = 0; i < n; i++)
        if (c[i].count == 1.0 && c[i].range == 4) found = c[i].mean == 1.0;
    assert_true(found);
    free(c);
}

/* The same history sampled densely (straight lines between the reversals,
 * plateaus) must count the same: only the reversals matter. */
static void test_astm_example_sampled(void **state)
{
    (void)state;
    const double rev[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
    double x[200];
    size_t m = 0;
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 10; k++) x[m++] = rev[i] + (rev[i + 1] - rev[i]) * k / 10.0;
    x[m++] = -2;
    x[m++] = -2; /* a plateau at the end */
    double r[200];
    assert_int_equal(gs_rainflow_reversals(x, m, r), 9);
    for (int i = 0; i < 9; i++) assert_true(fabs(r[i] - rev[i]) < 1e-12);
    gs_rainflow_cycle *c;
    size_t n;
    assert_int_equal(gs_rainflow_count(x, m, &c, &n), 0);
    assert_true(at(c, n, 4) == 1.5 && at(c, n, 8) == 1.0 && at(c, n, 9) == 0.5);
    free(c);
}

/* 0 4 1 3 0, by hand: the inner 1-3 closes as one cycle of range 2 when the
 * fall to 0 passes it; the big excursion 0-4-0 is two half cycles of 4. */
static void test_hand_counted(void **state)
{
    (void)state;
    const double x[] = {0, 4, 1, 3, 0};
    gs_rainflow_cycle *c;
    size_t n;
    assert_int_equal(gs_rainflow_count(x, 5, &c, &n), 0);
    assert_true(at(c, n, 2) == 1.0);
    assert_true(at(c, n, 4) == 1.0);
    assert_true(total(c, n) == 2.0);
    free(c);
    /* 0 5 2 4 1 6 0, by hand: 2-4 is a full cycle (range 2) inside 5-1;
     * then 5-1 (range 4) closes inside 0-6; 0-6 and 6-0 are halves of 6. */
    const double y[] = {0, 5, 2, 4, 1, 6, 0};
    assert_int_equal(gs_rainflow_count(y, 7, &c, &n), 0);
    assert_true(at(c, n, 2) == 1.0);
    assert_true(at(c, n, 4) == 1.0);
    assert_true(at(c, n, 6) == 1.0);
    assert_true(total(c, n) == 3.0);
    free(c);
}

/* A constant-amplitude history of k periods is k cycles of its range
 * (2k - 1 counted whole, the first and last halves). */
static void test_constant_amplitude(void **state)
{
    (void)state;
    enum { K = 50 };
    double x[2 * K + 1];
    for (int i = 0; i <= 2 * K; i++) x[i] = (i % 2) ? 3.0 : -1.0;
    gs_rainflow_cycle *c;
    size_t n;
    assert_int_equal(gs_rainflow_count(x, 2 * K + 1, &c, &n), 0);
    assert_true(fabs(at(c, n, 4) - K) < 1e-12);
    assert_true(fabs(total(c, n) - K) < 1e-12);
    free(c);
}

/* Any history: the counted half-ranges add up to the number of reversal
 * ranges (each range of the reversal sequence is used exactly once). */
static void test_ranges_conserved(void **state)
{
    (void)state;
    enum { N = 2000 };
    double *x = malloc(N * sizeof *x);
    uint64_t s = 88172645463325252ull;
    for (int i = 0; i < N; i++) {
        s ^= s << 13, s ^= s >> 7, s ^= s << 17;
        x[i] = (double)(s >> 11) / 9007199254740992.0 * 100.0 - 50.0;
    }
    double *r = malloc(N * sizeof *r);
    size_t m = gs_rainflow_reversals(x, N, r);
    gs_rainflow_cycle *c;
    size_t n;
    assert_int_equal(gs_rainflow_count(x, N, &c, &n), 0);
    assert_true(fabs(2.0 * total(c, n) - (double)(m - 1)) < 1e-9);
    for (size_t i = 0; i < n; i++) assert_true(c[i].range >= 0 && c[i].range <= 100.0);
    free(c);
    free(r);
    free(x);
}

static void test_degenerate(void **state)
{
    (void)state;
    gs_rainflow_cycle *c;
    size_t n;
    const double one[] = {3.0};
    assert_int_equal(gs_rainflow_count(one, 1, &c, &n), 0);
    assert_int_equal(n, 0);
    free(c);
    const double flat[] = {2, 2, 2, 2};
    assert_int_equal(gs_rainflow_count(flat, 4, &c, &n), 0);
    assert_int_equal(n, 0);
    free(c);
    assert_int_equal(gs_rainflow_count(NULL, 0, &c, &n), 0);
    assert_int_equal(n, 0);
    free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_astm_example),     cmocka_unit_test(test_astm_example_sampled),
        cmocka_unit_test(test_hand_counted),     cmocka_unit_test(test_constant_amplitude),
        cmocka_unit_test(test_ranges_conserved), cmocka_unit_test(test_degenerate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
