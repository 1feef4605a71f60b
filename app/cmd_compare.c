/* cmd_compare: `glidesim compare A.png B.png` tells how far two frames are
 * apart (pixels beyond a YIQ threshold, the largest difference, the pHash
 * distance), optionally writes a diff picture, and exits 0 when within the
 * tolerances, 1 when not, 2 on bad input. Metric and defaults: imgcheck/compare.h. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "compare.h"

typedef struct compare_args {
    const char *a, *b, *diff;
    int json;
    gs_compare_desc desc;
} compare_args;

static void compare_usage(FILE *f)
{
    fprintf(f,
            "usage: glidesim compare A.png B.png [options]\n\n"
            "  --diff OUT.png             write a diff picture: B faded to grey, changes within the\n"
            "                             threshold light blue, beyond it yellow (just) to red (far)\n"
            "  --threshold T              per-pixel YIQ distance 0..1 that counts as different\n"
            "                             (default %g, about one grey level; 0 = any change counts)\n"
            "  --max-diff-pixels N        pixels allowed beyond the threshold (default 0)\n"
            "  --max-diff-ratio R         the same as a share 0..1 of all pixels; the larger\n"
            "                             of the two allowances applies (default 0)\n"
            "  --max-phash-distance D     perceptual-hash bits allowed to differ (default %d)\n"
            "  --json                     print the result as JSON\n"
            "exit status: 0 within the tolerances, 1 not, 2 bad input\n",
            GS_COMPARE_DEFAULT_THRESHOLD, GS_COMPARE_DEFAULT_PHASH_DISTANCE);
}

static int bad_value(const char *opt, const char *v, const char *want)
{
    fprintf(stderr, "glidesim compare: %s: '%s' is not %s\n", opt, v, want);
    return -1;
}

static int parse_double(const char *opt, const char *v, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double x = strtod(v, &end);
    if (end == v || *end || errno || !(x >= lo && x <= hi)) {
        char want[64];
        snprintf(want, sizeof want, "a number in %g..%g", lo, hi);
        return bad_value(opt, v, want);
    }
    *out = x;
    return 0;
}

static int parse_long(const char *opt, const char *v, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long x = strtol(v, &end, 10);
    if (end == v || *end || errno || x < lo || x > hi) {
        char want[64];
        snprintf(want, sizeof want, "an integer in %ld..%ld", lo, hi);
        return bad_value(opt, v, want);
    }
    *out = x;
    return 0;
}

/* One "--name value" or "--name=value" option; -1 on error. */
static int parse_option(compare_args *ca, const char *name, const char *v)
{
    double x;
    long n;
    if (!strcmp(name, "--diff"))
        ca->diff = v;
    else if (!strcmp(name, "--threshold")) {
        if (parse_double(name, v, 0, 1, &x)) return -1;
        ca->desc.threshold = x == 0 ? GS_COMPARE_ANY_CHANGE : x;
    } else if (!strcmp(name, "--max-diff-pixels")) {
        if (parse_long(name, v, 0, GS_IMAGE_MAX_PIXELS, &n)) return -1;
        ca->desc.max_diff_pixels = n;
    } else if (!strcmp(name, "--max-diff-ratio")) {
        if (parse_double(name, v, 0, 1, &x)) return -1;
        ca->desc.max_diff_ratio = x;
    } else if (!strcmp(name, "--max-phash-distance")) {
        if (parse_long(name, v, 0, 64, &n)) return -1;
        ca->desc.max_phash_distance = n == 0 ? GS_COMPARE_PHASH_EQUAL : (int)n;
    } else {
        fprintf(stderr, "glidesim compare: unknown option '%s'\n", name);
        return -1;
    }
    return 0;
}

/* 0 parsed, 1 help shown, -1 bad command line. */
static int parse_args(int argc, char **argv, compare_args *ca)
{
    memset(ca, 0, sizeof *ca);
    int npos = 0;
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (!strcmp(s, "--help") || !strcmp(s, "-h")) return 1;
        if (!strcmp(s, "--json")) {
            ca->json = 1;
        } else if (!strncmp(s, "--", 2)) {
            char name[64];
            const char *eq = strchr(s, '=');
            const char *v;
            if (eq) {
                snprintf(name, sizeof name, "%.*s", (int)(eq - s), s);
                v = eq + 1;
            } else {
                snprintf(name, sizeof name, "%s", s);
                if (i + 1 >= argc) {
                    fprintf(stderr, "glidesim compare: %s needs a value\n", s);
                    return -1;
                }
                v = argv[++i];
            }
            if (parse_option(ca, name, v)) return -1;
        } else if (npos < 2) {
            if (npos++ == 0)
                ca->a = s;
            else
                ca->b = s;
        } else {
            fprintf(stderr, "glidesim compare: unexpected argument '%s' (two images only)\n", s);
            return -1;
        }
    }
    if (npos != 2) {
        fprintf(stderr, "glidesim compare: needs two images, A.png and B.png\n");
        return -1;
    }
    return 0;
}

static void print_error(const gs_error *err)
{
    char msg[1200];
    gs_error_format(err, msg, sizeof msg);
    fprintf(stderr, "glidesim compare: %s\n", msg);
}

