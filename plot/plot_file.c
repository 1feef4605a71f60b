/* plot_file: a figure as a PNG, SVG or PDF file. The surface type follows the
 * extension; the drawing is the same gs_plot_draw for all three. Files are
 * written under a temporary name and renamed, so a failed plot never leaves
 * a half-written figure where a report expects a good one. */
#define _POSIX_C_SOURCE 200809L
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <errno.h>
#include <fontconfig/fontconfig.h>
#include <pango/pangocairo.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot.h"

#define PT_PER_MM (72.0 / 25.4)

typedef enum file_kind { KIND_PNG, KIND_SVG, KIND_PDF, KIND_UNKNOWN } file_kind;

static file_kind kind_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (!dot || strchr(dot, '/')) return KIND_UNKNOWN;
    if (!strcasecmp(dot, ".png")) return KIND_PNG;
    if (!strcasecmp(dot, ".svg")) return KIND_SVG;
    if (!strcasecmp(dot, ".pdf")) return KIND_PDF;
    return KIND_UNKNOWN;
}

static void resolve(const gs_plot_file_desc *in, gs_plot_file_desc *out)
{
    *out = in ? *in : (gs_plot_file_desc){0};
    if (out->width_mm <= 0) out->width_mm = 160;
    if (out->height_mm <= 0) out->height_mm = 100;
    if (out->dpi <= 0) out->dpi = 200;
}

void gs_plot_png_size(const gs_plot_file_desc *file, int *width_px, int *height_px)
{
    gs_plot_file_desc f;
    resolve(file, &f);
    *width_px = (int)lround(f.width_mm / 25.4 * f.dpi);
    *height_px = (int)lround(f.height_mm / 25.4 * f.dpi);
}

/* The SVG is collected in memory first so its surface ids can be fixed. */
typedef struct mem_buf {
    char *data;
    size_t n, cap;
} mem_buf;

static cairo_status_t write_to_mem(void *closure, const unsigned char *data, unsigned int len)
{
    mem_buf *m = closure;
    if (m->n + len + 1 > m->cap) {
        size_t cap = m->cap ? m->cap : 1 << 16;
        while (cap < m->n + len + 1) cap *= 2;
        char *nd = realloc(m->data, cap);
        if (!nd) return CAIRO_STATUS_NO_MEMORY;
        m->data = nd;
        m->cap = cap;
    }
    memcpy(m->data + m->n, data, len);
    m->n += len;
    m->data[m->n] = '\0';
    return CAIRO_STATUS_SUCCESS;
}

/* cairo names the SVG's drawing group "surfaceN" after a process-wide
 * surface counter, so the second figure a process draws differs from the
 * first in that id alone. Renumbering the ids by first appearance makes the
 * file depend on the figure only. */
static int write_svg_stable(const mem_buf *m, FILE *f)
{
    static const char KEY[] = "surface";
    const size_t klen = sizeof KEY - 1;
    long seen[64];
    int n_seen = 0;
    const char *p = m->data, *end = m->data + m->n;
    while (p < end) {
        const char *hit = strstr(p, KEY);
        if (!hit) {
            if (fwrite(p, 1, (size_t)(end - p), f) != (size_t)(end - p)) return -1;
            break;
        }
        const char *digits = hit + klen;
        int is_ref = hit > m->data && (hit[-1] == '"' || hit[-1] == '#');
        if (!is_ref || *digits < '0' || *digits > '9') {
            if (fwrite(p, 1, (size_t)(digits - p), f) != (size_t)(digits - p)) return -1;
            p = digits;
            continue;
        }
        char *after;
        long id = strtol(digits, &after, 10);
        int k = 0;
        while (k < n_seen && seen[k] != id) k++;
        if (k == n_seen && n_seen < 64) seen[n_seen++] = id;
        if (fwrite(p, 1, (size_t)(digits - p), f) != (size_t)(digits - p)) return -1;
        fprintf(f, "%d", k + 1);
        p = after;
    }
    return ferror(f) ? -1 : 0;
}

