/* test_wave_field: the discretised sea holds the spectrum's energy, its
 * elevation/slopes/kinematics are mutually consistent (finite differences
 * and linear theory), the batch evaluation equals the point one bit for bit,
 * and the seed alone decides the sea. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "constants.h"
#include "wave_field.h"

static gs_wave_field make(double hs, double wp, int n, uint64_t seed, double spread)
{
    gs_sea_desc d = {
        .hs_m = hs, .peak_frequency_rad_s = wp, .components = n, .direction_rad = 30.0 * GS_DEG, .spreading_s = spread};
    gs_wave_field wf;
    gs_error err;
    assert_int_equal(gs_wave_field_make(&wf, &d, seed, &err), 0);
    return wf;
}

static void test_discrete_energy_matches_hs(void **state)
{
    (void)state;
    gs_wave_field wf = make(1.25, 0.84, 256, 3, 0.0);
    double hs = 4.0 * sqrt(gs_wave_field_moment(&wf, 0));
    assert_true(fabs(hs / 1.25 - 1.0) < 0.02);
    gs_wave_field_free(&wf);
}

static void test_realised_hs_long_record(void **state)
{
    (void)state;
    /* 4 sigma of the elevation over 3000 s at a point, averaged over seeds */
    double sum = 0.0;
    for (uint64_t seed = 1; seed <= 4; seed++) {
        gs_wave_field wf = make(0.5, 1.0, 128, seed, 0.0);
        double s2 = 0.0;
        int n = 0;
        for (double t = 0.0; t < 3000.0; t += 0.5, n++) {
            double e = gs_wave_field_elevation(&wf, 0.0, 0.0, t);
            s2 += e * e;
        }
        sum += 4.0 * sqrt(s2 / n);
        gs_wave_field_free(&wf);
    }
    assert_true(fabs(sum / 4.0 / 0.5 - 1.0) < 0.04);
}

static void test_batch_equals_point(void **state)
{
    (void)state;
    gs_wave_field wf = make(1.25, 0.84, 300, 9, 4.0);
    double x[50], y[50], e[50], dx[50], dy[50];
    for (int i = 0; i < 50; i++) {
        x[i] = i * 3.7 - 80.0;
        y[i] = 40.0 - i * 1.3;
    }
    gs_wave_field_surface_batch(&wf, 50, x, y, 12.34, e, dx, dy);
    for (int i = 0; i < 50; i++) assert_true(e[i] == gs_wave_field_elevation(&wf, x[i], y[i], 12.34));
    /* slopes against central differences */
    double h = 1e-4;
    for (int i = 0; i < 50; i += 7) {
        double fx = (gs_wave_field_elevation(&wf, x[i] + h, y[i], 12.34) -
                     gs_wave_field_elevation(&wf, x[i] - h, y[i], 12.34)) /
                    (2 * h);
        double fy = (gs_wave_field_elevation(&wf, x[i], y[i] + h, 12.34) -
                     gs_wave_field_elevation(&wf, x[i], y[i] - h, 12.34)) /
                    (2 * h);
        assert_true(fabs(fx - dx[i]) < 1e-6);
        assert_true(fabs(fy - dy[i]) < 1e-6);
    }
    gs_wave_field_free(&wf);
}

static void test_kinematics_linear_theory(void **state)
{
    (void)state;
    gs_wave_field wf = make(1.0, 1.0, 64, 5, 0.0);
    double t = 7.5, h = 1e-4;
    gs_wave_kinematics k, kp, km;
    gs_wave_field_kinematics(&wf, 3.0, -2.0, 0.0, t, &k);
    /* at the surface w_down = -d(eta)/dt and p = rho g eta */
    double deta =
        (gs_wave_field_elevation(&wf, 3.0, -2.0, t + h) - gs_wave_field_elevation(&wf, 3.0, -2.0, t - h)) / (2 * h);
    assert_true(fabs(k.vel_m_s[2] + deta) < 1e-6);
    assert_true(fabs(k.pressure_pa - GS_RHO_KG_M3 * GS_G_M_S2 * gs_wave_field_elevation(&wf, 3.0, -2.0, t)) < 1e-6);
    /* acceleration is the time derivative of velocity */
    gs_wave_field_kinematics(&wf, 3.0, -2.0, 7.0, t + h, &kp);
    gs_wave_field_kinematics(&wf, 3.0, -2.0, 7.0, t - h, &km);
    gs_wave_field_kinematics(&wf, 3.0, -2.0, 7.0, t, &k);
    for (int i = 0; i < 3; i++) assert_true(fabs((kp.vel_m_s[i] - km.vel_m_s[i]) / (2 * h) - k.acc_m_s2[i]) < 1e-6);
    /* long-crested: horizontal velocity along the travel direction (30 deg) */
    assert_true(fabs(k.vel_m_s[1] - tan(30.0 * GS_DEG) * k.vel_m_s[0]) < 1e-12);
    gs_wave_field_free(&wf);
}

static void test_seed_decides(void **state)
{
    (void)state;
    gs_wave_field a = make(0.5, 1.0, 128, 11, 2.0), b = make(0.5, 1.0, 128, 11, 2.0), c = make(0.5, 1.0, 128, 12, 2.0);
    int differ = 0;
    for (int i = 0; i < 128; i++) {
        assert_true(a.phase_rad[i] == b.phase_rad[i] && a.omega_rad_s[i] == b.omega_rad_s[i] &&
                    a.dir_rad[i] == b.dir_rad[i]);
        differ += a.phase_rad[i] != c.phase_rad[i];
    }
    assert_true(differ > 120);
    /* random frequency inside each bin */
    for (int i = 0; i < 128; i++) {
        assert_true(a.omega_rad_s[i] >= i * a.d_omega_rad_s && a.omega_rad_s[i] < (i + 1) * a.d_omega_rad_s);
        assert_true(fabs(a.k_rad_m[i] - a.omega_rad_s[i] * a.omega_rad_s[i] / GS_G_M_S2) < 1e-15);
    }
    gs_wave_field_free(&a);
    gs_wave_field_free(&b);
    gs_wave_field_free(&c);
}

static void test_calm_and_bad_input(void **state)
{
    (void)state;
    gs_wave_field wf = make(0.0, 1.0, 128, 1, 0.0);
    assert_int_equal(wf.n, 0);
    assert_true(gs_wave_field_elevation(&wf, 1.0, 2.0, 3.0) == 0.0);
    gs_wave_field_free(&wf);
    gs_sea_desc d = {.hs_m = -1.0};
    gs_error err;
    assert_int_equal(gs_wave_field_make(&wf, &d, 1, &err), -1);
    assert_string_equal(err.key, "sea.hs_m");
    d = (gs_sea_desc){.hs_m = 1.0, .components = 5000};
    assert_int_equal(gs_wave_field_make(&wf, &d, 1, &err), -1);
    assert_string_equal(err.key, "sea.components");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_discrete_energy_matches_hs),
        cmocka_unit_test(test_realised_hs_long_record),
        cmocka_unit_test(test_batch_equals_point),
        cmocka_unit_test(test_kinematics_linear_theory),
        cmocka_unit_test(test_seed_decides),
        cmocka_unit_test(test_calm_and_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
