/* obj_load: the small subset of Wavefront OBJ that assets/models uses
 * (v, vn, triangles or polygons as f v//vn or v/vt/vn), flattened to an
 * interleaved position + normal array for glDrawArrays. */
#ifndef GS_OBJ_LOAD_H
#define GS_OBJ_LOAD_H

#include "../sim/error.h"

typedef struct gs_mesh_data {
    float *vertices; /* 6 floats per vertex: position, normal */
    int count;       /* vertices (3 per triangle) */
} gs_mesh_data;

/* Parses OBJ text; name is used in error messages (file:line). */
int gs_obj_parse(const char *text, const char *name, gs_mesh_data *out, gs_error *err);
void gs_mesh_data_free(gs_mesh_data *m);

#endif
