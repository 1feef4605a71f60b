/* image: RGBA8 pictures and their PNG form; see image.h. libpng's low-level
 * API is used rather than png_image_*, because the simplified API converts
 * gamma for 16-bit and gAMA-tagged files and so would change sample values. */
#define _POSIX_C_SOURCE 200809L
#include "image.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int gs_image_make(gs_image *img, int width, int height, gs_error *err)
{
    img->width = img->height = 0;
    img->rgba = NULL;
    if (width <= 0 || height <= 0 || (long)width * height > GS_IMAGE_MAX_PIXELS)
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, NULL, "image size %dx%d out of range (at most %ld pixels)",
                            width, height, GS_IMAGE_MAX_PIXELS);
    img->rgba = calloc((size_t)width * (size_t)height, 4);
    if (!img->rgba)
        return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory for a %dx%d image", width, height);
    img->width = width;
    img->height = height;
    return 0;
}

void gs_image_free(gs_image *img)
{
    free(img->rgba);
    img->rgba = NULL;
    img->width = img->height = 0;
}

int gs_image_copy(gs_image *dst, const gs_image *src, gs_error *err)
{
    if (gs_image_make(dst, src->width, src->height, err)) return -1;
    memcpy(dst->rgba, src->rgba, (size_t)src->width * (size_t)src->height * 4);
    return 0;
}

/* libpng reports errors by longjmp; the message is kept here for gs_error.
 * Everything that must survive the jump lives in this struct, not in
 * locals, so no local needs to be volatile. */
typedef struct png_io {
    jmp_buf jmp;
    char message[256];
    FILE *file;
    uint8_t *pixels;
    png_bytep *rows;
} png_io;

static void png_io_error(png_structp png, png_const_charp msg)
{
    png_io *io = png_get_error_ptr(png);
    snprintf(io->message, sizeof io->message, "%s", msg);
    longjmp(io->jmp, 1);
}

static void png_io_warning(png_structp png, png_const_charp msg)
{
    (void)png; /* ancillary-chunk warnings do not change the pixels */
    (void)msg;
}

/* The transforms that turn any colour type and depth into RGBA8. */
static void png_request_rgba8(png_structp png, png_infop info)
{
    int color = png_get_color_type(png, info);
    int depth = png_get_bit_depth(png, info);
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth == 16) png_set_scale_16(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (!(color & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
}

static int png_decode(png_io *io, gs_image *img, const char *path, gs_error *err)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, io, png_io_error, png_io_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        return gs_error_set(err, GS_ERR_INTERNAL, path, 0, NULL, "out of memory starting libpng");
    }
    if (setjmp(io->jmp)) {
        png_destroy_read_struct(&png, &info, NULL);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "corrupt PNG: %s", io->message);
    }
    png_init_io(png, io->file);
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (w == 0 || h == 0 || (double)w * (double)h > (double)GS_IMAGE_MAX_PIXELS) {
        png_destroy_read_struct(&png, &info, NULL);
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "PNG is %lux%lu, larger than the %ld pixels accepted",
                            (unsigned long)w, (unsigned long)h, GS_IMAGE_MAX_PIXELS);
    }
    png_request_rgba8(png, info);
    if (png_get_rowbytes(png, info) != (size_t)w * 4) png_error(png, "unexpected row size after conversion to RGBA8");
    io->pixels = malloc((size_t)w * h * 4);
    io->rows = malloc(sizeof(png_bytep) * h);
    if (!io->pixels || !io->rows) png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < h; y++) io->rows[y] = io->pixels + (size_t)y * w * 4;
    png_read_image(png, io->rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    img->width = (int)w;
    img->height = (int)h;
    img->rgba = io->pixels;
    io->pixels = NULL;
    return 0;
}

int gs_image_load_png(gs_image *img, const char *path, gs_error *err)
{
    img->width = img->height = 0;
    img->rgba = NULL;
    png_io io;
    memset(&io, 0, sizeof io);
    io.file = fopen(path, "rb");
    if (!io.file) return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "cannot open: %s", strerror(errno));
    unsigned char sig[8];
    size_t n = fread(sig, 1, sizeof sig, io.file);
    int rc;
    if (n != sizeof sig || png_sig_cmp(sig, 0, sizeof sig))
        rc = gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "not a PNG file (no PNG signature)");
    else
        rc = png_decode(&io, img, path, err);
    fclose(io.file);
    free(io.pixels);
    free(io.rows);
    return rc;
}

static bool image_is_opaque(const gs_image *img)
{
    long n = (long)img->width * img->height;
    for (long i = 0; i < n; i++)
        if (img->rgba[i * 4 + 3] != 255) return false;
    return true;
}

static int png_encode(png_io *io, const gs_image *img, const gs_png_write_desc *d)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, io, png_io_error, png_io_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        snprintf(io->message, sizeof io->message, "out of memory starting libpng");
        return -1;
    }
    if (setjmp(io->jmp)) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, io->file);
    if (d->zlib_level) png_set_compression_level(png, d->zlib_level);
    if (d->filters) png_set_filter(png, PNG_FILTER_TYPE_BASE, d->filters);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
                 d->drop_alpha ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
                 d->interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
                 PNG_FILTER_TYPE_BASE);
    png_write_info(png, info);
    if (d->drop_alpha) png_set_filler(png, 0, PNG_FILLER_AFTER); /* strips the 4th byte */
    io->rows = malloc(sizeof(png_bytep) * (size_t)img->height);
    if (!io->rows) png_error(png, "out of memory");
    for (int y = 0; y < img->height; y++) io->rows[y] = gs_image_pixel(img, 0, y);
    png_write_image(png, io->rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int gs_image_save_png(const gs_image *img, const char *path, const gs_png_write_desc *desc, gs_error *err)
{
    gs_png_write_desc d = desc ? *desc : (gs_png_write_desc){0};
    if (d.zlib_level < 0 || d.zlib_level > 9)
        return gs_error_set(err, GS_ERR_INTERNAL, path, 0, NULL, "zlib level %d not in 1..9", d.zlib_level);
    if (d.drop_alpha && !image_is_opaque(img))
        return gs_error_set(err, GS_ERR_INTERNAL, path, 0, NULL,
                            "cannot drop the alpha channel of an image that is not opaque");
    char tmp[1100];
    if (snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid()) >= (int)sizeof tmp)
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "output path too long");
    png_io io;
    memset(&io, 0, sizeof io);
    io.file = fopen(tmp, "wb");
    if (!io.file) return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot create %s: %s", tmp, strerror(errno));
    int rc = png_encode(&io, img, &d);
    free(io.rows);
    if (fclose(io.file) != 0 && rc == 0) {
        rc = -1;
        snprintf(io.message, sizeof io.message, "%s", strerror(errno));
    }
    if (rc == 0 && rename(tmp, path) != 0) {
        rc = -1;
        snprintf(io.message, sizeof io.message, "cannot rename the temporary file: %s", strerror(errno));
    }
    if (rc != 0) {
        remove(tmp);
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot write PNG: %s", io.message);
    }
    return 0;
}
