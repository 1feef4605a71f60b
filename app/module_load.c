/* module_load: finding, loading and calling the late-loaded command modules
 * (module.h). Looked for in $GLIDESIM_MODULE_DIR if set, else beside the
 * executable (the build folder, or a folder the program was copied to), then
 * in the installed layout <exe dir>/../lib/glidesim. */
#define _DEFAULT_SOURCE
#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "data_dir.h"
#include "module.h"

/* Set by CMake: the installed module folder relative to the installed
 * executable's folder. */
#ifndef GLIDESIM_MODULE_REL
#define GLIDESIM_MODULE_REL "../lib/glidesim"
#endif

/* What each module links, as Debian packages: named when it does not load. */
static const char *debian_packages(const char *module)
{
    if (!strcmp(module, "render"))
        return "libosmesa6 libegl1 libavcodec59 libavformat59 libswscale6 libavutil57 libpangocairo-1.0-0 "
               "libcairo2 libpng16-16";
    if (!strcmp(module, "netcdf")) return "libnetcdf19";
    return "libcairo2 libpangocairo-1.0-0 libfontconfig1 libnetcdf19";
}

/* The candidate folders, in order; returns how many. */
static int module_dirs(char dirs[][PATH_MAX + 32])
{
    const char *env = getenv("GLIDESIM_MODULE_DIR");
    if (env && env[0]) {
        snprintf(dirs[0], PATH_MAX + 32, "%s", env);
        return 1;
    }
    char exe_dir[PATH_MAX];
    if (gs_exe_dir(exe_dir, sizeof exe_dir)) return 0;
    snprintf(dirs[0], PATH_MAX + 32, "%s", exe_dir);
    snprintf(dirs[1], PATH_MAX + 32, "%s/%s", exe_dir, GLIDESIM_MODULE_REL);
    return 2;
}

const gs_module *gs_module_open(const char *module, const char *name, const char *what)
{
    char dirs[2][PATH_MAX + 32], path[PATH_MAX + 64], file[64];
    snprintf(file, sizeof file, "glidesim-%s.so", module);
    int n = module_dirs(dirs), found = -1;
    for (int i = 0; i < n && found < 0; i++)
        if ((size_t)snprintf(path, sizeof path, "%s/%s", dirs[i], file) < sizeof path && access(path, F_OK) == 0)
            found = i;
    if (found < 0) {
        fprintf(stderr,
                "glidesim: %s: %s the %s module, %s, which is not installed (looked in %s%s%s).\n"
                "Install it with the program (cmake --install, or the glidesim .deb), or copy it beside the "
                "glidesim executable, or set GLIDESIM_MODULE_DIR; see docs/install.md\n",
                name, what, module, file, n > 0 ? dirs[0] : "nowhere: the executable's folder is unknown",
                n > 1 ? " and " : "", n > 1 ? dirs[1] : "");
        return NULL;
    }
    /* RTLD_NOW: a missing library or symbol is reported here, not halfway
     * through a render. Never closed: the process ends with the command;
     * opening it again returns the same handle. */
    void *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        fprintf(stderr,
                "glidesim: %s: cannot load the %s module %s: %s\n"
                "It needs these Debian packages: apt-get install %s\n",
                name, module, path, dlerror(), debian_packages(module));
        return NULL;
    }
    const gs_module *m = (const gs_module *)dlsym(handle, GS_MODULE_SYMBOL);
    if (!m || m->abi != GS_MODULE_ABI || !m->version || strcmp(m->version, GLIDESIM_VERSION)) {
        fprintf(stderr,
                "glidesim: %s: %s is not a module of this glidesim (%s): reinstall the program and its "
                "modules together\n",
                name, path, GLIDESIM_VERSION);
        return NULL;
    }
    return m;
}

int gs_module_run(const char *module, const char *name, int argc, char **argv)
{
    const gs_module *m = gs_module_open(module, name, "this command is in");
    if (!m) return 2;
    for (int i = 0; i < m->n_commands; i++)
        if (!strcmp(m->commands[i].name, name)) return m->commands[i].main(argc, argv);
    fprintf(stderr, "glidesim: %s: the %s module has no such command: reinstall the program and its modules together\n",
            name, module);
    return 2;
}
