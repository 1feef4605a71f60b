# The glidesim executable: main.c plus one cmd_*.c per sub-command, linked to
# whichever libraries this build has.
file(GLOB GS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_executable(glidesim ${GS_APP_SOURCES})
target_link_libraries(glidesim PRIVATE gs_scene gs_sim)
foreach(lib gs_render gs_plot gs_imgcheck)
  if(TARGET ${lib})
    target_link_libraries(glidesim PRIVATE ${lib})
  endif()
endforeach()
# build/glidesim, where README, the Makefile and docs expect it
set_target_properties(glidesim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
