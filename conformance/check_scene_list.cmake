# conformance.scene-list: every driver's --list must equal scenes.txt (names, in order).
# Usage: cmake -DLIST=scenes.txt "-DDRIVERS=drv1;drv2" -P check_scene_list.cmake
file(STRINGS ${LIST} _expected REGEX "^[a-z0-9_]+$")
foreach(_driver IN LISTS DRIVERS)
  execute_process(
    COMMAND ${_driver} --list
    OUTPUT_VARIABLE _out
    RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${_driver} --list failed (${_rc})")
  endif()
  string(REGEX REPLACE "\n$" "" _out "${_out}")
  string(REPLACE "\n" ";" _actual "${_out}")
  if(NOT "${_actual}" STREQUAL "${_expected}")
    foreach(_name IN LISTS _actual)
      if(NOT _name IN_LIST _expected)
        message(SEND_ERROR "${_driver}: scene ${_name} is missing from ${LIST}")
      endif()
    endforeach()
    foreach(_name IN LISTS _expected)
      if(NOT _name IN_LIST _actual)
        message(SEND_ERROR "${_driver}: ${LIST} lists ${_name}, which the driver does not have")
      endif()
    endforeach()
    message(FATAL_ERROR "${_driver} --list does not match ${LIST} (names or order)")
  endif()
  list(LENGTH _actual _n)
  message(STATUS "${_driver}: ${_n} scenes, as in ${LIST}")
endforeach()
