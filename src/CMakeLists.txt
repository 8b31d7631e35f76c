# libutahgl.so.1: the pipeline, folders in the order data flows through them.
file(GLOB_RECURSE UTAHGL_SOURCES CONFIGURE_DEPENDS
     api/*.cpp state/*.cpp geometry/*.cpp raster/*.cpp fragment/*.cpp
     framebuffer/*.cpp platform/*.cpp)
list(FILTER UTAHGL_SOURCES EXCLUDE REGEX "/platform/(glx|glvnd|x11|egl)/")  # the X faces, below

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
# Entry points keep their stack frames, so the error log (UTAHGL_DEBUG_ERRORS,
# state/leniency.cpp) names the command that recorded the error.
file(GLOB UTAHGL_API_SOURCES CONFIGURE_DEPENDS api/*.cpp)
set_source_files_properties(${UTAHGL_API_SOURCES}
  PROPERTIES COMPILE_OPTIONS -fno-optimize-sibling-calls)

# GL_VERSION's vendor information is the project version (api/query.cpp): one definition,
# on the one file, so a new version rebuilds only that.
set_source_files_properties(api/query.cpp PROPERTIES
  COMPILE_DEFINITIONS "UTAHGL_PROJECT_VERSION=\"${PROJECT_VERSION}\"")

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

# <build>/glvnd/libGLX_utahgl.so.0: the same pipeline and GLX face as a vendor of
# glvnd's libGLX, which loads it by name: the system's libGL.so.1 (or libGLX.so.0
# and libOpenGL.so.0) renders on utahgl with __GLX_VENDOR_LIBRARY_NAME=utahgl and
# LD_LIBRARY_PATH=<build>/glvnd (or the library installed in the libdir).
add_library(utahgl_glx_vendor SHARED $<TARGET_OBJECTS:utahgl_objects>
                                     $<TARGET_OBJECTS:utahgl_x11_objects>
                                     $<TARGET_OBJECTS:utahgl_glx_objects>
                                     platform/glvnd/glx_vendor.cpp)
target_include_directories(utahgl_glx_vendor PRIVATE ${PROJECT_SOURCE_DIR}/include
                                                   ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(utahgl_glx_vendor PRIVATE GL_GLEXT_PROTOTYPES GLX_GLXEXT_PROTOTYPES)
target_link_libraries(utahgl_glx_vendor PRIVATE glm::glm Threads::Threads X11::X11 X11::Xext)
set_target_properties(utahgl_glx_vendor PROPERTIES
  OUTPUT_NAME GLX_utahgl VERSION 0.0.0 SOVERSION 0
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/glvnd
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-glx-vendor.map)
target_link_options(utahgl_glx_vendor PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-glx-vendor.map
  -Wl,--no-undefined)
add_dependencies(utahgl utahgl_glx_vendor)

include(platform/egl/egl.cmake)  # the EGL face: in libGL.so.1, dropin/libEGL.so.1, glvnd/
