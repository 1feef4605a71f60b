# Tests of the umbilical's files and commands (issue 9): umbilical.nc read
# back with the netCDF library.
gs_add_test(test_output_netcdf SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_output_netcdf.c
            ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
            ${PROJECT_SOURCE_DIR}/app/output_netcdf.c ${PROJECT_SOURCE_DIR}/app/cable_load.c
            ${PROJECT_SOURCE_DIR}/app/umbilical_nc_vars.c LIBS gs_sim PkgConfig::GS_NETCDF)
# the fatigue: scene section
gs_add_test(test_scene_fatigue SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_fatigue.c
            ${CMAKE_CURRENT_SOURCE_DIR}/scene_test_util.c LIBS gs_scene gs_sim)
# summary.json's umbilical object
gs_add_test(test_output_umbilical SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_output_umbilical.c
            ${PROJECT_SOURCE_DIR}/app/output_umbilical.c LIBS gs_analysis gs_plot gs_scene gs_sim)
# the five cable figures
gs_add_test(test_umbilical_figures SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_umbilical_figures.c
            ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c LIBS gs_plot)
# `glidesim umbilical` as a subprocess
gs_add_test(test_cli_umbilical SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_umbilical.c
            ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c ${PROJECT_SOURCE_DIR}/app/cable_load.c
            ${PROJECT_SOURCE_DIR}/app/umbilical_nc_vars.c LIBS gs_analysis gs_plot PkgConfig::GS_NETCDF)
add_dependencies(test_cli_umbilical glidesim)
