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

/* Only the keys the chosen mode uses get values; the others are null, so a
 * schedule run does not read as if it had PID gains of 0 and a heading run
 * shows the gains it used (the calibrated defaults when none were given:
 * sc->sim is resolved). The rudder limits and sample period are the PID's. */
static void write_control(gs_json *j, const gs_keys_desc *d, const gs_control_desc *c)
{
    static const char *const PID_KEYS[] = {"control.heading_target_deg",
                                           "control.kp",
                                           "control.ki",
                                           "control.kd",
                                           "control.rudder_max_deg",
                                           "control.rudder_rate_max_deg_s",
                                           "control.sample_period_s"};
    int pid = c->mode == GS_CONTROL_HEADING_PID;
    gs_json_key(j, "control");
    gs_json_object_begin(j);
    gs_json_key(j, "mode");
    gs_json_string(j, pid ? "heading_pid" : "schedule");
    if (pid) {
        gs_json_key(j, "schedule");
        gs_json_null(j);
    } else {
        gs_keys_write_member(d, j, "control.schedule");
    }
    for (size_t i = 0; i < sizeof PID_KEYS / sizeof PID_KEYS[0]; i++) {
        if (pid) {
            gs_keys_write_member(d, j, PID_KEYS[i]);
        } else {
            gs_json_key(j, strchr(PID_KEYS[i], '.') + 1);
            gs_json_null(j);
        }
    }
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
    if (sc->vehicle_file[0])
        gs_json_string(&j, sc->vehicle_file);
    else
        gs_json_string(&j, "built-in gs_vehicle_paper()");
    gs_vehicle_values vv;
    memset(&vv, 0, sizeof vv);
    vv.v = sc->sim.vehicle;
    snprintf(vv.polar_file, sizeof vv.polar_file, "%s", sc->polar_file);
    gs_vehicle_write_json_members(&vv, &j);
    gs_json_object_end(&j);

    write_control(&j, &d, &sc->sim.control);

    write_section(&j, &d, "render");
    write_section(&j, &d, "fatigue");
    gs_json_object_end(&j);
}
