/* foil: the glider's passively pitching hydrofoils, quasi-static. Each foil
 * pivots freely and weathervanes into the relative flow until it meets its
 * mechanical stop at +/- foil_stop from the glider's x axis; past the stop
 * the flow meets it at the angle of attack alpha = |flow angle| - stop
 * (never negative). Lift is perpendicular to the relative flow on the side
 * that pushes the glider forward, drag along it (paper Eqs. 25-28, Fig. 3).
 * docs/model.md explains this choice against a spring-and-stops model. */
#ifndef GS_FOIL_H
#define GS_FOIL_H

#include "vehicle.h"

typedef struct gs_foil_result {
    double fx_n, fz_n; /* on the glider, body axes (z down) */
    double pitch_rad;  /* foil chord to glider x axis, nose up positive */
    double aoa_rad;    /* angle of attack (>= 0) */
} gs_foil_result;

/* ur, wr: velocity of the glider relative to the water, body axes. */
void gs_foil_forces(const gs_glider_params *p, double ur_m_s, double wr_m_s, gs_foil_result *out);

#endif
