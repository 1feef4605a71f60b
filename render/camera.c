/* camera: camera placement per kind, and the matrices. */
#include <cglm/cglm.h>
#include <math.h>
#include <string.h>

#include "../sim/constants.h"
#include "camera.h"

static const char *const KIND_NAMES[GS_CAMERA_KIND_COUNT] = {"follow", "side", "top", "underwater", "umbilical"};

int gs_camera_kind_parse(const char *name, gs_camera_kind *out)
{
    if (!name || !name[0]) {
        *out = GS_CAMERA_FOLLOW;
        return 0;
    }
    for (int i = 0; i < GS_CAMERA_KIND_COUNT; i++)
        if (!strcmp(name, KIND_NAMES[i])) {
            *out = (gs_camera_kind)i;
            return 0;
        }
    return -1;
}

const char *gs_camera_kind_name(gs_camera_kind kind)
{
    return (int)kind >= 0 && (int)kind < GS_CAMERA_KIND_COUNT ? KIND_NAMES[kind] : "?";
}

void gs_ned_to_gl(double n, double e, double d, double out[3])
{
    out[0] = e;
    out[1] = -d;
    out[2] = -n;
}

/* Defaults per kind: distance, elevation, azimuth (deg), fov (deg). */
static void kind_defaults(gs_camera_kind k, double *dist, double *elev, double *azim, double *fov)
{
    switch (k) {
        case GS_CAMERA_SIDE:
            *dist = 24;
            *elev = 12;
            *azim = 90;
            *fov = 38;
            break;
        case GS_CAMERA_TOP:
            *dist = 30;
            *elev = 89.9;
            *azim = 180;
            *fov = 50;
            break;
        case GS_CAMERA_UNDERWATER:
            *dist = 13;
            *elev = -28;
            *azim = 125;
            *fov = 55;
            break;
        case GS_CAMERA_UMBILICAL:
            *dist = 0; /* from the cable's length, in gs_camera_init */
            *elev = -4;
            *azim = 90;
            *fov = 40;
            break;
        default:
            *dist = 17;
            *elev = 22;
            *azim = 150;
            *fov = 45;
            break;
    }
}

/* Every point of a cable of length L (stretched by at most 10 %) between
 * ends a and b satisfies |p - a| + |p - b| <= 1.1 L, so it lies within
 * 0.55 L of the ends' midpoint, whatever its shape; the attachments sit
 * within 0.35 m of the bodies' reference points, and the bodies' meshes
 * (float with mast, glider with foils) reach 1.35 m from them. */
double gs_camera_umbilical_radius_m(double cable_length_m) { return 0.55 * cable_length_m + 1.35; }

/* Default distance of the umbilical camera: a sphere of radius R seen from
 * distance d subtends a cone of half-angle asin(R / d), so it fits the
 * narrower of the two fields of view when d = R / sin(fov / 2). */
static double umbilical_distance(const gs_camera_desc *d, double aspect)
{
    double half_v = 0.5 * d->fov_deg * GS_DEG;
    double half_h = atan(tan(half_v) * aspect);
    double half = half_v < half_h ? half_v : half_h;
    return gs_camera_umbilical_radius_m(d->cable_length_m) / sin(half);
}

void gs_camera_init(gs_camera *cam, const gs_camera_desc *desc, int width, int height)
{
    memset(cam, 0, sizeof *cam);
    cam->desc = *desc;
    double d, e, a, f;
    kind_defaults(desc->kind, &d, &e, &a, &f);
    if (cam->desc.distance_m <= 0) cam->desc.distance_m = d;
    if (cam->desc.elevation_deg == 0) cam->desc.elevation_deg = e;
    if (cam->desc.azimuth_deg == 0) cam->desc.azimuth_deg = a;
    if (cam->desc.fov_deg <= 0) cam->desc.fov_deg = f;
    if (cam->desc.heading_tau_s <= 0) cam->desc.heading_tau_s = 4.0;
    if (cam->desc.cable_length_m <= 0) cam->desc.cable_length_m = 7.0;
    cam->aspect = height > 0 ? (double)width / height : 1.0;
    if (cam->desc.distance_m <= 0) cam->desc.distance_m = umbilical_distance(&cam->desc, cam->aspect);
}

void gs_camera_reset(gs_camera *cam) { cam->have_heading = 0; }

