/* module_render: the entry table of glidesim-render.so (render, golden); see
 * module.h. */
#include <stddef.h>

#include "module.h"

static const gs_command COMMANDS[] = {
    {"render", NULL, gs_cmd_render},
    {"golden", NULL, gs_cmd_golden},
};

__attribute__((visibility("default"))) const gs_module glidesim_module = {
    GS_MODULE_ABI, GLIDESIM_VERSION, COMMANDS, (int)(sizeof COMMANDS / sizeof COMMANDS[0]), NULL};
