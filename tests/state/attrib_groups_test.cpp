// §6.1.14 and tables 6.5-6.31: each attribute group copies its own state and
// nothing else; matrices, lists and client state are never server state.
#include "state/attrib_groups.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace utahgl {
namespace {

// One piece of state: how to change it away from its initial value, whether a
// context holds the changed value, and the groups it belongs to (0: none).
struct Probe {
  const char* name;
  GLbitfield groups;
  std::function<void(Context&)> change;
  std::function<bool(const Context&)> changed;
};

#define UTAHGL_PROBE(groups, field, value)                                                      \
  Probe {                                                                                       \
#field, groups,                                                                             \
        [](Context & c) { c.field = value; }, [](const Context& c) { return c.field == value; } \
  }

const std::vector<Probe>& ServerProbes() {
  static const std::vector<Probe> p = {
      UTAHGL_PROBE(GL_CURRENT_BIT, current.color, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f)),
      UTAHGL_PROBE(GL_CURRENT_BIT, current.secondary_color, glm::vec4(0.5f)),
      UTAHGL_PROBE(GL_CURRENT_BIT, current.normal, glm::vec3(1.0f, 0.0f, 0.0f)),
      UTAHGL_PROBE(GL_CURRENT_BIT, current.edge_flag, false),
      UTAHGL_PROBE(GL_CURRENT_BIT, current.index, 3.0f),
      UTAHGL_PROBE(GL_CURRENT_BIT, raster_position.position, glm::vec4(5.0f, 6.0f, 0.5f, 1.0f)),
      UTAHGL_PROBE(GL_CURRENT_BIT, raster_position.valid, false),
      UTAHGL_PROBE(GL_CURRENT_BIT, raster_position.color, glm::vec4(0.0f)),
      UTAHGL_PROBE(GL_TRANSFORM_BIT, transform.matrix_mode, GLenum(GL_TEXTURE)),
      UTAHGL_PROBE(GL_TRANSFORM_BIT | GL_ENABLE_BIT, transform.normalize, true),
      UTAHGL_PROBE(GL_TRANSFORM_BIT | GL_ENABLE_BIT, transform.rescale_normal, true),
      UTAHGL_PROBE(GL_VIEWPORT_BIT, transform.viewport, (std::array<GLint, 4>{1, 2, 3, 4})),
      UTAHGL_PROBE(GL_VIEWPORT_BIT, transform.depth_range, (std::array<double, 2>{0.25, 0.5})),
      UTAHGL_PROBE(GL_LIGHTING_BIT | GL_ENABLE_BIT, lighting.lighting, true),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.light[3].diffuse, glm::vec4(0.5f)),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.light[7].position, glm::vec4(1.0f, 2.0f, 3.0f, 1.0f)),
      UTAHGL_PROBE(GL_LIGHTING_BIT | GL_ENABLE_BIT, lighting.light[5].enabled, true),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.material[kBack].shininess, 42.0f),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.light_model_ambient, glm::vec4(0.0f)),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.light_model_local_viewer, true),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.light_model_two_side, true),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.light_model_color_control,
                   GLenum(GL_SEPARATE_SPECULAR_COLOR)),
      UTAHGL_PROBE(GL_LIGHTING_BIT | GL_ENABLE_BIT, lighting.color_material, true),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.color_material_face, GLenum(GL_BACK)),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.color_material_parameter, GLenum(GL_EMISSION)),
      UTAHGL_PROBE(GL_LIGHTING_BIT, lighting.shade_model, GLenum(GL_FLAT)),
      UTAHGL_PROBE(GL_FOG_BIT | GL_ENABLE_BIT, lighting.color_sum, true),
      UTAHGL_PROBE(GL_POLYGON_BIT | GL_ENABLE_BIT, polygon.cull_face, true),
      UTAHGL_PROBE(GL_POLYGON_BIT, polygon.cull_face_mode, GLenum(GL_FRONT)),
      UTAHGL_PROBE(GL_POLYGON_BIT, polygon.front_face, GLenum(GL_CW)),
      UTAHGL_PROBE(GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT, depth.depth_test, true),
      UTAHGL_PROBE(GL_DEPTH_BUFFER_BIT, depth.depth_func, GLenum(GL_GREATER)),
      UTAHGL_PROBE(GL_DEPTH_BUFFER_BIT, depth.depth_writemask, false),
      UTAHGL_PROBE(GL_DEPTH_BUFFER_BIT, depth.depth_clear_value, 0.5),
      UTAHGL_PROBE(GL_COLOR_BUFFER_BIT, color_buffer.color_clear_value, glm::vec4(1.0f)),
      UTAHGL_PROBE(GL_COLOR_BUFFER_BIT, color_buffer.color_writemask,
                   (std::array<bool, 4>{true, false, true, false})),
      UTAHGL_PROBE(GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT, color_buffer.dither, false),
      UTAHGL_PROBE(GL_EVAL_BIT, evaluators.map2[kEvalVertex3].points,
                   (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12})),
      UTAHGL_PROBE(GL_EVAL_BIT, evaluators.map2[kEvalVertex3].order, (std::array<int, 2>{2, 2})),
      UTAHGL_PROBE(GL_EVAL_BIT | GL_ENABLE_BIT, evaluators.map1[kEvalNormal].enabled, true),
      UTAHGL_PROBE(GL_EVAL_BIT | GL_ENABLE_BIT, evaluators.map2[kEvalVertex4].enabled, true),
      UTAHGL_PROBE(GL_EVAL_BIT | GL_ENABLE_BIT, evaluators.auto_normal, true),
      UTAHGL_PROBE(GL_EVAL_BIT, evaluators.map1_grid_segments, 9),
      UTAHGL_PROBE(GL_EVAL_BIT, evaluators.map2_grid_domain, (std::array<float, 4>{1, 2, 3, 4})),
      UTAHGL_PROBE(GL_MULTISAMPLE_BIT | GL_ENABLE_BIT, multisample.multisample, false),
      UTAHGL_PROBE(GL_MULTISAMPLE_BIT | GL_ENABLE_BIT, multisample.sample_alpha_to_one, true),
      UTAHGL_PROBE(GL_MULTISAMPLE_BIT, multisample.sample_coverage_value, 0.5f),
      UTAHGL_PROBE(GL_MULTISAMPLE_BIT, multisample.sample_coverage_invert, true),
      UTAHGL_PROBE(GL_HINT_BIT, hints.fog_hint, GLenum(GL_NICEST)),
      UTAHGL_PROBE(GL_HINT_BIT, hints.perspective_correction_hint, GLenum(GL_FASTEST)),
      UTAHGL_PROBE(GL_LIST_BIT, lists.list_base, 7u),
      // Tables 6.19-6.22: every unit's texture state (the enables also ENABLE_BIT's).
      UTAHGL_PROBE(GL_TEXTURE_BIT | GL_ENABLE_BIT, texture.units[2].enabled[kTexture3D], true),
      UTAHGL_PROBE(GL_TEXTURE_BIT | GL_ENABLE_BIT, texture.units[3].gen[1].enabled, true),
      UTAHGL_PROBE(GL_TEXTURE_BIT, texture.units[1].env.mode, GLenum(GL_DECAL)),
      UTAHGL_PROBE(GL_TEXTURE_BIT, texture.units[3].env.lod_bias, 2.0f),
      UTAHGL_PROBE(GL_TEXTURE_BIT, texture.units[2].gen[3].mode, GLenum(GL_OBJECT_LINEAR)),
      UTAHGL_PROBE(GL_TEXTURE_BIT, texture.units[0].gen[0].eye_plane, glm::vec4(2.0f)),
      UTAHGL_PROBE(GL_TEXTURE_BIT, texture.active_texture, 2u),
      UTAHGL_PROBE(GL_TEXTURE_BIT, texture.defaults[kTexture2D]->wrap_s, GLenum(GL_CLAMP)),
      UTAHGL_PROBE(GL_TEXTURE_BIT, texture.defaults[kTextureCubeMap]->border_color,
                   glm::vec4(1.0f)),
      // In no group: matrices, LIST_INDEX/LIST_MODE, the error, Begin/End, client state.
      UTAHGL_PROBE(0, transform.modelview.top(), glm::mat4(2.0f)),
      UTAHGL_PROBE(0, transform.projection.top(), glm::mat4(3.0f)),
      UTAHGL_PROBE(0, texture.units[0].matrix.top(), glm::mat4(4.0f)),
      UTAHGL_PROBE(0, lists.list_index, 5u),
      UTAHGL_PROBE(0, lists.list_mode, GLenum(GL_COMPILE)),
      UTAHGL_PROBE(0, error, GLenum(GL_INVALID_VALUE)),
      UTAHGL_PROBE(0, begin_end.mode, GLenum(GL_TRIANGLES)),
      UTAHGL_PROBE(0, pack.alignment, 1),
      UTAHGL_PROBE(0, vertex_array[kColorArray].enabled, true),
      UTAHGL_PROBE(0, vertex_array.array_buffer, 3u),
  };
  return p;
}

