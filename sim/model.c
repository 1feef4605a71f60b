/* model: the coupled float-umbilical-glider right-hand side; see model.h. */
#include "model.h"

#include <stdlib.h>
#include <string.h>

#include "body.h"
#include "constants.h"
#include "detmath.h"
#include "float_waves.h"
#include "foil.h"
#include "rudder.h"

_Static_assert(sizeof(gs_body_state) == 8 * sizeof(double), "gs_body_state must be 8 doubles");

int gs_model_make(gs_model *m, const gs_sim_desc *desc, const gs_wave_field *wf, gs_error *err)
{
    memset(m, 0, sizeof *m);
    m->desc = desc;
    m->wf = wf;
    gs_sincos(desc->current.direction_rad, &m->current_sin, &m->current_cos);
    size_t n = (size_t)(wf->n > 0 ? wf->n : 1);
    m->cos_phi = calloc(n, sizeof(double));
    m->sin_phi = calloc(n, sizeof(double));
    if (!m->cos_phi || !m->sin_phi || gs_drift_make(&m->drift, wf, &desc->vehicle) ||
        gs_wave_phasor_make(&m->phasor, wf)) {
        gs_model_free(m);
        return gs_error_set(err, GS_ERR_INTERNAL, NULL, 0, NULL, "out of memory");
    }
    int rc = desc->loads.rao ? gs_rao_table_make_wamit(&m->rao, wf, desc->loads.rao, err)
                             : gs_rao_table_make_box(&m->rao, wf, &desc->vehicle, !desc->loads.diffraction_off, err);
    gs_umbilical_env env = {.wf = wf, .current = &desc->current};
    if (rc || gs_umbilical_make_env(&m->umbilical, &desc->vehicle.umbilical, &env, err)) {
        gs_model_free(m);
        return -1;
    }
    return 0;
}

void gs_model_free(gs_model *m)
{
    free(m->cos_phi);
    free(m->sin_phi);
    gs_rao_table_free(&m->rao);
    gs_drift_free(&m->drift);
    gs_wave_phasor_free(&m->phasor);
    gs_umbilical_free(&m->umbilical);
    m->cos_phi = m->sin_phi = NULL;
}

/* Wave loads on the float (body axes), first and second order. */
static void float_wave_loads(gs_model *m, double t, const gs_body_state *sf, double tau[4])
{
    const gs_sim_desc *d = m->desc;
    gs_float_waves_desc fw = {.first_order = !d->loads.first_order_off,
                              .drift = d->loads.drift != GS_DRIFT_OFF,
                              .drift_mean_only = d->loads.drift == GS_DRIFT_MEAN};
    gs_float_waves_add(&fw, m->wf, &m->rao, &m->drift, &m->phasor, sf->north_m, sf->east_m, sf->heading_rad, t,
                       m->cos_phi, m->sin_phi, tau);
}

static void add_ned_force(gs_heading h, const double f_ned[3], double tau[4])
{
    double x, y;
    gs_ned_to_body(h, f_ned[0], f_ned[1], &x, &y);
    tau[0] += x;
    tau[1] += y;
    tau[2] += f_ned[2];
}

/* The current at depth z in the body's axes. */
static void current_in_body(const gs_model *m, gs_heading h, double z, double *uc, double *vc)
{
    double speed = gs_current_speed(&m->desc->current, z);
    gs_ned_to_body(h, speed * m->current_cos, speed * m->current_sin, uc, vc);
}

/* All eight state rates of one body from its loads. */
static void body_rates(const gs_body_params *p, const gs_body_state *b, gs_heading h, double uc, double vc,
                       const double tau[4], gs_body_state *ds)
{
    double acc[4];
    gs_body_kinematics(b, h, ds);
    gs_body_accelerations(p, b, uc, vc, tau, acc);
    ds->u_m_s = acc[0];
    ds->v_m_s = acc[1];
    ds->w_m_s = acc[2];
    ds->r_rad_s = acc[3];
}

