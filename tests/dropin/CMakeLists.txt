# dropin.osmesa: an unmodified OSMesa program runs on utahgl through <build>/dropin.
add_executable(dropin-program-mesa program.c)      # Mesa's headers and libOSMesa
target_link_libraries(dropin-program-mesa PRIVATE PkgConfig::OSMESA m)
add_executable(dropin-program-utahgl program.c)    # utahgl's headers and library
target_include_directories(dropin-program-utahgl BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(dropin-program-utahgl PRIVATE utahgl m)
add_test(NAME dropin.osmesa
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:dropin-program-mesa>
                 $<TARGET_FILE:dropin-program-utahgl> ${PROJECT_BINARY_DIR}/dropin)
set_tests_properties(dropin.osmesa PROPERTIES LABELS dropin)

# dropin.glxinfo, dropin.glxgears: Debian's mesa-utils, unmodified, on utahgl's libGL.so.1.
foreach(_client glxinfo glxgears)
  add_test(NAME dropin.${_client}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glx-clients.sh ${_client}
                   $<TARGET_FILE_DIR:utahgl_glx>)
  set_tests_properties(dropin.${_client} PROPERTIES LABELS dropin TIMEOUT 60 SKIP_RETURN_CODE 77)
endforeach()

# dropin.glewinfo: Debian's glewinfo and visualinfo (glew-utils), unmodified, on utahgl's
# libGL.so.1: GLEW sees GL 1.5 and every advertised extension with all their entry points.
add_test(NAME dropin.glewinfo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glew.sh $<TARGET_FILE_DIR:utahgl_glx>)
set_tests_properties(dropin.glewinfo PROPERTIES LABELS dropin TIMEOUT 60 SKIP_RETURN_CODE 77)

# dropin.debug-errors: UTAHGL_DEBUG_ERRORS=1 names the command of each error (README).
add_executable(dropin-debug-errors debug_errors.c)
target_include_directories(dropin-debug-errors BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(dropin-debug-errors PRIVATE utahgl)
add_test(NAME dropin.debug-errors COMMAND dropin-debug-errors)
set_tests_properties(dropin.debug-errors PROPERTIES LABELS dropin TIMEOUT 30)
