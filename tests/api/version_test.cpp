// GL_VERSION and GL_EXTENSIONS say exactly what is implemented (§6.1.11): GL 1.5 with the
// project's version, and the extensions below, each of whose commands resolves by name through
// both proc-address functions. The list is spelled out here, apart from the code's table
// (tools/glgen.py): an extension added to or dropped from GL_EXTENSIONS fails this test until
// it is added here too, with its commands.
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "api/gl_test.h"

// The GLX face's proc-address function (the unit tests link it; <GL/glx.h> would bring Xlib).
extern "C" void (*glXGetProcAddressARB(const GLubyte* name))();

namespace utahgl_test {
namespace {

using ApiVersion = GLTest;

std::vector<std::string> with_suffix(const std::string& suffix,
                                     std::initializer_list<const char*> names) {
  std::vector<std::string> out;
  for (const char* n : names) out.push_back(n + suffix);
  return out;
}

// glMultiTexCoord / glSecondaryColor / glWindowPos families: <stem><size><type>[v]<suffix>.
std::vector<std::string> family(const std::string& stem, std::initializer_list<int> sizes,
                                std::initializer_list<const char*> types,
                                const std::string& suffix) {
  std::vector<std::string> out;
  for (int n : sizes)
    for (const char* t : types)
      for (const char* v : {"", "v"}) out.push_back(stem + std::to_string(n) + t + v + suffix);
  return out;
}

// Every extension utahgl advertises, with the commands its specification adds.
const std::map<std::string, std::vector<std::string>>& advertised() {
  static const std::map<std::string, std::vector<std::string>> table = [] {
    std::map<std::string, std::vector<std::string>> t;
    t["GL_ARB_depth_texture"] = {};
    t["GL_ARB_multisample"] = {"glSampleCoverageARB"};
    t["GL_ARB_multitexture"] = family("glMultiTexCoord", {1, 2, 3, 4}, {"d", "f", "i", "s"}, "ARB");
    for (const char* f : {"glActiveTextureARB", "glClientActiveTextureARB"})
      t["GL_ARB_multitexture"].push_back(f);
    t["GL_ARB_occlusion_query"] = with_suffix(
        "ARB", {"glGenQueries", "glDeleteQueries", "glIsQuery", "glBeginQuery", "glEndQuery",
                "glGetQueryiv", "glGetQueryObjectiv", "glGetQueryObjectuiv"});
    t["GL_ARB_point_parameters"] = with_suffix("ARB", {"glPointParameterf", "glPointParameterfv"});
    t["GL_ARB_shadow"] = {};
    t["GL_ARB_texture_border_clamp"] = {};
    t["GL_ARB_texture_compression"] = with_suffix(
        "ARB", {"glCompressedTexImage1D", "glCompressedTexImage2D", "glCompressedTexImage3D",
                "glCompressedTexSubImage1D", "glCompressedTexSubImage2D",
                "glCompressedTexSubImage3D", "glGetCompressedTexImage"});
    t["GL_ARB_texture_cube_map"] = {};
    t["GL_ARB_texture_env_add"] = {};
    t["GL_ARB_texture_env_combine"] = {};
    t["GL_ARB_texture_env_crossbar"] = {};
    t["GL_ARB_texture_env_dot3"] = {};
    t["GL_ARB_texture_mirrored_repeat"] = {};
    t["GL_ARB_transpose_matrix"] =
        with_suffix("ARB", {"glLoadTransposeMatrixf", "glLoadTransposeMatrixd",
                            "glMultTransposeMatrixf", "glMultTransposeMatrixd"});
    t["GL_ARB_vertex_buffer_object"] =
        with_suffix("ARB", {"glBindBuffer", "glDeleteBuffers", "glGenBuffers", "glIsBuffer",
                            "glBufferData", "glBufferSubData", "glGetBufferSubData", "glMapBuffer",
                            "glUnmapBuffer", "glGetBufferParameteriv", "glGetBufferPointerv"});
    t["GL_ARB_window_pos"] = family("glWindowPos", {2, 3}, {"d", "f", "i", "s"}, "ARB");
    t["GL_EXT_abgr"] = {};
    t["GL_EXT_bgra"] = {};
    t["GL_EXT_blend_color"] = {"glBlendColorEXT"};
    t["GL_EXT_blend_func_separate"] = {"glBlendFuncSeparateEXT"};
    t["GL_EXT_blend_minmax"] = {"glBlendEquationEXT"};
    t["GL_EXT_blend_subtract"] = {"glBlendEquationEXT"};
    t["GL_EXT_copy_texture"] =
        with_suffix("EXT", {"glCopyTexImage1D", "glCopyTexImage2D", "glCopyTexSubImage1D",
                            "glCopyTexSubImage2D", "glCopyTexSubImage3D"});
    t["GL_EXT_draw_range_elements"] = {"glDrawRangeElementsEXT"};
    t["GL_EXT_fog_coord"] = with_suffix(
        "EXT", {"glFogCoordf", "glFogCoordfv", "glFogCoordd", "glFogCoorddv", "glFogCoordPointer"});
    t["GL_EXT_multi_draw_arrays"] = {"glMultiDrawArraysEXT", "glMultiDrawElementsEXT"};
    t["GL_EXT_packed_pixels"] = {};
    t["GL_EXT_point_parameters"] = with_suffix("EXT", {"glPointParameterf", "glPointParameterfv"});
    t["GL_EXT_rescale_normal"] = {};
    t["GL_EXT_secondary_color"] =
        family("glSecondaryColor", {3}, {"b", "d", "f", "i", "s", "ub", "ui", "us"}, "EXT");
    t["GL_EXT_secondary_color"].push_back("glSecondaryColorPointerEXT");
    t["GL_EXT_separate_specular_color"] = {};
    t["GL_EXT_shadow_funcs"] = {};
    t["GL_EXT_stencil_wrap"] = {};
    t["GL_EXT_subtexture"] = {"glTexSubImage1DEXT", "glTexSubImage2DEXT"};
    t["GL_EXT_texture"] = {};
    t["GL_EXT_texture3D"] = {"glTexImage3DEXT", "glTexSubImage3DEXT"};
    t["GL_EXT_texture_cube_map"] = {};
    t["GL_EXT_texture_edge_clamp"] = {};
    t["GL_EXT_texture_env_add"] = {};
    t["GL_EXT_texture_env_combine"] = {};
    t["GL_EXT_texture_lod_bias"] = {};
    t["GL_EXT_texture_object"] =
        with_suffix("EXT", {"glAreTexturesResident", "glBindTexture", "glDeleteTextures",
                            "glGenTextures", "glIsTexture", "glPrioritizeTextures"});
    t["GL_EXT_vertex_array"] =
        with_suffix("EXT", {"glArrayElement", "glColorPointer", "glDrawArrays", "glEdgeFlagPointer",
                            "glGetPointerv", "glIndexPointer", "glNormalPointer",
                            "glTexCoordPointer", "glVertexPointer"});
    t["GL_IBM_texture_mirrored_repeat"] = {};
    t["GL_INGR_blend_func_separate"] = {"glBlendFuncSeparateINGR"};
    t["GL_NV_blend_square"] = {};
    t["GL_NV_texgen_reflection"] = {};
    t["GL_SGIS_generate_mipmap"] = {};
    t["GL_SGIS_texture_border_clamp"] = {};
    t["GL_SGIS_texture_edge_clamp"] = {};
    t["GL_SGIS_texture_lod"] = {};
    return t;
  }();
  return table;
}

std::string get_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "(null)";
}

TEST_F(ApiVersion, VersionIsOnePointFiveWithTheProjectVersion) {
  EXPECT_EQ(get_string(GL_VERSION), "1.5 utahgl " UTAHGL_PROJECT_VERSION);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// UTAHGL_GL_VERSION_OVERRIDE may claim less than 1.5, never more.
TEST_F(ApiVersion, OverrideClaimsOnlyALowerVersion) {
  const std::string full = "1.5 utahgl " UTAHGL_PROJECT_VERSION;
  for (const char* lower : {"1.0", "1.1", "1.2", "1.3", "1.4", "1.5"}) {
    ASSERT_EQ(setenv("UTAHGL_GL_VERSION_OVERRIDE", lower, 1), 0);
    EXPECT_EQ(get_string(GL_VERSION), std::string(lower) + " utahgl " UTAHGL_PROJECT_VERSION);
  }
  for (const char* ignored : {"1.6", "2.0", "2.1", "4.5", "1", "1.", "1.55", "", "x"}) {
    ASSERT_EQ(setenv("UTAHGL_GL_VERSION_OVERRIDE", ignored, 1), 0);
    EXPECT_EQ(get_string(GL_VERSION), full) << "override '" << ignored << "'";
  }
  unsetenv("UTAHGL_GL_VERSION_OVERRIDE");
  EXPECT_EQ(get_string(GL_VERSION), full);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiVersion, ExtensionsAreExactlyTheImplementedOnes) {
  std::istringstream in(get_string(GL_EXTENSIONS));
  std::vector<std::string> listed;
  for (std::string name; in >> name;) listed.push_back(name);
  std::vector<std::string> expected;
  for (const auto& [name, commands] : advertised()) expected.push_back(name);
  std::vector<std::string> sorted = listed;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a name twice";
  EXPECT_EQ(sorted, expected);
}

TEST_F(ApiVersion, EveryAdvertisedCommandResolvesThroughOSMesaAndGlx) {
  int commands = 0;
  for (const auto& [extension, names] : advertised()) {
    for (const std::string& name : names) {
      ++commands;
      const auto osmesa = OSMesaGetProcAddress(name.c_str());
      const auto glx = glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name.c_str()));
      EXPECT_NE(osmesa, nullptr) << extension << ": " << name;
      EXPECT_EQ(reinterpret_cast<void*>(glx), reinterpret_cast<void*>(osmesa))
          << extension << ": " << name;
    }
  }
  EXPECT_EQ(commands, 139);
  EXPECT_EQ(OSMesaGetProcAddress("glNoSuchCommandEXT"), nullptr);
  EXPECT_EQ(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glNoSuchCommandEXT")), nullptr);
}

}  // namespace
}  // namespace utahgl_test
