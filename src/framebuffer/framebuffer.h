// Storage for the colour and depth buffers (§4). The colour buffer is the
// caller's memory (OSMesa renders in place); the depth buffer is ours.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace utahgl {

// Byte order of one pixel in memory, as the OSMesa formats define them.
enum class ColorFormat : uint8_t { kRGBA8, kBGRA8, kARGB8, kRGB8, kBGR8 };

struct ColorBuffer {
  uint8_t* origin = nullptr;  // address of pixel (0, 0), the lower-left one
  ptrdiff_t row_stride = 0;   // bytes from row y to row y + 1 (negative when rows go top-down)
  ColorFormat format = ColorFormat::kRGBA8;
};

struct DepthBuffer {
  int bits = 0;                // 0 (none), 16 or 24
  std::vector<uint32_t> data;  // width * height values, row 0 at the bottom
  uint32_t max_value() const { return (1u << bits) - 1u; }
};

struct Framebuffer {
  int width = 0;
  int height = 0;
  ColorBuffer color;
  DepthBuffer depth;

  bool has_depth() const { return depth.bits > 0; }
};

}  // namespace utahgl
