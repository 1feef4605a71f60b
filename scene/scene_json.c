/* scene_json: the resolved scene as JSON, for summary.json: the same keys
 * and file units as the YAML (degrees), with every default filled in, so a
 * summary says exactly what was run. */
#include "scene.h"

#include <string.h>

#include "../sim/constants.h"
#include "json_write.h"
#include "keys.h"
#include "scene_internal.h"
#include "vehicle_file.h"

static void write_section(gs_json *j, const gs_keys_desc *d, const char *name)
{
    gs_json_key(j, name);
    gs_json_object_begin(j);
    gs_keys_write_members(d, j, name);
    gs_json_object_end(j);
}

void gs_scene_write_json(const gs_scene *sc, FILE *f, int indent)
{
    /* A copy so the render defaults can be shown resolved. */
    gs_scene copy = *sc;
    copy.render = gs_render_settings_resolve(&sc->render);
    gs_keys_desc d = gs_scene_keys(&copy);

    gs_json j;
    gs_json_init(&j, f, indent);
    gs_json_object_begin(&j);
    gs_json_key(&j, "name");
    gs_json_string(&j, sc->name);
    gs_json_key(&j, "path");
    gs_json_string(&j, sc->path);
    write_section(&j, &d, "sim");
    write_section(&j, &d, "sea");
    write_section(&j, &d, "current");

    gs_json_key(&j, "vehicle");
    gs_json_object_begin(&j);
    gs_json_key(&j, "file");
    if (sc->vehicle_file[0]) gs_json_string(&j, sc->vehicle_file);
    else gs_json_string(&j, "built-in gs_vehicle_paper()");
    gs_vehicle_values vv;
    memset(&vv, 0, sizeof vv);
    vv.v = sc->sim.vehicle;
    snprintf(vv.polar_file, sizeof vv.polar_file, "%s", sc->polar_file);
    gs_vehicle_write_json_members(&vv, &j);
    gs_json_object_end(&j);

    gs_json_key(&j, "control");
    gs_json_object_begin(&j);
    gs_json_key(&j, "mode");
    gs_json_string(&j, sc->sim.control.mode == GS_CONTROL_HEADING_PID ? "heading_pid" : "schedule");
    gs_keys_write_members(&d, &j, "control");
    gs_json_object_end(&j);

    write_section(&j, &d, "render");
    gs_json_object_end(&j);
}
