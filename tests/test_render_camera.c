/* test_render_camera: the umbilical camera's framing, from the camera
 * matrices alone (no GL). For float-glider configurations from hanging
 * straight down to trailing far aft, headings all round and several frame
 * shapes, every point a cable of the given length can reach (the extreme
 * points |p - a| + |p - b| = 1.1 L in many directions, i.e. 10 % stretch)
 * and the corners of both bodies' meshes project inside the viewport; the
 * framing is not trivially loose (a hanging cable spans a good part of the
 * frame height); the camera is under water and abeam; it follows the
 * vehicle. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "../render/camera.h"
#include "../sim/constants.h"

typedef struct config {
    double sg_north_m, sg_east_m, sg_down_m; /* glider relative to the float */
    double heading_deg;
    double sf_down_m;
} config;

static const config CONFIGS[] = {
    {0.0, 0.0, 7.0, 0.0, 0.0},      /* hanging straight down */
    {-3.5, 0.0, 6.06, 30.0, -0.8},  /* trailing 30 deg, float on a crest */
    {-6.9, 0.0, 1.0, 135.0, 0.5},   /* towed almost flat (extreme) */
    {0.0, 0.0, 3.0, -90.0, 0.0},    /* slack: glider risen 4 m */
    {2.0, 3.0, 6.0, 250.0, 0.3},    /* glider off to one side */
    {-0.3, 0.2, 7.07, 359.0, -1.2}, /* taut, stretched 1 % */
};

static gs_sample sample_for(const config *c, double base_north_m, double base_east_m)
{
    gs_sample s;
    memset(&s, 0, sizeof s);
    s.t_s = 10.0;
    s.sf.north_m = base_north_m;
    s.sf.east_m = base_east_m;
    s.sf.down_m = c->sf_down_m;
    s.sf.heading_rad = c->heading_deg * GS_DEG;
    s.sg.north_m = base_north_m + c->sg_north_m;
    s.sg.east_m = base_east_m + c->sg_east_m;
    s.sg.down_m = c->sf_down_m + c->sg_down_m;
    s.sg.heading_rad = s.sf.heading_rad;
    return s;
}

static int inside(const gs_camera *cam, int w, int h, const double p[3])
{
    double x, y;
    if (!gs_camera_project(cam, w, h, p[0], p[1], p[2], &x, &y)) return 0;
    return x >= 0 && x <= w && y >= 0 && y <= h;
}

/* Points on the ellipsoid |p - a| + |p - b| = 1.1 L around the chord a-b
 * (the farthest a cable of length L stretched 10 % can reach), in 26 x 13
 * directions; returns how many are outside the frame. */
static int ellipsoid_outside(const gs_camera *cam, int w, int h, const double a[3], const double b[3], double len)
{
    double m[3], ax[3], c = 0;
    for (int i = 0; i < 3; i++) {
        m[i] = 0.5 * (a[i] + b[i]);
        ax[i] = 0.5 * (b[i] - a[i]);
        c += ax[i] * ax[i];
    }
    c = sqrt(c); /* half focal distance */
    double sa = 0.55 * len, sb = sqrt(sa * sa - c * c);
    double u[3] = {1, 0, 0};
    if (c > 1e-9)
        for (int i = 0; i < 3; i++) u[i] = ax[i] / c;
    /* two unit vectors perpendicular to u */
    double t[3] = {fabs(u[0]) < 0.9 ? 1.0 : 0.0, fabs(u[0]) < 0.9 ? 0.0 : 1.0, 0.0};
    double v[3] = {u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]};
    double vn = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++) v[i] /= vn;
    double wv[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    int out = 0;
    for (int i = 0; i <= 12; i++) {
        double th = GS_PI * i / 12.0;
        for (int j = 0; j < 26; j++) {
            double ph = 2.0 * GS_PI * j / 26.0, p[3];
            for (int k = 0; k < 3; k++)
                p[k] = m[k] + sa * cos(th) * u[k] + sb * sin(th) * (cos(ph) * v[k] + sin(ph) * wv[k]);
            out += !inside(cam, w, h, p);
        }
    }
    return out;
}

/* Corners of a body's bounding box (body x forward, y starboard, z down)
 * at NED point o with heading psi; returns how many are outside. */
static int box_outside(const gs_camera *cam, int w, int h, const double o[3], double psi, const double lo[3],
                       const double hi[3])
{
    int out = 0;
    for (int k = 0; k < 8; k++) {
        double bx = k & 1 ? hi[0] : lo[0], by = k & 2 ? hi[1] : lo[1], bz = k & 4 ? hi[2] : lo[2];
        double p[3] = {o[0] + bx * cos(psi) - by * sin(psi), o[1] + bx * sin(psi) + by * cos(psi), o[2] + bz};
        out += !inside(cam, w, h, p);
    }
    return out;
}

