# gs_render: the headless renderer (OpenGL via OSMesa or EGL, PNG, MP4, HUD).
# Shaders (shaders/*.glsl) and models (assets/models/*.obj) are embedded into
# the library at build time.
pkg_check_modules(GS_RENDER_DEPS REQUIRED IMPORTED_TARGET
  osmesa egl cglm libpng pangocairo libavcodec libavformat libswscale libavutil)
find_package(Threads REQUIRED)

file(GLOB GS_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
file(GLOB GS_MODELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/models/*.obj)
set(GS_EMBED_C ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.c)
# a ';' list would be split into separate shell commands: pass it '|'-joined
string(REPLACE ";" "|" GS_EMBED_FILES "${GS_SHADERS};${GS_MODELS}")
add_custom_command(OUTPUT ${GS_EMBED_C}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GS_EMBED_C} "-DFILES=${GS_EMBED_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${GS_SHADERS} ${GS_MODELS} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding shaders and models" VERBATIM)

file(GLOB GS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_render STATIC ${GS_RENDER_SOURCES} ${GS_EMBED_C})
target_include_directories(gs_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gs_render PRIVATE GL_GLEXT_PROTOTYPES=1)
# matrices live in plain structs (float[4][4]), not 16-byte aligned
target_compile_definitions(gs_render PUBLIC CGLM_ALL_UNALIGNED=1)
# Link libOSMesa and libEGL only, never libGL/libOpenGL: the gl* entry points
# must come from libOSMesa (see shared rendering notes).
target_link_libraries(gs_render PUBLIC gs_sim PkgConfig::GS_RENDER_DEPS Threads::Threads m)
# the figure layout (render.layout: figure) draws its panels with the plot library
target_link_libraries(gs_render PUBLIC gs_plot)
