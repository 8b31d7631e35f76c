# libutahgl.so.1: the pipeline, folders in the order data flows through them.
file(GLOB_RECURSE UTAHGL_SOURCES CONFIGURE_DEPENDS
     api/*.cpp state/*.cpp geometry/*.cpp raster/*.cpp fragment/*.cpp
     framebuffer/*.cpp platform/*.cpp)
list(FILTER UTAHGL_SOURCES EXCLUDE REGEX "/platform/(glx|x11|egl)/")  # the X faces, below

# The objects are shared by the library and by the unit tests, which reach
# internal functions the export map hides.
add_library(utahgl_objects OBJECT ${UTAHGL_SOURCES})
set_target_properties(utahgl_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(utahgl_objects
  PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(utahgl_objects PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(utahgl_objects PUBLIC glm::glm Threads::Threads)

add_library(utahgl SHARED $<TARGET_OBJECTS:utahgl_objects>)
add_library(utahgl::utahgl ALIAS utahgl)
target_link_libraries(utahgl PRIVATE glm::glm Threads::Threads)
target_include_directories(utahgl INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/utahgl>)
set_target_properties(utahgl PROPERTIES
  VERSION 1.0.0 SOVERSION 1
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/CMakeLists.d/exports.map)
target_link_options(utahgl PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/CMakeLists.d/exports.map -Wl,--no-undefined)

# <build>/dropin/libOSMesa.so.8: programs linked against Mesa's libOSMesa run
# unmodified on utahgl with LD_LIBRARY_PATH=<build>/dropin.
set(UTAHGL_DROPIN_DIR ${PROJECT_BINARY_DIR}/dropin)
add_custom_command(TARGET utahgl POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${UTAHGL_DROPIN_DIR}
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:utahgl>
          ${UTAHGL_DROPIN_DIR}/libOSMesa.so.8
  VERBATIM)

# <build>/dropin/libGL.so.1: the pipeline with the GLX face over Xlib (and the
# OSMesa one), so unmodified X11 programs render on utahgl with
# LD_LIBRARY_PATH=<build>/dropin. Only this library talks to X.
find_package(X11 REQUIRED)  # libx11-dev, libxext-dev (MIT-SHM), x11proto-dev (GLX codes)
# platform/x11: the presentation path and configurations GLX and EGL share.
file(GLOB UTAHGL_X11_SOURCES CONFIGURE_DEPENDS platform/x11/*.cpp)
add_library(utahgl_x11_objects OBJECT ${UTAHGL_X11_SOURCES})  # also in the unit tests
set_target_properties(utahgl_x11_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(utahgl_x11_objects PUBLIC utahgl_objects X11::X11 X11::Xext)
file(GLOB UTAHGL_GLX_SOURCES CONFIGURE_DEPENDS platform/glx/*.cpp)
add_library(utahgl_glx_objects OBJECT ${UTAHGL_GLX_SOURCES})  # also in the unit tests
set_target_properties(utahgl_glx_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(utahgl_glx_objects PUBLIC GLX_GLXEXT_PROTOTYPES)
target_link_libraries(utahgl_glx_objects PUBLIC utahgl_x11_objects)
add_library(utahgl_glx SHARED $<TARGET_OBJECTS:utahgl_objects>
                              $<TARGET_OBJECTS:utahgl_x11_objects>
                              $<TARGET_OBJECTS:utahgl_glx_objects>)
target_link_libraries(utahgl_glx PRIVATE glm::glm Threads::Threads X11::X11 X11::Xext)
set_target_properties(utahgl_glx PROPERTIES
  OUTPUT_NAME GL SOVERSION 1
  LIBRARY_OUTPUT_DIRECTORY ${UTAHGL_DROPIN_DIR}
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-glx.map)
target_link_options(utahgl_glx PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-glx.map -Wl,--no-undefined)
add_dependencies(utahgl utahgl_glx)

include(platform/egl/egl.cmake)  # the EGL face: in libGL.so.1, dropin/libEGL.so.1, glvnd/
