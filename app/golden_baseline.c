/* golden_baseline: see golden_baseline.h. */
#define _POSIX_C_SOURCE 200809L
#include "golden_baseline.h"
#ifdef GS_GOLDEN_HAVE_RENDER

#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "atomic_file.h"
#include "json_write.h"

/* Defaults of the tolerant path. No second Mesa build was at hand to
 * calibrate them against real cross-version differences; they come from what
 * the mutations do to the canonical cases. The cable is thin and dark on
 * dark water: threshold 0.02 (about 5 grey levels) still counts 15-76 of its
 * pixels when it is hidden, a float moved 5 cm 27-88 (9-13 seen from the top
 * camera), against 8 allowed for edge pixels that rasterise differently. A
 * 3-level water shift moves no pixel by 0.02 but the mean colour by about 3
 * levels (0.5 allowed). The pHash of these low-contrast frames is noisy (one
 * frame later moves it 4-22 bits), so it only guards against gross changes.
 * Tune per case in baseline.json once a real cross-version diff is seen. */
static const gs_golden_tolerance DEFAULT_TOLERANCE = {0.02, 8, 0.5, 10};

/* ---- writing ---- */

/* A JSON string with the escapes of the scene's JSON writer. */
static void write_string(FILE *f, const char *s)
{
    gs_json j;
    gs_json_init(&j, f, 0);
    gs_json_string(&j, s);
}

static void write_identity(FILE *f, const gs_golden_identity *id)
{
    fprintf(f, "  \"identity\": {\n    \"gl_renderer\": ");
    write_string(f, id->gl_renderer);
    fprintf(f, ",\n    \"gl_version\": ");
    write_string(f, id->gl_version);
    fprintf(f,
            ",\n    \"mesa\": \"%s\",\n    \"llvm\": \"%s\",\n    \"backend\": \"%s\",\n    \"msaa\": %d,\n"
            "    \"antialias\": \"%s\"\n  },\n",
            id->mesa, id->llvm, id->backend, id->msaa, id->antialias);
}

static void write_frames(FILE *f, const gs_golden_baseline *b)
{
    fprintf(f, "  \"frames\": [");
    for (int i = 0; i < b->nframes; i++) {
        const gs_golden_frame *fr = &b->frames[i];
        char ex[33], ph[17];
        gs_exact_hash_hex(fr->exact, ex);
        gs_phash_hex(fr->phash, ph);
        fprintf(f,
                "%s\n    {\"t_s\": %.9g, \"file\": \"%s\", \"width\": %d, \"height\": %d, \"exact\": \"%s\", "
                "\"phash\": \"%s\"}",
                i ? "," : "", fr->t_s, fr->file, fr->width, fr->height, ex, ph);
    }
    fprintf(f, "\n  ]\n");
}

static void write_baseline(FILE *f, const gs_golden_baseline *b, const char *case_name)
{
    fprintf(f, "{\n  \"program\": \"glidesim\",\n  \"version\": \"%s\",\n  \"case\": ", GLIDESIM_VERSION);
    write_string(f, case_name);
    fprintf(f, ",\n  \"made_by\": \"glidesim golden --update\",\n");
    write_identity(f, &b->id);
    fprintf(f,
            "  \"tolerance\": {\"threshold\": %.9g, \"max_diff_pixels\": %ld, \"max_mean_delta\": %.9g, "
            "\"max_phash_distance\": %d},\n",
            b->tol.threshold, b->tol.max_diff_pixels, b->tol.max_mean_delta, b->tol.max_phash_distance);
    write_frames(f, b);
    fprintf(f, "}\n");
}

static int save_json(const gs_golden_baseline *b, const char *path, const char *case_name, gs_error *err)
{
    gs_atomic_file af;
    if (gs_atomic_open(&af, path, err)) return -1;
    write_baseline(af.f, b, case_name);
    return gs_atomic_commit(&af, err);
}

