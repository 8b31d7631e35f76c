// Client-memory image layout under the pixel storage modes (§3.6.4, used for
// packing by §4.3.2): where each group of an image lives, and element access.
#pragma once

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "state/context.h"

namespace utahgl {

// Components per group (table 3.6).
constexpr int format_components(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA:
    case GL_ABGR_EXT: return 4;
    case GL_RGB:
    case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
  }
}

// Table 3.8: the packed types of 1.2, one element per group. A row gives the
// bits of the first to the fourth component; the non-REV types put the first
// component in the highest bits, the REV types in the lowest.
//   UTAHGL_PACKED(type, bytes, components, bits of components 1-4, rev)
#define UTAHGL_PACKED_TYPES(X)                              \
  X(GL_UNSIGNED_BYTE_3_3_2, 1, 3, 3, 3, 2, 0, false)        \
  X(GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, 3, 3, 2, 0, true)     \
  X(GL_UNSIGNED_SHORT_5_6_5, 2, 3, 5, 6, 5, 0, false)       \
  X(GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, 5, 6, 5, 0, true)    \
  X(GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, 4, 4, 4, 4, false)     \
  X(GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, 4, 4, 4, 4, true)  \
  X(GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, 5, 5, 5, 1, false)     \
  X(GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, 5, 5, 5, 1, true)  \
  X(GL_UNSIGNED_INT_8_8_8_8, 4, 4, 8, 8, 8, 8, false)       \
  X(GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, 8, 8, 8, 8, true)    \
  X(GL_UNSIGNED_INT_10_10_10_2, 4, 4, 10, 10, 10, 2, false) \
  X(GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, 10, 10, 10, 2, true)

struct PackedType {
  int bytes = 0;       // 0: not a packed type
  int components = 0;  // the format must have exactly as many (§3.6.4)
  std::array<int, 4> bits{};
  std::array<int, 4> shift{};

  uint32_t max(int k) const { return (1u << bits[k]) - 1u; }
};

constexpr PackedType make_packed(int bytes, int n, std::array<int, 4> bits, bool rev) {
  PackedType p{bytes, n, bits, {}};
  int low = 0, high = 8 * bytes;
  for (int k = 0; k < n; ++k) {
    high -= bits[k];
    p.shift[k] = rev ? low : high;
    low += bits[k];
  }
  return p;
}

constexpr PackedType packed_type(GLenum type) {
  switch (type) {
#define UTAHGL_PACKED(t, bytes, n, b0, b1, b2, b3, rev) \
  case t: return make_packed(bytes, n, {b0, b1, b2, b3}, rev);
    UTAHGL_PACKED_TYPES(UTAHGL_PACKED)
#undef UTAHGL_PACKED
    default: return {};
  }
}

constexpr bool is_packed(GLenum type) { return packed_type(type).bytes != 0; }

// §3.6.4: a packed type goes only with a format of as many components, and
// only with formats of colour (RGB for three, RGBA or BGRA for four; table 3.8;
// EXT_abgr's ABGR_EXT for four too, as EXT_packed_pixels lets it).
constexpr bool packed_format_matches(GLenum format, GLenum type) {
  const PackedType p = packed_type(type);
  if (p.bytes == 0) return true;
  return p.components == 3 ? format == GL_RGB
                           : format == GL_RGBA || format == GL_BGRA || format == GL_ABGR_EXT;
}

// Bytes per element (tables 3.5 and 3.8).
constexpr int type_size(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_SHORT:
    case GL_SHORT: return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return 4;
    default: return is_packed(type) ? packed_type(type).bytes : 1;
  }
}

// Table 3.5 and 3.8: the types of pixel data other than BITMAP.
constexpr bool is_element_type(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return true;
    default: return is_packed(type);
  }
}

// Where each component of a group of a colour format goes among R, G, B, A
// (table 3.6); kLuminance stands for L, which is R, G and B at once on
// unpacking (§3.6.4) and R + G + B on packing (§4.3.2).
inline constexpr int kLuminance = 4;
struct ComponentChannels {
  int count;
  std::array<int, 4> channel;
  bool luminance;
};

