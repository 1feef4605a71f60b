/* golden_check: whether a case's freshly rendered frames match its
 * baseline. Exact path: every frame's exact hash equals the baseline's
 * (llvmpipe with the same identity is deterministic). Tolerant path: each
 * frame is compared with the reference PNG under the baseline's tolerances.
 * A failing frame is written with its diff picture under the output folder,
 * and the `glidesim compare` command that shows them is printed. */
#ifndef GS_GOLDEN_CHECK_H
#define GS_GOLDEN_CHECK_H

#include "golden_baseline.h"
#ifdef GS_GOLDEN_HAVE_RENDER

typedef struct gs_golden_check_desc {
    const char *dir;  /* the golden directory, holding NAME/ */
    const char *name; /* the case */
    const char *out;  /* failing frames go to OUT/NAME/ */
    int exact;        /* 1 exact hashes, 0 tolerant comparison */
    int quiet;        /* 1: print failing frames only */
} gs_golden_check_desc;

/* Frame count and sizes first, then every frame. Returns 0 all match,
 * 1 a frame differs, 2 a reference could not be read or compared. */
int gs_golden_check_frames(const gs_golden_check_desc *d, const gs_golden_baseline *b, const gs_golden_frames *f);

#endif
#endif
