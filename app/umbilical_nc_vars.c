/* umbilical_nc_vars: the table of umbilical.nc's variables, expanded from
 * the X-macro in umbilical_nc_vars.h. */
#include "umbilical_nc_vars.h"

const gs_nc_var_desc GS_UMBILICAL_NC_TABLE[GS_NCV_COUNT] = {
#define GS_NC_ROW(name, dims, units, long_name, std) {#name, dims, units, long_name, std},
    GS_UMBILICAL_NC_VARS(GS_NC_ROW)
#undef GS_NC_ROW
};
