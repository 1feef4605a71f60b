/* rudder: rudder lift and drag; see rudder.h. */
#include "rudder.h"

#include <math.h>

#include "constants.h"

void gs_rudder_add_forces(const gs_glider_params *p, double ur, double delta, double tau[4])
{
    double q = 0.5 * GS_RHO_KG_M3 * ur * fabs(ur) * p->rudder_area_m2;
    double cl = p->rudder_lift_slope_per_rad * delta;
    double cd = p->rudder_cd0 + p->rudder_cd_k * cl * cl;
    double lift = q * cl, drag = q * cd;
    tau[0] -= drag;
    tau[1] -= lift;
    tau[3] += lift * p->rudder_arm_m;
}
