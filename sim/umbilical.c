/* umbilical: choosing the cable model; see umbilical.h. */
#include "umbilical.h"

#include <string.h>

int gs_umbilical_make(gs_umbilical *u, const gs_umbilical_params *p, gs_error *err)
{
    memset(u, 0, sizeof *u);
    u->params = *p;
    switch (p->model) {
        case GS_UMBILICAL_SPRING:
            u->forces = gs_umbilical_spring_forces;
            return 0;
    }
    return gs_error_set(err, GS_ERR_INPUT, NULL, 0, "vehicle.umbilical.model", "unknown umbilical model %d",
                        (int)p->model);
}

void gs_umbilical_eval(const gs_umbilical *u, const gs_body_state *sf, const gs_body_state *sg,
                       gs_umbilical_forces *out)
{
    u->forces(&u->params, sf, sg, out);
}
