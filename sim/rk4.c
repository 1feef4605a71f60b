/* rk4: the classical Runge-Kutta step; see rk4.h. */
#include "rk4.h"

void gs_rk4_step(int n, double t, double dt, double *y, gs_rhs_fn f, void *ctx)
{
    double k1[GS_RK4_MAX_DIM], k2[GS_RK4_MAX_DIM], k3[GS_RK4_MAX_DIM], k4[GS_RK4_MAX_DIM];
    double tmp[GS_RK4_MAX_DIM];
    double h2 = 0.5 * dt;
    f(ctx, t, y, k1);
    for (int i = 0; i < n; i++) tmp[i] = y[i] + h2 * k1[i];
    f(ctx, t + h2, tmp, k2);
    for (int i = 0; i < n; i++) tmp[i] = y[i] + h2 * k2[i];
    f(ctx, t + h2, tmp, k3);
    for (int i = 0; i < n; i++) tmp[i] = y[i] + dt * k3[i];
    f(ctx, t + dt, tmp, k4);
    for (int i = 0; i < n; i++) y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}
