/* test_scene_vehicle: the shipped assets/vehicles/paper_2025.yaml holds
 * exactly the numbers of gs_vehicle_paper(), field by field (the lead may
 * recalibrate; this keeps the two in step), and the shipped NACA0012 CSV
 * equals the built-in polar. The file is read onto an all-zero vehicle, so
 * a field missing from the file shows up as 0 here. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "../scene/vehicle_file.h"
#include "../sim/vehicle.h"

#define SAME(field)                                                                                                    \
    do {                                                                                                               \
        if (got.field != want.field)                                                                                   \
            fail_msg("%s: file %.17g, gs_vehicle_paper() %.17g", #field, (double)got.field, (double)want.field);       \
    } while (0)
/* Angles go through degrees in the file: equal to rounding. */
#define CLOSE(field)                                                                                                   \
    do {                                                                                                               \
        if (fabs(got.field - want.field) > 1e-15)                                                                      \
            fail_msg("%s: file %.17g, gs_vehicle_paper() %.17g", #field, got.field, want.field);                       \
    } while (0)

#define SAME_BODY(b)                                                                                                   \
    SAME(b.mass_kg);                                                                                                   \
    SAME(b.izz_kg_m2);                                                                                                 \
    SAME(b.added_mass_surge_kg);                                                                                       \
    SAME(b.added_mass_sway_kg);                                                                                        \
    SAME(b.added_mass_heave_kg);                                                                                       \
    SAME(b.added_inertia_yaw_kg_m2);                                                                                   \
    SAME(b.drag_surge_kg_m);                                                                                           \
    SAME(b.drag_sway_kg_m);                                                                                            \
    SAME(b.drag_heave_kg_m);                                                                                           \
    SAME(b.drag_yaw_kg_m2);                                                                                            \
    SAME(b.length_m);                                                                                                  \
    SAME(b.beam_m)

static void test_file_equals_paper(void **state)
{
    (void)state;
    gs_vehicle_values vv;
    memset(&vv, 0, sizeof vv);
    gs_error err;
    memset(&err, 0, sizeof err);
    int rc = gs_vehicle_file_load(&vv, "assets/vehicles/paper_2025.yaml", &err);
    if (rc) fail_msg("%s:%d: %s: %s", err.file, err.line, err.key, err.message);
    rc = gs_vehicle_load_polar(&vv, &err);
    if (rc) fail_msg("%s:%d: %s: %s", err.file, err.line, err.key, err.message);
    gs_vehicle got = vv.v, want = gs_vehicle_paper();

    SAME_BODY(sf.body);
    SAME(sf.waterplane_area_m2);
    SAME(sf.hull_depth_m);
    SAME(sf.heave_damping_n_s_m);
    SAME_BODY(sg.body);
    SAME(sg.wet_weight_n);
    SAME(sg.foil_count);
    SAME(sg.foil_area_m2);
    CLOSE(sg.foil_stop_rad);
    SAME(sg.rudder_area_m2);
    SAME(sg.rudder_arm_m);
    SAME(sg.rudder_lift_slope_per_rad);
    SAME(sg.rudder_cd0);
    SAME(sg.rudder_cd_k);
    SAME(umbilical.model);
    SAME(umbilical.stiffness_n_m);
    SAME(umbilical.length_m);
    SAME(umbilical.arm_sf_m);
    SAME(umbilical.arm_sg_m);
    SAME(umbilical.wet_weight_n_m);

    assert_non_null(strstr(vv.polar_file, "polars/naca0012_sheldahl_klimas.csv"));
    assert_int_equal(got.sg.foil_polar.n, want.sg.foil_polar.n);
    for (int i = 0; i < got.sg.foil_polar.n; i++) {
        CLOSE(sg.foil_polar.alpha_rad[i]);
        SAME(sg.foil_polar.cl[i]);
        SAME(sg.foil_polar.cd[i]);
    }
}

/* Independent of both: a few numbers straight from the paper's Table 2 and
 * Sheldahl & Klimas, so a wrong edit of both copies is still caught. */
static void test_spot_values(void **state)
{
    (void)state;
    gs_vehicle_values vv;
    memset(&vv, 0, sizeof vv);
    gs_error err;
    assert_int_equal(gs_vehicle_file_load(&vv, "assets/vehicles/paper_2025.yaml", &err), 0);
    assert_int_equal(gs_vehicle_load_polar(&vv, &err), 0);
    assert_true(vv.v.sf.body.mass_kg == 60.0);
    assert_true(vv.v.sf.waterplane_area_m2 == 1.166);
    assert_true(vv.v.sg.body.mass_kg == 41.0);
    assert_true(vv.v.sg.wet_weight_n == 239.0);
    assert_true(vv.v.sg.foil_area_m2 == 0.113);
    assert_true(vv.v.sg.rudder_area_m2 == 0.035);
    assert_true(vv.v.umbilical.stiffness_n_m == 5e5);
    assert_true(vv.v.umbilical.length_m == 7.0);
    const gs_polar *p = &vv.v.sg.foil_polar;
    assert_int_equal(p->n, 28 + 31);  /* 0..27 by 1, 30..180 by 5 */
    assert_true(p->cl[9] == 0.8527);  /* 9 deg, Re 1.6e5, just before stall */
    assert_true(p->cl[10] == 0.1325); /* 10 deg: the stall cliff */
    for (int i = 0; i < p->n; i++)
        if (fabs(p->alpha_rad[i] - 145 * 3.14159265358979323846 / 180) < 1e-9) assert_true(p->cl[i] == -0.91);
    assert_true(p->cd[p->n - 1] == 0.025); /* 180 deg */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_file_equals_paper),
        cmocka_unit_test(test_spot_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
