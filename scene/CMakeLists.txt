# gs_scene: scene and vehicle YAML files (libyaml) -> gs_sim_desc and render
# settings, and the resolved scene as JSON. Links the sim for its defaults,
# polar loader and RAO reader.
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
file(GLOB GS_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_scene STATIC ${GS_SCENE_SOURCES})
target_include_directories(gs_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_scene PUBLIC gs_sim PRIVATE PkgConfig::YAML)
# data_dir.c: where the running program finds its shipped files (docs/install.md)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/data_dir.c APPEND PROPERTY COMPILE_DEFINITIONS
             GLIDESIM_BUILD_DIR="${PROJECT_BINARY_DIR}" GLIDESIM_DATA_REL="${GLIDESIM_DATA_REL}")
