/* cmd_golden: `glidesim golden` checks rendered frames against the golden
 * baselines in tests/golden/<case>/ (scene.yaml, baseline.json, frame PNGs),
 * and `glidesim golden --update` remakes them on purpose.
 *
 * The check has two paths. When this machine's renderer identity (GL_RENDERER,
 * GL_VERSION with the Mesa and LLVM versions, backend, MSAA samples) equals
 * the baseline's, llvmpipe is deterministic and every frame's exact hash must
 * match. Otherwise pixels legitimately move, and each frame is compared with
 * the reference PNG under the case's tolerances. The path taken is printed.
 * A failing frame is written, with its diff picture, under --out, and the
 * command that shows them is printed.
 *
 * --mutate changes what is drawn on purpose (the check must then fail); it is
 * how the tests prove the scheme is not blind. See docs/visual-regression.md. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "commands.h"

/* Without the renderer (GLIDESIM_RENDER=OFF) there are no frames to check. */
#if defined(__has_include)
#if __has_include("render.h")
#define GOLDEN_HAVE_RENDER 1
#endif
#endif

#ifndef GOLDEN_HAVE_RENDER
int gs_cmd_golden(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "glidesim golden: this glidesim was built without the renderer\n");
    return 2;
}
#else

#include "compare.h"
#include "render.h"
#include "scene.h"
#include "ytree.h"

#define GOLDEN_MAX_FRAMES 16
#define GOLDEN_MAX_CASES 64
#define GOLDEN_MAX_SETS 16

typedef enum golden_mutation {
    MUT_NONE = 0,
    MUT_HIDE_UMBILICAL,  /* image space: the cable's pixels painted over with the sea beside it */
    MUT_MOVE_FLOAT,      /* the float drawn move_cm further north */
    MUT_WATER_SHIFT,     /* image space: sea pixels 3 levels bluer */
    MUT_FRAME_LATER      /* every frame one frame period later */
} golden_mutation;

typedef struct golden_opts {
    int update, force_tolerant, require_exact, quiet;
    const char *dir, *out, *backend;
    golden_mutation mutation;
    double move_cm;
    const char *sets[GOLDEN_MAX_SETS];
    int nsets;
    const char *cases[GOLDEN_MAX_CASES];
    int ncases;
} golden_opts;

typedef struct golden_identity {
    char gl_renderer[256], gl_version[256], mesa[64], llvm[64], backend[16];
    int msaa;
} golden_identity;

/* Tolerances of the cross-identity path (baseline.json "tolerance"). */
typedef struct golden_tolerance {
    double threshold;
    long max_diff_pixels;
    double max_mean_delta;   /* largest |mean change| of one channel, levels */
    int max_phash_distance;
} golden_tolerance;

typedef struct golden_frame {
    double t_s;
    char file[64];
    int width, height;
    gs_exact_hash exact;
    uint64_t phash;
} golden_frame;

typedef struct golden_baseline {
    golden_identity id;
    golden_tolerance tol;
    int nframes;
    golden_frame frames[GOLDEN_MAX_FRAMES];
} golden_baseline;

/* What a render of one case produced. */
typedef struct golden_render {
    golden_identity id;
    int nframes;
    double t_s[GOLDEN_MAX_FRAMES];
    gs_image frames[GOLDEN_MAX_FRAMES];
} golden_render;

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
static const golden_tolerance GOLDEN_DEFAULT_TOLERANCE = {0.02, 8, 0.5, 10};

static void golden_usage(FILE *f)
{
    fprintf(f,
            "usage: glidesim golden [options] [CASE...]\n\n"
            "Renders each case of the golden directory (a folder with scene.yaml) and checks the\n"
            "frames against its baseline.json: exact hashes when the renderer identity matches,\n"
            "otherwise a tolerant pixel comparison with the reference PNGs.\n\n"
            "  --update               remake baseline.json and the reference PNGs (on purpose only)\n"
            "  --dir DIR              golden directory (default tests/golden)\n"
            "  --out DIR              where failing frames and diffs go (default golden-out)\n"
            "  --backend osmesa|egl   override the scenes' backend\n"
            "  --set key.path=value   override a scene key (repeatable)\n"
            "  --tolerant             take the tolerant path even when the identity matches\n"
            "  --exact                require exact hashes even when the identity differs\n"
            "                         (determinism checks: another backend or thread count)\n"
            "  --mutate KIND          draw something else on purpose, to prove the check fails:\n"
            "                         hide-umbilical | move-float | water-shift | frame-later\n"
            "  --move-cm CM           distance for move-float (default 5)\n"
            "  --quiet                print failures and the summary only\n"
            "exit status: 0 all frames match, 1 a frame differs, 2 bad input or missing baseline\n");
}

