/* module_plot: the entry table of glidesim-plot.so (plot, report, umbilical); see
 * module.h. */
#include <stddef.h>

#include "module.h"

static const gs_command COMMANDS[] = {
    {"plot", NULL, gs_cmd_plot},
    {"report", NULL, gs_cmd_report},
    {"umbilical", NULL, gs_cmd_umbilical},
};

__attribute__((visibility("default"))) const gs_module glidesim_module = {
    GS_MODULE_ABI, GLIDESIM_VERSION, COMMANDS, (int)(sizeof COMMANDS / sizeof COMMANDS[0]), NULL};