static void float_rhs(gs_model *m, double t, const gs_body_state *sf, const gs_umbilical_forces *uf, gs_body_state *ds)
{
    const gs_float_params *p = &m->desc->vehicle.sf;
    double tau[4] = {0};
    float_wave_loads(m, t, sf, tau);
    /* down_m is measured from the unloaded floating position (docs/model.md 2) */
    tau[2] -= GS_RHO_KG_M3 * GS_G_M_S2 * p->waterplane_area_m2 * sf->down_m;
    tau[2] -= p->heave_damping_n_s_m * sf->w_m_s;
    gs_heading h = gs_heading_make(sf->heading_rad);
    add_ned_force(h, uf->f_sf_ned, tau);
    tau[3] += uf->n_sf_nm;
    double uc, vc;
    current_in_body(m, h, 0.0, &uc, &vc);
    body_rates(&p->body, sf, h, uc, vc, tau, ds);
}

static void glider_rhs(gs_model *m, double t, const gs_body_state *sg, const gs_umbilical_forces *uf, gs_body_state *ds,
                       gs_model_diag *diag)
{
    const gs_glider_params *p = &m->desc->vehicle.sg;
    double tau[4] = {0, 0, p->wet_weight_n, 0};
    gs_heading h = gs_heading_make(sg->heading_rad);
    add_ned_force(h, uf->f_sg_ned, tau);
    tau[3] += uf->n_sg_nm;
    double uc, vc;
    current_in_body(m, h, sg->down_m, &uc, &vc);
    double ur = sg->u_m_s - uc, wr = sg->w_m_s;
    double uf_r = ur, wf_r = wr; /* flow seen by the foils */
    if (m->desc->loads.foil_orbital_velocity && m->wf->n > 0) {
        gs_wave_kinematics k;
        gs_wave_field_kinematics(m->wf, sg->north_m, sg->east_m, sg->down_m, t, &k);
        double ox, oy;
        gs_ned_to_body(h, k.vel_m_s[0], k.vel_m_s[1], &ox, &oy);
        uf_r -= ox;
        wf_r -= k.vel_m_s[2];
    }
    gs_foil_result fr;
    gs_foil_forces(p, uf_r, wf_r, &fr);
    tau[0] += fr.fx_n;
    tau[2] += fr.fz_n;
    gs_rudder_add_forces(p, ur, m->rudder_rad, tau);
    body_rates(&p->body, sg, h, uc, vc, tau, ds);
    if (diag) {
        diag->foil_pitch_rad = fr.pitch_rad;
        diag->foil_aoa_rad = fr.aoa_rad;
        diag->foil_thrust_n = fr.fx_n;
    }
}

void gs_model_rhs(gs_model *m, double t, const double *y, double *dydt, gs_model_diag *diag)
{
    gs_body_state sf, sg, dsf, dsg;
    memcpy(&sf, y, sizeof sf);
    memcpy(&sg, y + 8, sizeof sg);
    gs_umbilical_forces uf;
    gs_umbilical_stage(&m->umbilical, t, &sf, &sg, &uf);
    float_rhs(m, t, &sf, &uf, &dsf);
    glider_rhs(m, t, &sg, &uf, &dsg, diag);
    memcpy(dydt, &dsf, sizeof dsf);
    memcpy(dydt + 8, &dsg, sizeof dsg);
    if (diag) diag->tension_n = uf.tension_n;
}

void gs_model_begin_step(gs_model *m, double t, const double *y)
{
    if (m->wf->n > 0) gs_wave_phasor_move(&m->phasor, m->wf, y[0], y[1], t);
}

void gs_model_initial_state(gs_model *m, double heading, double *y)
{
    const gs_vehicle *v = &m->desc->vehicle;
    double hang = v->sg.wet_weight_n + v->umbilical.wet_weight_n_m * v->umbilical.length_m;
    /* the float sinks by the glider's hanging weight over rho g A_wp */
    double sf_down = hang / (GS_RHO_KG_M3 * GS_G_M_S2 * v->sf.waterplane_area_m2);
    double stretch = hang / v->umbilical.stiffness_n_m;
    gs_body_state sf = {0}, sg = {0};
    sf.down_m = sf_down;
    sf.heading_rad = heading;
    sg.down_m = sf_down + v->umbilical.length_m + stretch;
    if (v->umbilical.model == GS_UMBILICAL_LUMPED) {
        /* the cable's own static shape: hanging straight, stretched by its tension */
        double top[3] = {0.0, 0.0, sf_down};
        sg.down_m = sf_down + gs_umbilical_lumped_hang(&m->umbilical, top, v->sg.wet_weight_n);
    }
    sg.heading_rad = heading;
    memcpy(y, &sf, sizeof sf);
    memcpy(y + 8, &sg, sizeof sg);
}
