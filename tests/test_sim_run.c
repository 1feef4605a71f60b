/* test_sim_run: the driver — same desc and seed give a bit-identical record,
 * another seed a different one; a blow-up stops with the time and the
 * quantity; bad descs are rejected with the key; the record has one sample
 * per output period. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "constants.h"
#include "sim.h"

static gs_sim_desc turning(uint64_t seed)
{
    gs_sim_desc d = {.duration_s = 15.0,
                     .seed = seed,
                     .sea = {.hs_m = 1.25, .peak_frequency_rad_s = 0.84, .spreading_s = 3.0},
                     .current = {.speed_m_s = 0.1, .direction_rad = GS_PI / 2}};
    d.control.schedule_len = 2;
    d.control.schedule[0] = (gs_rudder_step){0.0, 20 * GS_DEG};
    d.control.schedule[1] = (gs_rudder_step){7.0, -50 * GS_DEG};
    return d;
}

static gs_record run(const gs_sim_desc *d, int *rc, gs_error *err)
{
    gs_sim *s = gs_sim_make(d, err);
    assert_non_null(s);
    gs_record r;
    gs_record_init(&r);
    *rc = gs_sim_run(s, &r, NULL, NULL, err);
    gs_sim_free(s);
    return r;
}

static void test_deterministic(void **state)
{
    (void)state;
    gs_sim_desc d1 = turning(5), d2 = turning(5), d3 = turning(6);
    gs_error err;
    int rc;
    gs_record a = run(&d1, &rc, &err), b = run(&d2, &rc, &err), c = run(&d3, &rc, &err);
    assert_int_equal(a.n, 151);
    assert_int_equal(a.n, b.n);
    assert_memory_equal(a.samples, b.samples, a.n * sizeof(gs_sample));
    assert_true(memcmp(a.samples, c.samples, a.n * sizeof(gs_sample)) != 0);
    assert_true(fabs(a.samples[10].t_s - 1.0) < 1e-12);
    gs_record_free(&a);
    gs_record_free(&b);
    gs_record_free(&c);
}

static void test_too_long_step_is_refused(void **state)
{
    (void)state;
    gs_sim_desc d = turning(1);
    d.dt_s = 0.05; /* omega dt = 138 rad/s x 0.05 s = 6.9 > 2.8 */
    gs_error err;
    assert_null(gs_sim_make(&d, &err));
    assert_string_equal(err.key, "sim.dt_s");
    assert_non_null(strstr(err.message, "sim.dt_s < 0.02"));
    d.dt_s = 0.02; /* 2.77: allowed */
    gs_sim *s = gs_sim_make(&d, &err);
    assert_non_null(s);
    gs_sim_free(s);
}

static void test_blow_up_is_reported(void **state)
{
    (void)state;
    gs_sim_desc d = turning(1);
    /* foils a thousand times too large: their heave damping (~rho A |v|) is
     * a stiff mode the step cannot resolve, though the cable's is fine */
    d.vehicle = gs_vehicle_paper();
    d.vehicle.sg.foil_area_m2 = 100.0;
    d.vehicle.sg.foil_count = 100;
    gs_error err = {0};
    int rc;
    gs_record r = run(&d, &rc, &err);
    assert_int_equal(rc, -1);
    assert_int_equal(err.kind, GS_ERR_DIVERGED);
    assert_non_null(strstr(err.message, "diverged at t ="));
    assert_true(err.key[0] != '\0');
    gs_record_free(&r);
}

static void test_bad_desc(void **state)
{
    (void)state;
    gs_error err;
    gs_sim_desc d = turning(1);
    d.duration_s = 0.0;
    assert_null(gs_sim_make(&d, &err));
    assert_string_equal(err.key, "sim.duration_s");
    d = turning(1);
    d.output_period_s = 0.015;
    assert_null(gs_sim_make(&d, &err));
    assert_string_equal(err.key, "sim.output_period_s");
    d = turning(1);
    d.current.speed_m_s = NAN;
    assert_null(gs_sim_make(&d, &err));
    assert_string_equal(err.key, "current.speed_m_s");
    d = turning(1);
    d.vehicle = gs_vehicle_paper();
    d.vehicle.sg.body.mass_kg = -1.0;
    assert_null(gs_sim_make(&d, &err));
    assert_string_equal(err.key, "vehicle.glider.mass_kg");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_too_long_step_is_refused),
        cmocka_unit_test(test_blow_up_is_reported),
        cmocka_unit_test(test_bad_desc),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