/* ---- small helpers ---- */

static int make_dirs(const char *path)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = '\0';
        if (mkdir(buf, 0777) && errno != EEXIST) return -1;
        *p = '/';
    }
    return mkdir(buf, 0777) && errno != EEXIST ? -1 : 0;
}

static void print_err(const gs_error *err)
{
    char msg[1400];
    gs_error_format(err, msg, sizeof msg);
    fprintf(stderr, "glidesim golden: %s\n", msg);
}

/* "... Mesa 22.3.6 ..." -> "22.3.6"; "" when the word is absent. */
static void version_after(const char *s, const char *word, char *out, size_t size)
{
    out[0] = '\0';
    const char *p = strstr(s, word);
    if (!p) return;
    p += strlen(word);
    while (*p == ' ') p++;
    size_t n = 0;
    while (p[n] && (p[n] == '.' || (p[n] >= '0' && p[n] <= '9')) && n + 1 < size) n++;
    snprintf(out, size, "%.*s", (int)n, p);
}

static int identity_equal(const golden_identity *a, const golden_identity *b)
{
    return !strcmp(a->gl_renderer, b->gl_renderer) && !strcmp(a->gl_version, b->gl_version) &&
           !strcmp(a->backend, b->backend) && a->msaa == b->msaa;
}

static void identity_print(const char *label, const golden_identity *id)
{
    printf("  %s: %s | %s | %s, %d samples\n", label, id->gl_renderer, id->gl_version, id->backend, id->msaa);
}

/* ---- rendering a case ---- */

static int frame_times(const gs_scene *sc, double later_s, double *t, gs_error *err)
{
    gs_render_settings rs = gs_render_settings_resolve(&sc->render);
    double start = rs.start_s, end = rs.end_s > 0 ? rs.end_s : start;
    int n = 0;
    for (int k = 0; n < GOLDEN_MAX_FRAMES; k++) {
        double tk = start + k / rs.fps;
        if (tk > end + 1e-9) break;
        t[n++] = tk + later_s;
    }
    if (t[n - 1] > sc->sim.duration_s + 1e-9)
        return gs_error_set(err, GS_ERR_INPUT, sc->path, 0, "render.end_s",
                            "frame at %g s is after the end of the run (sim.duration_s %g)", t[n - 1],
                            sc->sim.duration_s);
    return n;
}

/* The state at time t, interpolated between the recorded samples. */
static void sample_at(const gs_record *rec, double period_s, double t, gs_sample *out)
{
    size_t i = (size_t)floor(t / period_s + 1e-9);
    if (i + 1 >= rec->n) {
        *out = rec->samples[rec->n - 1];
        return;
    }
    gs_sample_lerp(&rec->samples[i], &rec->samples[i + 1], t, out);
}

static int run_sim(const gs_scene *sc, gs_record *rec, const gs_wave_field **wf, gs_sim **simp,
                   gs_error *err)
{
    gs_sim *sim = gs_sim_make(&sc->sim, err);
    if (!sim) return -1;
    gs_record_init(rec);
    if (gs_sim_run(sim, rec, NULL, NULL, err)) {
        gs_record_free(rec);
        gs_sim_free(sim);
        return -1;
    }
    *wf = gs_sim_get_wave_field(sim);
    *simp = sim;
    return 0;
}

static int render_desc_from_scene(const gs_scene *sc, const golden_opts *o, gs_render_desc *d,
                                  gs_error *err)
{
    gs_render_settings rs = gs_render_settings_resolve(&sc->render);
    memset(d, 0, sizeof *d);
    d->width = rs.width;
    d->height = rs.height;
    const char *backend = o->backend ? o->backend : rs.backend;
    if (gs_gl_backend_parse(backend, &d->backend))
        return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "backend", "unknown backend '%s' (osmesa or egl)", backend);
    if (gs_camera_kind_parse(rs.camera, &d->camera.kind))
        return gs_error_set(err, GS_ERR_INPUT, sc->path, 0, "render.camera", "unknown camera '%s'", rs.camera);
    d->camera.distance_m = rs.camera_distance_m;
    d->camera.elevation_deg = rs.camera_elevation_deg;
    d->camera.azimuth_deg = rs.camera_azimuth_deg;
    d->camera.fov_deg = rs.camera_fov_deg;
    d->hud = -1; /* the HUD is cairo/pango text: a separate concern, kept out of frame baselines */
    d->vehicle = &sc->sim.vehicle;
    return 0;
}