constexpr ComponentChannels format_channels(GLenum format) {
  switch (format) {
    case GL_RGBA: return {4, {0, 1, 2, 3}, false};
    case GL_BGRA: return {4, {2, 1, 0, 3}, false};
    case GL_ABGR_EXT: return {4, {3, 2, 1, 0}, false};  // EXT_abgr: RGBA reversed
    case GL_RGB: return {3, {0, 1, 2, 0}, false};
    case GL_BGR: return {3, {2, 1, 0, 0}, false};
    case GL_RED: return {1, {0, 0, 0, 0}, false};
    case GL_GREEN: return {1, {1, 0, 0, 0}, false};
    case GL_BLUE: return {1, {2, 0, 0, 0}, false};
    case GL_ALPHA: return {1, {3, 0, 0, 0}, false};
    case GL_LUMINANCE: return {1, {kLuminance, 0, 0, 0}, true};
    default:  // GL_LUMINANCE_ALPHA
      return {2, {kLuminance, 3, 0, 0}, true};
  }
}

// Table 3.6: the formats of colour groups (the others are indices or depth).
constexpr bool is_color_format(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA:
    case GL_ABGR_EXT:
    case GL_RGB:
    case GL_BGR:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA: return true;
    default: return false;
  }
}

struct ImageLayout {
  ptrdiff_t first = 0;       // bytes from the image pointer to group (0, 0)
  ptrdiff_t row_stride = 0;  // bytes from one row to the next
  int group_size = 0;        // bytes per group
  int element_size = 0;
  bool swap_bytes = false;

  ptrdiff_t offset(int column, int row) const {
    return first + row * row_stride + static_cast<ptrdiff_t>(column) * group_size;
  }
};

// §3.6.4: rows of row_length (or width) groups, padded to the alignment
// unless an element is at least as large; skip_pixels / skip_rows move the start.
inline ImageLayout image_layout(const PixelStoreState& store, GLsizei width, GLenum format,
                                GLenum type) {
  // A packed group is one element (§3.6.4).
  const ptrdiff_t n = is_packed(type) ? 1 : format_components(format), s = type_size(type);
  const ptrdiff_t l = store.row_length > 0 ? store.row_length : width;
  const ptrdiff_t a = store.alignment;
  const ptrdiff_t row_elements = s >= a ? n * l : a / s * ((s * n * l + a - 1) / a);
  ImageLayout out;
  out.row_stride = row_elements * s;
  out.group_size = static_cast<int>(n * s);
  out.element_size = static_cast<int>(s);
  out.first = store.skip_rows * out.row_stride + store.skip_pixels * n * s;
  out.swap_bytes = store.swap_bytes && s > 1;
  return out;
}

// A bitmap (type BITMAP, §3.6.4): one bit per pixel, rows of
// ceil(l / 8a) * a bytes; SKIP_PIXELS counts bits, SWAP_BYTES does not apply.
struct BitmapLayout {
  ptrdiff_t first = 0;       // bytes from the image pointer to the first row
  ptrdiff_t row_stride = 0;  // bytes from one row to the next
  int64_t first_bit = 0;     // bit of column 0 within its row
  bool lsb_first = false;    // bit 0 of a byte is its first pixel, not bit 7

  bool at(const uint8_t* image, int64_t column, int64_t row) const {
    const int64_t bit = first_bit + column;
    const uint8_t byte = image[first + row * row_stride + bit / 8];
    return (byte >> (lsb_first ? bit % 8 : 7 - bit % 8)) & 1;
  }

  void put(uint8_t* image, int64_t column, int64_t row, bool value) const {
    const int64_t bit = first_bit + column;
    uint8_t& byte = image[first + row * row_stride + bit / 8];
    const auto m = static_cast<uint8_t>(1u << (lsb_first ? bit % 8 : 7 - bit % 8));
    byte = static_cast<uint8_t>(value ? byte | m : byte & ~m);
  }
};

inline BitmapLayout bitmap_layout(const PixelStoreState& store, GLsizei width) {
  const int64_t l = store.row_length > 0 ? store.row_length : width;
  const int64_t a = store.alignment;
  BitmapLayout out;
  out.row_stride = static_cast<ptrdiff_t>(a * ((l + 8 * a - 1) / (8 * a)));
  out.first = store.skip_rows * out.row_stride;
  out.first_bit = store.skip_pixels;
  out.lsb_first = store.lsb_first;
  return out;
}

// Loads one element; SWAP_BYTES reverses its bytes (§3.6.4, table 3.4).
template <typename T>
T load_element(const uint8_t* p, bool swap) {
  uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

// Stores one element; SWAP_BYTES reverses its bytes (§4.3.2, table 4.5).
template <typename T>
void store_element(uint8_t* p, T value, bool swap) {
  uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  std::memcpy(p, bytes, sizeof(T));
}

}  // namespace utahgl
