/* rk4: the classical fourth-order Runge-Kutta step for y' = f(t, y), fixed
 * step, knowing nothing of the model (the paper: RK4 at 0.01 s). */
#ifndef GS_RK4_H
#define GS_RK4_H

typedef void (*gs_rhs_fn)(void *ctx, double t, const double *y, double *dydt);

#define GS_RK4_MAX_DIM 64

/* Advances y (dimension n <= GS_RK4_MAX_DIM) from t to t + dt in place. */
void gs_rk4_step(int n, double t, double dt, double *y, gs_rhs_fn f, void *ctx);

#endif
