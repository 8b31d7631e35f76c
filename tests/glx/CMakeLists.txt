# glx.*: GLX clients of the drop-in libGL.so.1 (utahgl_glx: the GLX and OSMesa faces in one
# process), each under an Xvfb of its own (run.sh).
find_program(XVFB Xvfb)
find_package(X11)
if(NOT XVFB OR NOT X11_FOUND)
  return()
endif()

# The conformance scenes (plain C), drawn through GLX and through OSMesa; glu.c's need GLU.
file(GLOB GLXTEST_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/conformance/scenes/*.c)
add_executable(glx-client client.cpp scenes_test.cpp windows_test.cpp buffers_test.cpp
                          bad_input_test.cpp xfont_test.cpp multisample_configs_test.cpp
                          ${GLXTEST_SCENES})
target_include_directories(glx-client BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include
                                                     ${PROJECT_SOURCE_DIR}/conformance/scenes)
target_compile_definitions(glx-client PRIVATE GL_GLEXT_PROTOTYPES GLX_GLXEXT_PROTOTYPES)
target_link_libraries(glx-client PRIVATE utahgl_glx utahglu_objects GTest::gtest X11::X11
                                         Threads::Threads ${CMAKE_DL_LIBS} m)

set(GLXTEST_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run.sh)
macro(glx_client_test name filter)
  add_test(NAME glx.${name} COMMAND ${GLXTEST_RUN} client $<TARGET_FILE:glx-client>
                                    $<TARGET_FILE:utahgl_glx> ${filter})
  set_tests_properties(glx.${name} PROPERTIES LABELS glx TIMEOUT 300)
endmacro()
glx_client_test(scenes-double-buffered "Scenes/DoubleBufferedWindow.*")
glx_client_test(scenes-single-buffered "Scenes/SingleBufferedWindow.*")
glx_client_test(scenes-pixmap "Scenes/GlxPixmap.*")
glx_client_test(scenes-pbuffer "Scenes/Pbuffer.*")
glx_client_test(windows "Windows.*")
glx_client_test(buffers "Buffers.*")
glx_client_test(bad-input "BadInput.*:GetProcAddress.*")
glx_client_test(xfont "Fonts/Xfont.*:Xfont*")
glx_client_test(multisample-configs "MultisampleConfigs.*")

# glXUseXFont against Mesa's: the same program on the system's libGL and on utahgl's.
add_executable(glx-xfont-draw xfont_draw.c)
target_include_directories(glx-xfont-draw BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(glx-xfont-draw PRIVATE utahgl_glx X11::X11)
find_library(GLXTEST_SYSTEM_GL NAMES GL)  # Mesa's (libgl-dev)
if(GLXTEST_SYSTEM_GL AND NOT UTAHGL_SANITIZE)
  add_executable(glx-xfont-draw-mesa xfont_draw.c)
  target_include_directories(glx-xfont-draw-mesa BEFORE PRIVATE /usr/include)
  target_link_libraries(glx-xfont-draw-mesa PRIVATE ${GLXTEST_SYSTEM_GL} X11::X11)
  add_test(NAME glx.xfont-vs-mesa COMMAND ${GLXTEST_RUN} xfont-vs-mesa
                                          $<TARGET_FILE:glx-xfont-draw>
                                          $<TARGET_FILE:glx-xfont-draw-mesa>)
  set_tests_properties(glx.xfont-vs-mesa PROPERTIES LABELS glx TIMEOUT 120)
endif()

# 4-sample windows against llvmpipe's: the same scenes on the system's libGL and on utahgl.
add_executable(glx-multisample-draw multisample_draw.c)
target_include_directories(glx-multisample-draw BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(glx-multisample-draw PRIVATE utahgl_glx X11::X11 m)
if(GLXTEST_SYSTEM_GL AND NOT UTAHGL_SANITIZE)
  add_executable(glx-multisample-draw-mesa multisample_draw.c)
  target_include_directories(glx-multisample-draw-mesa BEFORE PRIVATE /usr/include)
  target_link_libraries(glx-multisample-draw-mesa PRIVATE ${GLXTEST_SYSTEM_GL} X11::X11 m)
  add_test(NAME glx.multisample-vs-mesa COMMAND ${GLXTEST_RUN} multisample-vs-mesa
                                                $<TARGET_FILE:glx-multisample-draw>
                                                $<TARGET_FILE:glx-multisample-draw-mesa>)
  set_tests_properties(glx.multisample-vs-mesa PROPERTIES LABELS glx TIMEOUT 120)
endif()
