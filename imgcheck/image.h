/* image: an 8-bit RGBA picture in memory, and reading/writing it as PNG.
 *
 * Every PNG flavour (palette, grey, 16-bit, tRNS, interlaced) decodes to the
 * same top-down RGBA8 rows, with no gamma or colour-profile conversion: the
 * stored sample values are what the hashes and comparisons see, so two files
 * that carry the same pixels are the same image whatever their encoding. */
#ifndef GS_IMAGE_H
#define GS_IMAGE_H

#include <stdbool.h>
#include <stdint.h>

#include "error.h"

typedef struct gs_image {
    int width, height;
    uint8_t *rgba; /* width * height * 4 bytes, rows top to bottom */
} gs_image;

/* Largest image accepted (pixels), so width*height*4 stays far from overflow. */
#define GS_IMAGE_MAX_PIXELS (1L << 26)

/* Allocates a zeroed (transparent black) image; -1 with err on bad size/no memory. */
int gs_image_make(gs_image *img, int width, int height, gs_error *err);
void gs_image_free(gs_image *img);
int gs_image_copy(gs_image *dst, const gs_image *src, gs_error *err);

static inline uint8_t *gs_image_pixel(const gs_image *img, int x, int y)
{
    return img->rgba + ((long)y * img->width + x) * 4;
}

/* Decodes any PNG into RGBA8. On failure img is left empty and err names the
 * file and the problem (missing, not a PNG, corrupt, too large): GS_ERR_INPUT. */
int gs_image_load_png(gs_image *img, const char *path, gs_error *err);

/* How to encode; zero fields mean libpng's defaults. Different settings give
 * different bytes for the same pixels, which the tests rely on. */
typedef struct gs_png_write_desc {
    int zlib_level;  /* 1..9; 0 -> libpng default */
    int filters;     /* PNG_FILTER_* mask (png.h); 0 -> libpng's adaptive choice */
    bool drop_alpha; /* write RGB (only when every alpha is 255) */
    bool interlace;  /* Adam7 */
} gs_png_write_desc;

/* Writes to "<path>.tmp.<pid>" and renames, so a failed write leaves no
 * half-written file. desc may be NULL. GS_ERR_IO on failure. */
int gs_image_save_png(const gs_image *img, const char *path, const gs_png_write_desc *desc, gs_error *err);

#endif
