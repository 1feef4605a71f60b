/* camera: the scene cameras (follow, side, top, underwater, umbilical) as a
 * position and orientation computed from the simulated state, and the view
 * and projection matrices (cglm) used to draw and to project points (tests
 * find the float on screen with the same matrices).
 *
 * GL world frame: X = east, Y = up, Z = south (right-handed), metres. Vertex
 * positions are uploaded relative to the camera (the camera sits at the GL
 * origin), so the view matrix is a pure rotation and float32 keeps
 * millimetres even kilometres from the start point. */
#ifndef GS_CAMERA_H
#define GS_CAMERA_H

#include "../sim/record.h"

typedef enum gs_camera_kind {
    GS_CAMERA_FOLLOW = 0,
    GS_CAMERA_SIDE,
    GS_CAMERA_TOP,
    GS_CAMERA_UNDERWATER,
    GS_CAMERA_UMBILICAL, /* beam-on, under water, the whole cable in frame */
    GS_CAMERA_KIND_COUNT
} gs_camera_kind;

typedef struct gs_camera_desc {
    gs_camera_kind kind;
    double distance_m;     /* 0 -> the kind's default */
    double elevation_deg;  /* 0 -> default; negative looks up from below */
    double azimuth_deg;    /* 0 -> default; bearing of the camera from the target,
                              relative to the float's (smoothed) heading */
    double fov_deg;        /* vertical field of view; 0 -> default */
    double heading_tau_s;  /* smoothing of the heading the camera follows; 0 -> 4 */
    double cable_length_m; /* umbilical camera: unstretched cable length it must
                              frame whatever the cable's shape; 0 -> 7 */
} gs_camera_desc;

typedef struct gs_camera {
    gs_camera_desc desc; /* defaults resolved */
    double eye_gl[3];    /* world position of the eye (GL frame) */
    double target_gl[3];
    float view[4][4]; /* rotation only (camera-relative positions) */
    float proj[4][4];
    float view_proj[4][4];
    double aspect;
    /* heading smoothing state */
    int have_heading;
    double heading_rad, last_t_s;
} gs_camera;

/* Parses follow | side | top | underwater | umbilical; -1 if unknown. */
int gs_camera_kind_parse(const char *name, gs_camera_kind *out);
const char *gs_camera_kind_name(gs_camera_kind kind);
void gs_camera_init(gs_camera *cam, const gs_camera_desc *desc, int width, int height);
/* The umbilical camera's framing: every point within this distance of the
 * float-glider midpoint is in the frame at the default distance (see
 * camera.c). */
double gs_camera_umbilical_radius_m(double cable_length_m);
/* Forgets the smoothed heading (the next update starts from the sample's). */
void gs_camera_reset(gs_camera *cam);
/* Places the camera for the state s (frames in increasing time). */
void gs_camera_update(gs_camera *cam, const gs_sample *s);

/* NED point -> GL world point. */
void gs_ned_to_gl(double north_m, double east_m, double down_m, double out[3]);
/* Projects a world NED point to pixel coordinates (x right, y down from the
 * top-left corner). Returns 0 if the point is behind the camera. */
int gs_camera_project(const gs_camera *cam, int width, int height, double north_m, double east_m, double down_m,
                      double *px, double *py);

#endif
