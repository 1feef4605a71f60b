/* frame_profile: where a frame's time goes, stage by stage, for
 * bench/bench_render --stages. Off (a NULL profile) in normal runs, where it
 * costs nothing; on, every stage ends with glFinish so the rasterizer's work
 * for that stage is done before its clock stops. With LP_NUM_THREADS=0
 * llvmpipe rasterizes in the calling thread, so the process CPU time of a
 * stage is all the work of that stage (CPU time, not wall time: it is
 * meaningful on a loaded machine, within cache and frequency effects). The
 * overlap of the normal pipeline is lost while profiling. */
#ifndef GS_FRAME_PROFILE_H
#define GS_FRAME_PROFILE_H

typedef enum gs_frame_stage {
    GS_STAGE_SEA_MESH = 0, /* wave heights and slopes at every sea vertex (CPU) */
    GS_STAGE_SEA_DETAIL,   /* the short-wave slope tiles for this frame (CPU) */
    GS_STAGE_UPLOAD,       /* sea vertices and detail textures to GL */
    GS_STAGE_BODIES,       /* float, glider, cable tube (build, upload, draw) */
    GS_STAGE_SEA_DRAW,     /* the sea surface rasterized and shaded */
    GS_STAGE_SKY,          /* the background pass (and the plan view's track) */
    GS_STAGE_POST,         /* the anti-aliasing / copy pass */
    GS_STAGE_READBACK,     /* glReadPixels into the frame */
    GS_STAGE_HUD,          /* HUD panels, inset frame, overlay */
    GS_STAGE_COUNT
} gs_frame_stage;

typedef struct gs_frame_profile {
    double cpu_s[GS_STAGE_COUNT];
    long frames;
    double last_s; /* process CPU time at the last mark */
} gs_frame_profile;

const char *gs_frame_stage_name(gs_frame_stage s);
/* Starts the clock (at the start of a frame). No-op on NULL. */
void gs_frame_profile_start(gs_frame_profile *p);
/* Waits for GL, then adds the CPU time since the last mark to stage s. */
void gs_frame_profile_mark(gs_frame_profile *p, gs_frame_stage s);

#endif
