// Storage for the colour, depth and stencil buffers (§4). The colour buffer is
// the caller's memory (OSMesa renders in place); depth and stencil are ours.
// A double-buffered GLX window has a back buffer of its own besides.
#pragma once

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace utahgl {

// Byte order of one pixel in memory, as the OSMesa formats define them;
// kBGRX8 is kBGRA8 whose fourth byte holds no alpha (GLX visuals without
// alpha bits: A reads as 1, §4.3.2).
enum class ColorFormat : uint8_t { kRGBA8, kBGRA8, kARGB8, kRGB8, kBGR8, kBGRX8 };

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

// §4.1.5: stencil indices of s bits, one byte per pixel; Mesa rounds every
// request to 8 bits, and so does utahgl.
struct StencilBuffer {
  int bits = 0;               // 0 (none) or 8
  std::vector<uint8_t> data;  // width * height indices, row 0 at the bottom
  uint32_t max_value() const { return (1u << bits) - 1u; }
};

inline int stencil_storage_bits(int requested) { return requested > 0 ? 8 : 0; }

// §4.2.4: the accumulation buffer, signed 16 bits per channel as in Mesa
// (which gives 16 to any request > 0): values in [-1, 1] kept as v * 32767.
struct AccumBuffer {
  int bits = 0;               // per channel: 0 (none) or 16
  std::vector<int16_t> data;  // R, G, B, A of width * height pixels, row 0 at the bottom
};

inline int accum_storage_bits(int requested) { return requested > 0 ? 16 : 0; }

struct MultisampleBuffer;  // framebuffer/multisample.h

struct Framebuffer {
  int width = 0;
  int height = 0;
  ColorBuffer color;  // FRONT_LEFT
  // §4.2.1: BACK_LEFT when it is a buffer of its own, laid out as `color`
  // (same row stride and format); while its origin is null, BACK_LEFT names
  // `color` (a single-buffered drawable, or a pixmap of a double-buffered
  // configuration).
  ColorBuffer back;
  DepthBuffer depth;
  StencilBuffer stencil;
  AccumBuffer accum;
  // §3.2.1: SAMPLES, the samples per pixel of the multisample buffer; 0 for a
  // single-sample framebuffer (SAMPLE_BUFFERS 0).
  int samples = 0;
  // §3.2.1: with samples > 0, the sample planes that rendering writes; the
  // colour, depth and stencil buffers above then hold their resolution
  // (framebuffer/multisample.h), made when something reads them.
  std::shared_ptr<MultisampleBuffer> multisample;
  int sample_index = -1;  // a plane of a multisample buffer: its sample, else -1

  bool has_depth() const { return depth.bits > 0; }
  bool has_stencil() const { return stencil.bits > 0; }
  bool has_accum() const { return accum.bits > 0; }
};

}  // namespace utahgl
