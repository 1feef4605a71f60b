/* test_validation: the paper's results that glidesim must reproduce, over
 * three seeds (tolerances allow for one 200 s sea not being another):
 * - longitudinal SG speed at condition A within 15 % of 0.161 m/s;
 * - Table 6 mean speeds within 20 %, yaw rates with the paper's signs and
 *   within 25 %, sway speeds with the paper's signs;
 * - wave height sets the speed (B/A > 1.5) but not the turning radius
 *   (A and B radii within 15 % of each other), radius 2.8 m / 1.9 m;
 * - the current moves the trajectory along xi in C and along eta in D;
 * - heading control holds the target to about a degree at A after the
 *   initial turn, and does worse at B. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../app/validation.h"

static gs_validation v;

static int setup(void **state)
{
    (void)state;
    gs_error err;
    return gs_validation_run(&v, "scenes/paper", 3, NULL, NULL, &err);
}

static void test_longitudinal_speed(void **state)
{
    (void)state;
    assert_true(fabs(v.longitudinal_u.mean / GS_PAPER_LONGITUDINAL_U - 1.0) < 0.15);
}

static void test_table6(void **state)
{
    (void)state;
    for (int c = 0; c < GS_VAL_CONDITIONS; c++)
        for (int p = 0; p < GS_VAL_PHASES; p++) {
            const gs_val_turning *t = &v.turning[c][p];
            const gs_paper_turning *q = &GS_PAPER_TABLE6[c][p];
            assert_true(fabs(t->u_mean.mean / q->u_mean - 1.0) < 0.20);
            assert_true(t->r_mean.mean * q->r_mean > 0.0);
            assert_true(fabs(t->r_mean.mean / q->r_mean - 1.0) < 0.25);
            assert_true(t->v_mean.mean * q->v_mean > 0.0);
        }
}

static void test_radius_and_speed_ratio(void **state)
{
    (void)state;
    const gs_val_turning *A = v.turning[0], *B = v.turning[1];
    assert_true(B[0].u_mean.mean / A[0].u_mean.mean > 1.5);
    for (int p = 0; p < 2; p++) assert_true(fabs(B[p].radius_m.mean / A[p].radius_m.mean - 1.0) < 0.15);
    assert_true(fabs(A[0].radius_m.mean - 2.8) < 0.4);
    assert_true(fabs(A[1].radius_m.mean - 1.9) < 0.3);
}

static void test_current_drift(void **state)
{
    (void)state;
    /* C: current toward 0 deg moves the loops north of B's; D: toward 90 deg, east */
    double dn_c = v.centroid_north_m[2].mean - v.centroid_north_m[1].mean;
    double de_c = v.centroid_east_m[2].mean - v.centroid_east_m[1].mean;
    double dn_d = v.centroid_north_m[3].mean - v.centroid_north_m[1].mean;
    double de_d = v.centroid_east_m[3].mean - v.centroid_east_m[1].mean;
    assert_true(dn_c > 5.0 && fabs(de_c) < dn_c / 2);
    assert_true(de_d > 5.0 && fabs(dn_d) < de_d / 2);
}

static void test_heading_control(void **state)
{
    (void)state;
    assert_true(v.heading[0].sg_mae_settled_deg.mean < 1.5);
    assert_true(v.heading[1].sg_mae_deg.mean > v.heading[0].sg_mae_deg.mean);
    assert_true(v.heading[1].sf_mae_deg.mean > v.heading[0].sf_mae_deg.mean);
    assert_true(v.heading[1].mv_deg.mean > v.heading[0].mv_deg.mean);
    /* the float follows the glider through the umbilical, less precisely at B */
    assert_true(v.heading[1].sf_mae_deg.mean > v.heading[1].sg_mae_deg.mean);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_longitudinal_speed),     cmocka_unit_test(test_table6),
        cmocka_unit_test(test_radius_and_speed_ratio), cmocka_unit_test(test_current_drift),
        cmocka_unit_test(test_heading_control),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
