# Tests of the scene loader (scene/): YAML -> gs_sim_desc, --set, every
# class of bad input, and the shipped vehicle file against gs_vehicle_paper().
foreach(t scene_load scene_errors scene_vehicle scene_json key_docs)
  gs_add_test(test_${t} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c ${CMAKE_CURRENT_SOURCE_DIR}/scene_test_util.c
              LIBS gs_scene gs_sim)
endforeach()