void gs_golden_baseline_from_frames(gs_golden_baseline *b, const gs_golden_frames *f, gs_golden_tolerance tol)
{
    memset(b, 0, sizeof *b);
    b->id = f->id;
    b->tol = tol;
    b->nframes = f->nframes;
    for (int i = 0; i < f->nframes; i++) {
        gs_golden_frame *fr = &b->frames[i];
        fr->t_s = f->t_s[i];
        snprintf(fr->file, sizeof fr->file, "frame-%02d.png", i);
        fr->width = f->frames[i].width;
        fr->height = f->frames[i].height;
        fr->exact = gs_image_exact_hash(&f->frames[i]);
        fr->phash = gs_image_phash(&f->frames[i]);
    }
}

int gs_golden_baseline_save(const gs_golden_baseline *b, const gs_golden_frames *f, const char *dir, const char *name,
                            gs_error *err)
{
    char path[1200];
    for (int i = 0; i < b->nframes; i++) {
        gs_golden_case_path(path, sizeof path, dir, name, b->frames[i].file);
        if (gs_image_save_png(&f->frames[i], path, &(gs_png_write_desc){.zlib_level = 9}, err)) return -1;
    }
    gs_golden_case_path(path, sizeof path, dir, name, "baseline.json");
    return save_json(b, path, name, err);
}

/* ---- reading: jansson; every number range-checked before it is cast ---- */

/* Member root.path ("identity.msaa"), or NULL with err naming file and key. */
static json_t *member(json_t *root, const char *path, const char *file, gs_error *err)
{
    char part[64];
    json_t *cur = root;
    for (const char *p = path; cur;) {
        size_t len = strcspn(p, ".");
        snprintf(part, sizeof part, "%.*s", (int)len, p);
        cur = json_is_object(cur) ? json_object_get(cur, part) : NULL;
        if (!p[len]) break;
        p += len + 1;
    }
    if (!cur) gs_error_set(err, GS_ERR_INPUT, file, 0, path, "missing");
    return cur;
}

static int read_number(json_t *root, const char *path, const char *file, double lo, double hi, double *out,
                       gs_error *err)
{
    json_t *v = member(root, path, file, err);
    if (!v) return -1;
    if (!json_is_number(v)) return gs_error_set(err, GS_ERR_INPUT, file, 0, path, "must be a number");
    double x = json_number_value(v);
    if (!(x >= lo && x <= hi))
        return gs_error_set(err, GS_ERR_INPUT, file, 0, path, "must be in [%g, %g], got %.10g", lo, hi, x);
    *out = x;
    return 0;
}

/* A number that is also a whole number (a count, a size). */
static int read_whole(json_t *root, const char *path, const char *file, double lo, double hi, double *out,
                      gs_error *err)
{
    if (read_number(root, path, file, lo, hi, out, err)) return -1;
    if (*out != (double)(long long)*out)
        return gs_error_set(err, GS_ERR_INPUT, file, 0, path, "must be a whole number, got %.10g", *out);
    return 0;
}

static int read_string(json_t *root, const char *path, const char *file, char *out, size_t size, gs_error *err)
{
    json_t *v = member(root, path, file, err);
    if (!v) return -1;
    if (!json_is_string(v)) return gs_error_set(err, GS_ERR_INPUT, file, 0, path, "must be a string");
    if (json_string_length(v) >= size)
        return gs_error_set(err, GS_ERR_INPUT, file, 0, path, "longer than %zu characters", size - 1);
    snprintf(out, size, "%s", json_string_value(v));
    return 0;
}

static int read_identity(json_t *root, const char *file, gs_golden_identity *id, gs_error *err)
{
    double msaa;
    if (read_string(root, "identity.gl_renderer", file, id->gl_renderer, sizeof id->gl_renderer, err) ||
        read_string(root, "identity.gl_version", file, id->gl_version, sizeof id->gl_version, err) ||
        read_string(root, "identity.mesa", file, id->mesa, sizeof id->mesa, err) ||
        read_string(root, "identity.llvm", file, id->llvm, sizeof id->llvm, err) ||
        read_string(root, "identity.backend", file, id->backend, sizeof id->backend, err) ||
        read_whole(root, "identity.msaa", file, 0, 64, &msaa, err))
        return -1;
    id->msaa = (int)msaa;
    /* baselines made before the FXAA pass have no antialias entry: they
     * were multisampled (or not at all) */
    json_t *ident = json_object_get(root, "identity");
    if (json_object_get(ident, "antialias"))
        return read_string(root, "identity.antialias", file, id->antialias, sizeof id->antialias, err);
    snprintf(id->antialias, sizeof id->antialias, "%s", id->msaa > 1 ? "msaa" : "none");
    return 0;
}

