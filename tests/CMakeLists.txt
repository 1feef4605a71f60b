# Tests: cmocka programs run by ctest. Each area keeps its tests in its own
# tests/<area>.cmake. Every test is labelled "sanitize" unless it is too slow
# for the ASan/UBSan build, which `make check` runs as well.
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# gs_add_test(NAME SOURCES a.c b.c LIBS x y [LABELS l] [NO_SANITIZE])
function(gs_add_test name)
  cmake_parse_arguments(T "NO_SANITIZE" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE PkgConfig::CMOCKA ${T_LIBS})
  target_compile_definitions(${name} PRIVATE GS_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set(labels ${T_LABELS})
  if(NOT T_NO_SANITIZE)
    list(APPEND labels sanitize)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}"
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       ENVIRONMENT "GLIDESIM=$<TARGET_FILE:glidesim>")
endfunction()

# GLIDESIM_TEST_AREAS restricts the areas (handy while another area is mid-change).
set(GLIDESIM_TEST_AREAS "sim;analysis;scene;sweep;app;umbilical;render;plot;imgcheck;validation" CACHE STRING "test areas to build")
foreach(area ${GLIDESIM_TEST_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
  endif()
endforeach()
