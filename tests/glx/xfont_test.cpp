// glXUseXFont (GLX 1.4 §3.5): the lists draw a string exactly as the X
// server draws it with XDrawString, the oracle; missing glyphs get empty
// lists; the errors of the man page.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "client.h"

namespace glxtest {
namespace {

constexpr int kW = 320, kH = 64;
constexpr GLuint kBase = 1000;

// No depth buffer: text only.
struct TextWindow : CurrentWindow {
  TextWindow() : CurrentWindow(kW, kH, 0) {}
};

// The string by the X server: white on black, from the origin pixel that is
// GL's raster position pixel (x, ry): X row kH - 1 - ry.
Image x_string(Display* dpy, XFontStruct* fs, const std::string& text, int x, int ry,
               bool two_byte) {
  const Pixmap p = XCreatePixmap(dpy, DefaultRootWindow(dpy), kW, kH, 24);
  const GC gc = XCreateGC(dpy, p, 0, nullptr);
  XSetForeground(dpy, gc, BlackPixel(dpy, DefaultScreen(dpy)));
  XFillRectangle(dpy, p, gc, 0, 0, kW, kH);
  XSetForeground(dpy, gc, WhitePixel(dpy, DefaultScreen(dpy)));
  XSetFont(dpy, gc, fs->fid);
  if (two_byte) {
    std::vector<XChar2b> chars;
    for (size_t i = 0; i + 1 < text.size(); i += 2)
      chars.push_back(
          {static_cast<unsigned char>(text[i]), static_cast<unsigned char>(text[i + 1])});
    XDrawString16(dpy, p, gc, x, kH - 1 - ry, chars.data(), static_cast<int>(chars.size()));
  } else {
    XDrawString(dpy, p, gc, x, kH - 1 - ry, text.data(), static_cast<int>(text.size()));
  }
  Image out = read_x(dpy, p, kW, kH);
  XFreeGC(dpy, gc);
  XFreePixmap(dpy, p);
  return out;
}

// The same string by glCallLists of glXUseXFont's lists, drawn with the
// unpack state far from its defaults (the lists must not depend on it).
Image gl_string(TextWindow& w, XFontStruct* fs, int first, int count, const std::string& text,
                int x, int ry, bool two_byte) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glXUseXFont(fs->fid, first, count, static_cast<int>(kBase));
  GLint alignment = 0, lsb = 0, row_length = 0, skip_rows = 0, skip_pixels = -1, swap = -1;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
  glGetIntegerv(GL_UNPACK_SKIP_ROWS, &skip_rows);
  glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &skip_pixels);
  glGetIntegerv(GL_UNPACK_SWAP_BYTES, &swap);
  EXPECT_EQ(alignment, 8);
  EXPECT_EQ(lsb, GL_TRUE);
  EXPECT_EQ(row_length, 3);
  EXPECT_EQ(skip_rows, 2);
  EXPECT_EQ(skip_pixels, 0);
  EXPECT_EQ(swap, GL_FALSE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  glRasterPos2i(x, ry);
  glListBase(kBase - static_cast<GLuint>(first));
  if (two_byte)
    glCallLists(static_cast<GLsizei>(text.size() / 2), GL_2_BYTES, text.data());
  else
    glCallLists(static_cast<GLsizei>(text.size()), GL_UNSIGNED_BYTE, text.data());
  glXSwapBuffers(w.dpy, w.win);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDeleteLists(kBase, count);
  return read_x(w.dpy, w.win, kW, kH);
}

class Xfont : public testing::TestWithParam<const char*> {};

TEST_P(Xfont, MatchesXDrawString) {
  TextWindow w;
  XFontStruct* fs = XLoadQueryFont(w.dpy, GetParam());
  if (!fs) GTEST_SKIP() << "font " << GetParam() << " not installed";
  const std::string text = "Hello, glXUseXFont! {[0123456789]} gjpqy_|~";
  for (int ry : {20, 3}) {  // the second clips descenders at the window's bottom
    const Image expected = x_string(w.dpy, fs, text, 4, ry, false);
    const std::string diff = compare(expected, gl_string(w, fs, 32, 96, text, 4, ry, false));
    EXPECT_TRUE(diff.empty()) << GetParam() << " at row " << ry << ": " << diff;
  }
  XFreeFont(w.dpy, fs);
  EXPECT_TRUE(take_errors().empty());
}

INSTANTIATE_TEST_SUITE_P(Fonts, Xfont,
                         testing::Values("fixed", "9x15",
                                         "-adobe-times-medium-i-normal--24-*-*-*-*-*-iso8859-1",
                                         "-adobe-helvetica-bold-r-normal--18-*-*-*-*-*-iso8859-1"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           return std::string("font") + std::to_string(info.index);
                         });

// A font of two-byte glyphs (rows of 256): Greek and Cyrillic.
TEST(XfontTwoByte, MatchesXDrawString16) {
  TextWindow w;
  XFontStruct* fs = XLoadQueryFont(w.dpy, "-misc-fixed-medium-r-normal--18-*-*-*-*-*-iso10646-1");
  if (!fs) GTEST_SKIP() << "no iso10646 fixed font";
  ASSERT_GT(fs->max_byte1, 0u);
  std::string text;
  for (int c : {0x391, 0x392, 0x393, 0x394, 0x3a9, 0x3a3, 0x416, 0x42f, 0x44b})
    text += {static_cast<char>(c >> 8), static_cast<char>(c & 0xff)};
  const Image expected = x_string(w.dpy, fs, text, 4, 20, true);
  const std::string diff = compare(expected, gl_string(w, fs, 0x300, 0x200, text, 4, 20, true));
  EXPECT_TRUE(diff.empty()) << diff;
  XFreeFont(w.dpy, fs);
  EXPECT_TRUE(take_errors().empty());
}

GLfloat raster_x() {
  GLfloat pos[4] = {};
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  return pos[0];
}

// §3.5: glyphs the font does not define get empty lists; defined ones
// advance by their width.
TEST(XfontGlyphs, MissingGlyphsAreEmptyLists) {
  TextWindow w;
  XFontStruct* fs = XLoadQueryFont(w.dpy, "fixed");
  ASSERT_NE(fs, nullptr);
  const int past = fs->max_byte1 == 0 ? static_cast<int>(fs->max_char_or_byte2) + 1 : 0x10000;
  glXUseXFont(fs->fid, -2, 2, static_cast<int>(kBase));        // negative indices
  glXUseXFont(fs->fid, past, 2, static_cast<int>(kBase) + 2);  // past the last glyph
  glXUseXFont(fs->fid, 'A', 1, static_cast<int>(kBase) + 4);
  for (GLuint l = kBase; l < kBase + 5; ++l) EXPECT_TRUE(glIsList(l)) << l;
  glRasterPos2i(10, 10);
  for (GLuint l = kBase; l < kBase + 4; ++l) {
    glCallList(l);
    EXPECT_EQ(raster_x(), 10.0f) << "list " << l << " moved the raster position";
  }
  glCallList(kBase + 4);
  EXPECT_EQ(raster_x(), 10.0f + static_cast<float>(XTextWidth(fs, "A", 1)));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  XFreeFont(w.dpy, fs);
  EXPECT_TRUE(take_errors().empty());
}

// The lists are the share group's (GLX 1.4 §2.4): a context sharing them calls them.
TEST(XfontGlyphs, ListsAreShared) {
  TextWindow w;
  GLXContext other = glXCreateNewContext(w.dpy, w.config, GLX_RGBA_TYPE, w.ctx, True);
  ASSERT_NE(other, nullptr);
  const Font font = XLoadFont(w.dpy, "fixed");
  glXUseXFont(font, 'A', 1, static_cast<int>(kBase));
  ASSERT_TRUE(glXMakeCurrent(w.dpy, w.win, other));
  EXPECT_TRUE(glIsList(kBase));
  glRasterPos2i(0, 0);  // the other context's projection is the identity
  glCallList(kBase);
  GLfloat pos[4] = {};
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_GT(pos[0], kW / 2.0f);  // the window's centre, advanced
  glXMakeCurrent(w.dpy, w.win, w.ctx);
  glXDestroyContext(w.dpy, other);
  XUnloadFont(w.dpy, font);
  EXPECT_TRUE(take_errors().empty());
}

// List 0 cannot be made (glNewList's INVALID_VALUE): its glyph is not drawn.
TEST(XfontErrors, ListZeroIsInvalidValueAndDrawsNothing) {
  TextWindow w;
  const Font font = XLoadFont(w.dpy, "fixed");
  glRasterPos2i(10, 10);
  glXUseXFont(font, 'A', 2, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(raster_x(), 10.0f);
  EXPECT_TRUE(glIsList(1));  // 'B'
  XUnloadFont(w.dpy, font);
  EXPECT_TRUE(take_errors().empty());
}

TEST(XfontErrors, UnknownFontIsBadFont) {
  TextWindow w;
  glXUseXFont(0x3fffff, 32, 96, static_cast<int>(kBase));  // no such font
  const auto errors = take_errors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].error_code, BadFont);
  EXPECT_FALSE(glIsList(kBase));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(XfontErrors, InsideNewListIsBadContextState) {
  TextWindow w;
  const Font font = XLoadFont(w.dpy, "fixed");
  glNewList(5, GL_COMPILE);
  glXUseXFont(font, 32, 96, static_cast<int>(kBase));
  glEndList();
  const auto errors = take_errors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].error_code, glx_error_base() + GLXBadContextState);
  EXPECT_FALSE(glIsList(kBase));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  XUnloadFont(w.dpy, font);
}

TEST(XfontErrors, DestroyedWindowIsBadCurrentWindow) {
  TextWindow w;
  const Font font = XLoadFont(w.dpy, "fixed");
  const ::Window gone = make_window(w.dpy, w.config, 400, 0, 16, 16);
  ASSERT_TRUE(glXMakeCurrent(w.dpy, gone, w.ctx));
  XDestroyWindow(w.dpy, gone);
  XSync(w.dpy, False);
  glXUseXFont(font, 32, 96, static_cast<int>(kBase));
  const auto errors = take_errors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].error_code, glx_error_base() + GLXBadCurrentWindow);
  EXPECT_FALSE(glIsList(kBase));
  XUnloadFont(w.dpy, font);
}

TEST(XfontErrors, NoCurrentContextIsIgnored) {
  Display* dpy = display();
  const Font font = XLoadFont(dpy, "fixed");
  glXUseXFont(font, 32, 96, static_cast<int>(kBase));
  EXPECT_TRUE(take_errors().empty());
  XUnloadFont(dpy, font);
}

}  // namespace
}  // namespace glxtest
