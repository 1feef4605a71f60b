/* golden_case: see golden_case.h. */
#include "golden_case.h"
#ifdef GS_GOLDEN_HAVE_RENDER

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cable_track.h"
#include "scene.h"

int gs_golden_mutation_parse(const char *name, gs_golden_mutation *out)
{
    static const char *const names[] = {"none", "hide-umbilical", "move-float", "water-shift", "frame-later"};
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++)
        if (!strcmp(name, names[i])) {
            *out = (gs_golden_mutation)i;
            return 0;
        }
    return -1;
}

void gs_golden_case_path(char *buf, size_t size, const char *dir, const char *name, const char *file)
{
    snprintf(buf, size, "%s/%s/%s", dir, name, file);
}

void gs_golden_print_error(const gs_error *err)
{
    char msg[1400];
    gs_error_format(err, msg, sizeof msg);
    fprintf(stderr, "glidesim golden: %s\n", msg);
}

void gs_golden_frames_free(gs_golden_frames *f)
{
    for (int i = 0; i < f->nframes; i++) gs_image_free(&f->frames[i]);
    f->nframes = 0;
}

/* The render.start_s..end_s frames (at most GS_GOLDEN_MAX_FRAMES), shifted
 * by later_s; their number, or -1 when one falls after the run. */
