/* umbilical_spring: the paper's tension-only spring cable; see umbilical.h. */
#include "umbilical.h"

#include <math.h>

#include "detmath.h"

void gs_umbilical_spring_forces(const gs_umbilical_params *p, const gs_body_state *sf, const gs_body_state *sg,
                                gs_umbilical_forces *out)
{
    double d[3] = {sg->north_m - sf->north_m, sg->east_m - sf->east_m, sg->down_m - sf->down_m};
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double t = p->stiffness_n_m * (len - p->length_m);
    if (!(t > 0.0) || len <= 0.0) t = 0.0; /* a cable cannot push */
    for (int i = 0; i < 3; i++) {
        double f = len > 0.0 ? t * d[i] / len : 0.0;
        out->f_sf_ned[i] = f; /* pulls the float toward the glider */
        out->f_sg_ned[i] = -f;
    }
    out->f_sg_ned[2] += p->wet_weight_n_m * p->length_m;
    double s = gs_sin(sg->heading_rad - sf->heading_rad);
    out->n_sf_nm = t * p->arm_sf_m * s;
    out->n_sg_nm = -t * p->arm_sg_m * s;
    out->tension_n = t;
}
