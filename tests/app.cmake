# Tests of the glidesim front end (app/): option parsing, atomic outputs,
# CSV and progress formatting as units, and `glidesim run` as a subprocess
# ($GLIDESIM) on short scenes.
set(GS_APP_UNIT_SOURCES
    ${PROJECT_SOURCE_DIR}/app/cli_common.c ${PROJECT_SOURCE_DIR}/app/memory_limit.c ${PROJECT_SOURCE_DIR}/app/atomic_file.c
    ${PROJECT_SOURCE_DIR}/app/output_csv.c ${PROJECT_SOURCE_DIR}/app/format_g9.c ${PROJECT_SOURCE_DIR}/app/progress.c)
gs_add_test(test_cli_units SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_units.c ${GS_APP_UNIT_SOURCES}
            LIBS gs_scene gs_sim)
foreach(t cli_run cli_errors run_folder)
  gs_add_test(test_${t} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c)
  add_dependencies(test_${t} glidesim)
endforeach()
# The late-loaded modules (app/module.h): what each command maps, the
# program without its modules, GLIDESIM_MODULE_DIR.
if(TARGET glidesim_render AND TARGET glidesim_plot)
  gs_add_test(test_cli_modules SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_modules.c
              ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c)
  add_dependencies(test_cli_modules glidesim)
endif()
# The %.9g formatter of timeseries.csv against snprintf.
gs_add_test(test_format_g9 SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_format_g9.c ${PROJECT_SOURCE_DIR}/app/format_g9.c
            LIBS m)
target_include_directories(test_format_g9 PRIVATE ${PROJECT_SOURCE_DIR}/app)
# The installed program, moved, with the source and build trees hidden; the .deb.
gs_add_test(test_install SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_install.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
            LABELS install NO_SANITIZE)
target_compile_definitions(test_install PRIVATE PROJECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CMAKE_COMMAND="${CMAKE_COMMAND}" CPACK_COMMAND="${CMAKE_CPACK_COMMAND}")
add_dependencies(test_install glidesim)
