# Tests of the cable analysis library (analysis/): rainflow counting against
# ASTM E1049-85's worked example, extreme statistics on synthetic Rayleigh
# data, T-N damage in closed form, slack/snap events on made-up records.
foreach(t rainflow extremes cable_analysis)
  gs_add_test(test_${t} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c LIBS gs_analysis)
endforeach()
