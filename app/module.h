/* module: the code glidesim loads late. render and golden live in
 * glidesim-render.so (OpenGL through OSMesa/EGL and LLVM, FFmpeg, cairo and
 * pango), plot and report in glidesim-plot.so (cairo and pango), and the
 * umbilical.nc writer in glidesim-netcdf.so (netCDF-C, HDF5, curl), so that
 * the program itself links none of these and --help, hash, compare, validate
 * start in milliseconds. Why modules and how they are found: docs/install.md. */
#ifndef GS_MODULE_H
#define GS_MODULE_H

#include "commands.h"

/* Bumped when gs_module, gs_command or a module's api table (e.g.
 * gs_netcdf_api) change shape: 3 added gs_netcdf_api.write_table. */
#define GS_MODULE_ABI 3
/* The one symbol a module exports. */
#define GS_MODULE_SYMBOL "glidesim_module"

typedef struct gs_module {
    int abi;             /* GS_MODULE_ABI of the module's build */
    const char *version; /* GLIDESIM_VERSION of the module's build */
    const gs_command *commands;
    int n_commands;
    const void *api; /* a module with no commands: its functions (e.g. gs_netcdf_api) */
} gs_module;

/* Runs command NAME of module MODULE ("render", "plot"): finds
 * glidesim-MODULE.so, loads it and calls the command with argc/argv. A module
 * that is missing, does not load (a library it needs is not installed) or is
 * from another build is reported, naming what to install, with exit status 2. */
int gs_module_run(const char *module, const char *name, int argc, char **argv);

/* Finds and loads glidesim-MODULE.so as gs_module_run does (loaded once per
 * process) and returns it, or NULL after printing to stderr why, naming what
 * to install. who starts the message ("run"), what says what needs the
 * module ("umbilical.nc is written by"). */
const gs_module *gs_module_open(const char *module, const char *who, const char *what);

#endif