static void print_text(const compare_args *ca, const gs_compare_result *r, const char *ha, const char *hb,
                       const char *why)
{
    char pa[17], pb[17];
    gs_phash_hex(r->phash_a, pa);
    gs_phash_hex(r->phash_b, pb);
    printf("a: %s (%dx%d, " GS_EXACT_HASH_NAME ":%s)\n", ca->a, r->width, r->height, ha);
    printf("b: %s (%dx%d, " GS_EXACT_HASH_NAME ":%s)\n", ca->b, r->width, r->height, hb);
    printf("identical: %s\n", r->identical ? "yes" : "no");
    printf("changed_pixels: %ld (%.4f%%)\n", r->changed_pixels, 100.0 * r->changed_pixels / r->pixels);
    printf("diff_pixels: %ld (%.4f%%) beyond threshold %g, %ld allowed\n", r->diff_pixels, 100.0 * r->diff_ratio,
           r->threshold, r->allowed_diff_pixels);
    if (r->diff_pixels) printf("diff_box: x %d..%d, y %d..%d\n", r->bbox_x0, r->bbox_x1, r->bbox_y0, r->bbox_y1);
    printf("max_distance: %.6f at (%d,%d), largest channel change %d\n", r->max_distance, r->max_x, r->max_y,
           r->max_channel_delta);
    printf("phash_distance: %d (%d allowed; " GS_PHASH_NAME ":%s vs " GS_PHASH_NAME ":%s)\n", r->phash_distance,
           r->allowed_phash_distance, pa, pb);
    if (ca->diff) printf("diff_image: %s\n", ca->diff);
    printf("result: %s%s%s\n", r->pass ? "pass" : "FAIL", r->pass ? "" : ": ", why);
}

static void json_string(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

static void print_json(const compare_args *ca, const gs_compare_result *r, const char *ha, const char *hb,
                       const char *why)
{
    char pa[17], pb[17];
    gs_phash_hex(r->phash_a, pa);
    gs_phash_hex(r->phash_b, pb);
    printf("{\n  \"a\": {\"path\": ");
    json_string(ca->a);
    printf(", \"exact\": \"%s\", \"phash\": \"%s\"},\n  \"b\": {\"path\": ", ha, pa);
    json_string(ca->b);
    printf(", \"exact\": \"%s\", \"phash\": \"%s\"},\n", hb, pb);
    printf("  \"width\": %d, \"height\": %d, \"identical\": %s,\n", r->width, r->height,
           r->identical ? "true" : "false");
    printf("  \"changed_pixels\": %ld, \"diff_pixels\": %ld, \"diff_ratio\": %.9g,\n", r->changed_pixels,
           r->diff_pixels, r->diff_ratio);
    printf("  \"diff_box\": [%d, %d, %d, %d],\n", r->bbox_x0, r->bbox_y0, r->bbox_x1, r->bbox_y1);
    printf("  \"max_distance\": %.9g, \"max_at\": [%d, %d], \"max_channel_delta\": %d,\n", r->max_distance, r->max_x,
           r->max_y, r->max_channel_delta);
    printf("  \"phash_distance\": %d,\n", r->phash_distance);
    printf("  \"limits\": {\"threshold\": %.9g, \"max_diff_pixels\": %ld, \"max_phash_distance\": %d},\n", r->threshold,
           r->allowed_diff_pixels, r->allowed_phash_distance);
    printf("  \"pass\": %s, \"reason\": ", r->pass ? "true" : "false");
    json_string(why);
    printf("\n}\n");
}

static int load_both(const compare_args *ca, gs_image *a, gs_image *b)
{
    gs_error err = {0};
    if (gs_image_load_png(a, ca->a, &err)) {
        print_error(&err);
        return -1;
    }
    if (gs_image_load_png(b, ca->b, &err)) {
        print_error(&err);
        gs_image_free(a);
        return -1;
    }
    if (a->width != b->width || a->height != b->height) {
        fprintf(stderr, "glidesim compare: %s is %dx%d but %s is %dx%d; sizes differ, nothing compared\n", ca->a,
                a->width, a->height, ca->b, b->width, b->height);
        gs_image_free(a);
        gs_image_free(b);
        return -1;
    }
    return 0;
}

int gs_cmd_compare(int argc, char **argv)
{
    compare_args ca;
    int p = parse_args(argc, argv, &ca);
    if (p) {
        compare_usage(p > 0 ? stdout : stderr);
        return p > 0 ? 0 : 2;
    }
    gs_image a, b, diff;
    if (load_both(&ca, &a, &b)) return 2;
    gs_compare_result r;
    gs_error err = {0};
    int rc = gs_image_compare(&a, &b, &ca.desc, &r, ca.diff ? &diff : NULL, &err);
    if (rc == 0 && ca.diff && gs_image_save_png(&diff, ca.diff, NULL, &err)) rc = -2;
    if (rc == 0) {
        char ha[33], hb[33], why[512];
        gs_exact_hash_hex(gs_image_exact_hash(&a), ha);
        gs_exact_hash_hex(gs_image_exact_hash(&b), hb);
        gs_compare_explain(&r, why, sizeof why);
        if (ca.json)
            print_json(&ca, &r, ha, hb, why);
        else
            print_text(&ca, &r, ha, hb, why);
    } else {
        print_error(&err);
    }
    if (ca.diff) gs_image_free(&diff);
    gs_image_free(&a);
    gs_image_free(&b);
    if (rc == -2) return 1; /* could not write the diff */
    if (rc) return 2;
    return r.pass ? 0 : 1;
}
