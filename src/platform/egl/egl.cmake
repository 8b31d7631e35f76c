# The EGL face (included by src/CMakeLists.txt, after the GLX one).
#  - Its objects join libGL.so.1 (utahgl_glx): one pipeline, one current context.
#  - <build>/dropin/libEGL.so.1 forwards every EGL function to libGL.so.1, which it needs.
#  - <build>/glvnd/libEGL_utahgl.so.0 and 50_utahgl.json: the glvnd vendor, the pipeline and
#    the EGL face in one library exporting __egl_Main.
find_path(UTAHGL_EGL_INCLUDE EGL/egl.h)                   # libegl-dev
find_path(UTAHGL_GLVND_INCLUDE glvnd/libeglabi.h)         # libglvnd-core-dev
if(NOT UTAHGL_EGL_INCLUDE)
  message(STATUS "EGL headers not found: no EGL face")
  return()
endif()

file(GLOB UTAHGL_EGL_SOURCES CONFIGURE_DEPENDS platform/egl/*.cpp)
add_library(utahgl_egl_objects OBJECT ${UTAHGL_EGL_SOURCES})  # also in the unit tests
set_target_properties(utahgl_egl_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(utahgl_egl_objects PUBLIC EGL_EGLEXT_PROTOTYPES)
target_link_libraries(utahgl_egl_objects PUBLIC utahgl_objects X11::X11 X11::Xext)
target_sources(utahgl_glx PRIVATE $<TARGET_OBJECTS:utahgl_egl_objects>)

add_library(utahgl_egl SHARED platform/egl/dropin/libegl.cpp)
target_include_directories(utahgl_egl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(utahgl_egl PRIVATE EGL_EGLEXT_PROTOTYPES)
target_link_libraries(utahgl_egl PRIVATE utahgl_glx)
set_target_properties(utahgl_egl PROPERTIES
  OUTPUT_NAME EGL SOVERSION 1
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${UTAHGL_DROPIN_DIR}
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-egl.map)
target_link_options(utahgl_egl PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-egl.map -Wl,--no-undefined)
add_dependencies(utahgl utahgl_egl)

if(NOT UTAHGL_GLVND_INCLUDE)
  message(STATUS "glvnd/libeglabi.h not found: no EGL vendor library")
  return()
endif()
set(UTAHGL_GLVND_DIR ${PROJECT_BINARY_DIR}/glvnd)
add_library(utahgl_egl_vendor SHARED platform/egl/glvnd/vendor.cpp
                                     $<TARGET_OBJECTS:utahgl_objects>
                                     $<TARGET_OBJECTS:utahgl_egl_objects>
                                     $<TARGET_OBJECTS:utahgl_x11_objects>)
target_compile_definitions(utahgl_egl_vendor PRIVATE EGL_EGLEXT_PROTOTYPES)
target_link_libraries(utahgl_egl_vendor PRIVATE utahgl_objects glm::glm Threads::Threads
                                                X11::X11 X11::Xext)
set_target_properties(utahgl_egl_vendor PROPERTIES
  OUTPUT_NAME EGL_utahgl SOVERSION 0
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${UTAHGL_GLVND_DIR}
  LINK_DEPENDS ${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-egl-vendor.map)
target_link_options(utahgl_egl_vendor PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/CMakeLists.d/exports-egl-vendor.map
  -Wl,--no-undefined)
add_dependencies(utahgl utahgl_egl_vendor)

# The vendor's JSON (glvnd's egl_vendor.d format): in the build tree naming the
# library built, installed naming the library installed.
set(UTAHGL_EGL_VENDOR_JSON [=[{
    "file_format_version" : "1.0.0",
    "ICD" : {
        "library_path" : "@path@"
    }
}
]=])
string(REPLACE "@path@" "${UTAHGL_GLVND_DIR}/libEGL_utahgl.so.0" json "${UTAHGL_EGL_VENDOR_JSON}")
file(WRITE ${UTAHGL_GLVND_DIR}/50_utahgl.json "${json}")
string(REPLACE "@path@" "${CMAKE_INSTALL_FULL_LIBDIR}/libEGL_utahgl.so.0" json
       "${UTAHGL_EGL_VENDOR_JSON}")
file(WRITE ${UTAHGL_GLVND_DIR}/install/50_utahgl.json "${json}")
install(TARGETS utahgl_egl_vendor LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
install(FILES ${UTAHGL_GLVND_DIR}/install/50_utahgl.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/glvnd/egl_vendor.d)
