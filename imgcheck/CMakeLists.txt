# gs_imgcheck: decoding/encoding PNGs, exact and perceptual image hashes and
# the pixel comparison behind `glidesim hash`, `glidesim compare` and the
# golden-frame tests. libpng and xxHash come from Debian (.ci/install-deps).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET GLOBAL libpng)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET GLOBAL libxxhash)
file(GLOB GS_IMGCHECK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(gs_imgcheck STATIC ${GS_IMGCHECK_SOURCES})
target_include_directories(gs_imgcheck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# gs_sim only for gs_error and the deterministic cosine of the pHash DCT.
target_link_libraries(gs_imgcheck PUBLIC gs_sim PRIVATE PkgConfig::PNG PkgConfig::XXHASH m)
