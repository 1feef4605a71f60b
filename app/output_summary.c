/* output_summary: see output_summary.h. */
#include "output_summary.h"

#include "../scene/json_write.h"
#include "../sim/constants.h"

static void write_moments(gs_json *j, const char *name, const gs_moments *mo)
{
    gs_json_key(j, name);
    gs_json_object_begin(j);
    gs_json_member_number(j, "u_mean_m_s", mo->u_mean_m_s);
    gs_json_member_number(j, "u_std_m_s", mo->u_std_m_s);
    gs_json_member_number(j, "v_mean_m_s", mo->v_mean_m_s);
    gs_json_member_number(j, "v_std_m_s", mo->v_std_m_s);
    gs_json_member_number(j, "r_mean_deg_s", mo->r_mean_rad_s / GS_DEG);
    gs_json_member_number(j, "r_std_deg_s", mo->r_std_rad_s / GS_DEG);
    gs_json_object_end(j);
}

static void write_phases(gs_json *j, const gs_metrics *m)
{
    gs_json_key(j, "phases");
    gs_json_array_begin(j);
    for (int i = 0; i < m->n_phases; i++) {
        const gs_phase_stats *p = &m->phases[i];
        gs_json_object_begin(j);
        gs_json_member_number(j, "t_start_s", p->t_start_s);
        gs_json_member_number(j, "t_end_s", p->t_end_s);
        gs_json_member_number(j, "rudder_deg", p->rudder_rad / GS_DEG);
        gs_json_member_int(j, "samples", p->samples);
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
    gs_json_member_number(j, "target_deg", m->heading_target_rad / GS_DEG);
    gs_json_member_number(j, "sf_mae_deg", m->sf_mae_rad / GS_DEG);
    gs_json_member_number(j, "sg_mae_deg", m->sg_mae_rad / GS_DEG);
    gs_json_member_number(j, "rudder_mv_deg", m->rudder_mv_rad / GS_DEG);
    /* the same errors without the initial turn onto the target (docs/model.md, 12) */
    gs_json_member_number(j, "settled_from_s", GS_METRICS_SETTLE_S);
    gs_json_member_number(j, "sf_mae_settled_deg", m->sf_mae_settled_rad / GS_DEG);
    gs_json_member_number(j, "sg_mae_settled_deg", m->sg_mae_settled_rad / GS_DEG);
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
    gs_json_member_int(j, "frames", r->frames);
    gs_json_member_int(j, "width", r->width);
    gs_json_member_int(j, "height", r->height);
    gs_json_member_int(j, "fps", r->fps);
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
    gs_json_member_string(&j, "program", "glidesim");
    gs_json_member_string(&j, "version", GLIDESIM_VERSION);
    gs_json_member_uint64(&j, "seed", sc->sim.seed);
    gs_json_member_int(&j, "samples", (long long)n_samples);
    gs_json_key(&j, "scene");
    gs_scene_write_json(sc, f, 2);
    gs_json_value_written(&j);
    gs_json_member_number(&j, "hs_target_m", m->hs_target_m);
    gs_json_member_number(&j, "hs_realised_m", m->hs_realised_m);
    write_phases(&j, m);
    write_heading(&j, m);
    gs_json_key(&j, "umbilical");
    gs_umbilical_legacy legacy = {m->tension_mean_n, m->tension_max_n, m->slack_fraction};
    gs_output_umbilical_write_json(f, 2, &legacy, u);
    gs_json_value_written(&j);
    gs_json_member_number(&j, "sg_speed_mean_m_s", m->sg_speed_mean_m_s);
    gs_json_member_number(&j, "sg_speed_std_m_s", m->sg_speed_std_m_s);
    gs_json_member_number(&j, "sf_speed_mean_m_s", m->sf_speed_mean_m_s);
    if (render) write_render(&j, render);
    gs_json_object_end(&j);
    fputc('\n', f);
    return ferror(f) ? -1 : 0;
}
