/* golden_baseline: a case's baseline.json, what its frames looked like when
 * they were accepted: the renderer identity, per frame the time, size,
 * exact hash and perceptual hash (next to the reference PNG), and the
 * tolerances of the cross-identity path. Read with jansson (numbers
 * range-checked: bad input, not a frame failure), written by hand so that
 * the file stays short and diffable. */
#ifndef GS_GOLDEN_BASELINE_H
#define GS_GOLDEN_BASELINE_H

#include "golden_case.h"
#ifdef GS_GOLDEN_HAVE_RENDER

#include "hash.h"

/* Tolerances of the cross-identity path (baseline.json "tolerance"). */
typedef struct gs_golden_tolerance {
    double threshold;
    long max_diff_pixels;
    double max_mean_delta; /* largest |mean change| of one channel, levels */
    int max_phash_distance;
} gs_golden_tolerance;

typedef struct gs_golden_frame {
    double t_s;
    char file[64]; /* the reference PNG, in the case's folder */
    int width, height;
    gs_exact_hash exact;
    uint64_t phash;
} gs_golden_frame;

typedef struct gs_golden_baseline {
    gs_golden_identity id;
    gs_golden_tolerance tol;
    int nframes;
    gs_golden_frame frames[GS_GOLDEN_MAX_FRAMES];
} gs_golden_baseline;

/* The tolerances a remade baseline gets: those of the baseline at path when
 * it reads (they may have been tuned by hand), else the defaults. */
gs_golden_tolerance gs_golden_tolerance_kept(const char *path);

/* Reads path; on bad input err names file, line and key. */
int gs_golden_baseline_load(gs_golden_baseline *b, const char *path, gs_error *err);
/* The baseline of freshly rendered frames: "frame-NN.png", sizes, hashes. */
void gs_golden_baseline_from_frames(gs_golden_baseline *b, const gs_golden_frames *f, gs_golden_tolerance tol);
/* Writes the reference PNGs, then baseline.json (whole or not at all), into
 * DIR/CASE; the frames are those b was made from. */
int gs_golden_baseline_save(const gs_golden_baseline *b, const gs_golden_frames *f, const char *dir, const char *name,
                            gs_error *err);

#endif
#endif
