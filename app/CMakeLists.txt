# The glidesim program: the front end (main.c) with the commands that need
# only the simulation, scenes and PNG checks built in, and two modules it
# loads at the point of use (module.h, docs/install.md):
#   glidesim-render.so  render, golden   (OpenGL/LLVM, FFmpeg, cairo, pango)
#   glidesim-plot.so    plot, report, umbilical (cairo, pango, netCDF to read)
#   glidesim-netcdf.so  the umbilical.nc writer run uses (netCDF-C, HDF5)
# All other app/*.c go into the archive gs_app; each program takes from it
# only the objects its entry points reach, so the front end never links
# the renderer or the plot library.
file(GLOB GS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
list(FILTER GS_APP_SOURCES EXCLUDE REGEX "/(main|module_render|module_plot|module_netcdf)\\.c$")
add_library(gs_app STATIC ${GS_APP_SOURCES})
target_include_directories(gs_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# umbilical.nc (output_netcdf.c, cable_load.c): netCDF-C, compiled here but
# linked only into the modules that write (netcdf) or read (plot) the file
pkg_check_modules(GS_NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)
target_include_directories(gs_app PRIVATE $<TARGET_PROPERTY:PkgConfig::GS_NETCDF,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(gs_app PUBLIC gs_sweep gs_scene gs_analysis gs_sim ${CMAKE_DL_LIBS})
if(TARGET gs_imgcheck)
  target_link_libraries(gs_app PUBLIC gs_imgcheck)
endif()
target_compile_definitions(gs_app PRIVATE GLIDESIM_MODULE_REL="${GLIDESIM_MODULE_REL}")
# The render and plot commands compile here with those libraries' headers;
# their libraries are linked only into the modules.
foreach(lib gs_render gs_plot)
  if(TARGET ${lib})
    target_include_directories(gs_app PRIVATE $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_definitions(gs_app PRIVATE $<TARGET_PROPERTY:${lib},INTERFACE_COMPILE_DEFINITIONS>)
  endif()
endforeach()

add_executable(glidesim main.c)
target_link_libraries(glidesim PRIVATE gs_app)
# build/glidesim, where README, the Makefile and docs expect it
set_target_properties(glidesim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# gs_add_module(NAME SOURCE LIBS...): build/glidesim-NAME.so beside the program
function(gs_add_module name source)
  add_library(glidesim_${name} MODULE ${source})
  target_link_libraries(glidesim_${name} PRIVATE gs_app ${ARGN})
  # Only glidesim_module is exported: the copies of the static libraries
  # inside stay private to the module (fewer symbols to bind at load).
  target_link_options(glidesim_${name} PRIVATE -Wl,--exclude-libs,ALL)
  set_target_properties(glidesim_${name} PROPERTIES PREFIX "" OUTPUT_NAME glidesim-${name}
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  add_dependencies(glidesim glidesim_${name})
endfunction()
if(TARGET gs_render)
  gs_add_module(render module_render.c gs_render gs_plot PkgConfig::GS_NETCDF)
endif()
if(TARGET gs_plot)
  gs_add_module(plot module_plot.c gs_plot PkgConfig::GS_NETCDF)
endif()
gs_add_module(netcdf module_netcdf.c PkgConfig::GS_NETCDF)