static void identity_from_renderer(const gs_renderer *r, const gs_render_desc *d, golden_identity *id)
{
    memset(id, 0, sizeof *id);
    snprintf(id->gl_renderer, sizeof id->gl_renderer, "%s", gs_renderer_gl_renderer(r));
    snprintf(id->gl_version, sizeof id->gl_version, "%s", gs_renderer_gl_version(r));
    version_after(id->gl_version, "Mesa", id->mesa, sizeof id->mesa);
    version_after(id->gl_renderer, "LLVM", id->llvm, sizeof id->llvm);
    snprintf(id->backend, sizeof id->backend, "%s", d->backend == GS_GL_BACKEND_EGL ? "egl" : "osmesa");
    id->msaa = gs_renderer_samples(r);
}

/* Image-space stand-in for "umbilical not drawn" (the renderer has no switch
 * for it): every pixel within 3 px of the projected float-glider chord takes
 * the colour 8 px to its side, i.e. the sea next to the cable. */
static void mutate_hide_umbilical(gs_image *img, const gs_camera *cam, const gs_sample *s)
{
    double ax, ay, bx, by;
    if (!gs_camera_project(cam, img->width, img->height, s->sf.north_m, s->sf.east_m, s->sf.down_m + 0.2, &ax, &ay) ||
        !gs_camera_project(cam, img->width, img->height, s->sg.north_m, s->sg.east_m, s->sg.down_m - 0.3, &bx, &by))
        return;
    double dx = bx - ax, dy = by - ay, len = sqrt(dx * dx + dy * dy);
    if (len < 1) return;
    double nx = -dy / len, ny = dx / len; /* unit normal of the chord */
    gs_image src;
    if (gs_image_copy(&src, img, NULL)) return;
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            double u = ((x + 0.5 - ax) * dx + (y + 0.5 - ay) * dy) / (len * len);
            double dist = fabs((x + 0.5 - ax) * nx + (y + 0.5 - ay) * ny);
            if (u < 0 || u > 1 || dist > 3) continue;
            int sx = (int)lround(x + 8 * nx), sy = (int)lround(y + 8 * ny);
            if (sx < 0 || sy < 0 || sx >= img->width || sy >= img->height) continue;
            memcpy(gs_image_pixel(img, x, y), gs_image_pixel(&src, sx, sy), 4);
        }
    gs_image_free(&src);
}

/* Image-space stand-in for a water colour change: pixels where blue leads
 * (the sea) get 3 levels more blue. */
static void mutate_water_shift(gs_image *img)
{
    long n = (long)img->width * img->height;
    for (long i = 0; i < n; i++) {
        uint8_t *p = img->rgba + i * 4;
        if (p[2] > p[0] + 10 && p[2] >= p[1] && p[2] <= 252) p[2] += 3;
    }
}

static void golden_render_free(golden_render *gr)
{
    for (int i = 0; i < gr->nframes; i++) gs_image_free(&gr->frames[i]);
    gr->nframes = 0;
}

static int render_frames(gs_renderer *r, const gs_scene *sc, const golden_opts *o, const gs_record *rec,
                         const gs_wave_field *wf, golden_render *gr, gs_error *err)
{
    for (int i = 0; i < gr->nframes; i++) {
        gs_sample s;
        sample_at(rec, sc->sim.output_period_s, gr->t_s[i], &s);
        if (o->mutation == MUT_MOVE_FLOAT) s.sf.north_m += o->move_cm / 100.0;
        gs_image *img = &gr->frames[i];
        if (gs_image_make(img, sc->render.width, sc->render.height, err) ||
            gs_renderer_frame(r, wf, &s, img->rgba, err))
            return -1;
        if (o->mutation == MUT_HIDE_UMBILICAL) mutate_hide_umbilical(img, gs_renderer_camera(r), &s);
        if (o->mutation == MUT_WATER_SHIFT) mutate_water_shift(img);
    }
    return 0;
}

