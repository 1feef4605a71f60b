/* test_rao_lazy: the box RAO table fills a heading row when it is first read
 * (sim/rao.h). Every row read in any order, long- and short-crested, equals
 * bit for bit the closed form gs_rao_box times the amplitude, i.e. what the
 * whole table built at once held; the forces from it equal the reference sum
 * over the closed form; and reading one heading leaves the others unbuilt. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "constants.h"
#include "rao.h"

static int rows_built(const gs_rao_table *t)
{
    int n = 0;
    for (int h = 0; h < t->n_head; h++) n += t->row_ready[h];
    return n;
}

static void expect_row_exact(const gs_rao_table *t, const gs_wave_field *wf, const gs_vehicle *v, int h)
{
    for (int m = 0; m < GS_MODES; m++) {
        const double *re = gs_rao_row_re(t, h, m), *im = gs_rao_row_im(t, h, m);
        for (int i = 0; i < wf->n; i++) {
            double r[GS_MODES], s[GS_MODES];
            gs_rao_box(wf->omega_rad_s[i], h * t->d_head_rad, v, 1, r, s);
            double want_re = r[m] * wf->amp_m[i], want_im = s[m] * wf->amp_m[i];
            if (memcmp(&re[i], &want_re, sizeof(double)) || memcmp(&im[i], &want_im, sizeof(double)))
                fail_msg("row %d mode %d comp %d: %.17g %.17g, closed form %.17g %.17g", h, m, i, re[i], im[i], want_re,
                         want_im);
        }
    }
}

static void check_sea(double spreading_s)
{
    gs_sea_desc sd = {.hs_m = 1.25, .peak_frequency_rad_s = 0.84, .components = 64, .spreading_s = spreading_s};
    gs_wave_field wf;
    gs_error err;
    assert_int_equal(gs_wave_field_make(&wf, &sd, 7, &err), 0);
    gs_vehicle v = gs_vehicle_paper();
    gs_rao_table t;
    assert_int_equal(gs_rao_table_make_box(&t, &wf, &v, 1, &err), 0);
    assert_int_equal(t.one_direction, spreading_s == 0.0);
    assert_int_equal(rows_built(&t), 0);

    /* forces at one float heading: for a long-crested sea only the two rows
     * around the relative heading are built */
    double cph[64], sph[64], f[GS_MODES];
    for (int i = 0; i < wf.n; i++) {
        cph[i] = cos(0.3 * i);
        sph[i] = sin(0.3 * i);
    }
    double psi = 0.7;
    gs_rao_forces(&t, &wf, psi, cph, sph, f);
    if (t.one_direction) assert_int_equal(rows_built(&t), 2);
    /* the reference: heading-interpolated closed form, summed directly */
    for (int m = 0; m < GS_MODES; m++) {
        double ref = 0.0;
        for (int i = 0; i < wf.n; i++) {
            int h0, h1;
            double w1, r0[GS_MODES], s0[GS_MODES], r1[GS_MODES], s1[GS_MODES];
            gs_rao_head_weights(&t, wf.dir_rad[i] - psi, &h0, &h1, &w1);
            gs_rao_box(wf.omega_rad_s[i], h0 * t.d_head_rad, &v, 1, r0, s0);
            gs_rao_box(wf.omega_rad_s[i], h1 * t.d_head_rad, &v, 1, r1, s1);
            double re = wf.amp_m[i] * ((1 - w1) * r0[m] + w1 * r1[m]);
            double im = wf.amp_m[i] * ((1 - w1) * s0[m] + w1 * s1[m]);
            ref += re * cph[i] - im * sph[i];
        }
        assert_true(fabs(f[m] - ref) <= 1e-9 * (1.0 + fabs(ref)));
    }

    /* every row, in a scrambled order (37 is prime to 180) */
    for (int k = 0; k < t.n_head; k++) expect_row_exact(&t, &wf, &v, (k * 37) % t.n_head);
    assert_int_equal(rows_built(&t), t.n_head);
    gs_rao_table_free(&t);
    gs_wave_field_free(&wf);
}

static void test_long_crested(void **state)
{
    (void)state;
    check_sea(0.0);
}

static void test_short_crested(void **state)
{
    (void)state;
    check_sea(4.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_crested),
        cmocka_unit_test(test_short_crested),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
