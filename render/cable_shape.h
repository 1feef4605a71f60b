/* cable_shape: the simulated umbilical at one instant, as the renderer
 * draws it: the cable model's node positions and segment tensions (from a
 * gs_cable_record or a model snapshot), interpolated between recorded
 * instants the way gs_sample_lerp interpolates the bodies, and the smooth
 * centre line of the tube through those nodes. Nothing here invents a
 * shape: every node is drawn where the model put it, and between nodes the
 * line is a centripetal Catmull-Rom spline (no cusps or loops, Yuksel et
 * al. 2011), which passes through each node exactly. No GL. */
#ifndef GS_CABLE_SHAPE_H
#define GS_CABLE_SHAPE_H

#include "../sim/cable_record.h"

typedef struct gs_cable_frame {
    int n_nodes; /* N + 1; 0 = no cable shape (the spring's drawing) */
    int cap_nodes;
    double t_s;
    double *node_ned_m; /* [n_nodes][3] north, east, down; node 0 at the float */
    double *tension_n;  /* [n_nodes - 1], 0 when the segment is slack */
} gs_cable_frame;

void gs_cable_frame_init(gs_cable_frame *f);
void gs_cable_frame_free(gs_cable_frame *f);
/* Copies n_nodes nodes and n_nodes - 1 tensions. 0, or -1 when out of
 * memory or n_nodes < 2. */
int gs_cable_frame_set(gs_cable_frame *f, int n_nodes, double t_s, const double *node_ned_m, const double *tension_n);
/* Linear interpolation between a and b (same node count) at t_s, clamped to
 * [a.t, b.t]; out may be a or b. 0, or -1 (node counts differ, memory). */
int gs_cable_frame_lerp(gs_cable_frame *out, const gs_cable_frame *a, const gs_cable_frame *b, double t_s);
/* The record's cable at t_s, interpolated between the two frames around it
 * (the first or last frame outside the recorded span). 0, or -1 when the
 * record holds no frames or memory runs out. */
int gs_cable_frame_at(gs_cable_frame *out, const gs_cable_record *rec, double t_s);

/* Points of the drawn centre line per cable segment, for n_segments
 * segments: enough that the whole line has at least 64 (the spring's tube)
 * and at least 2 per segment, so a bend shows as a curve. */
int gs_cable_line_subdivisions(int n_segments);
/* The centre line through n_nodes nodes with sub points per segment:
 * (n_nodes - 1) * sub + 1 points into out_ned [][3]; point k * sub is node
 * k exactly. */
void gs_cable_centre_line(const double *node_ned_m, int n_nodes, int sub, double *out_ned);

#endif
