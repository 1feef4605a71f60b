# gs_analysis: what an engineer reads off a cable record - rainflow cycles,
# extreme statistics, T-N fatigue damage, slack and snap events. Pure C11 on
# top of gs_sim (the record and the deterministic math): no I/O.
file(GLOB GS_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_analysis STATIC ${GS_ANALYSIS_SOURCES})
target_include_directories(gs_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_analysis PUBLIC gs_sim)
