/* gl_context: the backend-independent part of the context interface. */
#define _POSIX_C_SOURCE     200809L
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl_context.h"

struct gs_gl_context {
    gs_gl_backend backend;
    void *impl;
    char renderer[128];
    char version[128];
    char vendor[128];
    char device[256];
};

int gs_gl_backend_parse(const char *name, gs_gl_backend *out)
{
    if (!name || !name[0] || !strcmp(name, "osmesa")) {
        *out = GS_GL_BACKEND_OSMESA;
        return 0;
    }
    if (!strcmp(name, "egl")) {
        *out = GS_GL_BACKEND_EGL;
        return 0;
    }
    return -1;
}

static void copy_gl_string(char *dst, size_t n, GLenum what)
{
    const char *s = (const char *)glGetString(what);
    snprintf(dst, n, "%s", s ? s : "unknown");
}

gs_gl_context *gs_gl_context_make(const gs_gl_context_desc *desc, gs_error *err)
{
    /* Pixels differ between Mesa drivers (softpipe has no MSAA); pin the one
     * the image tests were made with, but respect an explicit choice. */
    if (!getenv("GALLIUM_DRIVER")) setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    gs_gl_context *ctx = calloc(1, sizeof *ctx);
    if (!ctx) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        return NULL;
    }
    ctx->backend = desc->backend;
    int w = desc->width > 0 ? desc->width : 16, h = desc->height > 0 ? desc->height : 16;
    ctx->impl = desc->backend == GS_GL_BACKEND_EGL ? gs_gl_egl_make(err) : gs_gl_osmesa_make(w, h, err);
    if (!ctx->impl) {
        free(ctx);
        return NULL;
    }
    copy_gl_string(ctx->renderer, sizeof ctx->renderer, GL_RENDERER);
    copy_gl_string(ctx->version, sizeof ctx->version, GL_VERSION);
    copy_gl_string(ctx->vendor, sizeof ctx->vendor, GL_VENDOR);
    snprintf(ctx->device, sizeof ctx->device, "%s",
             desc->backend == GS_GL_BACKEND_EGL ? gs_gl_egl_device(ctx->impl) : "OSMesa (off-screen Mesa)");
    return ctx;
}

void gs_gl_context_free(gs_gl_context *ctx)
{
    if (!ctx) return;
    if (ctx->backend == GS_GL_BACKEND_EGL)
        gs_gl_egl_free(ctx->impl);
    else
        gs_gl_osmesa_free(ctx->impl);
    free(ctx);
}

int gs_gl_context_make_current(gs_gl_context *ctx)
{
    return ctx->backend == GS_GL_BACKEND_EGL ? gs_gl_egl_make_current(ctx->impl) : gs_gl_osmesa_make_current(ctx->impl);
}

const char *gs_gl_context_renderer(const gs_gl_context *ctx) { return ctx->renderer; }
const char *gs_gl_context_version(const gs_gl_context *ctx) { return ctx->version; }
const char *gs_gl_context_vendor(const gs_gl_context *ctx) { return ctx->vendor; }
const char *gs_gl_context_device(const gs_gl_context *ctx) { return ctx->device; }