/* Simulates the case's scene and renders its frames (with any mutation). */
static int golden_render_case(const char *scene_path, const golden_opts *o, golden_render *gr, gs_error *err)
{
    memset(gr, 0, sizeof *gr);
    gs_scene sc;
    if (gs_scene_load(&sc, scene_path, o->sets, o->nsets, err)) return -1;
    sc.render = gs_render_settings_resolve(&sc.render);
    double later = o->mutation == MUT_FRAME_LATER ? 1.0 / sc.render.fps : 0;
    int rc = -1, n = frame_times(&sc, later, gr->t_s, err);
    gs_render_desc d;
    gs_record rec;
    const gs_wave_field *wf;
    gs_sim *sim = NULL;
    gs_renderer *r = NULL;
    if (n > 0 && !render_desc_from_scene(&sc, o, &d, err) && !run_sim(&sc, &rec, &wf, &sim, err)) {
        gr->nframes = n;
        if ((r = gs_renderer_make(&d, err))) {
            identity_from_renderer(r, &d, &gr->id);
            rc = render_frames(r, &sc, o, &rec, wf, gr, err);
            gs_renderer_free(r);
        }
        gs_record_free(&rec);
        gs_sim_free(sim);
    }
    gs_scene_free(&sc);
    if (rc) golden_render_free(gr);
    return rc;
}

/* ---- baseline.json ---- */

static void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
    }
    fputc('"', f);
}

static void baseline_write(FILE *f, const golden_baseline *b, const char *case_name)
{
    const golden_identity *id = &b->id;
    fprintf(f, "{\n  \"program\": \"glidesim\",\n  \"version\": \"%s\",\n  \"case\": ", GLIDESIM_VERSION);
    json_str(f, case_name);
    fprintf(f, ",\n  \"made_by\": \"glidesim golden --update\",\n  \"identity\": {\n    \"gl_renderer\": ");
    json_str(f, id->gl_renderer);
    fprintf(f, ",\n    \"gl_version\": ");
    json_str(f, id->gl_version);
    fprintf(f, ",\n    \"mesa\": \"%s\",\n    \"llvm\": \"%s\",\n    \"backend\": \"%s\",\n    \"msaa\": %d\n  },\n",
            id->mesa, id->llvm, id->backend, id->msaa);
    fprintf(f, "  \"tolerance\": {\"threshold\": %.9g, \"max_diff_pixels\": %ld, \"max_mean_delta\": %.9g, "
               "\"max_phash_distance\": %d},\n  \"frames\": [",
            b->tol.threshold, b->tol.max_diff_pixels, b->tol.max_mean_delta, b->tol.max_phash_distance);
    for (int i = 0; i < b->nframes; i++) {
        const golden_frame *fr = &b->frames[i];
        char ex[33], ph[17];
        gs_exact_hash_hex(fr->exact, ex);
        gs_phash_hex(fr->phash, ph);
        fprintf(f, "%s\n    {\"t_s\": %.9g, \"file\": \"%s\", \"width\": %d, \"height\": %d, \"exact\": \"%s\", \"phash\": \"%s\"}",
                i ? "," : "", fr->t_s, fr->file, fr->width, fr->height, ex, ph);
    }
    fprintf(f, "\n  ]\n}\n");
}

static int baseline_save(const char *path, const golden_baseline *b, const char *case_name, gs_error *err)
{
    char tmp[1300];
    if (snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid()) >= (int)sizeof tmp)
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "path too long");
    FILE *f = fopen(tmp, "w");
    if (!f) return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot create: %s", strerror(errno));
    baseline_write(f, b, case_name);
    if (fclose(f) || rename(tmp, path)) {
        remove(tmp);
        return gs_error_set(err, GS_ERR_IO, path, 0, NULL, "cannot write: %s", strerror(errno));
    }
    return 0;
}

/* Scalar text of root.path, or NULL with err naming file, line and key. */
static const char *json_text(const gs_ynode *root, const char *path, const char *file, gs_error *err)
{
    const gs_ynode *n = gs_ytree_find(root, path);
    if (!n || n->kind != GS_YNODE_SCALAR) {
        gs_error_set(err, GS_ERR_INPUT, file, n ? n->line : 0, path, "missing or not a value");
        return NULL;
    }
    return n->text;
}

static int json_number(const gs_ynode *root, const char *path, const char *file, double *out, gs_error *err)
{
    const char *t = json_text(root, path, file, err);
    if (!t) return -1;
    char *end;
    *out = strtod(t, &end);
    if (end == t || *end)
        return gs_error_set(err, GS_ERR_INPUT, file, gs_ytree_find(root, path)->line, path, "'%s' is not a number", t);
    return 0;
}

