// Vertices as given by the application, structure of arrays: glEnd, vertex
// arrays and display-list replay all hand one of these to geometry/.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace utahgl {

struct VertexBatch {
  std::vector<glm::vec4> position;  // object coordinates
  std::vector<glm::vec3> normal;
  std::vector<glm::vec4> color;
  std::vector<glm::vec4> texture_coords;
  std::vector<uint8_t> edge_flag;

  size_t size() const { return position.size(); }
  void clear() {
    position.clear();
    normal.clear();
    color.clear();
    texture_coords.clear();
    edge_flag.clear();
  }
};

}  // namespace utahgl
