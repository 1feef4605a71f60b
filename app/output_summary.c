/* output_summary: see output_summary.h. */
#include "output_summary.h"

#include "../scene/json_write.h"
#include "../sim/constants.h"

static void write_moments(gs_json *j, const char *name, const gs_moments *mo)
{
    gs_json_key(j, name);
    gs_json_object_begin(j);
    gs_json_key(j, "u_mean_m_s");
    gs_json_number(j, mo->u_mean_m_s);
    gs_json_key(j, "u_std_m_s");
    gs_json_number(j, mo->u_std_m_s);
    gs_json_key(j, "v_mean_m_s");
    gs_json_number(j, mo->v_mean_m_s);
    gs_json_key(j, "v_std_m_s");
    gs_json_number(j, mo->v_std_m_s);
    gs_json_key(j, "r_mean_deg_s");
    gs_json_number(j, mo->r_mean_rad_s / GS_DEG);
    gs_json_key(j, "r_std_deg_s");
    gs_json_number(j, mo->r_std_rad_s / GS_DEG);
    gs_json_object_end(j);
}

static void write_phases(gs_json *j, const gs_metrics *m)
{
    gs_json_key(j, "phases");
    gs_json_array_begin(j);
    for (int i = 0; i < m->n_phases; i++) {
        const gs_phase_stats *p = &m->phases[i];
        gs_json_object_begin(j);
        gs_json_key(j, "t_start_s");
        gs_json_number(j, p->t_start_s);
        gs_json_key(j, "t_end_s");
        gs_json_number(j, p->t_end_s);
        gs_json_key(j, "rudder_deg");
        gs_json_number(j, p->rudder_rad / GS_DEG);
        gs_json_key(j, "samples");
        gs_json_int(j, p->samples);
        write_moments(j, "sg", &p->sg);
        write_moments(j, "sf", &p->sf);
        gs_json_object_end(j);
    }
    gs_json_array_end(j);
}

static void write_heading(gs_json *j, const gs_metrics *m)
{
    gs_json_key(j, "heading");
    if (!m->has_heading) {
        gs_json_null(j);
        return;
    }
    gs_json_object_begin(j);
    gs_json_key(j, "target_deg");
    gs_json_number(j, m->heading_target_rad / GS_DEG);
    gs_json_key(j, "sf_mae_deg");
    gs_json_number(j, m->sf_mae_rad / GS_DEG);
    gs_json_key(j, "sg_mae_deg");
    gs_json_number(j, m->sg_mae_rad / GS_DEG);
    gs_json_key(j, "rudder_mv_deg");
    gs_json_number(j, m->rudder_mv_rad / GS_DEG);
    /* the same errors without the initial turn onto the target (docs/model.md, 12) */
    gs_json_key(j, "settled_from_s");
    gs_json_number(j, GS_METRICS_SETTLE_S);
    gs_json_key(j, "sf_mae_settled_deg");
    gs_json_number(j, m->sf_mae_settled_rad / GS_DEG);
    gs_json_key(j, "sg_mae_settled_deg");
    gs_json_number(j, m->sg_mae_settled_rad / GS_DEG);
    gs_json_object_end(j);
}

static void write_render(gs_json *j, const gs_summary_render *r)
{
    gs_json_key(j, "render");
    gs_json_object_begin(j);
    const char *keys[] = {"backend", "device", "gl_vendor", "gl_renderer", "gl_version", "antialias"};
    const char *vals[] = {r->backend, r->device, r->gl_vendor, r->gl_renderer, r->gl_version, r->antialias};
    for (int i = 0; i < 6; i++) {
        gs_json_key(j, keys[i]);
        gs_json_string(j, vals[i] ? vals[i] : "");
    }
    gs_json_key(j, "frames");
    gs_json_int(j, r->frames);
    gs_json_key(j, "width");
    gs_json_int(j, r->width);
    gs_json_key(j, "height");
    gs_json_int(j, r->height);
    gs_json_key(j, "fps");
    gs_json_int(j, r->fps);
    gs_json_object_end(j);
}

int gs_output_summary_write(FILE *f, const gs_scene *sc, const gs_metrics *m, size_t n_samples,
                            const gs_umbilical_summary *u)
{
    return gs_output_summary_write_render(f, sc, m, n_samples, u, NULL);
}

int gs_output_summary_write_render(FILE *f, const gs_scene *sc, const gs_metrics *m, size_t n_samples,
                                   const gs_umbilical_summary *u, const gs_summary_render *render)
{
    gs_json j;
    gs_json_init(&j, f, 0);
    gs_json_object_begin(&j);
    gs_json_key(&j, "program");
    gs_json_string(&j, "glidesim");
    gs_json_key(&j, "version");
    gs_json_string(&j, GLIDESIM_VERSION);
    gs_json_key(&j, "seed");
    gs_json_uint64(&j, sc->sim.seed);
    gs_json_key(&j, "samples");
    gs_json_int(&j, (long long)n_samples);
    gs_json_key(&j, "scene");
    gs_scene_write_json(sc, f, 2);
    gs_json_value_written(&j);
    gs_json_key(&j, "hs_target_m");
    gs_json_number(&j, m->hs_target_m);
    gs_json_key(&j, "hs_realised_m");
    gs_json_number(&j, m->hs_realised_m);
    write_phases(&j, m);
    write_heading(&j, m);
    gs_json_key(&j, "umbilical");
    gs_umbilical_legacy legacy = {m->tension_mean_n, m->tension_max_n, m->slack_fraction};
    gs_output_umbilical_write_json(f, 2, &legacy, u);
    gs_json_value_written(&j);
    gs_json_key(&j, "sg_speed_mean_m_s");
    gs_json_number(&j, m->sg_speed_mean_m_s);
    gs_json_key(&j, "sg_speed_std_m_s");
    gs_json_number(&j, m->sg_speed_std_m_s);
    gs_json_key(&j, "sf_speed_mean_m_s");
    gs_json_number(&j, m->sf_speed_mean_m_s);
    if (render) write_render(&j, render);
    gs_json_object_end(&j);
    fputc('\n', f);
    return ferror(f) ? -1 : 0;
}
