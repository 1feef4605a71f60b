# Tests of the scene loader (scene/): YAML -> gs_sim_desc, --set, every
# class of bad input, and the shipped vehicle file against gs_vehicle_paper().
foreach(t scene_load scene_errors scene_vehicle scene_json key_docs rao_length_scale data_files)
  gs_add_test(test_${t} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c ${CMAKE_CURRENT_SOURCE_DIR}/scene_test_util.c
              LIBS gs_scene gs_sim)
endforeach()
# Resource bounds of the readers and of a run, before any work.
gs_add_test(test_input_bounds SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_input_bounds.c
            ${CMAKE_CURRENT_SOURCE_DIR}/scene_test_util.c ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_util.c
            LIBS gs_scene gs_sim)
add_dependencies(test_input_bounds glidesim)
