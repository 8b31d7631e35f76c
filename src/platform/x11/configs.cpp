#include "platform/x11/configs.h"

#include <X11/Xutil.h>

#include <iterator>
#include <utility>

#include "framebuffer/multisample.h"

namespace utahgl::x11 {
namespace {

// The kinds of buffers each visual carries: double or single, and depth 24
// with stencil 8, depth 24 alone, or neither; then each of those again with
// an accumulation buffer. Those come after the others and, as Mesa's
// llvmpipe lists them, with GLX_SLOW_CONFIG: table 3.4 sorts them after the
// others. Last, as llvmpipe offers them, the kinds without accumulation with
// a multisample buffer of kMultisampleSamples samples.
struct Kind {
  bool double_buffer;
  int depth_size;
  int stencil_size;
  int accum_size;
  int samples = 0;
};
constexpr int kSamples = kMultisampleSamples;
constexpr Kind kKinds[] = {{true, 24, 8, 0},
                           {true, 0, 0, 0},
                           {false, 24, 8, 0},
                           {false, 0, 0, 0},
                           {true, 24, 0, 0},
                           {false, 24, 0, 0},
                           {true, 24, 8, kAccumBits},
                           {true, 0, 0, kAccumBits},
                           {false, 24, 8, kAccumBits},
                           {false, 0, 0, kAccumBits},
                           {true, 24, 0, kAccumBits},
                           {false, 24, 0, kAccumBits},
                           {true, 24, 8, 0, kSamples},
                           {true, 0, 0, 0, kSamples},
                           {false, 24, 8, 0, kSamples},
                           {false, 0, 0, 0, kSamples},
                           {true, 24, 0, 0, kSamples},
                           {false, 24, 0, 0, kSamples}};

int pixmap_bits_per_pixel(Display* dpy, int depth) {
  int n = 0, bpp = 0;
  XPixmapFormatValues* formats = XListPixmapFormats(dpy, &n);
  for (int i = 0; i < n; ++i)
    if (formats[i].depth == depth) bpp = formats[i].bits_per_pixel;
  if (formats) XFree(formats);
  return bpp;
}

FBConfig config_of(const Kind& k, int id, int alpha_size) {
  FBConfig c;
  c.id = id;
  c.double_buffer = k.double_buffer;
  c.depth_size = k.depth_size;
  c.stencil_size = k.stencil_size;
  c.accum_size = k.accum_size;
  c.samples = k.samples;
  c.alpha_size = alpha_size;
  return c;
}

}  // namespace

bool visual_format(Display* dpy, const Visual* v, int depth, ColorFormat& out) {
  if (depth != 24 || v->c_class != TrueColor || pixmap_bits_per_pixel(dpy, depth) != 32)
    return false;
  const bool lsb = ImageByteOrder(dpy) == LSBFirst;
  if (v->red_mask == 0xff0000 && v->green_mask == 0xff00 && v->blue_mask == 0xff) {
    out = lsb ? ColorFormat::kBGRA8 : ColorFormat::kARGB8;
    return true;
  }
  if (v->red_mask == 0xff && v->green_mask == 0xff00 && v->blue_mask == 0xff0000 && lsb) {
    out = ColorFormat::kRGBA8;
    return true;
  }
  return false;
}

ColorFormat FBConfig::buffer_format() const {
  return alpha_size == 0 && format == ColorFormat::kBGRA8 ? ColorFormat::kBGRX8 : format;
}

// Each kind first gets a visual of its own, so that a visual names one
// configuration where the server has visuals enough; then every other pair.
// The kinds without alpha follow, on every visual laid out as BGRA (the one
// layout with a colour format without alpha: ColorFormat::kBGRX8), so that
// the first configuration of a visual is its richest.
std::vector<FBConfig> make_configs(Display* dpy, int screen, int first_id) {
  XVisualInfo templ{};
  templ.screen = screen;
  int n = 0;
  XVisualInfo* infos = XGetVisualInfo(dpy, VisualScreenMask, &templ, &n);
  std::vector<std::pair<XVisualInfo, ColorFormat>> visuals;
  for (int i = 0; i < n; ++i) {
    ColorFormat f;
    if (visual_format(dpy, infos[i].visual, infos[i].depth, f)) visuals.push_back({infos[i], f});
  }
  if (infos) XFree(infos);
  std::vector<FBConfig> out;
  if (visuals.empty()) return out;
  auto add = [&](size_t v, const Kind& k, int alpha_size = kChannelBits) {
    FBConfig c = config_of(k, first_id + static_cast<int>(out.size()), alpha_size);
    c.screen = screen;
    c.visual = visuals[v].first.visual;
    c.visual_id = visuals[v].first.visualid;
    c.format = visuals[v].second;
    out.push_back(c);
  };
  const size_t kinds = std::size(kKinds);
  for (size_t k = 0; k < kinds; ++k) add(k % visuals.size(), kKinds[k]);
  for (size_t v = 0; v < visuals.size(); ++v)
    for (size_t k = 0; k < kinds; ++k)
      if (k % visuals.size() != v) add(v, kKinds[k]);
  for (size_t v = 0; v < visuals.size(); ++v)
    if (visuals[v].second == ColorFormat::kBGRA8)
      for (const Kind& k : kKinds) add(v, k, 0);
  return out;
}

std::vector<FBConfig> offscreen_configs(int first_id) {
  std::vector<FBConfig> out;
  for (int alpha_size : {kChannelBits, 0})
    for (const Kind& k : kKinds)
      out.push_back(config_of(k, first_id + static_cast<int>(out.size()), alpha_size));
  return out;
}

}  // namespace utahgl::x11
