/* gl_context_egl: the EGL backend. Surfaceless platform first (Mesa, no X,
 * no DRM node needed); failing that, the device platform, trying each device
 * until one initialises (how headless NVIDIA machines are reached). */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdlib.h>

#include "gl_context.h"

typedef struct egl_impl {
    EGLDisplay dpy;
    EGLContext ctx;
} egl_impl;

static EGLDisplay open_display(void)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_display) return EGL_NO_DISPLAY;
    EGLint major, minor;
    EGLDisplay dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) return dpy;
    PFNEGLQUERYDEVICESEXTPROC query_devices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    if (!query_devices) return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (!query_devices(16, devices, &n)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < n; i++) {
        dpy = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
        if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) return dpy;
    }
    return EGL_NO_DISPLAY;
}

void *gs_gl_egl_make(gs_error *err)
{
    static const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    egl_impl *e = calloc(1, sizeof *e);
    if (!e) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        return NULL;
    }
    e->dpy = open_display();
    if (e->dpy == EGL_NO_DISPLAY) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "render.backend",
                     "EGL: no surfaceless or device display could be initialised");
        goto fail;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "render.backend", "EGL: desktop OpenGL not available");
        goto fail;
    }
    e->ctx = eglCreateContext(e->dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (e->ctx == EGL_NO_CONTEXT) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "render.backend",
                     "EGL: could not create an OpenGL 3.3 core context (error 0x%x)", eglGetError());
        goto fail;
    }
    if (gs_gl_egl_make_current(e) != 0) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "render.backend", "eglMakeCurrent failed");
        goto fail;
    }
    return e;
fail:
    gs_gl_egl_free(e);
    return NULL;
}

int gs_gl_egl_make_current(void *impl)
{
    egl_impl *e = impl;
    return eglMakeCurrent(e->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, e->ctx) ? 0 : -1;
}

void gs_gl_egl_free(void *impl)
{
    egl_impl *e = impl;
    if (!e) return;
    if (e->dpy != EGL_NO_DISPLAY) {
        eglMakeCurrent(e->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (e->ctx != EGL_NO_CONTEXT) eglDestroyContext(e->dpy, e->ctx);
        /* no eglTerminate: the display is one per process, shared by every
         * renderer in it, and terminating it would pull the driver out from
         * under the others */
    }
    free(e);
}
