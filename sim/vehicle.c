/* vehicle: the paper's vehicle (Table 2) and its checks; see vehicle.h.
 * Numbers that the paper leaves open are marked "choice" and explained in
 * docs/model.md; assets/vehicles/paper_2025.yaml repeats them. */
#include "vehicle.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "constants.h"

/* NACA0012, Sheldahl & Klimas (1981) SAND80-2114, Re = 1.6e5 for 0-27 deg,
 * the Re-independent 30-180 deg table (physics notes (e); 145 deg = -0.91). */
static const double NACA0012[][3] = {
    {0, 0, 0.0103},       {1, 0.11, 0.0104},    {2, 0.22, 0.0108},   {3, 0.33, 0.0114},   {4, 0.44, 0.0124},
    {5, 0.55, 0.014},     {6, 0.66, 0.0152},    {7, 0.746, 0.017},   {8, 0.8274, 0.0185}, {9, 0.8527, 0.0203},
    {10, 0.1325, 0.0188}, {11, 0.1095, 0.076},  {12, 0.1533, 0.134}, {13, 0.203, 0.152},  {14, 0.2546, 0.171},
    {15, 0.3082, 0.19},   {16, 0.362, 0.21},    {17, 0.42, 0.231},   {18, 0.4768, 0.252}, {19, 0.5322, 0.274},
    {20, 0.587, 0.297},   {21, 0.6414, 0.32},   {22, 0.6956, 0.344}, {23, 0.7497, 0.369}, {24, 0.8034, 0.394},
    {25, 0.8572, 0.42},   {26, 0.9109, 0.446},  {27, 0.9646, 0.473}, {30, 0.915, 0.57},   {35, 1.02, 0.745},
    {40, 1.075, 0.92},    {45, 1.085, 1.075},   {50, 1.04, 1.215},   {55, 0.965, 1.345},  {60, 0.875, 1.47},
    {65, 0.765, 1.575},   {70, 0.65, 1.665},    {75, 0.515, 1.735},  {80, 0.37, 1.78},    {85, 0.22, 1.8},
    {90, 0.07, 1.8},      {95, -0.07, 1.78},    {100, -0.22, 1.75},  {105, -0.37, 1.7},   {110, -0.51, 1.635},
    {115, -0.625, 1.555}, {120, -0.735, 1.465}, {125, -0.84, 1.35},  {130, -0.91, 1.225}, {135, -0.945, 1.085},
    {140, -0.945, 0.925}, {145, -0.91, 0.755},  {150, -0.85, 0.575}, {155, -0.74, 0.42},  {160, -0.66, 0.32},
    {165, -0.675, 0.23},  {170, -0.85, 0.14},   {175, -0.69, 0.055}, {180, 0, 0.025},
};

static gs_polar naca0012(void)
{
    gs_polar p = {0};
    p.n = (int)(sizeof NACA0012 / sizeof NACA0012[0]);
    for (int i = 0; i < p.n; i++) {
        p.alpha_rad[i] = NACA0012[i][0] * GS_DEG;
        p.cl[i] = NACA0012[i][1];
        p.cd[i] = NACA0012[i][2];
    }
    return p;
}

gs_vehicle gs_vehicle_paper(void)
{
    gs_vehicle v = {0};
    v.sf.body = (gs_body_params){
        .mass_kg = 60.0,
        .izz_kg_m2 = 16.2,
        .added_mass_surge_kg = 3.0,
        .added_mass_sway_kg = 120.0,
        .added_mass_heave_kg = 84.0, /* Table 2 (the text's 2.1 m_F would be 126) */
        .added_inertia_yaw_kg_m2 = 48.0,
        .drag_surge_kg_m = 34.3,
        .drag_sway_kg_m = 238.0,
        .drag_heave_kg_m = 0.0,
        .drag_yaw_kg_m2 = 110.0,
        .length_m = 2.1,
        .beam_m = 0.6,
    };
    v.sf.waterplane_area_m2 = 1.166;
    v.sf.hull_depth_m = 0.16;
    v.sf.heave_damping_n_s_m = 0.0;
    v.sg.body = (gs_body_params){
        .mass_kg = 41.0,
        .izz_kg_m2 = 11.75,
        .added_mass_surge_kg = 4.1,
        .added_mass_sway_kg = 49.1,
        .added_mass_heave_kg = 86.1,
        .added_inertia_yaw_kg_m2 = 1.175,
        .drag_surge_kg_m = 85.2,
        .drag_sway_kg_m = 370.0,
        .drag_heave_kg_m = 2550.0,
        .drag_yaw_kg_m2 = 180.0,
        .length_m = 1.9,
        .beam_m = 0.4,
    };
    v.sg.wet_weight_n = 239.0;
    v.sg.foil_count = 12;
    v.sg.foil_area_m2 = 0.113;          /* choice: per foil */
    v.sg.foil_stop_rad = 29.0 * GS_DEG; /* choice: calibrated at condition A */
    v.sg.foil_polar = naca0012();
    v.sg.rudder_area_m2 = 0.035;
    v.sg.rudder_arm_m = 0.9;
    v.sg.rudder_lift_slope_per_rad = 7.8; /* choice: calibrated at condition A */
    v.sg.rudder_cd0 = 0.02;
    v.sg.rudder_cd_k = 0.05;
    v.umbilical = (gs_umbilical_params){
        .model = GS_UMBILICAL_SPRING,
        .stiffness_n_m = 5e5,
        .length_m = 7.0,
        .arm_sf_m = 0.16,
        .arm_sg_m = 0.27,
        .wet_weight_n_m = 0.0,
    };
    return v;
}

