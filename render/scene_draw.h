/* scene_draw: the GL side of a frame: programs, vehicle meshes, the sea and
 * the umbilical tube, and the draw calls in their order (sky, bodies, cable,
 * trail, sea). Internal to render/. */
#ifndef GS_SCENE_DRAW_H
#define GS_SCENE_DRAW_H

#include <GL/gl.h>
#include <GL/glext.h>

#include "../sim/error.h"
#include "camera.h"
#include "sea_mesh.h"

typedef enum gs_model_id {
    GS_MODEL_FLOAT_HULL = 0,
    GS_MODEL_FLOAT_DECK,
    GS_MODEL_GLIDER_FRAME,
    GS_MODEL_GLIDER_FOIL,
    GS_MODEL_GLIDER_RUDDER,
    GS_MODEL_COUNT
} gs_model_id;

typedef struct gs_gl_mesh {
    GLuint vao, vbo;
    int count;
} gs_gl_mesh;

typedef struct gs_scene_gl {
    GLuint prog_sky, prog_sea, prog_mesh, prog_line;
    GLuint vao_empty;
    gs_gl_mesh models[GS_MODEL_COUNT];
    GLuint sea_vao, sea_vbo, sea_ibo;
    int sea_index_count;
    float *sea_vertices; /* 6 floats per node, camera-relative */
    int sea_nodes;
    GLuint tube_vao, tube_vbo, tube_ibo;
    int tube_index_count;
    float *tube_vertices;
    GLuint trail_vao, trail_vbo;
    float sun_dir[3];
} gs_scene_gl;

/* A posed model: which mesh, its model matrix (body -> camera-relative
 * world) and its material. */
typedef struct gs_draw_item {
    gs_model_id model;
    float matrix[4][4];
    float color[3];
    float shininess;
} gs_draw_item;

/* The cable: ring of points along its centre line (camera-relative). */
#define GS_TUBE_SEGMENTS 64
#define GS_TUBE_SIDES    10
typedef struct gs_tube {
    float centre[GS_TUBE_SEGMENTS + 1][3];
    float radius_m;
    float color[3], color2[3];
    float dash_m; /* 0: solid */
} gs_tube;

int gs_scene_gl_make(gs_scene_gl *g, const gs_sea_mesh *sea, double sun_elev_rad, double sun_azim_rad, gs_error *err);
void gs_scene_gl_free(gs_scene_gl *g);

/* Uploads the sea mesh relative to the camera eye. */
void gs_scene_gl_upload_sea(gs_scene_gl *g, const gs_sea_mesh *sea, const double eye_gl[3]);
void gs_scene_gl_draw(gs_scene_gl *g, const gs_camera *cam, const gs_draw_item *items, int nitems, const gs_tube *tube,
                      const float *trail, int trail_points);

#endif
