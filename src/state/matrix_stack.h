// A matrix stack of table 6.5 (§2.11.2): the top is the current matrix.
#pragma once

#include <glm/mat4x4.hpp>
#include <vector>

namespace utahgl {

class MatrixStack {
 public:
  explicit MatrixStack(int max_depth) : max_depth_(max_depth) {
    stack_.reserve(max_depth);
    stack_.emplace_back(1.0f);
  }
  glm::mat4& top() { return stack_.back(); }
  const glm::mat4& top() const { return stack_.back(); }
  int depth() const { return static_cast<int>(stack_.size()); }
  int max_depth() const { return max_depth_; }
  // Both return false (and change nothing) on overflow / underflow.
  bool push() {
    if (depth() >= max_depth_) return false;
    stack_.push_back(stack_.back());
    return true;
  }
  bool pop() {
    if (depth() <= 1) return false;
    stack_.pop_back();
    return true;
  }

 private:
  std::vector<glm::mat4> stack_;
  int max_depth_;
};

}  // namespace utahgl