static int frame_times(const gs_scene *sc, double later_s, double *t, gs_error *err)
{
    gs_render_settings rs = gs_render_settings_resolve(&sc->render);
    double start = rs.start_s, end = rs.end_s > 0 ? rs.end_s : start;
    int n = 0;
    for (int k = 0; n < GS_GOLDEN_MAX_FRAMES; k++) {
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

static gs_sim *run_sim(const gs_scene *sc, gs_record *rec, gs_error *err)
{
    gs_sim *sim = gs_sim_make(&sc->sim, err);
    if (!sim) return NULL;
    gs_record_init(rec);
    if (gs_sim_run(sim, rec, NULL, NULL, err)) {
        gs_record_free(rec);
        gs_sim_free(sim);
        return NULL;
    }
    return sim;
}

static int render_desc_from_scene(const gs_scene *sc, const char *backend_override, gs_render_desc *d, gs_error *err)
{
    gs_render_settings rs = gs_render_settings_resolve(&sc->render);
    memset(d, 0, sizeof *d);
    d->width = rs.width;
    d->height = rs.height;
    const char *backend = backend_override ? backend_override : rs.backend;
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

/* Pixels within 3 px of the projected segment a-b take the colour 8 px to
 * its side in src (the sea next to the cable). */
static void hide_segment(gs_image *img, const gs_image *src, const gs_camera *cam, const double *a, const double *b)
{
    double ax, ay, bx, by;
    if (!gs_camera_project(cam, img->width, img->height, a[0], a[1], a[2], &ax, &ay) ||
        !gs_camera_project(cam, img->width, img->height, b[0], b[1], b[2], &bx, &by))
        return;
    double dx = bx - ax, dy = by - ay, len = sqrt(dx * dx + dy * dy);
    if (len < 1) return;
    double nx = -dy / len, ny = dx / len; /* unit normal of the chord */
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            double u = ((x + 0.5 - ax) * dx + (y + 0.5 - ay) * dy) / (len * len);
            double dist = fabs((x + 0.5 - ax) * nx + (y + 0.5 - ay) * ny);
            if (u < 0 || u > 1 || dist > 3) continue;
            int sx = (int)lround(x + 8 * nx), sy = (int)lround(y + 8 * ny);
            if (sx < 0 || sy < 0 || sx >= img->width || sy >= img->height) continue;
            memcpy(gs_image_pixel(img, x, y), gs_image_pixel(src, sx, sy), 4);
        }
}

/* Image-space stand-in for "umbilical not drawn" (the renderer has no switch
 * for it): the pixels along the projected float-glider chord (the spring),
 * or along the simulated cable's nodes, take the colour of the sea beside
 * them. */
static void mutate_hide_umbilical(gs_image *img, const gs_camera *cam, const gs_sample *s, const gs_cable_frame *c)
{
    gs_image src;
    if (gs_image_copy(&src, img, NULL)) return;
    if (c->n_nodes >= 2) {
        for (int k = 0; k + 1 < c->n_nodes; k++)
            hide_segment(img, &src, cam, c->node_ned_m + 3 * k, c->node_ned_m + 3 * (k + 1));
    } else {
        double a[3] = {s->sf.north_m, s->sf.east_m, s->sf.down_m + 0.2};
        double b[3] = {s->sg.north_m, s->sg.east_m, s->sg.down_m - 0.3};
        hide_segment(img, &src, cam, a, b);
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

/* The simulated cable at t into f (a model with a shape of its own),
 * interpolated between the recorded frames as the samples are; none (f
 * empty) for the spring. */
static int cable_at(gs_renderer *r, const gs_sim *sim, const gs_record *rec, double t, gs_cable_frame *f, gs_error *err)
{
    f->n_nodes = 0;
    if (!gs_umbilical_has_shape(gs_sim_umbilical(sim))) return gs_renderer_set_cable(r, NULL, err);
    if (gs_cable_frame_at(f, &rec->cable, t)) return gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "no cable record");
    return gs_renderer_set_cable(r, f, err);
}

/* Renders out->nframes frames at out->t_s from the recorded run. */
static int render_frames(gs_renderer *r, const gs_scene *sc, const gs_golden_case_desc *d, const gs_record *rec,
                         const gs_sim *sim, gs_golden_frames *out, gs_error *err)
{
    const gs_wave_field *wf = gs_sim_get_wave_field(sim);
    gs_cable_frame cable;
    gs_cable_frame_init(&cable);
    int rc = 0;
    for (int i = 0; rc == 0 && i < out->nframes; i++) {
        gs_sample s;
        sample_at(rec, sc->sim.output_period_s, out->t_s[i], &s);
        if ((rc = cable_at(r, sim, rec, out->t_s[i], &cable, err)) != 0) break;
        if (d->mutation == GS_GOLDEN_MUT_MOVE_FLOAT) s.sf.north_m += d->move_cm / 100.0;
        gs_image *img = &out->frames[i];
        if ((rc = gs_image_make(img, sc->render.width, sc->render.height, err)) != 0 ||
            (rc = gs_renderer_frame(r, wf, &s, img->rgba, err)) != 0)
            break;
        if (d->mutation == GS_GOLDEN_MUT_HIDE_UMBILICAL) mutate_hide_umbilical(img, gs_renderer_camera(r), &s, &cable);
        if (d->mutation == GS_GOLDEN_MUT_WATER_SHIFT) mutate_water_shift(img);
    }
    gs_cable_frame_free(&cable);
    return rc;
}

static int render_record(const gs_render_desc *rd, const gs_scene *sc, const gs_golden_case_desc *d,
                         const gs_record *rec, const gs_sim *sim, gs_golden_frames *out, gs_error *err)
{
    gs_renderer *r = gs_renderer_make(rd, err);
    if (!r) return -1;
    gs_golden_identity_from_renderer(&out->id, r, rd->backend);
    int rc = render_frames(r, sc, d, rec, sim, out, err);
    gs_renderer_free(r);
    return rc;
}

static int render_scene(const gs_scene *sc, const gs_golden_case_desc *d, gs_golden_frames *out, gs_error *err)
{
    double later_s = d->mutation == GS_GOLDEN_MUT_FRAME_LATER ? 1.0 / sc->render.fps : 0;
    int n = frame_times(sc, later_s, out->t_s, err);
    gs_render_desc rd;
    gs_record rec;
    gs_sim *sim;
    if (n <= 0 || render_desc_from_scene(sc, d->backend, &rd, err) || !(sim = run_sim(sc, &rec, err))) return -1;
    out->nframes = n;
    int rc = render_record(&rd, sc, d, &rec, sim, out, err);
    gs_record_free(&rec);
    gs_sim_free(sim);
    return rc;
}

int gs_golden_case_render(gs_golden_frames *out, const gs_golden_case_desc *d, gs_error *err)
{
    memset(out, 0, sizeof *out);
    gs_scene sc;
    if (gs_scene_load(&sc, d->scene_path, d->sets, d->nsets, err)) return -1;
    sc.render = gs_render_settings_resolve(&sc.render);
    int rc = render_scene(&sc, d, out, err);
    gs_scene_free(&sc);
    if (rc) gs_golden_frames_free(out);
    return rc;
}

#endif
