# gs_plot: journal-style figures from run folders (cairo + pango). Links
# gs_sim only for gs_error.
pkg_check_modules(GS_PANGOCAIRO REQUIRED IMPORTED_TARGET cairo pangocairo fontconfig)
file(GLOB GS_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_plot STATIC ${GS_PLOT_SOURCES})
target_include_directories(gs_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_plot PUBLIC gs_sim PkgConfig::GS_PANGOCAIRO m)
