/* float_waves: the wave loads on the surface float — first order from the
 * RAO table and second order from the drift model — at the float's actual
 * position and heading. For a long-crested sea (the paper's case) all the
 * sums run in one fused pass over the components: the phasors are rotated
 * from the step's reference and fed straight into the RAO and drift sums. */
#ifndef GS_FLOAT_WAVES_H
#define GS_FLOAT_WAVES_H

#include "drift.h"
#include "rao.h"
#include "wave_phasor.h"

typedef struct gs_float_waves_desc {
    int first_order;     /* include first-order forces */
    int drift;           /* include drift */
    int drift_mean_only; /* drift as its mean only */
} gs_float_waves_desc;

/* tau (X, Y, Z, N; body axes) += wave loads on a float at (x, y) heading psi
 * at time t. cos_phi/sin_phi are scratch of length wf->n. */
void gs_float_waves_add(const gs_float_waves_desc *d, const gs_wave_field *wf, const gs_rao_table *rao, gs_drift *drift,
                        gs_wave_phasor *ph, double x, double y, double psi, double t, double *cos_phi, double *sin_phi,
                        double tau[4]);

#endif
