// §3.5.1: polygon facing and culling.
#pragma once

#include <GL/gl.h>

#include <glm/vec4.hpp>

namespace utahgl::geometry {

// det[x y w] of three clip-space vertices. Its sign is that of the window-space
// signed area of the visible part of the triangle, even when some w < 0, so
// facing needs no perspective divide.
double orientation(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c);

// `orientation` is non-zero; positive is counter-clockwise in window space.
inline bool is_front_facing(double orientation, GLenum front_face) {
  return (orientation > 0.0) == (front_face == GL_CCW);
}

// glCullFace: which faces are discarded while CULL_FACE is enabled.
inline bool is_culled(GLenum cull_face_mode, bool front_facing) {
  return cull_face_mode == GL_FRONT_AND_BACK || (cull_face_mode == GL_FRONT) == front_facing;
}

}  // namespace utahgl::geometry