static int json_copy(const gs_ynode *root, const char *path, const char *file, char *out, size_t size,
                     gs_error *err)
{
    const char *t = json_text(root, path, file, err);
    if (!t) return -1;
    snprintf(out, size, "%s", t);
    return 0;
}

static int baseline_read_identity(const gs_ynode *root, const char *file, golden_baseline *b, gs_error *err)
{
    double msaa;
    golden_identity *id = &b->id;
    if (json_copy(root, "identity.gl_renderer", file, id->gl_renderer, sizeof id->gl_renderer, err) ||
        json_copy(root, "identity.gl_version", file, id->gl_version, sizeof id->gl_version, err) ||
        json_copy(root, "identity.mesa", file, id->mesa, sizeof id->mesa, err) ||
        json_copy(root, "identity.llvm", file, id->llvm, sizeof id->llvm, err) ||
        json_copy(root, "identity.backend", file, id->backend, sizeof id->backend, err) ||
        json_number(root, "identity.msaa", file, &msaa, err))
        return -1;
    id->msaa = (int)msaa;
    double v[4];
    if (json_number(root, "tolerance.threshold", file, &v[0], err) ||
        json_number(root, "tolerance.max_diff_pixels", file, &v[1], err) ||
        json_number(root, "tolerance.max_mean_delta", file, &v[2], err) ||
        json_number(root, "tolerance.max_phash_distance", file, &v[3], err))
        return -1;
    b->tol = (golden_tolerance){v[0], (long)v[1], v[2], (int)v[3]};
    return 0;
}

static int baseline_read_frame(const gs_ynode *fr, const char *file, golden_frame *out, gs_error *err)
{
    double t, w, h;
    char ex[64], ph[64];
    if (json_number(fr, "t_s", file, &t, err) || json_copy(fr, "file", file, out->file, sizeof out->file, err) ||
        json_number(fr, "width", file, &w, err) || json_number(fr, "height", file, &h, err) ||
        json_copy(fr, "exact", file, ex, sizeof ex, err) || json_copy(fr, "phash", file, ph, sizeof ph, err))
        return -1;
    out->t_s = t;
    out->width = (int)w;
    out->height = (int)h;
    if (gs_exact_hash_parse(ex, &out->exact) || gs_phash_parse(ph, &out->phash))
        return gs_error_set(err, GS_ERR_INPUT, file, fr->line, "frames", "malformed hash '%s' / '%s'", ex, ph);
    return 0;
}

/* libyaml reads the JSON we write (JSON is a subset of YAML's flow style). */
static int baseline_load(const char *path, golden_baseline *b, gs_error *err)
{
    memset(b, 0, sizeof *b);
    gs_ynode *root = gs_ytree_load_file(path, err);
    if (!root) return -1;
    int rc = baseline_read_identity(root, path, b, err);
    const gs_ynode *frames = gs_ytree_get(root, "frames");
    if (!rc && (!frames || frames->kind != GS_YNODE_SEQ || frames->n < 1 || frames->n > GOLDEN_MAX_FRAMES))
        rc = gs_error_set(err, GS_ERR_INPUT, path, frames ? frames->line : 0, "frames",
                          "must be a list of 1 to %d frames", GOLDEN_MAX_FRAMES);
    for (int i = 0; !rc && i < frames->n; i++) rc = baseline_read_frame(frames->items[i], path, &b->frames[i], err);
    if (!rc) b->nframes = frames->n;
    gs_ytree_free(root);
    return rc;
}

/* ---- update and check ---- */