static int read_tolerance(json_t *root, const char *file, gs_golden_tolerance *tol, gs_error *err)
{
    double v[4];
    if (read_number(root, "tolerance.threshold", file, 0, 1, &v[0], err) ||
        read_whole(root, "tolerance.max_diff_pixels", file, 0, 1e12, &v[1], err) ||
        read_number(root, "tolerance.max_mean_delta", file, 0, 255, &v[2], err) ||
        read_whole(root, "tolerance.max_phash_distance", file, 0, 64, &v[3], err))
        return -1;
    *tol = (gs_golden_tolerance){v[0], (long)v[1], v[2], (int)v[3]};
    return 0;
}

static int read_frame(json_t *fr, const char *file, gs_golden_frame *out, gs_error *err)
{
    double t, w, h;
    char ex[64], ph[64];
    if (read_number(fr, "t_s", file, 0, 1e7, &t, err) ||
        read_string(fr, "file", file, out->file, sizeof out->file, err) ||
        read_whole(fr, "width", file, 1, 16384, &w, err) || read_whole(fr, "height", file, 1, 16384, &h, err) ||
        read_string(fr, "exact", file, ex, sizeof ex, err) || read_string(fr, "phash", file, ph, sizeof ph, err))
        return -1;
    out->t_s = t;
    out->width = (int)w;
    out->height = (int)h;
    if (gs_exact_hash_parse(ex, &out->exact) || gs_phash_parse(ph, &out->phash))
        return gs_error_set(err, GS_ERR_INPUT, file, 0, "frames", "malformed hash '%s' / '%s'", ex, ph);
    return 0;
}

static int read_frames(json_t *root, const char *file, gs_golden_baseline *b, gs_error *err)
{
    json_t *frames = json_object_get(root, "frames");
    size_t n = json_array_size(frames);
    if (!json_is_array(frames) || n < 1 || n > GS_GOLDEN_MAX_FRAMES)
        return gs_error_set(err, GS_ERR_INPUT, file, 0, "frames", "must be a list of 1 to %d frames",
                            GS_GOLDEN_MAX_FRAMES);
    for (size_t i = 0; i < n; i++) {
        json_t *fr = json_array_get(frames, i);
        if (!json_is_object(fr))
            return gs_error_set(err, GS_ERR_INPUT, file, 0, "frames", "frame %zu is not an object", i + 1);
        if (read_frame(fr, file, &b->frames[i], err)) return -1;
    }
    b->nframes = (int)n;
    return 0;
}

int gs_golden_baseline_load(gs_golden_baseline *b, const char *path, gs_error *err)
{
    memset(b, 0, sizeof *b);
    json_error_t je;
    json_t *root = json_load_file(path, JSON_REJECT_DUPLICATES | JSON_DECODE_INT_AS_REAL, &je);
    if (!root) return gs_error_set(err, GS_ERR_INPUT, path, je.line > 0 ? je.line : 0, NULL, "%s", je.text);
    int rc = read_identity(root, path, &b->id, err) || read_tolerance(root, path, &b->tol, err) ||
                     read_frames(root, path, b, err)
                 ? -1
                 : 0;
    json_decref(root);
    return rc;
}

gs_golden_tolerance gs_golden_tolerance_kept(const char *path)
{
    gs_golden_baseline old;
    if (access(path, F_OK) == 0 && gs_golden_baseline_load(&old, path, NULL) == 0) return old.tol;
    return DEFAULT_TOLERANCE;
}

#endif