const std::vector<Probe>& ClientProbes() {
  static const std::vector<Probe> p = {
      UTAHGL_PROBE(GL_CLIENT_PIXEL_STORE_BIT, pack.alignment, 1),
      UTAHGL_PROBE(GL_CLIENT_PIXEL_STORE_BIT, pack.swap_bytes, true),
      UTAHGL_PROBE(GL_CLIENT_PIXEL_STORE_BIT, unpack.row_length, 17),
      UTAHGL_PROBE(GL_CLIENT_PIXEL_STORE_BIT, unpack.skip_images, 2),
      UTAHGL_PROBE(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array[kColorArray].enabled, true),
      UTAHGL_PROBE(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array[kVertexArray].stride, 24),
      UTAHGL_PROBE(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array[kNormalArray].buffer, 4u),
      UTAHGL_PROBE(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array.array_buffer, 3u),
      UTAHGL_PROBE(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array.element_array_buffer, 2u),
      // Server state is no client group's.
      UTAHGL_PROBE(0, current.color, glm::vec4(0.0f)),
      UTAHGL_PROBE(0, lighting.lighting, true),
      UTAHGL_PROBE(0, transform.modelview.top(), glm::mat4(2.0f)),
  };
  return p;
}
#undef UTAHGL_PROBE

std::unique_ptr<Context> Changed(const std::vector<Probe>& probes) {
  auto c = std::make_unique<Context>();
  for (const Probe& p : probes) p.change(*c);
  return c;
}