static int case_update(const char *dir, const char *name, const golden_opts *o)
{
    char scene[1024], path[1200];
    snprintf(scene, sizeof scene, "%s/%s/scene.yaml", dir, name);
    golden_render gr;
    gs_error err = {0};
    if (golden_render_case(scene, o, &gr, &err)) {
        print_err(&err);
        return 2;
    }
    golden_baseline b = {.id = gr.id, .tol = GOLDEN_DEFAULT_TOLERANCE, .nframes = gr.nframes};
    golden_baseline old;
    snprintf(path, sizeof path, "%s/%s/baseline.json", dir, name);
    if (access(path, F_OK) == 0 && baseline_load(path, &old, NULL) == 0) b.tol = old.tol; /* keep tuned tolerances */
    int rc = 0;
    for (int i = 0; i < gr.nframes && !rc; i++) {
        golden_frame *f = &b.frames[i];
        f->t_s = gr.t_s[i];
        snprintf(f->file, sizeof f->file, "frame-%02d.png", i);
        f->width = gr.frames[i].width;
        f->height = gr.frames[i].height;
        f->exact = gs_image_exact_hash(&gr.frames[i]);
        f->phash = gs_image_phash(&gr.frames[i]);
        snprintf(path, sizeof path, "%s/%s/%s", dir, name, f->file);
        rc = gs_image_save_png(&gr.frames[i], path, &(gs_png_write_desc){.zlib_level = 9}, &err);
    }
    snprintf(path, sizeof path, "%s/%s/baseline.json", dir, name);
    if (!rc) rc = baseline_save(path, &b, name, &err);
    golden_render_free(&gr);
    if (rc) {
        print_err(&err);
        return 1;
    }
    printf("golden %s: baseline written (%d frames)\n", name, b.nframes);
    identity_print("identity", &b.id);
    return 0;
}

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

/* Writes the new frame and its diff against the reference (if readable). */
static void save_failure(const golden_opts *o, const char *name, const char *ref_path, const golden_frame *f,
                         const gs_image *img)
{
    char dir[1024], new_path[1200], diff_path[1200];
    snprintf(dir, sizeof dir, "%s/%s", o->out, name);
    if (make_dirs(dir)) {
        fprintf(stderr, "glidesim golden: cannot create %s: %s\n", dir, strerror(errno));
        return;
    }
    snprintf(new_path, sizeof new_path, "%s/%.*s.new.png", dir, (int)strlen(f->file) - 4, f->file);
    snprintf(diff_path, sizeof diff_path, "%s/%.*s.diff.png", dir, (int)strlen(f->file) - 4, f->file);
    gs_image ref, diff;
    gs_compare_result r;
    gs_error err = {0};
    if (gs_image_save_png(img, new_path, NULL, &err)) print_err(&err);
    if (!gs_image_load_png(&ref, ref_path, NULL)) {
        if (!gs_image_compare(&ref, img, NULL, &r, &diff, NULL)) {
            printf("    against %s: %ld pixels changed, %ld beyond %g", ref_path, r.changed_pixels, r.diff_pixels,
                   r.threshold);
            if (r.diff_pixels)
                printf(" in x %d..%d, y %d..%d", r.bbox_x0, r.bbox_x1, r.bbox_y0, r.bbox_y1);
            printf("; largest %.3f at (%d,%d)\n", r.max_distance, r.max_x, r.max_y);
            if (gs_image_save_png(&diff, diff_path, NULL, &err)) print_err(&err);
            gs_image_free(&diff);
        }
        gs_image_free(&ref);
    }
    printf("    new frame: %s\n    diff:      %s\n    see: glidesim compare %s %s --diff %s\n", new_path,
           diff_path, ref_path, new_path, diff_path);
}

static int check_exact(const golden_frame *f, const gs_image *img, char *why, size_t size)
{
    gs_exact_hash h = gs_image_exact_hash(img);
    if (gs_exact_hash_equal(h, f->exact)) return 0;
    char want[33], got[33];
    gs_exact_hash_hex(f->exact, want);
    gs_exact_hash_hex(h, got);
    snprintf(why, size, "exact hash %s, baseline %s", got, want);
    return 1;
}

static int check_tolerant(const golden_baseline *b, const char *ref_path, const gs_image *img, char *why,
                          size_t size)
{
    gs_image ref;
    gs_error err = {0};
    if (gs_image_load_png(&ref, ref_path, &err)) {
        snprintf(why, size, "no reference frame: %.600s", err.message);
        return 2;
    }
    gs_compare_desc d = {.threshold = b->tol.threshold, .max_diff_pixels = b->tol.max_diff_pixels,
                         .max_phash_distance = b->tol.max_phash_distance ? b->tol.max_phash_distance : GS_COMPARE_PHASH_EQUAL};
    gs_compare_result r;
    int rc = gs_image_compare(&ref, img, &d, &r, NULL, &err);
    double shift = rc ? 0 : mean_shift(&ref, img);
    gs_image_free(&ref);
    if (rc) {
        snprintf(why, size, "%s", err.message);
        return 2;
    }
    gs_compare_explain(&r, why, (int)size);
    if (shift > b->tol.max_mean_delta) {
        size_t n = strlen(why);
        snprintf(why + n, size - n, "%smean colour moved by %.2f levels (%.2f allowed)", n ? "; " : "", shift,
                 b->tol.max_mean_delta);
        return 1;
    }
    return r.pass ? 0 : 1;
}

