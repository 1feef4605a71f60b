/* render_run: the whole `glidesim render` pipeline below the command line:
 * simulate the scene step by step, sample the state at the video frame
 * times (linear interpolation between 0.01 s steps), render each frame and
 * hand it to the encoder thread (MP4, PNGs), while recording the same 10 Hz
 * samples `glidesim run` records (so timeseries.csv and summary.json match a
 * plain run bit for bit). Also: one frame of a scene at a given time, for
 * tests and image-regression checks. */
#ifndef GS_RENDER_RUN_H
#define GS_RENDER_RUN_H

#include "../scene/scene.h"
#include "../sim/sim.h"
#include "render.h"

/* The scene's render: section -> renderer desc (camera and backend names
 * checked; err->key names the render.* key). */
int gs_render_desc_from_settings(const gs_render_settings *rs, const gs_sim_desc *sim, gs_render_desc *out,
                                 gs_error *err);
/* render.time_scale resolved: simulated seconds per video second. */
double gs_render_time_scale(const gs_render_settings *rs);
/* Number of frames and the first frame's time for these settings
 * (frames = simulated span x fps / time_scale). */
long gs_render_frame_count(const gs_render_settings *rs, const gs_sim_desc *sim, double *t0_s);
/* The same count in double, before any conversion: what a caller checks
 * against GS_RENDER_MAX_FRAMES (the count above it is held at it). */
double gs_render_frame_count_exact(const gs_render_settings *rs, const gs_sim_desc *sim);
/* The most frames a render may have (10^7: 93 hours of 30 fps video). A
 * tiny render.time_scale once asked for 10^301, beyond any integer. */
#define GS_RENDER_MAX_FRAMES 10000000L

typedef void (*gs_render_progress_fn)(void *user, long frames_done, long frames_total);

typedef struct gs_render_run_desc {
    const gs_sim_desc *sim;
    const gs_render_settings *settings;
    const char *title;      /* HUD title (scene name) */
    const char *video_path; /* NULL: no video */
    int video_fragmented;   /* 1: video_path is written as fragmented MP4 (video_writer.h) */
    const char *png_dir;    /* NULL: no PNGs; else frames go to png_dir/frame_NNNNNN.png */
    int png_every;          /* every k-th frame (1 = all) */
    gs_render_progress_fn progress;
    void *progress_user;
    gs_frame_overlay_fn overlay;
    void *overlay_user;
    /* polled before each frame; nonzero stops the run (it then fails with
     * "interrupted", the frames so far encoded and the video finished) */
    int (*stop)(void);
} gs_render_run_desc;

typedef struct gs_render_run_result {
    long frames;
    long pngs;
    double wall_s;
    char codec[32];
    char gl_renderer[128], gl_version[128], gl_vendor[128];
    char gl_device[256]; /* the OSMesa / EGL device or platform used */
} gs_render_run_result;

/* Runs the pipeline; rec (initialised by the caller) receives the run's
 * samples and step statistics exactly as gs_sim_run would. 0 or -1 with err. */
int gs_render_run(const gs_render_run_desc *d, gs_record *rec, gs_render_run_result *res, gs_error *err);

/* Simulates from 0 to t_s and renders that instant into rgba
 * (width*height*4, top row first), without the HUD (text is a separate
 * concern for image baselines) and with the camera unsmoothed. */
int gs_render_scene_frame(const gs_sim_desc *sim, const gs_render_settings *rs, double t_s, uint8_t *rgba,
                          gs_error *err);

#endif
