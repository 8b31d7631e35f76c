# piglit.glx: Debian's prebuilt piglit GL 1.x tests on Mesa and on utahgl's drop-in libGL.so.1
# (conformance/piglit/README.md). Skipped (return code 77) when piglit is not installed.
# Only without sanitizers: piglit's binaries lack the runtime a sanitized libGL.so.1 needs.
if(TARGET utahgl_glx AND NOT UTAHGL_SANITIZE)
  add_test(NAME piglit.glx
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh --build ${CMAKE_BINARY_DIR} --dropin
                   $<TARGET_FILE_DIR:utahgl_glx>)
  # Its own two Xvfb servers and both cores: alone, and long enough for the whole list.
  set_tests_properties(piglit.glx PROPERTIES LABELS "conformance;piglit" TIMEOUT 900
                                             SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  # piglit.full: the whole GL 1.x list of piglit's quick profile (tests-full.txt, made by
  # make-list.py), label piglit-full, which scripts/test.sh leaves out: ctest -L piglit-full.
  add_test(NAME piglit.full
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh --build ${CMAKE_BINARY_DIR} --dropin
                   $<TARGET_FILE_DIR:utahgl_glx> --list ${CMAKE_CURRENT_SOURCE_DIR}/tests-full.txt
                   --out ${CMAKE_CURRENT_BINARY_DIR}/full --timeout 60)
  set_tests_properties(piglit.full PROPERTIES LABELS "piglit-full" TIMEOUT 5400
                                              SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()

# piglit.glvnd: a handful of the GL 1.x tests through the system's libGL.so.1 with utahgl as
# its GLX vendor (run.sh --vendor), so the glvnd path is exercised by piglit too.
if(TARGET utahgl_glx_vendor AND NOT UTAHGL_SANITIZE)
  add_test(NAME piglit.glvnd
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh --build ${CMAKE_BINARY_DIR}
                   --vendor $<TARGET_FILE_DIR:utahgl_glx_vendor>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/glvnd --jobs 1
                   --only "^(gl-1\\.0-(readpixsanity|front-invalidate-back|dlist-materials|scissor-many|texgen)|gl-1\\.1-xor-copypixels|gl-1\\.2-(texture-base-level|rescale-normal)|gl-1\\.3-texture-env|gl-1\\.4-(rgba-mipmap-texture-with-rgb-visual|dlist-multidrawarrays)|gl-1\\.5-get-array-attribs)$")
  set_tests_properties(piglit.glvnd PROPERTIES LABELS "glvnd;piglit" TIMEOUT 300
                                               SKIP_RETURN_CODE 77)
endif()
