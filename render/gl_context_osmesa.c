/* gl_context_osmesa: the OSMesa backend. The default framebuffer is only a
 * small buffer OSMesa insists on; all drawing goes to the renderer's FBOs and
 * is read back with glReadPixels (same path as EGL). */
#include <GL/osmesa.h>
#include <stdlib.h>

#include "gl_context.h"

typedef struct osmesa_impl {
    OSMesaContext ctx;
    int width, height;
    unsigned char *buffer;
} osmesa_impl;

void *gs_gl_osmesa_make(int width, int height, gs_error *err)
{
    static const int attribs[] = {OSMESA_FORMAT,
                                  OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS,
                                  24,
                                  OSMESA_STENCIL_BITS,
                                  8,
                                  OSMESA_PROFILE,
                                  OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION,
                                  3,
                                  OSMESA_CONTEXT_MINOR_VERSION,
                                  3,
                                  0};
    osmesa_impl *m = calloc(1, sizeof *m);
    if (!m) goto oom;
    m->width = width;
    m->height = height;
    m->buffer = malloc((size_t)width * (size_t)height * 4);
    if (!m->buffer) goto oom;
    m->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!m->ctx) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "render.backend",
                     "OSMesa could not create an OpenGL 3.3 core context");
        goto fail;
    }
    if (gs_gl_osmesa_make_current(m) != 0) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "render.backend", "OSMesaMakeCurrent failed");
        goto fail;
    }
    return m;
oom:
    gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
fail:
    gs_gl_osmesa_free(m);
    return NULL;
}

int gs_gl_osmesa_make_current(void *impl)
{
    osmesa_impl *m = impl;
    if (!OSMesaMakeCurrent(m->ctx, m->buffer, GL_UNSIGNED_BYTE, m->width, m->height)) return -1;
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    return 0;
}

void gs_gl_osmesa_free(void *impl)
{
    osmesa_impl *m = impl;
    if (!m) return;
    if (m->ctx) OSMesaDestroyContext(m->ctx);
    free(m->buffer);
    free(m);
}
