# Tests of sweeps (sweep/ and `glidesim sweep`): the reader and expansion as
# units, the command as a subprocess on tiny sweeps, and a real one-node
# Slurm cluster running the shipped sbatch script.
gs_add_test(test_sweep_file SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_file.c LIBS gs_sweep gs_scene gs_sim)
# Not in the ASan run: its interrupt tests wait on cases of a fixed
# simulated length, minutes each under the sanitizers (the reader and the
# expansion are covered there by test_sweep_file).
gs_add_test(test_cli_sweep SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_sweep.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
            ${CMAKE_CURRENT_SOURCE_DIR}/sweep_nc_check.c LIBS PkgConfig::GS_NETCDF NO_SANITIZE)
add_dependencies(test_cli_sweep glidesim)
# A real Slurm (root, slurm-wlm and munge from .ci/install-deps): not in the
# ASan run, which would start a second cluster for the same check.
gs_add_test(test_slurm_sweep SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_sweep.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
            LABELS slurm NO_SANITIZE)
add_dependencies(test_slurm_sweep glidesim)
set_tests_properties(test_slurm_sweep PROPERTIES TIMEOUT 300)
gs_add_test(test_sweep_bounds SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_bounds.c LIBS gs_sweep gs_scene gs_sim)
# The climate figures drawn from a hand-made sweep folder, and the report's
# climate page of it through the program.
if(TARGET gs_plot)
  gs_add_test(test_sweep_report SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_report.c
              ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c LIBS gs_plot)
  add_dependencies(test_sweep_report glidesim)
endif()
