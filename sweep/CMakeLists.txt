# gs_sweep: sweep files (YAML, read through scene/'s ytree) expanded into
# cases, and the results tables and climate summary read back from a sweep
# folder (jansson). No simulation, rendering or plotting here.
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
file(GLOB GS_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_sweep STATIC ${GS_SWEEP_SOURCES})
target_include_directories(gs_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_sweep PUBLIC gs_scene gs_sim PRIVATE PkgConfig::JANSSON m)
