# gs_sim: the simulation library. Pure C11 + libm: no OpenGL, video or YAML.
file(GLOB GS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_sim STATIC ${GS_SIM_SOURCES})
target_include_directories(gs_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_sim PUBLIC m)
