/* model: the wave glider as an ODE system y' = f(t, y) — the right-hand
 * side only, kept apart from the stepper (rk4.h) and the driver (sim.h), as
 * GSL does. The state is the two bodies' gs_body_state, float first:
 * y = (SF: north, east, down, heading, u, v, w, r; SG: the same), 16 values.
 * The rudder is an input held constant over a step. */
#ifndef GS_MODEL_H
#define GS_MODEL_H

#include "drift.h"
#include "rao.h"
#include "sim.h"
#include "umbilical.h"
#include "wave_phasor.h"

#define GS_STATE_DIM 16

typedef struct gs_model {
    const gs_sim_desc *desc; /* resolved; owned by the sim */
    const gs_wave_field *wf;
    gs_rao_table rao;
    gs_drift drift;
    gs_umbilical umbilical;
    double rudder_rad;               /* input, held over the step */
    double current_cos, current_sin; /* of the current's direction, once per run */
    gs_wave_phasor phasor;           /* the components' phasors near the float */
    double *cos_phi, *sin_phi;       /* scratch, wf->n */
} gs_model;

/* What a sample reports beyond the state. */
typedef struct gs_model_diag {
    double tension_n;
    double foil_pitch_rad, foil_aoa_rad, foil_thrust_n;
} gs_model_diag;

int gs_model_make(gs_model *m, const gs_sim_desc *desc, const gs_wave_field *wf, gs_error *err);
void gs_model_free(gs_model *m);

/* f(t, y); diag may be NULL. */
void gs_model_rhs(gs_model *m, double t_s, const double *y, double *dydt, gs_model_diag *diag);

/* Call before each step: moves the float's phasor reference to the state y at t. */
void gs_model_begin_step(gs_model *m, double t_s, const double *y);

/* The still-water equilibrium: float at its loaded draft, glider hanging
 * l_um + W/k below, both at rest on the given heading; a lumped cable is put
 * in its static hanging shape. */
void gs_model_initial_state(gs_model *m, double heading_rad, double *y);

#endif
