/* wave_phasor: small-angle rotation of the component phasors; see wave_phasor.h. */
#include "wave_phasor.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int gs_wave_phasor_make(gs_wave_phasor *p, const gs_wave_field *wf)
{
    memset(p, 0, sizeof *p);
    p->n = wf->n;
    size_t n = (size_t)(wf->n > 0 ? wf->n : 1);
    p->c0 = calloc(n, sizeof(double));
    p->s0 = calloc(n, sizeof(double));
    p->dphi = calloc(n, sizeof(double));
    if (!p->c0 || !p->s0 || !p->dphi) {
        gs_wave_phasor_free(p);
        return -1;
    }
    for (int i = 0; i < wf->n; i++) {
        if (wf->omega_rad_s[i] > p->omega_max) p->omega_max = wf->omega_rad_s[i];
        if (wf->k_rad_m[i] > p->k_max) p->k_max = wf->k_rad_m[i];
    }
    return 0;
}

void gs_wave_phasor_free(gs_wave_phasor *p)
{
    free(p->c0);
    free(p->s0);
    free(p->dphi);
    memset(p, 0, sizeof *p);
}

static int near_reference(const gs_wave_phasor *p, double x, double y, double t)
{
    if (!p->valid) return 0;
    double bound = p->omega_max * fabs(t - p->t0) + p->k_max * (fabs(x - p->x0) + fabs(y - p->y0));
    return bound <= GS_PHASOR_MAX_ANGLE;
}

typedef double v2d __attribute__((vector_size(16)));

/* (c, s) = (c0, s0) rotated by dphi, two lanes at a time. */
static void rotate(int n, const double *c0, const double *s0, const double *dphi, double *c, double *s)
{
    int i = 0;
    for (; i + 2 <= n; i += 2) {
        v2d a, ca, sa, th;
        memcpy(&th, dphi + i, sizeof th);
        memcpy(&ca, c0 + i, sizeof ca);
        memcpy(&sa, s0 + i, sizeof sa);
        a = th * th;
        v2d sn = th * (1.0 - a * (1.0 / 6.0) * (1.0 - a * (1.0 / 20.0) * (1.0 - a * (1.0 / 42.0))));
        v2d cs = 1.0 - a * 0.5 * (1.0 - a * (1.0 / 12.0) * (1.0 - a * (1.0 / 30.0) * (1.0 - a * (1.0 / 56.0))));
        v2d rc = ca * cs - sa * sn, rs = sa * cs + ca * sn;
        memcpy(c + i, &rc, sizeof rc);
        memcpy(s + i, &rs, sizeof rs);
    }
    for (; i < n; i++) {
        double th = dphi[i], a = th * th;
        double sn = th * (1.0 - a * (1.0 / 6.0) * (1.0 - a * (1.0 / 20.0) * (1.0 - a * (1.0 / 42.0))));
        double cs = 1.0 - a * 0.5 * (1.0 - a * (1.0 / 12.0) * (1.0 - a * (1.0 / 30.0) * (1.0 - a * (1.0 / 56.0))));
        double rc = c0[i] * cs - s0[i] * sn, rs = s0[i] * cs + c0[i] * sn;
        c[i] = rc;
        s[i] = rs;
    }
}

static void fill_dphi(gs_wave_phasor *p, const gs_wave_field *wf, double x, double y, double t)
{
    double dt = t - p->t0, dx = x - p->x0, dy = y - p->y0;
    for (int i = 0; i < wf->n; i++) p->dphi[i] = wf->omega_rad_s[i] * dt - wf->kx[i] * dx - wf->ky[i] * dy;
}

void gs_wave_phasor_eval(gs_wave_phasor *p, const gs_wave_field *wf, double x, double y, double t, double *c, double *s)
{
    if (!near_reference(p, x, y, t)) {
        gs_wave_field_phases(wf, x, y, t, c, s);
        return;
    }
    fill_dphi(p, wf, x, y, t);
    rotate(wf->n, p->c0, p->s0, p->dphi, c, s);
}

void gs_wave_phasor_move(gs_wave_phasor *p, const gs_wave_field *wf, double x, double y, double t)
{
    if (near_reference(p, x, y, t) && p->moves % GS_PHASOR_REFRESH != 0) {
        fill_dphi(p, wf, x, y, t);
        rotate(wf->n, p->c0, p->s0, p->dphi, p->c0, p->s0);
    } else {
        gs_wave_field_phases(wf, x, y, t, p->c0, p->s0);
    }
    p->x0 = x;
    p->y0 = y;
    p->t0 = t;
    p->valid = 1;
    p->moves++;
}
