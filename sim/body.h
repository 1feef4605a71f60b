/* body: the 4-DOF (surge, sway, heave, yaw) rigid-body equations shared by
 * the float and the glider, in the paper's form (Eqs. 6, 17):
 *   M_RB nu' + C_RB nu + M_A nu_r' + C_A nu_r + D(nu_r) nu_r + g = tau
 * with the paper's Coriolis terms C = M L u_r (the selection matrix L keeps
 * only the sway-row, yaw-column entry: sway feels (m + A22) u_r r), quadratic
 * damping on the velocity relative to the current, and nu_c' the change of
 * the (constant, NED) current seen in the rotating body axes. */
#ifndef GS_BODY_H
#define GS_BODY_H

#include "record.h"
#include "vehicle.h"

/* cos and sin of a body's heading, computed once per right-hand side. */
typedef struct gs_heading {
    double c, s;
} gs_heading;
gs_heading gs_heading_make(double psi_rad);

/* Position and heading rates from the body-frame velocities. */
void gs_body_kinematics(const gs_body_state *s, gs_heading h, gs_body_state *ds);

/* Horizontal vectors between NED and body axes. */
void gs_ned_to_body(gs_heading h, double n, double e, double *x, double *y);
void gs_body_to_ned(gs_heading h, double x, double y, double *n, double *e);

/* Accelerations (u', v', w', r') given external loads tau (X, Y, Z, N; body
 * axes, restoring included by the caller) and the current (uc, vc) in body axes. */
void gs_body_accelerations(const gs_body_params *p, const gs_body_state *s, double uc, double vc, const double tau[4],
                           double acc[4]);

#endif
