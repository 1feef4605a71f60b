/* hash: two fingerprints of a decoded image.
 *
 * The exact hash decides "same pixels or not": XXH3-128 (xxHash, seed 0) of
 * the byte stream  width (uint32 little-endian), height (uint32 LE), then the
 * RGBA8 rows top to bottom. It is a hash of pixels, not of PNG bytes, so any
 * re-encoding of the same pixels hashes the same, and the size is part of it
 * (a 4x2 and a 2x4 image with equal bytes differ).
 *
 * The perceptual hash (DCT pHash, 64 bits) answers "roughly the same
 * picture": BT.601 luma, area-averaged to 32x32, 2-D DCT-II, the 8x8 lowest
 * frequencies. Its 63 AC coefficients give one bit each (above their median:
 * 1), and the top bit, at the DC position, says whether the mean luma is
 * above mid-grey, so a black and a white frame do not share a hash. By design
 * it ignores small details: a vanished 1-px cable barely moves it. */
#ifndef GS_HASH_H
#define GS_HASH_H

#include <stdint.h>

#include "image.h"

#define GS_EXACT_HASH_NAME "xxh3-128"
#define GS_PHASH_NAME      "phash"

typedef struct gs_exact_hash {
    uint8_t bytes[16]; /* canonical (big-endian) XXH128 digest */
} gs_exact_hash;

gs_exact_hash gs_image_exact_hash(const gs_image *img);
/* 32 lower-case hex digits + NUL. */
void gs_exact_hash_hex(gs_exact_hash h, char out[33]);
int gs_exact_hash_equal(gs_exact_hash a, gs_exact_hash b);
/* Parses 32 hex digits (with or without the "xxh3-128:" prefix); -1 if malformed. */
int gs_exact_hash_parse(const char *s, gs_exact_hash *out);

/* Bit 63 = DC position (mean luma > 127.5); bit 63-k = coefficient k in
 * row-major order (k = 8*v + u, v vertical, u horizontal frequency). */
uint64_t gs_image_phash(const gs_image *img);
/* 16 lower-case hex digits + NUL. */
void gs_phash_hex(uint64_t h, char out[17]);
int gs_phash_parse(const char *s, uint64_t *out);
int gs_phash_distance(uint64_t a, uint64_t b);

#endif
