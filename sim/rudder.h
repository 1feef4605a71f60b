/* rudder: lift and drag of the glider's tail rudder (paper Eqs. 29-31),
 * tau = (-F_D, -F_L, 0, F_L l_g) with F = 1/2 rho u_r|u_r| A C(delta).
 * Signs as the paper's Table 6: a positive rudder angle yaws the glider to a
 * positive yaw rate (heading increases) and pushes its stern to port, so the
 * sway speed goes negative. CL = slope * delta without stall (the NACA0012
 * polar stalls at 10 deg and cannot give the paper's turning radii; see
 * docs/model.md), CD = cd0 + k CL^2. */
#ifndef GS_RUDDER_H
#define GS_RUDDER_H

#include "vehicle.h"

/* Adds the rudder loads to tau (X, Y, Z, N). */
void gs_rudder_add_forces(const gs_glider_params *p, double ur_m_s, double delta_rad, double tau[4]);

#endif
