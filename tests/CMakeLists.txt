# utahgl_tests: one GoogleTest executable for every unit test under tests/.
# It links the library's objects rather than libutahgl.so, so internal tests
# (tests/geometry, tests/raster, ...) can reach functions the export map hides;
# tests/api and tests/platform use only the public headers.
include(GoogleTest)

file(GLOB_RECURSE UTAHGL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER UTAHGL_TEST_SOURCES EXCLUDE REGEX "/tests/glx/")  # X clients, built in glx/
list(FILTER UTAHGL_TEST_SOURCES EXCLUDE REGEX "/tests/alloc/")  # own operator new, in alloc/

add_executable(utahgl_tests ${UTAHGL_TEST_SOURCES})
target_include_directories(utahgl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(utahgl_tests PRIVATE utahgl_objects utahgl_x11_objects utahgl_glx_objects
                                           utahglu_objects
                                           GTest::gtest_main glm::glm Threads::Threads)

gtest_discover_tests(utahgl_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)

# Programs built against Mesa load the sanitizer-free Mesa runtime first, so the
# drop-in check runs only in the plain build.
if(NOT UTAHGL_SANITIZE AND TARGET PkgConfig::OSMESA)
  add_subdirectory(dropin)
endif()

add_subdirectory(alloc)

# GLX clients of the drop-in libGL.so.1 under their own Xvfb.
add_subdirectory(glx)
