# install.cmake: `cmake --install BUILD [--prefix DIR]` and the .deb (CPack).
# Layout under the prefix (docs/install.md); the program finds the modules
# and data relative to bin/glidesim, so the prefix is free and the installed
# tree may be moved or copied:
#   bin/glidesim
#   lib/glidesim/glidesim-render.so, glidesim-plot.so, glidesim-netcdf.so
#   share/glidesim/assets, scenes, shaders
#   share/doc/glidesim/README.md, docs/
install(TARGETS glidesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(module render plot netcdf)
  if(TARGET glidesim_${module})
    install(TARGETS glidesim_${module} LIBRARY DESTINATION ${GLIDESIM_MODULE_INSTALL_DIR})
  endif()
endforeach()
# The shaders and models are compiled into the render module; they are
# installed as well so that what the frames were drawn from can be read.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/shaders
        DESTINATION ${GLIDESIM_DATA_INSTALL_DIR} PATTERN "*.py" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

# cpack -G DEB (from the build folder) or `make deb`: glidesim_VERSION_amd64.deb.
# Its Depends line is computed by dpkg-shlibdeps from the program and the
# modules, so it names exactly the Debian libraries they load.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glidesim)
set(CPACK_PACKAGE_VENDOR glidesim)
set(CPACK_PACKAGE_CONTACT "glidesim maintainers <glidesim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "wave glider simulator (Li, Gu & Zhu 2025 model) with a headless renderer")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# loaded by Mesa and pango at run time, so not seen by dpkg-shlibdeps
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri, libegl-mesa0, fonts-dejavu-core")
set(CPACK_STRIP_FILES ON)
include(CPack)
