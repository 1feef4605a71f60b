/* golden_check: see golden_check.h. */
#include "golden_check.h"
#ifdef GS_GOLDEN_HAVE_RENDER

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "compare.h"

/* Per-channel mean of b - a, in levels; the largest magnitude. */
static double mean_shift(const gs_image *a, const gs_image *b)
{
    double sum[3] = {0, 0, 0}, worst = 0;
    long n = (long)a->width * a->height;
    for (long i = 0; i < n; i++)
        for (int c = 0; c < 3; c++) sum[c] += (double)b->rgba[i * 4 + c] - a->rgba[i * 4 + c];
    for (int c = 0; c < 3; c++)
        if (fabs(sum[c] / n) > worst) worst = fabs(sum[c] / n);
    return worst;
}

/* Compares with the reference and writes the diff picture, if the reference reads. */
static void save_diff(const char *ref_path, const gs_image *img, const char *diff_path)
{
    gs_image ref, diff;
    gs_compare_result r;
    gs_error err = {0};
    if (gs_image_load_png(&ref, ref_path, NULL)) return;
    if (!gs_image_compare(&ref, img, NULL, &r, &diff, NULL)) {
        printf("    against %s: %ld pixels changed, %ld beyond %g", ref_path, r.changed_pixels, r.diff_pixels,
               r.threshold);
        if (r.diff_pixels) printf(" in x %d..%d, y %d..%d", r.bbox_x0, r.bbox_x1, r.bbox_y0, r.bbox_y1);
        printf("; largest %.3f at (%d,%d)\n", r.max_distance, r.max_x, r.max_y);
        if (gs_image_save_png(&diff, diff_path, NULL, &err)) gs_golden_print_error(&err);
        gs_image_free(&diff);
    }
    gs_image_free(&ref);
}

/* Writes the new frame and its diff against the reference. */
static void save_failure(const gs_golden_check_desc *d, const char *ref_path, const gs_golden_frame *f,
                         const gs_image *img)
{
    char dir[1024], new_path[1200], diff_path[1200];
    gs_error err = {0};
    snprintf(dir, sizeof dir, "%s/%s", d->out, d->name);
    if (gs_make_dirs(dir, &err)) {
        gs_golden_print_error(&err);
        return;
    }
    int stem = (int)strlen(f->file) - 4; /* without ".png" */
    snprintf(new_path, sizeof new_path, "%s/%.*s.new.png", dir, stem, f->file);
    snprintf(diff_path, sizeof diff_path, "%s/%.*s.diff.png", dir, stem, f->file);
    if (gs_image_save_png(img, new_path, NULL, &err)) gs_golden_print_error(&err);
    save_diff(ref_path, img, diff_path);
    printf("    new frame: %s\n    diff:      %s\n    see: glidesim compare %s %s --diff %s\n", new_path, diff_path,
           ref_path, new_path, diff_path);
}

static int check_exact(const gs_golden_frame *f, const gs_image *img, char *why, size_t size)
{
    gs_exact_hash h = gs_image_exact_hash(img);
    if (gs_exact_hash_equal(h, f->exact)) return 0;
    char want[33], got[33];
    gs_exact_hash_hex(f->exact, want);
    gs_exact_hash_hex(h, got);
    snprintf(why, size, "exact hash %s, baseline %s", got, want);
    return 1;
}

static int check_tolerant(const gs_golden_tolerance *tol, const char *ref_path, const gs_image *img, char *why,
                          size_t size)
{
    gs_image ref;
    gs_error err = {0};
    if (gs_image_load_png(&ref, ref_path, &err)) {
        snprintf(why, size, "no reference frame: %.600s", err.message);
        return 2;
    }
    gs_compare_desc d = {.threshold = tol->threshold,
                         .max_diff_pixels = tol->max_diff_pixels,
                         .max_phash_distance =
                             tol->max_phash_distance ? tol->max_phash_distance : GS_COMPARE_PHASH_EQUAL};
    gs_compare_result r;
    int rc = gs_image_compare(&ref, img, &d, &r, NULL, &err);
    double shift = rc ? 0 : mean_shift(&ref, img);
    gs_image_free(&ref);
    if (rc) {
        snprintf(why, size, "%s", err.message);
        return 2;
    }
    gs_compare_explain(&r, why, (int)size);
    if (shift > tol->max_mean_delta) {
        size_t n = strlen(why);
        snprintf(why + n, size - n, "%smean colour moved by %.2f levels (%.2f allowed)", n ? "; " : "", shift,
                 tol->max_mean_delta);
        return 1;
    }
    return r.pass ? 0 : 1;
}

/* 0 when the frames are as many and as large as the baseline's, else 1 (printed). */
static int check_sizes(const gs_golden_baseline *b, const gs_golden_frames *f)
{
    if (f->nframes != b->nframes) {
        printf("  FAIL: %d frames rendered, baseline has %d\n", f->nframes, b->nframes);
        return 1;
    }
    for (int i = 0; i < b->nframes; i++)
        if (f->frames[i].width != b->frames[i].width || f->frames[i].height != b->frames[i].height) {
            printf("  FAIL: frame %d is %dx%d, baseline %dx%d\n", i, f->frames[i].width, f->frames[i].height,
                   b->frames[i].width, b->frames[i].height);
            return 1;
        }
    return 0;
}

static int check_frame(const gs_golden_check_desc *d, const gs_golden_baseline *b, int i, const gs_image *img)
{
    const gs_golden_frame *f = &b->frames[i];
    char ref_path[1200], why[800] = "";
    gs_golden_case_path(ref_path, sizeof ref_path, d->dir, d->name, f->file);
    int rc = d->exact ? check_exact(f, img, why, sizeof why) : check_tolerant(&b->tol, ref_path, img, why, sizeof why);
    if (rc == 0 && !d->quiet) printf("  frame %d (t = %g s): ok\n", i, f->t_s);
    if (rc) {
        printf("  frame %d (t = %g s): FAIL: %s\n", i, f->t_s, why);
        save_failure(d, ref_path, f, img);
    }
    return rc;
}

int gs_golden_check_frames(const gs_golden_check_desc *d, const gs_golden_baseline *b, const gs_golden_frames *f)
{
    if (check_sizes(b, f)) return 1;
    int worst = 0;
    for (int i = 0; i < b->nframes; i++) {
        int rc = check_frame(d, b, i, &f->frames[i]);
        if (rc > worst) worst = rc;
    }
    return worst;
}

#endif
