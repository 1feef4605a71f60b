/* golden_case: one golden case, a folder with scene.yaml (and, once made,
 * baseline.json and frame PNGs). Here the case's scene is simulated and its
 * frames rendered, optionally with a mutation: something drawn differently
 * on purpose, which the check must then catch. Also where a case's files
 * are, and how the golden files report an error. */
#ifndef GS_GOLDEN_CASE_H
#define GS_GOLDEN_CASE_H

#include "golden_identity.h"
#ifdef GS_GOLDEN_HAVE_RENDER

#include <stddef.h>

#include "image.h"

typedef enum gs_golden_mutation {
    GS_GOLDEN_MUT_NONE = 0,
    GS_GOLDEN_MUT_HIDE_UMBILICAL, /* image space: the cable's pixels painted over with the sea beside it */
    GS_GOLDEN_MUT_MOVE_FLOAT,     /* the float drawn move_cm further north */
    GS_GOLDEN_MUT_WATER_SHIFT,    /* image space: sea pixels 3 levels bluer */
    GS_GOLDEN_MUT_FRAME_LATER     /* every frame one frame period later */
} gs_golden_mutation;

/* "none", "hide-umbilical", "move-float", "water-shift", "frame-later";
 * -1 for any other name. */
int gs_golden_mutation_parse(const char *name, gs_golden_mutation *out);

/* Zero means: the scene as it is. */
typedef struct gs_golden_case_desc {
    const char *scene_path;
    const char *const *sets; /* --set key.path=value overrides */
    int nsets;
    const char *backend; /* NULL: the scene's render.backend */
    gs_golden_mutation mutation;
    double move_cm; /* for GS_GOLDEN_MUT_MOVE_FLOAT */
} gs_golden_case_desc;

/* What a render of one case produced. */
typedef struct gs_golden_frames {
    gs_golden_identity id;
    int nframes;
    double t_s[GS_GOLDEN_MAX_FRAMES];
    gs_image frames[GS_GOLDEN_MAX_FRAMES];
} gs_golden_frames;

/* Simulates the case's scene and renders its frames (with any mutation).
 * On failure out holds no frames. */
int gs_golden_case_render(gs_golden_frames *out, const gs_golden_case_desc *d, gs_error *err);
void gs_golden_frames_free(gs_golden_frames *f);

/* "DIR/CASE/FILE" into buf. */
void gs_golden_case_path(char *buf, size_t size, const char *dir, const char *name, const char *file);
/* "glidesim golden: FILE:LINE: KEY: message" on stderr. */
void gs_golden_print_error(const gs_error *err);

#endif
#endif
