// §2.11: vertex coordinates from object to eye and clip coordinates, normals
// to eye coordinates (§2.11.3), texture coordinates by the texture matrix.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "state/context.h"

namespace utahgl::geometry {

// out[i] = m * in[i]: positions to eye or clip coordinates, texture coordinates.
void transform_points(const glm::mat4& m, std::span<const glm::vec4> in,
                      std::vector<glm::vec4>& out);

// §2.11.3: eye-space normals, rescaled or normalized as TransformState says.
void transform_normals(const DerivedState& derived, const TransformState& transform,
                       std::span<const glm::vec3> in, std::vector<glm::vec3>& out);

}  // namespace utahgl::geometry