static int check_frames(const golden_opts *o, const char *name, const golden_baseline *b, const golden_render *gr,
                        int exact)
{
    int worst = 0;
    for (int i = 0; i < b->nframes; i++) {
        const golden_frame *f = &b->frames[i];
        char ref_path[1200], why[800] = "";
        snprintf(ref_path, sizeof ref_path, "%s/%s/%s", o->dir, name, f->file);
        int rc = exact ? check_exact(f, &gr->frames[i], why, sizeof why)
                       : check_tolerant(b, ref_path, &gr->frames[i], why, sizeof why);
        if (rc == 0 && !o->quiet) printf("  frame %d (t = %g s): ok\n", i, f->t_s);
        if (rc) {
            printf("  frame %d (t = %g s): FAIL: %s\n", i, f->t_s, why);
            save_failure(o, name, ref_path, f, &gr->frames[i]);
        }
        if (rc > worst) worst = rc;
    }
    return worst;
}

static int case_check(const char *name, const golden_opts *o)
{
    char path[1200], scene[1200];
    golden_baseline b;
    gs_error err = {0};
    snprintf(scene, sizeof scene, "%s/%s/scene.yaml", o->dir, name);
    if (access(scene, R_OK)) {
        fprintf(stderr, "glidesim golden: no case '%s': cannot read %s\n", name, scene);
        return 2;
    }
    snprintf(path, sizeof path, "%s/%s/baseline.json", o->dir, name);
    if (baseline_load(path, &b, &err)) {
        print_err(&err);
        fprintf(stderr, "glidesim golden: make it with: glidesim golden --update --dir %s %s\n", o->dir, name);
        return 2;
    }
    snprintf(scene, sizeof scene, "%s/%s/scene.yaml", o->dir, name);
    golden_render gr;
    if (golden_render_case(scene, o, &gr, &err)) {
        print_err(&err);
        return 2;
    }
    int same = identity_equal(&gr.id, &b.id), rc = 0;
    int exact = o->require_exact || (same && !o->force_tolerant);
    printf("golden %s: %s path (%s)\n", name, exact ? "exact-hash" : "tolerant",
           o->require_exact ? "--exact given" : same ? (o->force_tolerant ? "identity matches, --tolerant given" : "renderer identity matches the baseline")
                                             : "renderer identity differs from the baseline");
    if (!same || !o->quiet) {
        identity_print("baseline", &b.id);
        identity_print("this run", &gr.id);
    }
    if (gr.nframes != b.nframes) {
        printf("  FAIL: %d frames rendered, baseline has %d\n", gr.nframes, b.nframes);
        rc = 1;
    }
    for (int i = 0; !rc && i < b.nframes; i++)
        if (gr.frames[i].width != b.frames[i].width || gr.frames[i].height != b.frames[i].height) {
            printf("  FAIL: frame %d is %dx%d, baseline %dx%d\n", i, gr.frames[i].width, gr.frames[i].height,
                   b.frames[i].width, b.frames[i].height);
            rc = 1;
        }
    if (!rc) rc = check_frames(o, name, &b, &gr, exact);
    golden_render_free(&gr);
    printf("golden %s: %s\n", name, rc ? "FAIL" : "pass");
    if (rc == 1 && !o->mutation)
        printf("  if the change is intended, look at the frames, then: glidesim golden --update --dir %s %s\n"
               "  and commit %s/%s with the change that explains it\n", o->dir, name, o->dir, name);
    return rc;
}

/* ---- command line ---- */

