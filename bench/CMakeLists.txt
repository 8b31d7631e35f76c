# Whole-scene throughput, utahgl against Mesa's libOSMesa (llvmpipe) on the same
# machine in the same run. The scenes (plain C) are built twice: against
# utahgl's headers and library, and against the system's headers and Mesa.
# `ninja bench` runs both and prints the comparison; nothing here asserts.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(UTAHGL_BENCH_SOURCES scenes.c bench_main.cpp)

add_executable(bench-utahgl ${UTAHGL_BENCH_SOURCES})
target_include_directories(bench-utahgl PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bench-utahgl PRIVATE utahgl benchmark::benchmark m)

add_executable(bench-mesa ${UTAHGL_BENCH_SOURCES})  # system <GL/gl.h>, <GL/osmesa.h>
target_link_libraries(bench-mesa PRIVATE PkgConfig::OSMESA benchmark::benchmark m)

add_custom_target(bench
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare.py
          --utahgl $<TARGET_FILE:bench-utahgl> --mesa $<TARGET_FILE:bench-mesa>
          --build-type ${CMAKE_BUILD_TYPE}
  DEPENDS bench-utahgl bench-mesa
  USES_TERMINAL
  VERBATIM
  COMMENT "Comparing utahgl with Mesa llvmpipe (frames per second)")
