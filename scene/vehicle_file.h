/* vehicle_file: the vehicle YAML (assets/vehicles/paper_2025.yaml and the
 * like): every field of gs_vehicle under float:, glider:, umbilical:, SI
 * units, angles in degrees. The same keys override single fields from a
 * scene's vehicle: section. The scene starts from gs_vehicle_paper(), so a
 * field a file leaves out keeps the paper's value. */
#ifndef GS_VEHICLE_FILE_H
#define GS_VEHICLE_FILE_H

#include "../sim/vehicle.h"
#include "file_ref.h"
#include "json_write.h"
#include "keys.h"
#include "ytree.h"

typedef struct gs_vehicle_values {
    gs_vehicle v;
    char polar_file[512];  /* glider.foil_polar_file, resolved; "" -> built-in */
    gs_file_ref polar_ref; /* where polar_file was named (for messages) */
} gs_vehicle_values;

/* Reads a vehicle file into vv (on top of what vv holds). */
int gs_vehicle_file_load(gs_vehicle_values *vv, const char *path, gs_error *err);
/* Applies a scene's vehicle: section (its file: key is left to the caller). */
int gs_vehicle_apply_overrides(gs_vehicle_values *vv, const gs_ynode *section, gs_error *err);
/* Loads vv->polar_file into the glider's polar, if set. Errors say where
 * the polar was named (vv->polar_ref) as well as what is wrong. */
int gs_vehicle_load_polar(gs_vehicle_values *vv, gs_error *err);
/* The vehicle file's key table bound to vv (for docs checks and listings). */
gs_keys_desc gs_vehicle_keys(gs_vehicle_values *vv);
/* The float/glider/umbilical members as JSON (file units). */
void gs_vehicle_write_json_members(const gs_vehicle_values *vv, gs_json *j);

#endif
