/* umbilical: the cable between float and glider, behind a small interface
 * so that a second model (a lumped-mass cable) can be added as one new file.
 * A model turns the two bodies' states into forces (NED) on each end, the
 * torsional yaw moments, and the tension it reports. */
#ifndef GS_UMBILICAL_H
#define GS_UMBILICAL_H

#include "error.h"
#include "record.h"
#include "vehicle.h"

typedef struct gs_umbilical_forces {
    double f_sf_ned[3]; /* force on the float, N */
    double f_sg_ned[3]; /* force on the glider, N */
    double n_sf_nm;     /* torsional yaw moment on the float */
    double n_sg_nm;     /* ... on the glider */
    double tension_n;   /* >= 0; 0 when slack */
} gs_umbilical_forces;

typedef void (*gs_umbilical_forces_fn)(const gs_umbilical_params *p, const gs_body_state *sf, const gs_body_state *sg,
                                       gs_umbilical_forces *out);

typedef struct gs_umbilical {
    gs_umbilical_params params;
    gs_umbilical_forces_fn forces;
} gs_umbilical;

int gs_umbilical_make(gs_umbilical *u, const gs_umbilical_params *p, gs_error *err);
void gs_umbilical_eval(const gs_umbilical *u, const gs_body_state *sf, const gs_body_state *sg,
                       gs_umbilical_forces *out);

/* The paper's model (Sec. 2.4): tension-only spring F_t = k (|r_F - r_G| - l)
 * between the two centres, along the cable, and yaw moments
 * +F_t l_F sin(psi_G - psi_F) on the float, -F_t l_G sin(psi_G - psi_F) on
 * the glider. The cable's wet weight (per metre) hangs on the glider. */
void gs_umbilical_spring_forces(const gs_umbilical_params *p, const gs_body_state *sf, const gs_body_state *sg,
                                gs_umbilical_forces *out);

#endif
