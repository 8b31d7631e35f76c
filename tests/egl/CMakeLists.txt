# egl.*: EGL clients of the drop-in libEGL.so.1 and libGL.so.1 (both linked, as
# xscreensaver's hacks link them), each under an Xvfb of its own (../glx/run.sh), and
# xscreensaver's GL hacks running on the drop-in folder (hacks.sh).
find_program(XVFB Xvfb)
find_package(X11)
if(NOT XVFB OR NOT TARGET utahgl_egl)
  return()
endif()

file(GLOB EGLTEST_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/conformance/scenes/*.c)
add_executable(egl-client ../glx/client.cpp egl_client.cpp scenes_test.cpp x11_test.cpp
                          ${EGLTEST_SCENES})
target_include_directories(egl-client BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include
                                                     ${PROJECT_SOURCE_DIR}/conformance/scenes)
target_compile_definitions(egl-client PRIVATE GL_GLEXT_PROTOTYPES GLX_GLXEXT_PROTOTYPES
                                              EGL_EGLEXT_PROTOTYPES)
target_link_libraries(egl-client PRIVATE utahgl_egl utahgl_glx utahglu_objects GTest::gtest
                                         X11::X11 Threads::Threads ${CMAKE_DL_LIBS} m)

set(EGLTEST_RUN ${PROJECT_SOURCE_DIR}/tests/glx/run.sh)
macro(egl_client_test name filter)
  add_test(NAME egl.${name} COMMAND ${EGLTEST_RUN} client $<TARGET_FILE:egl-client>
                                    $<TARGET_FILE:utahgl_egl> ${filter})
  set_tests_properties(egl.${name} PROPERTIES LABELS egl TIMEOUT 300)
endmacro()
egl_client_test(scenes-window "EglScenes/WindowSurface.*")
egl_client_test(scenes-pixmap "EglScenes/PixmapSurface.*")
egl_client_test(scenes-pbuffer "EglScenes/PbufferSurface.*")
egl_client_test(scenes-surfaceless "EglScenes/SurfacelessPbuffer.*")
egl_client_test(x11 "EglX11.*")
egl_client_test(info "EglInfo.*")

# A program that dlopens the drop-in after registering an atexit handler that tears EGL
# down (as waffle does for piglit): the library's registries outlive its destructors. Not
# under the sanitizers, whose runtime must come first in a program's libraries.
if(NOT UTAHGL_SANITIZE)
  add_executable(egl-atexit atexit.c)
  target_include_directories(egl-atexit BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(egl-atexit PRIVATE X11::X11 ${CMAKE_DL_LIBS})
  add_dependencies(egl-atexit utahgl_egl)
  add_test(NAME egl.atexit COMMAND env LD_LIBRARY_PATH=$<TARGET_FILE_DIR:utahgl_egl>
                                   ${CMAKE_CURRENT_SOURCE_DIR}/xvfb-run.sh $<TARGET_FILE:egl-atexit>)
  set_tests_properties(egl.atexit PROPERTIES LABELS egl TIMEOUT 60
                                             PASS_REGULAR_EXPRESSION "teardown done")
endif()

# A few of Debian's xscreensaver GL hacks (xscreensaver-gl), which create their contexts
# with EGL, for a few seconds each on the drop-in folder.
if(EXISTS /usr/libexec/xscreensaver/gears AND NOT UTAHGL_SANITIZE)
  add_test(NAME egl.xscreensaver-hacks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hacks.sh $<TARGET_FILE_DIR:utahgl_egl> gears superquadrics
                   cubenetic)
  set_tests_properties(egl.xscreensaver-hacks PROPERTIES LABELS egl TIMEOUT 120)
endif()

# The glvnd vendor: a program of the system's libEGL and libOpenGL selects utahgl by the
# vendor JSON; with xscreensaver's gears as well (system libEGL and libGL).
find_library(EGLTEST_SYSTEM_EGL NAMES EGL)       # glvnd's (libegl-dev)
find_library(EGLTEST_SYSTEM_OPENGL NAMES OpenGL)  # glvnd's (libopengl-dev)
if(TARGET utahgl_egl_vendor AND EGLTEST_SYSTEM_EGL AND EGLTEST_SYSTEM_OPENGL
   AND NOT UTAHGL_SANITIZE)
  add_executable(egl-vendor-client vendor.c)
  target_include_directories(egl-vendor-client BEFORE PRIVATE /usr/include)
  target_link_libraries(egl-vendor-client PRIVATE ${EGLTEST_SYSTEM_EGL} ${EGLTEST_SYSTEM_OPENGL})
  add_dependencies(egl-vendor-client utahgl_egl_vendor)
  set(EGLTEST_VENDOR_JSON $<TARGET_FILE_DIR:utahgl_egl_vendor>/50_utahgl.json)
  add_test(NAME egl.glvnd-vendor
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vendor.sh ${EGLTEST_VENDOR_JSON}
                   $<TARGET_FILE:egl-vendor-client>)
  set_tests_properties(egl.glvnd-vendor PROPERTIES LABELS egl TIMEOUT 120)
endif()
