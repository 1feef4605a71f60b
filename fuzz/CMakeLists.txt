# fuzz: one libFuzzer harness per reader of outside input (scene and --set,
# vehicle file, WAMIT, polar, PNG, CSV, JSON, baseline.json, OBJ, sweep
# file). With GLIDESIM_FUZZ (clang) they are libFuzzer targets and each gets
# a short smoke run in ctest (label "fuzz"); in every build they replay the
# regression inputs of tests/fuzz/<target>/ (label "sanitize"), through
# fuzz_main.c when libFuzzer is not linked. `make fuzz` runs them longer.
set(GS_FUZZ_SMOKE_SECONDS 10 CACHE STRING "seconds of each fuzz smoke run in ctest")

set(seeds_scene scenes)
set(seeds_set fuzz/seeds/set)
set(seeds_vehicle assets/vehicles)
set(seeds_wamit fuzz/seeds/wamit)
set(seeds_polar assets/polars)
set(seeds_png tests/golden)
set(seeds_csv fuzz/seeds/csv)
set(seeds_json fuzz/seeds/json tests/golden)
set(seeds_baseline tests/golden)
set(seeds_obj assets/models)
set(seeds_sweep scenes/sweeps scenes/climate)

set(libs_scene gs_scene gs_sim)
set(libs_set gs_scene gs_sim)
set(libs_vehicle gs_scene gs_sim)
set(libs_wamit gs_sim)
set(libs_polar gs_sim)
set(libs_png gs_imgcheck gs_sim)
set(libs_csv gs_plot gs_sim)
set(libs_json gs_plot gs_sim)
set(libs_baseline gs_scene gs_imgcheck gs_render gs_sim)
set(libs_obj gs_render gs_sim)
set(libs_sweep gs_sweep gs_scene gs_sim)
set(extra_baseline ${PROJECT_SOURCE_DIR}/app/golden_baseline.c ${PROJECT_SOURCE_DIR}/app/golden_case.c ${PROJECT_SOURCE_DIR}/app/golden_identity.c
                   ${PROJECT_SOURCE_DIR}/app/atomic_file.c)

set(GS_FUZZ_TARGETS "")
foreach(t scene set vehicle wamit polar png csv json baseline obj sweep)
  set(ok 1)
  foreach(lib ${libs_${t}})
    if(NOT TARGET ${lib})
      set(ok 0)
    endif()
  endforeach()
  if(NOT ok)
    continue()
  endif()
  set(main ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_main.c)
  if(GLIDESIM_FUZZ)
    set(main "")
  endif()
  add_executable(fuzz_${t} fuzz_${t}.c fuzz_util.c ${main} ${extra_${t}})
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/app)
  target_link_libraries(fuzz_${t} PRIVATE ${libs_${t}})
  if(GLIDESIM_FUZZ)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
  list(APPEND GS_FUZZ_TARGETS ${t})

  file(GLOB regress CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/${t}/*)
  if(regress)
    add_test(NAME fuzz_regress_${t} COMMAND fuzz_${t} -runs=0 ${regress})
    set_tests_properties(fuzz_regress_${t} PROPERTIES LABELS sanitize WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()

  if(GLIDESIM_FUZZ)
    set(corpus ${PROJECT_BINARY_DIR}/fuzz-corpus/${t})
    set(artifacts ${PROJECT_BINARY_DIR}/fuzz-artifacts)
    set(seed_dirs "")
    foreach(s ${seeds_${t}})
      list(APPEND seed_dirs ${PROJECT_SOURCE_DIR}/${s})
    endforeach()
    # -max_len 65536: long enough for every seed (the hull OBJ is 117 KB and
    # is truncated, which is itself a useful input).
    # $GS_FUZZ_SECONDS (set by `make fuzz`) overrides the smoke run's length.
    add_test(NAME fuzz_smoke_${t}
             COMMAND sh -c "mkdir -p '${corpus}' '${artifacts}' && exec \"$0\" -max_total_time=\${GS_FUZZ_SECONDS:-${GS_FUZZ_SMOKE_SECONDS}} \"$@\""
                     $<TARGET_FILE:fuzz_${t}> -timeout=10 -rss_limit_mb=2560 -max_len=65536
                     -print_final_stats=1 -artifact_prefix=${artifacts}/${t}- ${corpus} ${seed_dirs})
    set_tests_properties(fuzz_smoke_${t} PROPERTIES LABELS fuzz WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
endforeach()
set(GS_FUZZ_TARGETS ${GS_FUZZ_TARGETS} PARENT_SCOPE)
