/* gl_context: a headless OpenGL 3.3 core context behind one small interface,
 * with two backends: OSMesa (the default on Debian 12) and EGL (surfaceless
 * platform, or the device platform on a machine with a GPU). Both render into
 * FBOs and read back with glReadPixels, so on llvmpipe they give the same
 * pixels; only context creation differs. */
#ifndef GS_GL_CONTEXT_H
#define GS_GL_CONTEXT_H

#include "../sim/error.h"

typedef enum gs_gl_backend { GS_GL_BACKEND_OSMESA = 0, GS_GL_BACKEND_EGL } gs_gl_backend;

typedef struct gs_gl_context_desc {
    gs_gl_backend backend;
    int width, height; /* the default framebuffer (OSMesa); 0 -> 16 x 16 */
} gs_gl_context_desc;

typedef struct gs_gl_context gs_gl_context;

/* Pins GALLIUM_DRIVER=llvmpipe unless the user has set it, creates the
 * context and makes it current. NULL with err on failure. */
gs_gl_context *gs_gl_context_make(const gs_gl_context_desc *desc, gs_error *err);
void gs_gl_context_free(gs_gl_context *ctx);
int gs_gl_context_make_current(gs_gl_context *ctx);
/* GL_RENDERER, GL_VERSION and GL_VENDOR, read once at creation. */
const char *gs_gl_context_renderer(const gs_gl_context *ctx);
const char *gs_gl_context_version(const gs_gl_context *ctx);
const char *gs_gl_context_vendor(const gs_gl_context *ctx);
/* Which device or platform the context runs on: "OSMesa", "EGL device 0
 * of 2 (hardware, /dev/dri/renderD128)", "EGL surfaceless platform ...". */
const char *gs_gl_context_device(const gs_gl_context *ctx);
/* Parses "osmesa" / "egl" ("" -> osmesa); -1 if unknown. */
int gs_gl_backend_parse(const char *name, gs_gl_backend *out);

/* Backend entry points (gl_context_osmesa.c, gl_context_egl.c). */
void *gs_gl_osmesa_make(int width, int height, gs_error *err);
int gs_gl_osmesa_make_current(void *impl);
void gs_gl_osmesa_free(void *impl);
void *gs_gl_egl_make(gs_error *err);
int gs_gl_egl_make_current(void *impl);
const char *gs_gl_egl_device(const void *impl);
void gs_gl_egl_free(void *impl);

#endif
