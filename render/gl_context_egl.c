/* gl_context_egl: the EGL backend. A hardware device first when the machine
 * has one (device platform: any device without EGL_MESA_device_software,
 * e.g. a headless NVIDIA or a DRM render node), then the surfaceless
 * platform (Mesa's llvmpipe, no X, no DRM node needed), then any device at
 * all. The GL_RENDERER of the context made is what the run's log and the
 * golden identity report, so a GPU is never mistaken for llvmpipe. */
#include <stdio.h>
#include <string.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdlib.h>

#include "gl_context.h"

typedef struct egl_impl {
    EGLDisplay dpy;
    EGLContext ctx;
    char device[256]; /* which display was chosen, for the log and summary.json */
} egl_impl;

/* A device is software when it says so (Mesa's llvmpipe device). */
static int device_is_software(EGLDeviceEXT dev)
{
    PFNEGLQUERYDEVICESTRINGEXTPROC query_string =
        (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
    const char *ext = query_string ? query_string(dev, EGL_EXTENSIONS) : NULL;
    return ext && strstr(ext, "EGL_MESA_device_software") != NULL;
}

/* The first device of the wanted kind that initialises (Mesa may list
 * render nodes it cannot use, so each is tried). */
static EGLDisplay open_device(PFNEGLGETPLATFORMDISPLAYEXTPROC get_display, int hardware_only, char *what,
                              size_t what_size)
{
    PFNEGLQUERYDEVICESEXTPROC query_devices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    if (!query_devices) return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint n = 0, major, minor;
    if (!query_devices(16, devices, &n)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < n; i++) {
        if (hardware_only && device_is_software(devices[i])) continue;
        EGLDisplay dpy = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
        if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) {
            PFNEGLQUERYDEVICESTRINGEXTPROC query_string =
                (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
            const char *node = NULL;
#ifdef EGL_DRM_DEVICE_FILE_EXT
            const char *ext = query_string ? query_string(devices[i], EGL_EXTENSIONS) : NULL;
            if (ext && strstr(ext, "EGL_EXT_device_drm")) node = query_string(devices[i], EGL_DRM_DEVICE_FILE_EXT);
#endif
            snprintf(what, what_size, "EGL device %d of %d (%s%s%s)", (int)i, (int)n,
                     device_is_software(devices[i]) ? "software" : "hardware", node ? ", " : "", node ? node : "");
            return dpy;
        }
    }
    return EGL_NO_DISPLAY;
}

static EGLDisplay open_display(char *what, size_t what_size)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_display) return EGL_NO_DISPLAY;
    EGLDisplay dpy = open_device(get_display, 1, what, what_size);
    if (dpy != EGL_NO_DISPLAY) return dpy;
    EGLint major, minor;
    dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (dpy != EGL_NO_DISPLAY && eglInitialize(dpy, &major, &minor)) {
        snprintf(what, what_size, "EGL surfaceless platform (no hardware device)");
        return dpy;
    }
    return open_device(get_display, 0, what, what_size);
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
    e->dpy = open_display(e->device, sizeof e->device);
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

const char *gs_gl_egl_device(const void *impl) { return ((const egl_impl *)impl)->device; }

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
