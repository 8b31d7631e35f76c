# utahgl conformance suite: scenes rendered by utahgl and by Mesa's libOSMesa, compared by the
# runner. Needs PkgConfig::OSMESA and OpenImageIO::OpenImageIO (found at the top level).
#
#   conformance-mesa     the scenes on Mesa, built against the system's <GL/gl.h> only
#   conformance-utahgl   the same scenes on utahgl (only when the target utahgl exists)
#   conformance-runner   renders on both, compares, prints a table, writes an HTML report
#
#   ctest -L conformance                   one test per scene, conformance.<scene>
#   cmake --build . --target conformance-report     all scenes, report in <build>/conformance
#   cmake --build . --target conformance-selfcheck  Mesa llvmpipe against Mesa softpipe

set(CONFORMANCE_SCENES
    scenes/registry.c
    scenes/shapes.c
    scenes/lighting.c
    scenes/material.c
    scenes/shading.c
    scenes/primitives.c
    scenes/transform.c
    scenes/clipping.c
    scenes/depth.c
    scenes/raster.c
    scenes/readback.c
    scenes/formats.c
    scenes/arrays.c
    scenes/bitmap.c
    scenes/buffers.c
    scenes/evaluators.c
    scenes/glu.c
    scenes/lists.c
    scenes/attrib.c
    scenes/stencil.c
    scenes/points_lines.c
    scenes/clip_planes.c
    scenes/polygon.c
    scenes/pixels.c
    scenes/fragment_ops.c
    scenes/render_mode.c
    scenes/accum.c
    scenes/draw_buffer.c
    scenes/texture_common.c
    scenes/texture.c
    scenes/texture_env.c)

# The reference driver: never utahgl's headers. glViewport is wrapped so that the driver can
# emulate UTAHGL_DEBUG_SUBPIXEL_SHIFT (see driver.c), used to validate the runner Mesa-on-Mesa.
add_executable(conformance-mesa driver.c ${CONFORMANCE_SCENES})
target_compile_definitions(conformance-mesa PRIVATE CONFORMANCE_MESA=1)
# Mesa's GLU (libglu1-mesa-dev) after libOSMesa, so its GL calls bind to OSMesa's.
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
target_link_libraries(conformance-mesa PRIVATE PkgConfig::OSMESA PkgConfig::GLU m)
target_link_options(conformance-mesa PRIVATE -Wl,--wrap=glViewport)
# Mesa leaks at exit (LeakSanitizer would fail every reference render), and its code is not
# ours: the reference driver is built without the sanitizers, also with UTAHGL_SANITIZE=ON.
# The same scene code runs sanitized in conformance-utahgl.
foreach(_prop COMPILE_OPTIONS LINK_OPTIONS)
  get_target_property(_opts conformance-mesa ${_prop})
  if(_opts)
    list(FILTER _opts EXCLUDE REGEX "^-f(no-)?sanitize")
    set_target_properties(conformance-mesa PROPERTIES ${_prop} "${_opts}")
  endif()
endforeach()

if(TARGET utahgl)
  add_executable(conformance-utahgl driver.c ${CONFORMANCE_SCENES})
  target_include_directories(conformance-utahgl BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(conformance-utahgl PRIVATE utahglu utahgl m)
endif()

# The runner uses OpenImageIO; the drivers must not (it could pull in a system libGL). Debian
# 12's OpenImageIOTargets.cmake lists /usr/include/opencv4 (from libopencv-dev, not installed)
# in the interface of OpenImageIO::OpenImageIO, which makes generation fail; the pkg-config
# module has no such problem, so it is preferred.
pkg_check_modules(CONFORMANCE_OIIO IMPORTED_TARGET OpenImageIO)
add_executable(conformance-runner runner.cpp)
if(CONFORMANCE_OIIO_FOUND)
  target_link_libraries(conformance-runner PRIVATE PkgConfig::CONFORMANCE_OIIO)
else()
  target_link_libraries(conformance-runner PRIVATE OpenImageIO::OpenImageIO)
endif()

# A wrapper that runs the Mesa driver on softpipe, as a stand-in for utahgl in the self-check.
file(
  GENERATE
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/conformance-softpipe
  CONTENT "#!/bin/sh\nGALLIUM_DRIVER=softpipe exec \"$<TARGET_FILE:conformance-mesa>\" \"$@\"\n"
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
                   WORLD_EXECUTE)

# The scene list, kept in scenes.txt; conformance.scene-list checks it matches --list.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                                       ${CMAKE_CURRENT_SOURCE_DIR}/scenes.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/scenes.txt CONFORMANCE_SCENE_NAMES REGEX "^[a-z0-9_]+$")

set(_drivers $<TARGET_FILE:conformance-mesa>)
if(TARGET utahgl)
  list(APPEND _drivers $<TARGET_FILE:conformance-utahgl>)
endif()
add_test(NAME conformance.scene-list
         COMMAND ${CMAKE_COMMAND} -DLIST=${CMAKE_CURRENT_SOURCE_DIR}/scenes.txt
                 "-DDRIVERS=${_drivers}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_list.cmake)
set_tests_properties(conformance.scene-list PROPERTIES LABELS conformance)

if(TARGET utahgl)
  add_test(NAME conformance.threads-identical
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threads_identical.sh
                   $<TARGET_FILE:conformance-utahgl>)
  set_tests_properties(conformance.threads-identical PROPERTIES LABELS conformance)
endif()

set(CONFORMANCE_OUT ${CMAKE_BINARY_DIR}/conformance)
add_custom_target(
  conformance-selfcheck
  COMMAND conformance-runner --utahgl ${CMAKE_CURRENT_BINARY_DIR}/conformance-softpipe --mesa
          $<TARGET_FILE:conformance-mesa> --out ${CONFORMANCE_OUT}/selfcheck --all --report
          --exit-zero
  DEPENDS conformance-runner conformance-mesa
  USES_TERMINAL
  COMMENT "Conformance runner validated on Mesa alone: llvmpipe (reference) vs softpipe")

if(TARGET utahgl)
  foreach(_scene IN LISTS CONFORMANCE_SCENE_NAMES)
    add_test(NAME conformance.${_scene}
             COMMAND conformance-runner --utahgl $<TARGET_FILE:conformance-utahgl> --mesa
                     $<TARGET_FILE:conformance-mesa> --out ${CONFORMANCE_OUT}/tests --scene
                     ${_scene})
    set_tests_properties(conformance.${_scene} PROPERTIES LABELS conformance TIMEOUT 120)
  endforeach()
  add_custom_target(
    conformance-report
    COMMAND conformance-runner --utahgl $<TARGET_FILE:conformance-utahgl> --mesa
            $<TARGET_FILE:conformance-mesa> --out ${CONFORMANCE_OUT} --all --report
    DEPENDS conformance-runner conformance-mesa conformance-utahgl
    USES_TERMINAL
    COMMENT "Conformance report: ${CONFORMANCE_OUT}/index.html")
endif()

add_subdirectory(piglit) # piglit.glx: piglit's GL 1.x tests through the GLX drop-in
add_subdirectory(replay) # replay.*, hacks-live.*: apitrace replays and the hacks live