static double wrap_pi(double a)
{
    while (a > GS_PI) a -= 2 * GS_PI;
    while (a < -GS_PI) a += 2 * GS_PI;
    return a;
}

/* The heading the camera frame turns with: the float's, low-passed so that
 * the view does not shake with every yaw oscillation. */
static double smoothed_heading(gs_camera *cam, const gs_sample *s)
{
    double h = s->sf.heading_rad;
    if (!cam->have_heading || s->t_s < cam->last_t_s) {
        cam->heading_rad = h;
        cam->have_heading = 1;
    } else {
        double dt = s->t_s - cam->last_t_s;
        double w = dt / (cam->desc.heading_tau_s + dt);
        cam->heading_rad = wrap_pi(cam->heading_rad + w * wrap_pi(h - cam->heading_rad));
    }
    cam->last_t_s = s->t_s;
    return cam->heading_rad;
}

void gs_camera_update(gs_camera *cam, const gs_sample *s)
{
    double heading = smoothed_heading(cam, s);
    double tn, te, td; /* target, NED */
    switch (cam->desc.kind) {
        case GS_CAMERA_SIDE:
        case GS_CAMERA_UNDERWATER:
        case GS_CAMERA_UMBILICAL:
            /* the vertical plane between float and glider */
            tn = 0.5 * (s->sf.north_m + s->sg.north_m);
            te = 0.5 * (s->sf.east_m + s->sg.east_m);
            td = 0.5 * (s->sf.down_m + s->sg.down_m);
            break;
        case GS_CAMERA_TOP:
            tn = s->sf.north_m;
            te = s->sf.east_m;
            td = 0.0;
            break;
        default:
            /* a little below the float so the cable's top half is in view */
            tn = s->sf.north_m;
            te = s->sf.east_m;
            td = 1.5;
            break;
    }
    double bearing = heading + cam->desc.azimuth_deg * GS_DEG;
    double el = cam->desc.elevation_deg * GS_DEG, dist = cam->desc.distance_m;
    double en = tn + dist * cos(el) * cos(bearing);
    double ee = te + dist * cos(el) * sin(bearing);
    double ed = td - dist * sin(el);
    /* the umbilical view is an underwater one: keep the eye below the wave
     * troughs of a rough sea (moving it down only lengthens the distance to
     * the target, so the framing still holds) */
    if (cam->desc.kind == GS_CAMERA_UMBILICAL && ed < 2.0) ed = 2.0;
    gs_ned_to_gl(tn, te, td, cam->target_gl);
    gs_ned_to_gl(en, ee, ed, cam->eye_gl);

    vec3 eye = {0, 0, 0}, centre, up = {0, 1, 0};
    for (int i = 0; i < 3; i++) centre[i] = (float)(cam->target_gl[i] - cam->eye_gl[i]);
    if (fabs(cam->desc.elevation_deg) > 80.0) {
        /* looking (nearly) straight down: north up, like a chart, so that
         * the trajectory reads as in a plot */
        double fw[3];
        gs_ned_to_gl(1.0, 0.0, 0.0, fw);
        up[0] = (float)fw[0];
        up[1] = 0.0f;
        up[2] = (float)fw[2];
    }
    glm_lookat(eye, centre, up, cam->view);
    /* near plane 0.2 m: the float and sea close to the camera; far plane past
     * the sea mesh */
    glm_perspective((float)(cam->desc.fov_deg * GS_DEG), (float)cam->aspect, 0.2f, 6000.0f, cam->proj);
    glm_mat4_mul(cam->proj, cam->view, cam->view_proj);
}

int gs_camera_project(const gs_camera *cam, int width, int height, double n, double e, double d, double *px, double *py)
{
    double p[3];
    gs_ned_to_gl(n, e, d, p);
    vec4 rel = {(float)(p[0] - cam->eye_gl[0]), (float)(p[1] - cam->eye_gl[1]), (float)(p[2] - cam->eye_gl[2]), 1.0f};
    vec4 clip;
    glm_mat4_mulv((vec4 *)cam->view_proj, rel, clip);
    if (clip[3] <= 0.0f) return 0;
    double ndc_x = clip[0] / clip[3], ndc_y = clip[1] / clip[3];
    *px = (ndc_x * 0.5 + 0.5) * width;
    *py = (1.0 - (ndc_y * 0.5 + 0.5)) * height;
    return 1;
}