static void check_framing(int w, int h, double fov_deg, double len)
{
    for (size_t i = 0; i < sizeof CONFIGS / sizeof CONFIGS[0]; i++) {
        gs_camera cam;
        gs_camera_desc d = {.kind = GS_CAMERA_UMBILICAL, .fov_deg = fov_deg, .cable_length_m = len};
        gs_camera_init(&cam, &d, w, h);
        gs_sample s = sample_for(&CONFIGS[i], 1000.0, -250.0);
        gs_camera_update(&cam, &s);
        /* attachments: float keel, glider tow-strut clamp (renderer.c) */
        double a[3] = {s.sf.north_m, s.sf.east_m, s.sf.down_m + 0.05};
        double psi = s.sg.heading_rad;
        double b[3] = {s.sg.north_m + 0.25 * cos(psi), s.sg.east_m + 0.25 * sin(psi), s.sg.down_m - 0.33};
        double scale = len / 7.0; /* the configurations are for a 7 m cable */
        if (scale != 1.0) {
            for (int k = 0; k < 3; k++) b[k] = a[k] + (b[k] - a[k]) * scale;
            s.sg.north_m = b[0] - 0.25 * cos(psi);
            s.sg.east_m = b[1] - 0.25 * sin(psi);
            s.sg.down_m = b[2] + 0.33;
            gs_camera_update(&cam, &s);
        }
        assert_int_equal(ellipsoid_outside(&cam, w, h, a, b, len), 0);
        /* mesh extents (assets/models): hull and deck with the mast from the
         * keel (0.05 m below the float's point) up 0.8 m; frame and foils */
        double sf_o[3] = {s.sf.north_m, s.sf.east_m, s.sf.down_m + 0.05};
        double sf_lo[3] = {-1.05, -0.30, -0.80}, sf_hi[3] = {1.05, 0.30, 0.0};
        double sg_o[3] = {s.sg.north_m, s.sg.east_m, s.sg.down_m};
        double sg_lo[3] = {-1.0, -0.65, -0.36}, sg_hi[3] = {1.05, 0.65, 0.06};
        assert_int_equal(box_outside(&cam, w, h, sf_o, s.sf.heading_rad, sf_lo, sf_hi), 0);
        assert_int_equal(box_outside(&cam, w, h, sg_o, s.sg.heading_rad, sg_lo, sg_hi), 0);
    }
}

static void test_whole_cable_in_frame(void **state)
{
    (void)state;
    check_framing(1280, 720, 0, 7.0); /* 16:9, default field of view */
    check_framing(320, 180, 0, 7.0);
    check_framing(426, 360, 0, 7.0); /* a side panel, nearly square */
    check_framing(180, 320, 0, 7.0); /* portrait: the width limits */
    check_framing(640, 360, 25, 7.0);
    check_framing(640, 360, 0, 20.0); /* a longer cable is framed too */
}

/* Not trivially loose: a cable hanging straight down spans more than 40 %
 * of the frame height (the bound is 2 x 3.85 m of 2 x 5.2 m radius). */
static void test_framing_is_tight(void **state)
{
    (void)state;
    gs_camera cam;
    gs_camera_desc d = {.kind = GS_CAMERA_UMBILICAL};
    gs_camera_init(&cam, &d, 1280, 720);
    gs_sample s = sample_for(&CONFIGS[0], 0.0, 0.0);
    gs_camera_update(&cam, &s);
    double x0, y0, x1, y1;
    assert_true(gs_camera_project(&cam, 1280, 720, 0.0, 0.0, 0.05, &x0, &y0));
    assert_true(gs_camera_project(&cam, 1280, 720, 0.0, 0.0, 6.67, &x1, &y1));
    assert_true(y1 - y0 > 0.4 * 720);
    assert_true(fabs(x1 - x0) < 2.0); /* vertical stays vertical from the beam */
}

/* Under water, abeam (looking at right angles to the heading), and it
 * follows the vehicle: moving both bodies moves the eye by the same. */
static void test_under_water_abeam_following(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof CONFIGS / sizeof CONFIGS[0]; i++) {
        gs_camera a, b;
        gs_camera_desc d = {.kind = GS_CAMERA_UMBILICAL};
        gs_camera_init(&a, &d, 640, 360);
        gs_camera_init(&b, &d, 640, 360);
        gs_sample s0 = sample_for(&CONFIGS[i], 0.0, 0.0), s1 = sample_for(&CONFIGS[i], 523.0, -77.0);
        gs_camera_update(&a, &s0);
        gs_camera_update(&b, &s1);
        assert_true(a.eye_gl[1] <= -2.0); /* GL y is up */
        double vx = a.target_gl[0] - a.eye_gl[0], vz = a.target_gl[2] - a.eye_gl[2];
        double fwd[3];
        gs_ned_to_gl(cos(s0.sf.heading_rad), sin(s0.sf.heading_rad), 0.0, fwd);
        assert_true(fabs(vx * fwd[0] + vz * fwd[2]) < 1e-9 * (fabs(vx) + fabs(vz)) + 1e-9);
        double moved[3];
        gs_ned_to_gl(523.0, -77.0, 0.0, moved);
        for (int k = 0; k < 3; k++) assert_true(fabs(b.eye_gl[k] - a.eye_gl[k] - moved[k]) < 1e-9);
    }
    gs_camera_kind k;
    assert_int_equal(gs_camera_kind_parse("umbilical", &k), 0);
    assert_int_equal(k, GS_CAMERA_UMBILICAL);
    assert_string_equal(gs_camera_kind_name(GS_CAMERA_UMBILICAL), "umbilical");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_whole_cable_in_frame),
        cmocka_unit_test(test_framing_is_tight),
        cmocka_unit_test(test_under_water_abeam_following),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
