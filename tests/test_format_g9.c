/* test_format_g9: gs_format_g9 (app/format_g9.c) against snprintf("%.9g"),
 * the reference it replaces in timeseries.csv: random bit patterns over the
 * whole double range, values of the magnitudes a run writes, every power of
 * ten and its neighbours, the 9-digit rounding boundaries (x.xxxxxxxx5 ties
 * and the values one ulp either side), 999999999.5-style carries into the
 * next decade, and zeros, infinities, subnormals, extremes. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "format_g9.h"

static long mismatches;

static void check(double v)
{
    char want[64], got[GS_G9_BUF];
    snprintf(want, sizeof want, "%.9g", v);
    int len = gs_format_g9(got, v);
    if (strcmp(want, got) || len != (int)strlen(want)) {
        if (mismatches++ < 10) print_error("%a: snprintf '%s', gs_format_g9 '%s' (%d)\n", v, want, got, len);
    }
}

static void check_around(double v)
{
    check(v);
    check(-v);
    check(nextafter(v, INFINITY));
    check(nextafter(v, -INFINITY));
}

/* splitmix64: a fixed, seeded sequence */
static uint64_t next_u64(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static void test_random_bits(void **state)
{
    (void)state;
    uint64_t s = 1;
    mismatches = 0;
    for (int i = 0; i < 100000; i++) {
        uint64_t b = next_u64(&s);
        double v;
        memcpy(&v, &b, sizeof v);
        if (!isnan(v)) check(v);
    }
    assert_int_equal(mismatches, 0);
}

static void test_run_magnitudes(void **state)
{
    (void)state;
    uint64_t s = 2;
    mismatches = 0;
    for (int i = 0; i < 100000; i++) {
        /* log-uniform over 1e-12 .. 1e6, both signs: positions, speeds,
         * angles, tensions, elevations */
        double u = (double)(next_u64(&s) >> 11) / 9007199254740992.0;
        double v = pow(10.0, -12.0 + 18.0 * u);
        check((next_u64(&s) & 1) ? v : -v);
        /* times on the output grid */
        check(0.1 * (i % 20001));
    }
    assert_int_equal(mismatches, 0);
}

static void test_boundaries(void **state)
{
    (void)state;
    mismatches = 0;
    for (int e = -30; e <= 40; e++) {
        double p = pow(10.0, e);
        check_around(p);
        /* nine-digit ties and carries at this decade */
        check_around(1.000000005 * p);
        check_around(9.999999995 * p);
        check_around(9.9999999949999 * p);
        check_around(1.234567885 * p);
        check_around(5.000000015 * p);
        check_around(0.5 * p);
    }
    static const double special[] = {0.0,       -0.0,       INFINITY,    -INFINITY, DBL_MIN, DBL_MAX, DBL_TRUE_MIN,
                                     1e-320,    1e308,      0.1,         0.2,       0.3,     1.0 / 3, 2.0 / 3,
                                     123456789, 1234567895, 99999999.95, 0.0001,    0.00001, 1e9,     1e8};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++) check_around(special[i]);
    assert_int_equal(mismatches, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_bits),
        cmocka_unit_test(test_run_magnitudes),
        cmocka_unit_test(test_boundaries),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
