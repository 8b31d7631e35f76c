// §6.1.14 and tables 6.5-6.31 (the "Attribute" column): the state of each
// attribute group, once. Used by glPushAttrib/glPopAttrib,
// glPushClientAttrib/glPopClientAttrib and glXCopyContext (GLX 1.4 §3.3.7).
//   UTAHGL_ATTRIB(bit, field)         server group: a field of Context
//   UTAHGL_CLIENT_ATTRIB(bit, field)  client group (its bits overlap the server ones)
// A field is a path into Context that ServerAttribs / ClientAttribs
// (state/attrib_groups.h) mirror; a whole struct is named where it holds one
// group's state only, so state added to it later joins its group. Matrices, display
// lists, buffer and query objects, the error, Begin/End, LIST_INDEX and LIST_MODE
// belong to no group.
// clang-format off

// Table 6.5: current values and the current raster position.
UTAHGL_ATTRIB(GL_CURRENT_BIT, current)
UTAHGL_ATTRIB(GL_CURRENT_BIT, raster_position)

// Table 6.4: transformation state; the matrices belong to no group.
UTAHGL_ATTRIB(GL_TRANSFORM_BIT, transform.matrix_mode)
UTAHGL_ATTRIB(GL_TRANSFORM_BIT, transform.normalize)
UTAHGL_ATTRIB(GL_TRANSFORM_BIT, transform.rescale_normal)
UTAHGL_ATTRIB(GL_TRANSFORM_BIT, transform.clip_plane)
UTAHGL_ATTRIB(GL_TRANSFORM_BIT, transform.clip_plane_enabled)
UTAHGL_ATTRIB(GL_VIEWPORT_BIT, transform.viewport)
UTAHGL_ATTRIB(GL_VIEWPORT_BIT, transform.depth_range)

// Tables 6.9-6.11: lighting; COLOR_SUM is fog state (table 6.9).
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.lighting)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.light)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.material)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.light_model_ambient)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.light_model_local_viewer)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.light_model_two_side)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.light_model_color_control)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.color_material)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.color_material_face)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.color_material_parameter)
UTAHGL_ATTRIB(GL_LIGHTING_BIT, lighting.shade_model)
UTAHGL_ATTRIB(GL_FOG_BIT, lighting.color_sum)

// Table 6.12: points and lines, whole structs (POINT_SMOOTH, LINE_SMOOTH and LINE_STIPPLE
// are also enables).
UTAHGL_ATTRIB(GL_POINT_BIT, point)
UTAHGL_ATTRIB(GL_LINE_BIT, line)

// Tables 6.12-6.17: whole structs of one group each (STENCIL_TEST is also an enable).
UTAHGL_ATTRIB(GL_POLYGON_BIT, polygon)
UTAHGL_ATTRIB(GL_POLYGON_STIPPLE_BIT, polygon_stipple)
UTAHGL_ATTRIB(GL_DEPTH_BUFFER_BIT, depth)
UTAHGL_ATTRIB(GL_COLOR_BUFFER_BIT, color_buffer)
UTAHGL_ATTRIB(GL_STENCIL_BUFFER_BIT, stencil)
UTAHGL_ATTRIB(GL_SCISSOR_BIT, scissor)
UTAHGL_ATTRIB(GL_FOG_BIT, fog)
UTAHGL_ATTRIB(GL_ACCUM_BUFFER_BIT, accum)

// Table 6.28: READ_BUFFER (DRAW_BUFFER is in color_buffer).
UTAHGL_ATTRIB(GL_PIXEL_MODE_BIT, read_buffer)

// Table 6.24: evaluators, maps and their control points included.
UTAHGL_ATTRIB(GL_EVAL_BIT, evaluators)

// Tables 6.20-6.21: pixel transfer modes and zoom (the maps belong to no group, as in Mesa).
UTAHGL_ATTRIB(GL_PIXEL_MODE_BIT, pixel.transfer)

// Table 6.25: hints.
UTAHGL_ATTRIB(GL_HINT_BIT, hints)

// Table 6.31: LIST_BASE only.
UTAHGL_ATTRIB(GL_LIST_BIT, lists.list_base)

// Tables 6.19-6.22: every unit's enables, bindings, environment and coordinate
// generation, the parameters of the bound objects, and ACTIVE_TEXTURE
// (state/texture_attribs.h); the texture matrices belong to no group.
UTAHGL_ATTRIB(GL_TEXTURE_BIT, texture)

// §6.1.14: ENABLE_BIT holds every flag of Enable/Disable, the rows of
// capabilities.inc; the texture unit enables of every unit, not just the active one.
#define UTAHGL_CAP(cap, field) UTAHGL_ATTRIB(GL_ENABLE_BIT, field)
#define UTAHGL_UNIT_CAP(cap, field)
#include "state/capabilities.inc"
#undef UTAHGL_UNIT_CAP
#undef UTAHGL_CAP
UTAHGL_ATTRIB(GL_ENABLE_BIT, texture.units)

// §3.2.1: the multisample enables (also ENABLE_BIT's) and the coverage value and invert.
UTAHGL_ATTRIB(GL_MULTISAMPLE_BIT, multisample)

// Tables 6.6-6.8 and 6.18: client state.
UTAHGL_CLIENT_ATTRIB(GL_CLIENT_PIXEL_STORE_BIT, pack)
UTAHGL_CLIENT_ATTRIB(GL_CLIENT_PIXEL_STORE_BIT, unpack)
UTAHGL_CLIENT_ATTRIB(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array.arrays)
UTAHGL_CLIENT_ATTRIB(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array.array_buffer)
UTAHGL_CLIENT_ATTRIB(GL_CLIENT_VERTEX_ARRAY_BIT, vertex_array.element_array_buffer)
UTAHGL_CLIENT_ATTRIB(GL_CLIENT_VERTEX_ARRAY_BIT, texture.client_active_texture)
// clang-format on
