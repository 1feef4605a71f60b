/* output_summary: summary.json, the run's numbers for reports: program and
 * version, seed, the resolved scene, target and realised Hs, the paper's
 * per-phase statistics (Table 6) or heading metrics (Table 7), umbilical
 * tension. Degrees and deg/s as in the CSV; NaN as null. */
#ifndef GS_OUTPUT_SUMMARY_H
#define GS_OUTPUT_SUMMARY_H

#include <stdio.h>

#include "../scene/scene.h"
#include "../sim/metrics.h"
#include "output_umbilical.h"

/* What drew the frames of `glidesim render` (summary.json "render" block):
 * the OpenGL strings and the device or platform chosen (issue 11: a GPU
 * when the machine has one). */
typedef struct gs_summary_render {
    const char *backend, *device, *gl_vendor, *gl_renderer, *gl_version, *antialias;
    long frames;
    int width, height, fps;
} gs_summary_render;

/* u: the cable inspection for the umbilical block, or NULL (legacy keys only).
 * render: the renderer block of a render, or NULL (glidesim run). */
int gs_output_summary_write(FILE *f, const gs_scene *sc, const gs_metrics *m, size_t n_samples,
                            const gs_umbilical_summary *u);
int gs_output_summary_write_render(FILE *f, const gs_scene *sc, const gs_metrics *m, size_t n_samples,
                                   const gs_umbilical_summary *u, const gs_summary_render *render);

#endif
