# glvnd.*: utahgl as glvnd's GLX vendor (libGLX_utahgl.so.0) under the system's libGL.so.1
# and libGLX.so.0 + libOpenGL.so.0 (Debian libglvnd-dev, libgl-dev), each under an Xvfb of
# its own. The clients load the sanitizer-free system libraries first: plain builds only.
find_program(GLVNDTEST_XVFB Xvfb)
find_package(X11)
find_library(GLVNDTEST_GL NAMES GL)
find_library(GLVNDTEST_GLX NAMES GLX)
find_library(GLVNDTEST_OPENGL NAMES OpenGL)
if(UTAHGL_SANITIZE OR NOT GLVNDTEST_XVFB OR NOT X11_FOUND OR NOT GLVNDTEST_GL OR NOT GLVNDTEST_GLX
   OR NOT GLVNDTEST_OPENGL)
  return()
endif()

# client.c twice, with the system's headers: against libGL.so.1, and against the split pair.
add_executable(glvnd-client-gl client.c)
target_link_libraries(glvnd-client-gl PRIVATE ${GLVNDTEST_GL} X11::X11 Threads::Threads m)
add_executable(glvnd-client-glx client.c)
target_link_libraries(glvnd-client-glx PRIVATE ${GLVNDTEST_GLX} ${GLVNDTEST_OPENGL} X11::X11
                                               Threads::Threads m)

set(GLVNDTEST_VENDOR $<TARGET_FILE_DIR:utahgl_glx_vendor>)
set(GLVNDTEST_CLIENTS $<TARGET_FILE:glvnd-client-gl> $<TARGET_FILE:glvnd-client-glx>)
add_test(NAME glvnd.same-image
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh same-image ${GLVNDTEST_VENDOR}
                 $<TARGET_FILE_DIR:utahgl_glx> ${GLVNDTEST_CLIENTS})
foreach(_mode procs threads bad-input)
  add_test(NAME glvnd.${_mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${_mode} ${GLVNDTEST_VENDOR}
                   ${GLVNDTEST_CLIENTS})
endforeach()
set_tests_properties(glvnd.same-image glvnd.procs glvnd.threads glvnd.bad-input
                     PROPERTIES LABELS glvnd TIMEOUT 60)

# Debian's mesa-utils, unmodified, on the system's libGL.so.1 with utahgl as its vendor.
foreach(_client glxinfo glxgears)
  add_test(NAME glvnd.${_client}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/dropin/glx-clients.sh ${_client}
                   ${GLVNDTEST_VENDOR} vendor)
  set_tests_properties(glvnd.${_client} PROPERTIES LABELS glvnd TIMEOUT 60 SKIP_RETURN_CODE 77)
endforeach()
