/* module_netcdf: the entry of glidesim-netcdf.so, the umbilical.nc and
 * results.nc writers (output_netcdf.h); no commands, only its api. See
 * module.h. */
#include <stddef.h>

#include "module.h"
#include "output_netcdf.h"

static const gs_netcdf_api API = {gs_output_netcdf_write, gs_output_nc_table_write};

__attribute__((visibility("default")))
const gs_module glidesim_module = {GS_MODULE_ABI, GLIDESIM_VERSION, NULL, 0, &API};