static int list_cases(golden_opts *o)
{
    DIR *d = opendir(o->dir);
    if (!d) {
        fprintf(stderr, "glidesim golden: cannot open %s: %s\n", o->dir, strerror(errno));
        return -1;
    }
    static char names[GOLDEN_MAX_CASES][256];
    struct dirent *e;
    while ((e = readdir(d)) && o->ncases < GOLDEN_MAX_CASES) {
        char scene[1400];
        snprintf(scene, sizeof scene, "%s/%s/scene.yaml", o->dir, e->d_name);
        if (e->d_name[0] == '.' || access(scene, R_OK)) continue;
        snprintf(names[o->ncases], sizeof names[0], "%s", e->d_name);
        o->cases[o->ncases] = names[o->ncases];
        o->ncases++;
    }
    closedir(d);
    for (int i = 1; i < o->ncases; i++) /* sorted, so the output order is stable */
        for (int j = i; j > 0 && strcmp(o->cases[j - 1], o->cases[j]) > 0; j--) {
            const char *t = o->cases[j];
            o->cases[j] = o->cases[j - 1];
            o->cases[j - 1] = t;
        }
    if (o->ncases == 0) fprintf(stderr, "glidesim golden: no case (folder with scene.yaml) in %s\n", o->dir);
    return o->ncases ? 0 : -1;
}

static int parse_mutation(const char *s, golden_mutation *m)
{
    static const char *const names[] = {"none", "hide-umbilical", "move-float", "water-shift", "frame-later"};
    for (int i = 0; i < 5; i++)
        if (!strcmp(s, names[i])) {
            *m = (golden_mutation)i;
            return 0;
        }
    fprintf(stderr, "glidesim golden: --mutate: unknown '%s' (hide-umbilical, move-float, water-shift, frame-later)\n", s);
    return -1;
}

/* Options that take a value; -1 on error. */
static int parse_valued(golden_opts *o, const char *opt, const char *v)
{
    if (!strcmp(opt, "--dir")) o->dir = v;
    else if (!strcmp(opt, "--out")) o->out = v;
    else if (!strcmp(opt, "--backend")) o->backend = v;
    else if (!strcmp(opt, "--mutate")) return parse_mutation(v, &o->mutation);
    else if (!strcmp(opt, "--set")) {
        if (o->nsets >= GOLDEN_MAX_SETS) {
            fprintf(stderr, "glidesim golden: at most %d --set\n", GOLDEN_MAX_SETS);
            return -1;
        }
        o->sets[o->nsets++] = v;
    } else if (!strcmp(opt, "--move-cm")) {
        char *end;
        o->move_cm = strtod(v, &end);
        if (end == v || *end || !(fabs(o->move_cm) <= 1000)) {
            fprintf(stderr, "glidesim golden: --move-cm: '%s' is not a distance in cm\n", v);
            return -1;
        }
    } else {
        fprintf(stderr, "glidesim golden: unknown option '%s'\n", opt);
        return -1;
    }
    return 0;
}

/* 0 parsed, 1 help, -1 error. */
static int parse_golden_args(int argc, char **argv, golden_opts *o)
{
    memset(o, 0, sizeof *o);
    o->dir = "tests/golden";
    o->out = "golden-out";
    o->move_cm = 5;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) return 1;
        else if (!strcmp(a, "--update")) o->update = 1;
        else if (!strcmp(a, "--tolerant")) o->force_tolerant = 1;
        else if (!strcmp(a, "--exact")) o->require_exact = 1;
        else if (!strcmp(a, "--quiet")) o->quiet = 1;
        else if (!strncmp(a, "--", 2)) {
            if (i + 1 >= argc) {
                fprintf(stderr, "glidesim golden: %s needs a value\n", a);
                return -1;
            }
            if (parse_valued(o, a, argv[++i])) return -1;
        } else if (o->ncases < GOLDEN_MAX_CASES) {
            o->cases[o->ncases++] = a;
        }
    }
    if (o->update && (o->mutation || o->force_tolerant || o->require_exact || o->nsets)) {
        fprintf(stderr, "glidesim golden: --update cannot be combined with --mutate, --set, --tolerant or --exact "
                        "(a baseline is made from the case's scene.yaml as it is)\n");
        return -1;
    }
    return 0;
}

int gs_cmd_golden(int argc, char **argv)
{
    golden_opts o;
    int p = parse_golden_args(argc, argv, &o);
    if (p) {
        golden_usage(p > 0 ? stdout : stderr);
        return p > 0 ? 0 : 2;
    }
    if (o.ncases == 0 && list_cases(&o)) return 2;
    int worst = 0, failed = 0;
    for (int i = 0; i < o.ncases; i++) {
        int rc = o.update ? case_update(o.dir, o.cases[i], &o) : case_check(o.cases[i], &o);
        if (rc) failed++;
        if (rc > worst) worst = rc;
    }
    if (!o.update) printf("golden: %d of %d cases pass\n", o.ncases - failed, o.ncases);
    return worst;
}

#endif /* GOLDEN_HAVE_RENDER */
