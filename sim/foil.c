/* foil: the quasi-static foil-stop model; see foil.h. */
#include "foil.h"

#include <math.h>

#include "constants.h"
#include "detmath.h"

void gs_foil_forces(const gs_glider_params *p, double ur, double wr, gs_foil_result *out)
{
    double v2 = ur * ur + wr * wr;
    double v = sqrt(v2);
    out->fx_n = out->fz_n = out->aoa_rad = out->pitch_rad = 0.0;
    if (v < 1e-9 || p->foil_count == 0) return;
    double flow = gs_atan2(fabs(wr), fabs(ur)); /* flow angle to the horizontal */
    double aoa = flow > p->foil_stop_rad ? flow - p->foil_stop_rad : 0.0;
    double up = wr < 0.0 ? 1.0 : -1.0; /* rising glider: foil nose up */
    out->pitch_rad = up * (flow < p->foil_stop_rad ? flow : p->foil_stop_rad);
    out->aoa_rad = aoa;
    double cl, cd;
    gs_polar_eval(&p->foil_polar, aoa, &cl, &cd);
    double q = 0.5 * GS_RHO_KG_M3 * v2 * p->foil_area_m2 * p->foil_count;
    double lift = q * cl, drag = q * cd;
    /* drag against the relative velocity; lift normal to it, forward side:
     * direction (|wr|, -sign(wr) ur) / v */
    double sgn = wr < 0.0 ? -1.0 : 1.0;
    out->fx_n = -drag * ur / v + lift * fabs(wr) / v;
    out->fz_n = -drag * wr / v - lift * sgn * ur / v;
}
