# cmake --install: library, headers, pkg-config file, CMake package config.
include(CMakePackageConfigHelpers)

install(TARGETS utahgl EXPORT utahglTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The glvnd GLX vendor: libGLX dlopens libGLX_<name>.so.0 by name, so it goes where the
# dynamic linker looks, the libdir (lib/<multiarch> under /usr; run ldconfig under /usr/local).
install(TARGETS utahgl_glx_vendor LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
install(FILES include/GL/gl.h include/GL/glext.h include/GL/osmesa.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/utahgl/GL)
install(EXPORT utahglTargets NAMESPACE utahgl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/utahgl)

configure_package_config_file(CMakeLists.d/utahglConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/utahglConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/utahgl)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/utahglConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/utahglConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/utahglConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/utahgl)

configure_file(CMakeLists.d/utahgl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/utahgl.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/utahgl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The installed package works for a consumer (find_package and pkg-config).
if(NOT UTAHGL_SANITIZE)
  add_test(NAME install.consumer
           COMMAND ${PROJECT_SOURCE_DIR}/tests/install/run.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/tests/install)
  set_tests_properties(install.consumer PROPERTIES LABELS install)
endif()
