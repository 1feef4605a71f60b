/* body: the shared 4-DOF rigid-body equations; see body.h. */
#include "body.h"

#include <math.h>

#include "detmath.h"

gs_heading gs_heading_make(double psi)
{
    gs_heading h;
    gs_sincos(psi, &h.s, &h.c);
    return h;
}

void gs_ned_to_body(gs_heading h, double n, double e, double *x, double *y)
{
    *x = h.c * n + h.s * e;
    *y = -h.s * n + h.c * e;
}

void gs_body_to_ned(gs_heading h, double x, double y, double *n, double *e)
{
    *n = h.c * x - h.s * y;
    *e = h.s * x + h.c * y;
}

void gs_body_kinematics(const gs_body_state *s, gs_heading h, gs_body_state *ds)
{
    gs_body_to_ned(h, s->u_m_s, s->v_m_s, &ds->north_m, &ds->east_m);
    ds->down_m = s->w_m_s;
    ds->heading_rad = s->r_rad_s;
}

void gs_body_accelerations(const gs_body_params *p, const gs_body_state *s, double uc, double vc, const double tau[4],
                           double acc[4])
{
    double ur = s->u_m_s - uc, vr = s->v_m_s - vc, wr = s->w_m_s, r = s->r_rad_s;
    /* a constant NED current turns in body axes: d(nu_c)/dt = (r vc, -r uc) */
    double ucdot = r * vc, vcdot = -r * uc;
    double m = p->mass_kg;
    double a11 = p->added_mass_surge_kg, a22 = p->added_mass_sway_kg;
    double a33 = p->added_mass_heave_kg, a66 = p->added_inertia_yaw_kg_m2;
    double x = tau[0] + a11 * ucdot - p->drag_surge_kg_m * ur * fabs(ur);
    double y = tau[1] + a22 * vcdot - (m + a22) * ur * r - p->drag_sway_kg_m * vr * fabs(vr);
    double z = tau[2] - p->drag_heave_kg_m * wr * fabs(wr);
    double n = tau[3] - p->drag_yaw_kg_m2 * r * fabs(r);
    acc[0] = x / (m + a11);
    acc[1] = y / (m + a22);
    acc[2] = z / (m + a33);
    acc[3] = n / (p->izz_kg_m2 + a66);
}
