/* test_umbilical_momentum: the lumped cable's coupling to the two bodies
 * keeps momentum, over a condition-B run with waves (30 s, N = 20, default
 * implicit scheme). Two balances:
 *  - the cable's own: over every committed sub-step, the change of the
 *    interior nodes' momentum (structural mass x velocity; the added mass is
 *    the entrained water's momentum, its reaction one of the water's forces)
 *    equals the impulse of the end forces the integrator applied plus that
 *    of weight, buoyancy, drag and water inertia on the nodes; and each
 *    sub-step starts from the momentum the last one ended with;
 *  - the coupling's: what the bodies received (the cable's end forces at
 *    their four RK4 stages, weighted 1 2 2 1 / 6) equals what the cable's
 *    committed sub-steps took from them. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "constants.h"
#include "sim.h"
#include "umbilical.h"

typedef struct tally {
    double dt;
    /* cable side: impulses on the cable from the float, the glider, the water
     * and gravity (N s); momentum after the last sub-step */
    double i_sf[3], i_sg[3], i_nodes[3], p[3];
    double i_abs;            /* integral of |force on the float|, N s: the impulse scale */
    double i_axis[3];        /* integral of |force component| on the float and the glider, N s */
    double step_err_max;     /* largest per-sub-step balance error, N s */
    double chain_err_max;    /* largest jump of momentum between sub-steps */
    double p_abs_max;        /* largest |momentum component|: the cable really moved */
    double b_sf[3], b_sg[3]; /* body side: RK4-weighted end forces the bodies got, N s */
    int stage, n_sub;
} tally;

static void on_substep(void *user, const gs_umbilical_substep *s)
{
    tally *k = user;
    for (int x = 0; x < 3; x++) {
        double w = x == 2 ? s->end_weight_n : 0.0; /* the end half-segments hang on the bodies */
        double from_sf = -(s->f_sf_ned[x] - w), from_sg = -(s->f_sg_ned[x] - w);
        k->i_sf[x] += s->h_s * from_sf;
        k->i_sg[x] += s->h_s * from_sg;
        k->i_nodes[x] += s->h_s * s->f_nodes_ned[x];
        k->i_axis[x] += s->h_s * (fabs(from_sf) + fabs(from_sg));
        double err = s->momentum_ned[x] - s->momentum_start_ned[x] - s->h_s * (from_sf + from_sg + s->f_nodes_ned[x]);
        k->step_err_max = fmax(k->step_err_max, fabs(err));
        k->chain_err_max = fmax(k->chain_err_max, fabs(s->momentum_start_ned[x] - k->p[x]));
        k->p[x] = s->momentum_ned[x];
        k->p_abs_max = fmax(k->p_abs_max, fabs(k->p[x]));
    }
    k->i_abs += s->h_s * sqrt(s->f_sf_ned[0] * s->f_sf_ned[0] + s->f_sf_ned[1] * s->f_sf_ned[1] +
                              s->f_sf_ned[2] * s->f_sf_ned[2]);
    k->n_sub++;
}

static void on_stage(void *user, double t, const gs_umbilical_forces *f)
{
    (void)t;
    tally *k = user;
    static const double w[4] = {1, 2, 2, 1};
    for (int x = 0; x < 3; x++) {
        k->b_sf[x] += k->dt / 6 * w[k->stage] * f->f_sf_ned[x];
        k->b_sg[x] += k->dt / 6 * w[k->stage] * f->f_sg_ned[x];
    }
    k->stage = (k->stage + 1) % 4;
}