/* CRC-32 of PNG chunks (ISO 3309 polynomial, as the PNG spec gives it). */
static uint32_t png_crc(const unsigned char *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

static void put_be32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

/* cairo's PNG carries no resolution, so slide and document tools assume 72
 * or 96 dpi and import a 160 mm figure at 440 mm. A pHYs chunk (pixels per
 * metre) right after IHDR, where the PNG spec wants it before IDAT, gives
 * the PNG its physical size. */
static int write_png_with_dpi(const mem_buf *m, double dpi, FILE *f)
{
    const size_t head = 8 + 8 + 13 + 4; /* signature + IHDR chunk */
    if (m->n < head || memcmp(m->data + 12, "IHDR", 4) != 0) return -1;
    unsigned char chunk[4 + 4 + 9 + 4];
    uint32_t ppm = (uint32_t)lround(dpi / 0.0254);
    put_be32(chunk, 9);
    memcpy(chunk + 4, "pHYs", 4);
    put_be32(chunk + 8, ppm);
    put_be32(chunk + 12, ppm);
    chunk[16] = 1; /* unit: metre */
    put_be32(chunk + 17, png_crc(chunk + 4, 4 + 9));
    if (fwrite(m->data, 1, head, f) != head || fwrite(chunk, 1, sizeof chunk, f) != sizeof chunk ||
        fwrite(m->data + head, 1, m->n - head, f) != m->n - head)
        return -1;
    return 0;
}

static cairo_status_t write_to_file(void *closure, const unsigned char *data, unsigned int len)
{
    return fwrite(data, 1, len, (FILE *)closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* Draws into a vector surface or an image and streams it to f. */
static int render(file_kind kind, const gs_plot_file_desc *fd, const char *title, gs_plot_draw_fn draw,
                  const void *user, FILE *f, gs_error *err)
{
    double w_pt = fd->width_mm * PT_PER_MM, h_pt = fd->height_mm * PT_PER_MM;
    cairo_surface_t *s;
    int wpx = 0, hpx = 0;
    mem_buf svg = {0};
    if (kind == KIND_PNG) {
        gs_plot_png_size(fd, &wpx, &hpx);
        s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, wpx, hpx);
    } else if (kind == KIND_SVG) {
        s = cairo_svg_surface_create_for_stream(write_to_mem, &svg, w_pt, h_pt);
        cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
    } else {
        s = cairo_pdf_surface_create_for_stream(write_to_file, f, w_pt, h_pt);
        /* a fixed date instead of "now": the same figure gives the same file */
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "glidesim " GLIDESIM_VERSION);
        if (title) cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, title);
    }
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "cairo surface: %s",
                     cairo_status_to_string(cairo_surface_status(s)));
        cairo_surface_destroy(s);
        free(svg.data);
        return -1;
    }
    cairo_t *cr = cairo_create(s);
    if (kind == KIND_PNG) cairo_scale(cr, (double)wpx / w_pt, (double)hpx / h_pt);
    int rc = draw(cr, w_pt, h_pt, user, err);
    cairo_destroy(cr);
    if (rc == 0 && kind == KIND_PNG) {
        cairo_surface_flush(s);
        mem_buf png = {0};
        if (cairo_surface_write_to_png_stream(s, write_to_mem, &png) != CAIRO_STATUS_SUCCESS)
            rc = gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "cannot encode the PNG");
        else if (write_png_with_dpi(&png, fd->dpi, f))
            rc = gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "cannot write: %s", strerror(errno));
        free(png.data);
    }
    cairo_surface_finish(s);
    if (rc == 0 && cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
        rc = gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "cairo: %s", cairo_status_to_string(cairo_surface_status(s)));
    cairo_surface_destroy(s);
    if (rc == 0 && kind == KIND_SVG && write_svg_stable(&svg, f))
        rc = gs_error_set(err, GS_ERR_IO, NULL, 0, NULL, "cannot write: %s", strerror(errno));
    free(svg.data);
    return rc;
}

static int draw_figure(cairo_t *cr, double w, double h, const void *user, gs_error *err)
{
    return gs_plot_draw(cr, w, h, (const gs_plot_desc *)user, err);
}

int gs_plot_write(const char *path, const gs_plot_file_desc *file, const gs_plot_desc *desc, gs_error *err)
{
    return gs_plot_write_with(path, file, desc->title, draw_figure, desc, err);
}

int gs_plot_write_with(const char *path, const gs_plot_file_desc *file, const char *title, gs_plot_draw_fn draw,
                       const void *user, gs_error *err)
{
    file_kind kind = kind_of(path);
    if (kind == KIND_UNKNOWN)
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "output must end in .png, .svg or .pdf");
    gs_plot_file_desc fd;
    resolve(file, &fd);
    if (!(fd.width_mm <= 2000 && fd.height_mm <= 2000 && fd.dpi <= 2400))
        return gs_error_set(err, GS_ERR_INPUT, path, 0, NULL, "size or dpi out of range (at most 2000 mm, 2400 dpi)");
    char tmp[1200];
    snprintf(tmp, sizeof tmp, "%s.tmp-XXXXXX", path);
    int fdno = mkstemp(tmp);
    if (fdno < 0)
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot create a file next to it: %s", strerror(errno));
    FILE *f = fdopen(fdno, "wb");
    if (!f) {
        close(fdno);
        unlink(tmp);
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot open: %s", strerror(errno));
    }
    int rc = render(kind, &fd, title, draw, user, f, err);
    if (fclose(f) != 0 && rc == 0)
        rc = gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot write: %s", strerror(errno));
    /* an error of the drawing or encoding names the file being written */
    if (rc && err && !err->file[0]) snprintf(err->file, sizeof err->file, "%s", path);
    /* mkstemp makes the file 0600; a figure is an ordinary document */
    if (rc == 0) {
        mode_t m = umask(0);
        umask(m);
        chmod(tmp, 0666 & ~m);
    }
    if (rc == 0 && rename(tmp, path) != 0)
        rc = gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot rename into place: %s", strerror(errno));
    if (rc) unlink(tmp);
    return rc;
}

/* Freeing cairo's and fontconfig's caches at exit only matters to a leak
 * checker, and cairo_debug_reset_static_data() asserts (abort) when any
 * cairo object is still alive — pango may still hold one from its font
 * map's worker thread, which made a plain `glidesim plot` abort now and
 * then. So only the sanitizer builds, whose leak reports need it, do it. */
void gs_plot_shutdown(void)
{
#ifdef GLIDESIM_LEAK_CHECKED
    pango_cairo_font_map_set_default(NULL);
    cairo_debug_reset_static_data();
    FcFini();
#endif
}
