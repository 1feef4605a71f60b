/* compare: how far apart two same-sized images are, and whether that is
 * within the given tolerances.
 *
 * Per pixel the colour distance is the YIQ metric that pixelmatch uses
 * (Kotsarenko & Ramos, "Measuring perceived color difference using YIQ NTSC
 * transmission color space in mobile applications", 2010): after blending
 * semi-transparent pixels onto white, delta = 0.5053 dY^2 + 0.299 dI^2 +
 * 0.1957 dQ^2, and a pixel "differs" when delta > 35215 * threshold^2, 35215
 * being the largest delta any two colours reach. Distances are reported as
 * sqrt(delta / 35215), 0..1, on the same scale as the threshold.
 *
 * Defaults (zero fields) are strict, see docs/visual-regression.md: a pixel
 * counts once it moves by more than about one grey level in every channel
 * (threshold 0.005; a one-level change of R, G and B together is 0.0038), no
 * such pixel is allowed, and the pHash distance may be at most 4 of 64. */
#ifndef GS_COMPARE_H
#define GS_COMPARE_H

#include <stdbool.h>
#include <stdint.h>

#include "hash.h"
#include "image.h"

#define GS_COMPARE_DEFAULT_THRESHOLD      0.005
#define GS_COMPARE_DEFAULT_PHASH_DISTANCE 4
/* threshold value meaning "every changed pixel counts" */
#define GS_COMPARE_ANY_CHANGE (-1.0)
/* max_phash_distance value meaning "the pHashes must be equal" */
#define GS_COMPARE_PHASH_EQUAL (-1)

typedef struct gs_compare_desc {
    double threshold;       /* per-pixel YIQ distance, (0,1]; 0 -> 0.005; GS_COMPARE_ANY_CHANGE */
    long max_diff_pixels;   /* pixels allowed above threshold; 0 -> none */
    double max_diff_ratio;  /* the same as a share of all pixels; the larger allowance wins */
    int max_phash_distance; /* 0 -> 4; GS_COMPARE_PHASH_EQUAL -> 0 */
} gs_compare_desc;

typedef struct gs_compare_result {
    int width, height;
    long pixels;
    bool identical;                         /* every RGBA byte equal (so the exact hashes are too) */
    long changed_pixels;                    /* pixels whose RGBA differs at all */
    long diff_pixels;                       /* pixels whose YIQ distance exceeds the threshold */
    double diff_ratio;                      /* diff_pixels / pixels */
    double max_distance;                    /* largest YIQ distance, 0..1 */
    int max_x, max_y;                       /* where it is (-1 when identical) */
    int max_channel_delta;                  /* largest |difference| of one RGBA byte, 0..255 */
    int bbox_x0, bbox_y0, bbox_x1, bbox_y1; /* inclusive box of the diff pixels; -1 when none */
    uint64_t phash_a, phash_b;
    int phash_distance;
    /* the limits applied (defaults resolved) and the verdict */
    double threshold; /* 0 for "any change" */
    long allowed_diff_pixels;
    int allowed_phash_distance;
    bool pass;
} gs_compare_result;

/* Compares a with b. When diff is not NULL it receives a new image (free it
 * with gs_image_free): b faded to light grey, sub-threshold changes in light
 * blue, pixels above threshold from yellow (just over) to red (far over).
 * Different sizes or bad limits: -1, GS_ERR_INPUT. */
int gs_image_compare(const gs_image *a, const gs_image *b, const gs_compare_desc *desc, gs_compare_result *out,
                     gs_image *diff, gs_error *err);

/* YIQ distance of two RGBA pixels, sqrt(delta / 35215) in 0..1. */
double gs_pixel_distance(const uint8_t *p, const uint8_t *q);

/* One line saying why a comparison failed ("" when it passed). */
void gs_compare_explain(const gs_compare_result *r, char *buf, int size);

#endif
