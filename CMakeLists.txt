cmake_minimum_required(VERSION 3.20)
project(glidesim VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLIDESIM_WERROR "Treat warnings as errors" OFF)
option(GLIDESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# -ffp-contract=off: no fused multiply-add contraction, so results do not
# depend on which instructions the compiler picks (determinism, see docs/model.md).
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
if(GLIDESIM_WERROR)
  add_compile_options(-Werror)
endif()
option(GLIDESIM_FUZZ "Build the fuzz/ harnesses as libFuzzer targets (clang; implies GLIDESIM_SANITIZE)" OFF)
if(GLIDESIM_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GLIDESIM_FUZZ needs clang: cmake -DCMAKE_C_COMPILER=clang ...")
  endif()
  set(GLIDESIM_SANITIZE ON)
  # Coverage for libFuzzer in every library; the harnesses link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(GLIDESIM_SANITIZE)
  # Leak-checked builds free the font and cairo caches at exit (plot_file.c).
  add_compile_definitions(GLIDESIM_LEAK_CHECKED=1)
  if(CMAKE_C_COMPILER_ID MATCHES "Clang")
    # clang also checks float -> int casts that overflow (GCC's undefined
    # does not), the class of bug a huge computed index is.
    add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                        -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  else()
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  endif()
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2")
# The static libraries are linked into the late-loaded render and plot
# modules too (app/module.h): position-independent code, without the
# semantic interposition that would stop GCC inlining across functions.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Installed layout (docs/install.md): the program finds its modules and data
# relative to its own folder, so a prefix can be chosen at install time
# (cmake --install --prefix) and the tree moved or copied afterwards.
include(GNUInstallDirs)
set(GLIDESIM_MODULE_INSTALL_DIR lib/glidesim)
set(GLIDESIM_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/glidesim)
file(RELATIVE_PATH GLIDESIM_MODULE_REL /p/${CMAKE_INSTALL_BINDIR} /p/${GLIDESIM_MODULE_INSTALL_DIR})
file(RELATIVE_PATH GLIDESIM_DATA_REL /p/${CMAKE_INSTALL_BINDIR} /p/${GLIDESIM_DATA_INSTALL_DIR})

add_compile_definitions(GLIDESIM_VERSION="${PROJECT_VERSION}"
                        GLIDESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(PkgConfig REQUIRED)

enable_testing()

add_subdirectory(sim)
add_subdirectory(scene)
add_subdirectory(analysis)
add_subdirectory(sweep)
if(EXISTS ${PROJECT_SOURCE_DIR}/plot/CMakeLists.txt)
  add_subdirectory(plot)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/imgcheck/CMakeLists.txt)
  add_subdirectory(imgcheck)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(fuzz)
add_subdirectory(bench)
include(cmake/install.cmake)