double gs_vehicle_sf_static_draft_m(const gs_vehicle *v)
{
    double load =
        v->sf.body.mass_kg * GS_G_M_S2 + v->sg.wet_weight_n + v->umbilical.wet_weight_n_m * v->umbilical.length_m;
    return load / (GS_RHO_KG_M3 * GS_G_M_S2 * v->sf.waterplane_area_m2);
}

typedef struct field_check {
    const char *key;
    double value;
    double lo, hi; /* allowed closed range */
} field_check;

static int check_fields(const field_check *f, size_t n, const char *prefix, gs_error *err)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(f[i].value) || f[i].value < f[i].lo || f[i].value > f[i].hi) {
            char key[128];
            snprintf(key, sizeof key, "vehicle.%s%s", prefix, f[i].key);
            return gs_error_set(err, GS_ERR_INPUT, NULL, 0, key, "must be in [%g, %g], got %.10g", f[i].lo, f[i].hi,
                                f[i].value);
        }
    return 0;
}

static int check_body(const gs_body_params *b, const char *prefix, gs_error *err)
{
    const field_check f[] = {
        {"mass_kg", b->mass_kg, 1e-3, 1e5},
        {"izz_kg_m2", b->izz_kg_m2, 1e-4, 1e6},
        {"added_mass_surge_kg", b->added_mass_surge_kg, 0, 1e6},
        {"added_mass_sway_kg", b->added_mass_sway_kg, 0, 1e6},
        {"added_mass_heave_kg", b->added_mass_heave_kg, 0, 1e6},
        {"added_inertia_yaw_kg_m2", b->added_inertia_yaw_kg_m2, 0, 1e6},
        {"drag_surge_kg_m", b->drag_surge_kg_m, 0, 1e6},
        {"drag_sway_kg_m", b->drag_sway_kg_m, 0, 1e6},
        {"drag_heave_kg_m", b->drag_heave_kg_m, 0, 1e6},
        {"drag_yaw_kg_m2", b->drag_yaw_kg_m2, 0, 1e6},
        {"length_m", b->length_m, 1e-3, 100},
        {"beam_m", b->beam_m, 1e-3, 100},
    };
    return check_fields(f, sizeof f / sizeof f[0], prefix, err);
}

int gs_vehicle_check(const gs_vehicle *v, gs_error *err)
{
    if (check_body(&v->sf.body, "float.", err) || check_body(&v->sg.body, "glider.", err)) return -1;
    const field_check f[] = {
        {"float.waterplane_area_m2", v->sf.waterplane_area_m2, 1e-4, 1e4},
        {"float.hull_depth_m", v->sf.hull_depth_m, 0, 100},
        {"float.heave_damping_n_s_m", v->sf.heave_damping_n_s_m, 0, 1e7},
        {"glider.wet_weight_n", v->sg.wet_weight_n, 0, 1e6},
        {"glider.foil_area_m2", v->sg.foil_area_m2, 0, 100},
        {"glider.foil_stop_deg", v->sg.foil_stop_rad / GS_DEG, 0, 90},
        {"glider.rudder_area_m2", v->sg.rudder_area_m2, 0, 100},
        {"glider.rudder_arm_m", v->sg.rudder_arm_m, 0, 100},
        {"glider.rudder_lift_slope_per_rad", v->sg.rudder_lift_slope_per_rad, 0, 100},
        {"glider.rudder_cd0", v->sg.rudder_cd0, 0, 10},
        {"glider.rudder_cd_k", v->sg.rudder_cd_k, 0, 10},
        {"umbilical.stiffness_n_m", v->umbilical.stiffness_n_m, 1, 1e9},
        {"umbilical.length_m", v->umbilical.length_m, 0.1, 1000},
        {"umbilical.arm_sf_m", v->umbilical.arm_sf_m, 0, 100},
        {"umbilical.arm_sg_m", v->umbilical.arm_sg_m, 0, 100},
        {"umbilical.wet_weight_n_m", v->umbilical.wet_weight_n_m, 0, 1e4},
    };
    if (check_fields(f, sizeof f / sizeof f[0], "", err)) return -1;
    if (v->sg.foil_count < 0 || v->sg.foil_count > 100)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "vehicle.glider.foil_count", "must be 0..100, got %d",
                            v->sg.foil_count);
    return gs_polar_check(&v->sg.foil_polar, "vehicle.glider.foil_polar_file", err);
}
