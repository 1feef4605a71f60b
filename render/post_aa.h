/* post_aa: the frame's render target and its last pass. The scene is drawn
 * into a single-sample texture (or a 4x multisampled buffer resolved into
 * it), then one full-screen pass copies it into the read-back buffer,
 * flipped to top row first, and in the default mode anti-aliases it with
 * glidesim's own FXAA-style shader (shaders/post_aa.frag.glsl). Post-process
 * anti-aliasing shades each pixel once; 4x MSAA costs llvmpipe about twice
 * the raster work of the whole frame (docs/render.md). Internal to render/. */
#ifndef GS_POST_AA_H
#define GS_POST_AA_H

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdint.h>

#include "../sim/error.h"
#include "frame_profile.h"

typedef enum gs_aa_mode {
    GS_AA_DEFAULT = 0, /* = FXAA */
    GS_AA_FXAA,
    GS_AA_MSAA, /* multisampling (samples from gs_post_make, clamped to GL_MAX_SAMPLES) */
    GS_AA_NONE
} gs_aa_mode;

/* "fxaa" | "msaa" | "none" ("" -> fxaa); -1 if unknown. */
int gs_aa_mode_parse(const char *name, gs_aa_mode *out);
const char *gs_aa_mode_name(gs_aa_mode mode);

typedef struct gs_post {
    int width, height, samples;
    gs_aa_mode mode; /* resolved: never GS_AA_DEFAULT */
    GLuint fbo_scene, tex_scene, rb_depth;
    GLuint fbo_ms, rb_ms_color, rb_ms_depth;
    GLuint fbo_out, rb_out;
    GLuint prog, vao;
    GLint u_size;
    gs_frame_profile *profile; /* NULL: not profiled */
} gs_post;

/* Needs a current GL context. msaa_samples is used by GS_AA_MSAA (0 -> 4). */
int gs_post_make(gs_post *p, int width, int height, gs_aa_mode mode, int msaa_samples, gs_error *err);
void gs_post_free(gs_post *p);
/* Binds the buffer the scene is drawn into (viewport set to the frame). */
void gs_post_begin(const gs_post *p);
/* Resolves, runs the pass and reads the frame back into rgba (top row first). */
int gs_post_finish(const gs_post *p, uint8_t *rgba, gs_error *err);
/* The pass alone on a given image (top row first), for tests. */
int gs_post_apply(const gs_post *p, const uint8_t *rgba_in, uint8_t *rgba_out, gs_error *err);

#endif
