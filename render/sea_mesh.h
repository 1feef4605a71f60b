/* sea_mesh: the rendered sea surface, evaluated from the simulation's own
 * wave field (same components, phases, time origin, dispersion), in double
 * precision on the CPU.
 *
 * The mesh is a tensor-product grid around a centre point (the float): node
 * offsets grow geometrically away from the centre, so it is dense near the
 * vehicle and reaches the far field with few vertices, and it has no cracks or
 * T-junctions. Because the grid is a product of a north and an east axis, each
 * component factors as a e^{i(w t + eps)} e^{-i kx x} e^{-i ky y}: the
 * per-column and per-row factors are computed once a frame and each vertex
 * costs a few multiply-adds per component instead of a cosine.
 *
 * Where the grid is too coarse for a component (far away), that component is
 * faded out per axis (a separable low-pass), which keeps the far sea from
 * aliasing into noise; where the grid resolves every component (around the
 * vehicle) the factor is exactly 1 and the surface equals
 * gs_wave_field_elevation to round-off. Rows are split between threads, each
 * owning fixed rows, so results do not depend on the thread count. */
#ifndef GS_SEA_MESH_H
#define GS_SEA_MESH_H

#include "../sim/wave_field.h"

typedef struct gs_sea_mesh_desc {
    int nodes;            /* per axis, odd; 0 -> 181 */
    double spacing_min_m; /* node spacing at the centre; 0 -> 0.25 */
    double extent_m;      /* half width of the grid; 0 -> 2500 */
    int threads;          /* 0 -> 2 */
} gs_sea_mesh_desc;

typedef struct gs_sea_mesh {
    gs_sea_mesh_desc desc;
    int n;             /* nodes per axis */
    double *offset_m;  /* n node offsets from the centre (same on both axes) */
    double *spacing_m; /* local spacing at each node */
    unsigned *indices; /* 6 (n-1)^2 triangle indices, fixed */
    int index_count;
    /* per frame: world positions and surface of every node, row-major
     * (row = north index, column = east index) */
    double centre_north_m, centre_east_m, t_s;
    double *eta_m, *deta_dn, *deta_de;
    /* scratch, per frame */
    int ncomp;
    double *col_re, *col_im, *row_re, *row_im, *amp_re, *amp_im;
} gs_sea_mesh;

int gs_sea_mesh_make(gs_sea_mesh *m, const gs_sea_mesh_desc *desc);
void gs_sea_mesh_free(gs_sea_mesh *m);
/* Evaluates the surface of wf at time t on the grid centred at (north, east). */
int gs_sea_mesh_update(gs_sea_mesh *m, const gs_wave_field *wf, double centre_north_m, double centre_east_m,
                       double t_s);
/* World position of node (row, col). */
double gs_sea_mesh_node_north(const gs_sea_mesh *m, int row);
double gs_sea_mesh_node_east(const gs_sea_mesh *m, int col);
/* Fade factor of a wave number component along one axis at a node spacing:
 * 1 where resolved, 0 where it would alias. */
double gs_sea_mesh_fade(double k_axis_rad_m, double spacing_m);

#endif
