// §2.14.3: which material parameters follow the current colour.
#pragma once

#include <glm/vec4.hpp>

#include "state/context.h"

namespace utahgl {

inline bool color_material_tracks_face(GLenum face_mode, Face face) {
  return face_mode == GL_FRONT_AND_BACK || (face_mode == GL_FRONT) == (face == kFront);
}

// Writes `color` into the parameter(s) COLOR_MATERIAL tracks, on one material.
inline void track_color(GLenum parameter, Material& m, const glm::vec4& color) {
  switch (parameter) {
    case GL_AMBIENT: m.ambient = color; break;
    case GL_DIFFUSE: m.diffuse = color; break;
    case GL_SPECULAR: m.specular = color; break;
    case GL_EMISSION: m.emission = color; break;
    case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = color; break;
    default: break;
  }
}

inline void apply_color_material(LightingState& l, const glm::vec4& color) {
  for (Face f : {kFront, kBack})
    if (color_material_tracks_face(l.color_material_face, f))
      track_color(l.color_material_parameter, l.material[f], color);
}

}  // namespace utahgl
