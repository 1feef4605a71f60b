# gs_plot: journal-style figures from run folders (cairo + pango). Links
# gs_sim for gs_error and the cable record, gs_analysis for the umbilical
# figures' rainflow and extreme statistics.
pkg_check_modules(GS_PANGOCAIRO REQUIRED IMPORTED_TARGET cairo pangocairo fontconfig)
# jansson reads summary.json here and baseline.json in app/golden_baseline.c
# (both reach the program only through the plot and render modules).
pkg_check_modules(GS_JANSSON REQUIRED IMPORTED_TARGET GLOBAL jansson)
file(GLOB GS_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_plot STATIC ${GS_PLOT_SOURCES})
target_include_directories(gs_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_plot PUBLIC gs_analysis gs_sim PkgConfig::GS_PANGOCAIRO PkgConfig::GS_JANSSON m)
