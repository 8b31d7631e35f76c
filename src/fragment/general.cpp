// The general fragment path: one function per colour format that performs
// every operation in the order of §3.9-§4.1, reading the state at run time,
// four pixels at a time. It is chosen only while texturing, fog, the alpha
// test, blending or a logic op is on, or for fragments whose values come per
// pixel (PixelValues); the specialised paths of block.cpp serve everything
// else.
#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "fragment/block_ops.h"
#include "fragment/texture_env.h"
#include "fragment/textured.h"

namespace utahgl::fragment {
namespace {

// The lanes' entries of a per-pixel array (block order).
[[gnu::always_inline]] inline F32x4 pixel_lanes(const float* values, const Span& s) {
  F32x4 v;
  std::memcpy(&v, values + s.row * kBlockSize + s.half * kLanes, sizeof(v));
  return v;
}

[[gnu::always_inline]] inline F32x4 splat(float v) { return F32x4{} + v; }

// §3.10: the fog factor of fog coordinates c, clamped to [0, 1]. LINEAR with
// start = end divides by nothing (as Mesa: the factor's scale becomes 1).
F32x4 fog_factor(const GeneralOps& o, F32x4 c) {
  F32x4 f;
  switch (o.fog_mode) {
    case GL_LINEAR: {
      const float range = o.fog_end - o.fog_start;
      f = (o.fog_end - c) * (range != 0.0f ? 1.0f / range : 1.0f);
      break;
    }
    case GL_EXP2:
      for (int i = 0; i < kLanes; ++i)
        f[i] = std::exp(-(o.fog_density * c[i]) * (o.fog_density * c[i]));
      break;
    default:  // GL_EXP
      for (int i = 0; i < kLanes; ++i) f[i] = std::exp(-o.fog_density * c[i]);
      break;
  }
  return clamp01(f);
}

// §3.5.1 / §3.6: the fragment's colour from its planes or per-pixel values,
// §3.8 texturing of the primary colour, §3.9 the colour sum and clamp,
// §3.10 fog, §3.11 coverage times alpha.
Rgba fragment_color(const GeneralOps& o, const Attributes& a, const ColorPlanes<true>& p,
                    const BlockPlane& fog, const BlockTexturing* texturing, const Span& s) {
  const F32x4 w = 1.0f / p.inv_w.at(s.row, s.half);
  Rgba c;
  if (a.pixels.color != nullptr) {
    const std::array<float, 4>* v = a.pixels.color + s.row * kBlockSize + s.half * kLanes;
    for (int k = 0; k < 4; ++k) c[k] = F32x4{v[0][k], v[1][k], v[2][k], v[3][k]};
  } else {
    for (int k = 0; k < 4; ++k) c[k] = p.color_over_w[k].at(s.row, s.half) * w;
  }
  if (texturing != nullptr) {
    for (F32x4& v : c) v = clamp01(v);
    c = texturing->apply(c, p.inv_w, s);
  }
  if (o.color_sum) {
    for (int k = 0; k < 3; ++k) c[k] += p.secondary.over_w[k].at(s.row, s.half) * w;
  }
  for (F32x4& v : c) v = clamp01(v);
  if (o.fog) {
    const F32x4 f = fog_factor(o, fog.at(s.row, s.half) * w);
    for (int k = 0; k < 3; ++k) c[k] = f * c[k] + (1.0f - f) * o.fog_color[k];
  }
  if (a.pixels.coverage != nullptr) c[3] *= clamp01(pixel_lanes(a.pixels.coverage, s));
  return c;
}

// §4.1.4: the comparison of the fragment's alpha with the reference.
U32x4 alpha_passes(GLenum func, F32x4 alpha, float ref) {
  switch (func) {
    case GL_NEVER: return U32x4{};
    case GL_LESS: return mask_of(alpha < ref);
    case GL_EQUAL: return mask_of(alpha == ref);
    case GL_LEQUAL: return mask_of(alpha <= ref);
    case GL_GREATER: return mask_of(alpha > ref);
    case GL_NOTEQUAL: return mask_of(alpha != ref);
    case GL_GEQUAL: return mask_of(alpha >= ref);
    default: return ~U32x4{};  // GL_ALWAYS
  }
}

// §4.1.3: alpha to coverage and alpha to one, for one sample plane.
U32x4 sample_alpha(const GeneralOps& o, F32x4& alpha) {
  const U32x4 keep = o.alpha_to_coverage ? mask_of(alpha > o.coverage_ref) : ~U32x4{};
  if (o.alpha_to_one) alpha = F32x4{} + 1.0f;
  return keep;
}

// A colour in [0, 1] to 8 bits, ties to even (as color_words).
[[gnu::always_inline]] inline U32x4 to_unorm8(F32x4 v) {
  return reinterpret_cast<U32x4>(clamp01(v) * 255.0f + 12582912.0f) & 0xffu;
}

template <ColorFormat kFormat>
U32x4 pack(const std::array<U32x4, 4>& c) {
  constexpr FormatLayout l = layout(kFormat);
  U32x4 word = (c[0] << 8 * l.offset[0]) | (c[1] << 8 * l.offset[1]) | (c[2] << 8 * l.offset[2]);
  if constexpr (l.offset[3] >= 0) word |= c[3] << 8 * l.offset[3];
  return word;
}

// §4.1.7: the destination's components; without an alpha channel A_d is 1.
template <ColorFormat kFormat>
Rgba unpack(U32x4 word) {
  constexpr FormatLayout l = layout(kFormat);
  Rgba d;
  for (int k = 0; k < 4; ++k) {
    if (l.offset[k] < 0) {
      d[k] = splat(1.0f);
    } else {
      const I32x4 byte = reinterpret_cast<I32x4>((word >> 8 * l.offset[k]) & 0xffu);
      d[k] = __builtin_convertvector(byte, F32x4) * (1.0f / 255.0f);
    }
  }
  return d;
}

// §4.1.7, table 4.1: the factor for component k (inlined: the factors are
// constant across the span loop, so the switch costs a predicted branch).
[[gnu::always_inline]] inline F32x4 blend_factor(GLenum factor, int k, const Rgba& s, const Rgba& d,
                                                 const std::array<float, 4>& constant) {
  switch (factor) {
    case GL_ZERO: return F32x4{};
    case GL_SRC_COLOR: return s[k];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - s[k];
    case GL_DST_COLOR: return d[k];
    case GL_ONE_MINUS_DST_COLOR: return 1.0f - d[k];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1.0f - d[3];
    case GL_CONSTANT_COLOR: return splat(constant[k]);
    case GL_ONE_MINUS_CONSTANT_COLOR: return splat(1.0f - constant[k]);
    case GL_CONSTANT_ALPHA: return splat(constant[3]);
    case GL_ONE_MINUS_CONSTANT_ALPHA: return splat(1.0f - constant[3]);
    case GL_SRC_ALPHA_SATURATE: {
      if (k == 3) return splat(1.0f);
      const F32x4 inv = 1.0f - d[3];
      return s[3] < inv ? s[3] : inv;
    }
    default: return splat(1.0f);  // GL_ONE
  }
}

// §4.1.7: the blend equation of one component, clamped (§4.1.7's final clamp).
[[gnu::always_inline]] inline F32x4 blend_equation(GLenum equation, F32x4 s, F32x4 d, F32x4 sf,
                                                   F32x4 df) {
  switch (equation) {
    case GL_FUNC_SUBTRACT: return clamp01(s * sf - d * df);
    case GL_FUNC_REVERSE_SUBTRACT: return clamp01(d * df - s * sf);
    case GL_MIN: return s < d ? s : d;
    case GL_MAX: return s > d ? s : d;
    default: return clamp01(s * sf + d * df);  // GL_FUNC_ADD
  }
}

// The source as the buffer will hold it: blending combines 8-bit values, as
// llvmpipe does with 8-bit buffers.
Rgba quantized(const Rgba& c) {
  Rgba q;
  for (int k = 0; k < 4; ++k) {
    q[k] =
        __builtin_convertvector(reinterpret_cast<I32x4>(to_unorm8(c[k])), F32x4) * (1.0f / 255.0f);
  }
  return q;
}

template <ColorFormat kFormat>
U32x4 blend(const GeneralOps& o, const Rgba& color, U32x4 old) {
  const Rgba s = quantized(color), d = unpack<kFormat>(old);
  std::array<U32x4, 4> out;
  for (int k = 0; k < 4; ++k) {
    const bool alpha = k == 3;
    const F32x4 sf =
        blend_factor(alpha ? o.blend_src_alpha : o.blend_src_rgb, k, s, d, o.blend_color);
    const F32x4 df =
        blend_factor(alpha ? o.blend_dst_alpha : o.blend_dst_rgb, k, s, d, o.blend_color);
    out[k] = to_unorm8(blend_equation(o.blend_equation, s[k], d[k], sf, df));
  }
  return pack<kFormat>(out);
}

// §4.1.10, table 4.2: the logic op on source s and destination d, bitwise.
U32x4 logic_op(GLenum op, U32x4 s, U32x4 d) {
  switch (op) {
    case GL_CLEAR: return U32x4{};
    case GL_AND: return s & d;
    case GL_AND_REVERSE: return s & ~d;
    case GL_AND_INVERTED: return ~s & d;
    case GL_NOOP: return d;
    case GL_XOR: return s ^ d;
    case GL_OR: return s | d;
    case GL_NOR: return ~(s | d);
    case GL_EQUIV: return ~(s ^ d);
    case GL_INVERT: return ~d;
    case GL_OR_REVERSE: return s | ~d;
    case GL_COPY_INVERTED: return ~s;
    case GL_OR_INVERTED: return ~s | d;
    case GL_NAND: return ~(s & d);
    case GL_SET: return ~U32x4{};
    default: return s;  // GL_COPY
  }
}

template <ColorFormat kFormat>
U32x4 load_colors(const uint8_t* p, const Span& s) {
  constexpr int kBytes = layout(kFormat).bytes;
  if constexpr (kBytes == 4) return load_lanes(p, s);
  U32x4 v{};
  for (int i = 0; i < kLanes; ++i) {
    if ((s.bits >> i) & 1) v[i] = load_pixel(p + i * kBytes, kBytes);
  }
  return v;
}

// §4.1.7-§4.1.10 then §4.2.2: blending or the logic op (which overrides it),
// then the colour writemask, for the surviving lanes.
template <ColorFormat kFormat>
void write_color(const Target& t, uint8_t* buffer, const Rgba& color, const Span& s, U32x4 live) {
  constexpr int kBytes = layout(kFormat).bytes;
  uint8_t* dst = buffer + static_cast<ptrdiff_t>(s.y) * t.color_stride + s.x * kBytes;
  const U32x4 old = load_colors<kFormat>(dst, s);
  U32x4 words;
  if (t.ops.logic_op) {
    words = logic_op(t.ops.logic_op_mode,
                     pack<kFormat>({to_unorm8(color[0]), to_unorm8(color[1]), to_unorm8(color[2]),
                                    to_unorm8(color[3])}),
                     old);
  } else if (t.ops.blend) {
    words = blend<kFormat>(t.ops, color, old);
  } else {
    words = pack<kFormat>(
        {to_unorm8(color[0]), to_unorm8(color[1]), to_unorm8(color[2]), to_unorm8(color[3])});
  }
  const U32x4 merged = select(U32x4{} + t.color_mask, words, old);
  if constexpr (kBytes == 4) {
    store_lanes(dst, s, select(live, merged, old));
  } else {
    for (int i = 0; i < kLanes; ++i) {
      if (live[i] != 0) store_pixel(dst + i * kBytes, kBytes, merged[i]);
    }
  }
}

template <ColorFormat kFormat>
void shade_general(const Target& target, const Attributes& a, int x, int y, uint64_t mask) {
  const Target t = target;  // a copy, which stores into the buffers cannot alias
  const ColorPlanes<true> planes(a, x, y);
  const BlockPlane z(a.z, x, y), fog(a.fog_over_w, x, y);
  // Built when the block's first fragment needs its colour.
  std::optional<BlockTexturing> texturing;
  const bool textured = t.ops.texture != nullptr && t.ops.texture->count > 0;
  const auto shade = [&](const Span& s) {
    if (textured && !texturing) texturing.emplace(*t.ops.texture, a, x, y);
    return fragment_color(t.ops, a, planes, fog, texturing ? &*texturing : nullptr, s);
  };
  uint64_t passed = 0;
  for (int row = 0; row < kBlockSize; ++row) {
    for (int half = 0; half < 2; ++half) {
      const uint32_t bits = span_bits(mask, row, half);
      if (bits == 0) continue;
      const Span s = span(t, x, y, row, half, bits);
      U32x4 live = lane_mask(bits);
      // Without the alpha test the colour has no say in which fragments
      // survive (and computing it changes nothing), so the stencil and depth
      // tests go first and fragments they discard are never textured.
      Rgba color{};
      if (t.ops.alpha_test || t.ops.sample_alpha) {
        color = shade(s);
        if (t.ops.sample_alpha) live &= sample_alpha(t.ops, color[3]);
        if (t.ops.alpha_test) live &= alpha_passes(t.ops.alpha_func, color[3], t.ops.alpha_ref);
      }
      const F32x4 zw = a.pixels.depth ? pixel_lanes(a.pixels.depth, s) : z.at(row, half);
      live = t.stencil.buffer ? stencil_and_depth_lanes(t, zw, s, live)
                              : depth_test_dynamic(t, zw, s, live);
      const uint32_t survivors = bits_of(live);
      passed |= uint64_t{survivors} << (row * kBlockSize + half * kLanes);
      if (survivors == 0 || t.color_mask == 0) continue;
      if (!t.ops.alpha_test && !t.ops.sample_alpha) color = shade(s);
      // §4.2.1: each buffer blends with (or logic-ops on) its own contents.
      write_color<kFormat>(t, t.color, color, s, live);
      if (t.second_color) write_color<kFormat>(t, t.second_color, color, s, live);
    }
  }
  // §4.1.6: only while an occlusion query is active.
  if (t.samples_passed) {
    std::atomic_ref<uint64_t>(*t.samples_passed)
        .fetch_add(std::popcount(passed), std::memory_order_relaxed);
  }
}

// shade_general for the state textured_path accepts: the same operations in
// the same order, without the ones that are off. kDepth: the depth function
// when it is LESS or LEQUAL with depth writes (the common cases, inlined),
// else 0 (decided at run time).
template <ColorFormat kFormat, GLenum kMode, GLenum kDepth>
void shade_textured(const Target& target, const Attributes& a, int x, int y, uint64_t mask) {
  if (a.pixels.color != nullptr || a.pixels.depth != nullptr || a.pixels.coverage != nullptr) {
    shade_general<kFormat>(target, a, x, y, mask);
    return;
  }
  const Target t = target;  // a copy, which stores into the buffers cannot alias
  const TextureOps& ops = *t.ops.texture;
  const Sampler& sm = ops.samplers[0];
  const bool color = has_color(sm.base_format), alpha = has_alpha(sm.base_format);
  const int parity = top_row_parity(ops.framebuffer_height);
  const ColorPlanes<false> planes(a, x, y);
  const BlockPlane z(a.z, x, y);
  std::optional<CoordinatePlanes> coords;  // when the first fragment needs its colour
  std::array<SpanCoordinates, 2> ahead;    // per half, for row ahead_row
  std::array<int, 2> ahead_row{-1, -1};
  uint64_t passed = 0;
  for (int row = 0; row < kBlockSize; ++row) {
    std::array<Span, 2> spans;
    std::array<U32x4, 2> live{};  // set for every half that textured marks
    uint32_t textured = 0;        // the halves with fragments to colour
    for (int half = 0; half < 2; ++half) {
      const uint32_t bits = span_bits(mask, row, half);
      if (bits == 0) continue;
      spans[half] = span(t, x, y, row, half, bits);
      if constexpr (kDepth != 0) {
        live[half] = depth_test<kDepth, true>(t, z.at(row, half), spans[half], lane_mask(bits));
      } else {
        live[half] = depth_test_dynamic(t, z.at(row, half), spans[half], lane_mask(bits));
      }
      const uint32_t survivors = bits_of(live[half]);
      passed |= uint64_t{survivors} << (row * kBlockSize + half * kLanes);
      if (survivors != 0 && t.color_mask != 0) textured |= 1u << half;
    }
    if (textured == 0) continue;
    if (!coords) coords.emplace(a, ops.units[0].unit, x, y);
    // The row of a quad met first (its bottom row in llvmpipe's top-down
    // frame) leaves the quad's other row its coordinates and lambda.
    std::array<SpanCoordinates, 2> here;
    for (int half = 0; half < 2; ++half) {
      if (((textured >> half) & 1) == 0) continue;
      if (ahead_row[half] == row) {
        here[half] = ahead[half];
        continue;
      }
      const std::array<SpanCoordinates, 2> quad =
          quad_coordinates(sm, *coords, planes.inv_w, spans[half], parity);
      here[half] = quad[0];
      if (((y + row - parity) & 1) != 0 && row + 1 < kBlockSize) {  // the next row is its top
        ahead[half] = quad[1];
        ahead_row[half] = row + 1;
      }
    }
    std::array<Rgba, 2> texels;
    if (textured == 3) sample_row(sm, here[0], here[1], &texels[0], &texels[1]);
    for (int half = 0; half < 2; ++half) {
      if (((textured >> half) & 1) == 0) continue;
      const Span& s = spans[half];
      if (textured != 3) texels[half] = sample(sm, here[half].c, here[half].lambda, s.bits);
      const F32x4 w = 1.0f / planes.inv_w.at(row, half);
      Rgba c;
      for (int k = 0; k < 4; ++k) c[k] = clamp01(planes.color_over_w[k].at(row, half) * w);
      Rgba v = replace_or_modulate<kMode>(c, texels[half], color, alpha);
      for (F32x4& channel : v) channel = clamp01(channel);
      write_color<kFormat>(t, t.color, v, s, live[half]);
    }
  }
  if (t.samples_passed) {
    std::atomic_ref<uint64_t>(*t.samples_passed)
        .fetch_add(std::popcount(passed), std::memory_order_relaxed);
  }
}

// One path per colour format, in ColorFormat's order.
template <GLenum kMode, GLenum kDepth, size_t... kFormat>
constexpr std::array<BlockFn, kColorFormatCount> textured_paths(std::index_sequence<kFormat...>) {
  return {&shade_textured<static_cast<ColorFormat>(kFormat), kMode, kDepth>...};
}

template <GLenum kMode, GLenum kDepth>
constexpr std::array<BlockFn, kColorFormatCount> kTexturedPaths =
    textured_paths<kMode, kDepth>(std::make_index_sequence<kColorFormatCount>{});

template <GLenum kMode>
BlockFn textured_path_for(ColorFormat format, const StencilTest& st) {
  const int f = static_cast<int>(format);
  if (st.depth_write && st.depth_func == GL_LESS) return kTexturedPaths<kMode, GL_LESS>[f];
  if (st.depth_write && st.depth_func == GL_LEQUAL) return kTexturedPaths<kMode, GL_LEQUAL>[f];
  return kTexturedPaths<kMode, 0>[f];
}

template <size_t... kFormat>
constexpr std::array<BlockFn, kColorFormatCount> general_paths(std::index_sequence<kFormat...>) {
  return {&shade_general<static_cast<ColorFormat>(kFormat)>...};
}

constexpr std::array<BlockFn, kColorFormatCount> kGeneralPaths =
    general_paths(std::make_index_sequence<kColorFormatCount>{});

}  // namespace

BlockFn general_path(ColorFormat format) { return kGeneralPaths[static_cast<int>(format)]; }

BlockFn textured_path(ColorFormat format, const Target& t, const TextureOps& texture) {
  const GeneralOps& o = t.ops;
  if (t.second_color != nullptr || t.stencil.buffer != nullptr || o.color_sum || o.fog ||
      o.alpha_test || o.sample_alpha || o.blend || o.logic_op || texture.count != 1 ||
      !texture.samplers[0].fast || texture.units[0].env == nullptr) {
    return nullptr;
  }
  switch (texture.units[0].env->mode) {
    case GL_REPLACE: return textured_path_for<GL_REPLACE>(format, t.stencil);
    case GL_MODULATE: return textured_path_for<GL_MODULATE>(format, t.stencil);
    default: return nullptr;
  }
}

}  // namespace utahgl::fragment