static void test_momentum(void **state)
{
    (void)state;
    gs_sim_desc d = {.duration_s = 30.0, .seed = 1, .sea = {.hs_m = 1.25, .peak_frequency_rad_s = 0.84}};
    d.vehicle = gs_vehicle_paper();
    d.control.schedule_len = 1;
    d.control.schedule[0] = (gs_rudder_step){0.0, 20 * GS_DEG};
    d.vehicle.umbilical.model = GS_UMBILICAL_LUMPED;
    gs_error err;
    gs_sim *s = gs_sim_make(&d, &err);
    assert_non_null(s);
    tally k = {.dt = gs_sim_get_desc(s)->dt_s};
    gs_umbilical_observer o = {on_substep, on_stage, &k};
    gs_sim_observe_umbilical(s, &o);
    /* the driver's own stages only: gs_sim_step, no samples in between */
    while (!gs_sim_done(s)) assert_int_equal(gs_sim_step(s, &err), 0);
    const gs_umbilical *u = gs_sim_umbilical(s);
    double half_wet = 0.5 * u->params.wet_weight_n_m * u->params.length_m / u->params.segments;
    long steps = gs_sim_step_count(s);
    assert_int_equal(k.stage, 0);
    assert_true(k.n_sub >= steps);
    /* the run exercised the balance: the cable moved, the sea dragged it */
    assert_true(k.p_abs_max > 0.1);
    assert_true(fabs(k.i_nodes[0]) + fabs(k.i_nodes[1]) > 10.0);

    /* The cable's balance holds to rounding: the end forces reported are the
     * end segments' forces in the linearisation the last Newton iteration
     * solved exactly (a direct block solve), so nothing but rounding of
     * ~6000 sub-steps' sums of forces of ~1e3 N separates the two sides
     * (measured ~3e-11 N s against an impulse scale of ~9e3 N s). 1e-9 of
     * the impulse scale leaves room for rounding and is still 1e6 below what
     * one wrong sign, a stage copy's force (~1 N s apart over the run) or a
     * missed sub-step would leave. The run starts from rest (the static
     * shape), so the momentum at the end is the whole change. */
    double tol = 1e-9 * k.i_abs;
    printf("cable balance: P_end = (%.4g %.4g %.4g) kg m/s, impulse scale %.4g N s, per-sub-step error %.3g N s\n",
           k.p[0], k.p[1], k.p[2], k.i_abs, k.step_err_max);
    assert_true(k.step_err_max < tol);
    assert_true(k.chain_err_max < tol);
    for (int x = 0; x < 3; x++) assert_true(fabs(k.p[x] - (k.i_sf[x] + k.i_sg[x] + k.i_nodes[x])) < tol);

    /* The coupling: the bodies got the cable's end forces at their RK4
     * stages, from scratch copies of the cable advanced to each stage's end
     * positions; the cable's committed sub-steps took theirs along the
     * accepted motion. These are two consistent quadratures of one end-force
     * history (RK4's weights on the stage copies, the committed backward
     * Euler sub-steps' right-point rule), so they differ by discretisation
     * error only. Measured over
     * this run, against each axis's impulse scale (the integral of |force
     * component| on both ends): 1.5e-3 north, 1.2e-3 east, 1.7e-4 down (the
     * scheme is consistent, not exactly conservative: docs/model.md 7b).
     * 5e-3 of the scale horizontally (4 N s north, 2 N s east) and 1e-3
     * down (17 N s) pass that with a margin of 3 and 6 and fail a sign error
     * (2e4 N s down), a lost end force (the float's horizontal impulse is ~25
     * and ~70 N s) or a 2 % error in one stage's force (28 N s down). */
    for (int x = 0; x < 3; x++) {
        double wz = x == 2 ? half_wet * d.duration_s : 0.0;
        double gap_sf = (k.b_sf[x] - wz) + k.i_sf[x], gap_sg = (k.b_sg[x] - wz) + k.i_sg[x];
        printf("axis %d (scale %.4g N s): float got %.6g N s, cable took %.6g (gap %.3g); glider got %.6g, cable gave "
               "%.6g (gap %.3g)\n",
               x, k.i_axis[x], k.b_sf[x] - wz, -k.i_sf[x], gap_sf, k.b_sg[x] - wz, -k.i_sg[x], gap_sg);
        double ctol = (x == 2 ? 1e-3 : 5e-3) * k.i_axis[x];
        assert_true(fabs(gap_sf) < ctol);
        assert_true(fabs(gap_sg) < ctol);
    }
    gs_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_momentum)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
