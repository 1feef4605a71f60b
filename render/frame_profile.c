/* frame_profile: per-stage CPU time of a frame (see frame_profile.h). */
#define _POSIX_C_SOURCE 200809L
#include <time.h>

#include "frame_profile.h"
#include "gl_util.h"

static double process_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

const char *gs_frame_stage_name(gs_frame_stage s)
{
    static const char *const names[GS_STAGE_COUNT] = {"sea mesh (wave field at vertices)",
                                                      "sea detail tiles",
                                                      "uploads (sea vertices, detail textures)",
                                                      "bodies and cable tube",
                                                      "sea surface raster+shading",
                                                      "sky pass, track",
                                                      "post pass (AA/copy)",
                                                      "readback (glReadPixels)",
                                                      "HUD, inset frame, overlay"};
    return s >= 0 && s < GS_STAGE_COUNT ? names[s] : "?";
}

void gs_frame_profile_start(gs_frame_profile *p)
{
    if (!p) return;
    glFinish();
    p->last_s = process_cpu_s();
}

void gs_frame_profile_mark(gs_frame_profile *p, gs_frame_stage s)
{
    if (!p) return;
    glFinish();
    double t = process_cpu_s();
    p->cpu_s[s] += t - p->last_s;
    p->last_s = t;
}
