/* cable_track: the umbilical beside the render pipeline's step-by-step
 * simulation. After every step it takes the cable model's snapshot (node
 * positions, segment tensions), so that a video frame between two steps
 * gets the cable interpolated between them exactly as the bodies are, and
 * it fills the record's cable part (output-rate frames, per-step end
 * tensions) as gs_sim_run does, so `glidesim render` leaves the record
 * `glidesim run` leaves. */
#ifndef GS_CABLE_TRACK_H
#define GS_CABLE_TRACK_H

#include "../sim/error.h"
#include "../sim/sim.h"
#include "../sim/umbilical.h"
#include "cable_shape.h"

/* Does the model simulate a shape of its own? The spring (two end points,
 * no mass) does not: the renderer draws its stand-in. */
int gs_umbilical_has_shape(const gs_umbilical *u);

typedef struct gs_cable_track {
    const gs_sim *sim;
    const gs_umbilical *u;
    int has_shape;
    gs_cable_frame prev, cur; /* the snapshots of the last two steps */
    double *scratch;          /* one snapshot: nodes, tensions, strains */
} gs_cable_track;

/* rec (may be NULL) gets its cable record started as gs_sim_run does. */
int gs_cable_track_start(gs_cable_track *ct, const gs_sim *sim, gs_record *rec, gs_error *err);
void gs_cable_track_free(gs_cable_track *ct);
/* After a step (stepped = 1) or at the start (0), with the sim's sample of
 * that instant: snapshots the cable, pushes the step's end tensions and, on
 * an output step, a frame into rec (NULL: none). */
int gs_cable_track_record(gs_cable_track *ct, const gs_sample *now, gs_record *rec, int stepped, int output_step,
                          gs_error *err);
/* The cable at t between the last two snapshots (at_cur: the latest one,
 * as the sample is then taken). Leaves out empty for a model without a
 * shape. */
int gs_cable_track_at(gs_cable_track *ct, double t_s, int at_cur, gs_cable_frame *out, gs_error *err);

#endif
