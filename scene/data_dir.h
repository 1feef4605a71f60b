/* data_dir: where the running program finds the files it ships with
 * (assets/, scenes/) and the modules it loads late (render, plot), worked
 * out at run time from the executable's own location, so that an installed
 * or copied program does not depend on the folder it was built in
 * (docs/install.md). */
#ifndef GS_DATA_DIR_H
#define GS_DATA_DIR_H

#include <stddef.h>

/* The folder of the running executable, symbolic links resolved. Returns 0,
 * or -1 if it cannot be found (out is then ""). */
int gs_exe_dir(char *out, size_t size);

/* Whether the running executable is the one in the build folder it was
 * built in (build/glidesim): it then uses the source tree's files. */
int gs_running_from_build_dir(void);

/* The data folder: $GLIDESIM_DATA_DIR if set; else the source tree when
 * running from the build folder; else the installed layout,
 * <exe dir>/../share/glidesim. Returns 0 if that folder exists, -1 if not
 * (out still holds the folder looked for, for messages). */
int gs_data_dir(char *out, size_t size);

/* <data folder>/REL. Returns 0 if that file or folder exists, else -1 (out
 * still holds the path looked for, "" if even that is unknown). */
int gs_data_path(char *out, size_t size, const char *rel);

#endif