// A context that took the groups of `mask` from a changed one: a probe is
// changed exactly when one of its groups is in the mask.
void ExpectOnlyGroups(const std::vector<Probe>& probes, const Context& c, GLbitfield mask,
                      const std::string& what) {
  for (const Probe& p : probes)
    EXPECT_EQ(p.changed(c), (p.groups & mask) != 0) << what << ": " << p.name;
}

// A changed context that got back the groups of `mask`: a probe keeps its
// change exactly when none of its groups is in the mask.
void ExpectRestored(const std::vector<Probe>& probes, const Context& c, GLbitfield mask,
                    const std::string& what) {
  for (const Probe& p : probes)
    EXPECT_EQ(p.changed(c), (p.groups & mask) == 0) << what << ": " << p.name;
}

struct Group {
  GLbitfield bit;
  const char* name;
};

#define UTAHGL_GROUP(bit) \
  Group { bit, #bit }
const Group kServerGroups[] = {
    UTAHGL_GROUP(GL_CURRENT_BIT),
    UTAHGL_GROUP(GL_POINT_BIT),
    UTAHGL_GROUP(GL_LINE_BIT),
    UTAHGL_GROUP(GL_POLYGON_BIT),
    UTAHGL_GROUP(GL_POLYGON_STIPPLE_BIT),
    UTAHGL_GROUP(GL_PIXEL_MODE_BIT),
    UTAHGL_GROUP(GL_LIGHTING_BIT),
    UTAHGL_GROUP(GL_FOG_BIT),
    UTAHGL_GROUP(GL_DEPTH_BUFFER_BIT),
    UTAHGL_GROUP(GL_ACCUM_BUFFER_BIT),
    UTAHGL_GROUP(GL_STENCIL_BUFFER_BIT),
    UTAHGL_GROUP(GL_VIEWPORT_BIT),
    UTAHGL_GROUP(GL_TRANSFORM_BIT),
    UTAHGL_GROUP(GL_ENABLE_BIT),
    UTAHGL_GROUP(GL_COLOR_BUFFER_BIT),
    UTAHGL_GROUP(GL_HINT_BIT),
    UTAHGL_GROUP(GL_EVAL_BIT),
    UTAHGL_GROUP(GL_LIST_BIT),
    UTAHGL_GROUP(GL_TEXTURE_BIT),
    UTAHGL_GROUP(GL_SCISSOR_BIT),
    UTAHGL_GROUP(GL_MULTISAMPLE_BIT),
    UTAHGL_GROUP(GL_ALL_ATTRIB_BITS),
    UTAHGL_GROUP(GL_LIGHTING_BIT | GL_DEPTH_BUFFER_BIT),
};
const Group kClientGroups[] = {
    UTAHGL_GROUP(GL_CLIENT_PIXEL_STORE_BIT),
    UTAHGL_GROUP(GL_CLIENT_VERTEX_ARRAY_BIT),
    UTAHGL_GROUP(GL_CLIENT_ALL_ATTRIB_BITS),
};
#undef UTAHGL_GROUP

TEST(AttribGroups, ProbesStartUnchanged) {
  Context fresh;
  ExpectOnlyGroups(ServerProbes(), fresh, 0, "fresh");
  ExpectOnlyGroups(ClientProbes(), fresh, 0, "fresh");
}

// GLX 1.4 §3.3.7: glXCopyContext copies the groups of its mask only.
TEST(AttribGroups, CopyTakesTheGroupsOfTheMaskOnly) {
  const std::unique_ptr<Context> src = Changed(ServerProbes());
  for (const Group& g : kServerGroups) {
    Context dst;
    dst.dirty = 0;
    copy_attrib_groups(*src, dst, g.bit);
    ExpectOnlyGroups(ServerProbes(), dst, g.bit, g.name);
    EXPECT_EQ(dst.dirty, kDirtyAll) << g.name;
  }
}

// Saving then restoring gives back the saved groups over later changes, and
// leaves the later changes to every other piece of state.
TEST(AttribGroups, RestoreUndoesTheSavedGroupsOnly) {
  for (const Group& g : kServerGroups) {
    Context c;
    ServerAttribs saved = save_attrib_groups(c, g.bit);
    for (const Probe& p : ServerProbes()) p.change(c);
    c.dirty = 0;
    restore_attrib_groups(std::move(saved), c);
    ExpectRestored(ServerProbes(), c, g.bit, g.name);
    EXPECT_EQ(c.dirty, kDirtyAll) << g.name;
  }
}

TEST(AttribGroups, ClientRestoreUndoesTheSavedGroupsOnly) {
  for (const Group& g : kClientGroups) {
    Context c;
    ClientAttribs saved = save_client_attrib_groups(c, g.bit);
    for (const Probe& p : ClientProbes()) p.change(c);
    restore_client_attrib_groups(std::move(saved), c);
    ExpectRestored(ClientProbes(), c, g.bit, g.name);
  }
}

// The client bits overlap the server ones (CLIENT_PIXEL_STORE_BIT is
// CURRENT_BIT): the server copy never reads them as client groups.
TEST(AttribGroups, CopyNeverTakesClientState) {
  const std::unique_ptr<Context> src = Changed(ClientProbes());
  Context dst;
  copy_attrib_groups(*src, dst, GL_ALL_ATTRIB_BITS);
  for (const Probe& p : ClientProbes()) {
    if (p.groups != 0) {
      EXPECT_FALSE(p.changed(dst)) << p.name;
    }
  }
}

// EVAL_BIT carries the control points with it, a copy of their own.
TEST(AttribGroups, EvalCopyOwnsItsControlPoints) {
  Context src;
  src.evaluators.map1[kEvalVertex3].points = {1, 2, 3, 4, 5, 6};
  src.evaluators.map1[kEvalVertex3].order = {2, 1};
  Context dst;
  copy_attrib_groups(src, dst, GL_EVAL_BIT);
  src.evaluators.map1[kEvalVertex3].points.assign(6, 0.0f);
  EXPECT_EQ(dst.evaluators.map1[kEvalVertex3].points, (std::vector<float>{1, 2, 3, 4, 5, 6}));
}

TEST(AttribGroups, CopyOntoItselfKeepsTheState) {
  const std::unique_ptr<Context> c = Changed(ServerProbes());
  copy_attrib_groups(*c, *c, GL_ALL_ATTRIB_BITS);
  for (const Probe& p : ServerProbes()) EXPECT_TRUE(p.changed(*c)) << p.name;
}

}  // namespace
}  // namespace utahgl
