# replay.*: apitrace traces of programs nobody here wrote (glxgears, the lecture demos'
# freeglut + Mesa builds, xscreensaver's GL hacks), recorded on Mesa and replayed on Mesa and
# on utahgl's drop-in libraries, fixed frames compared by the conformance bar; hacks-live.*:
# the hacks 5 s in a window on utahgl (README.md here). programs.txt lists them.
#
#   ctest -L '^(replay|hacks)$'  the ci group, replays and live (part of the default run)
#   ctest -L replay-full         every program of the list; -L hacks-full: every hack live
#   cmake --build . --target replay-report     the tables in <build>/conformance/replay
#
# Only without sanitizers: the programs lack the runtime a sanitized libGL.so.1 needs.
if(NOT TARGET utahgl_glx OR UTAHGL_SANITIZE)
  return()
endif()
set(_missing "")
foreach(_tool apitrace glretrace eglretrace Xvfb xwd xwininfo xwdtopnm ppmhist xdotool glxinfo)
  find_program(REPLAY_TOOL_${_tool} ${_tool})
  if(NOT REPLAY_TOOL_${_tool})
    list(APPEND _missing ${_tool})
  endif()
endforeach()
if(_missing)
  message(STATUS "replay: ${_missing} not found (scripts/setup-debian.sh), no replay tests")
  return()
endif()

# The frame counter preloaded into the live runs: plain C, no sanitizer, no utahgl.
add_library(replay-swapcount SHARED swapcount.c)
set_target_properties(replay-swapcount PROPERTIES OUTPUT_NAME replay-swapcount)
target_link_libraries(replay-swapcount PRIVATE ${CMAKE_DL_LIBS})

set(_script ${CMAKE_CURRENT_SOURCE_DIR}/replay.sh)
set(_args --build ${CMAKE_BINARY_DIR} --dropin $<TARGET_FILE_DIR:utahgl_glx>)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                                       ${CMAKE_CURRENT_SOURCE_DIR}/programs.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/programs.txt _lines REGEX "^[A-Za-z0-9]")
foreach(_line IN LISTS _lines)
  string(REGEX MATCHALL "[^ \t]+" _words "${_line}")
  list(GET _words 0 _name)
  list(GET _words 2 _group)
  list(GET _words 5 _kind)
  # The ci group in the default run; the others behind "full" (scripts/test.sh: -LE full).
  # The ci group records 100 frames (at most 8 s) to stay fast; the full lists 300 (20 s).
  set(_record --frames 300 --seconds 20)
  if(_group STREQUAL "ci")
    set(_record --frames 100 --seconds 8)
    set(_replay_labels "conformance;replay")
    set(_live_labels "conformance;hacks")
  else()
    set(_replay_labels "conformance;replay-full;full")
    set(_live_labels "conformance;hacks-full;full")
  endif()
  add_test(NAME replay.${_name} COMMAND ${_script} ${_args} ${_record} replay ${_name})
  set_tests_properties(replay.${_name} PROPERTIES LABELS "${_replay_labels}" TIMEOUT 600
                                                  SKIP_RETURN_CODE 77)
  if(_kind STREQUAL "@hack" AND NOT _group STREQUAL "beyond")
    add_test(NAME hacks-live.${_name} COMMAND ${_script} ${_args} live ${_name})
    set_tests_properties(hacks-live.${_name} PROPERTIES LABELS "${_live_labels}" TIMEOUT 120
                                                        SKIP_RETURN_CODE 77)
  endif()
endforeach()

add_custom_target(
  replay-report
  COMMAND ${_script} ${_args} report
  COMMENT "The replay and live tables in ${CMAKE_BINARY_DIR}/conformance/replay")
