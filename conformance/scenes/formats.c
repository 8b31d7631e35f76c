/* utahgl conformance suite: the OSMesa colour buffer formats and layout (OSMesaMakeCurrent,
 * OSMesaPixelStore). Every scene draws the same asymmetric frame; the driver converts the
 * buffer from the scene's format, so every image must look the same. */
#include "scene.h"
#include "shapes.h"

static void draw_format_frame(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  sc_camera(3.4);
  /* Pure red, green and blue bars along the bottom (channel order), a white corner marker at
   * the top left (orientation), then a lit torus. */
  glBegin(GL_QUADS);
  static const float bars[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) {
    float x0 = -1.6f + 0.9f * (float)i;
    glColor3fv(bars[i]);
    glVertex3f(x0, -1.2f, -0.3f);
    glVertex3f(x0 + 0.8f, -1.2f, -0.3f);
    glVertex3f(x0 + 0.8f, -0.9f, -0.3f);
    glVertex3f(x0, -0.9f, -0.3f);
  }
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex3f(-1.6f, 0.8f, -0.3f);
  glVertex3f(-1.2f, 0.8f, -0.3f);
  glVertex3f(-1.2f, 1.2f, -0.3f);
  glVertex3f(-1.6f, 1.2f, -0.3f);
  glEnd();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  glColor4f(0.85f, 0.5f, 0.3f, 0.8f);
  glTranslatef(0.35f, 0.15f, 0.0f);
  glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
  shape_torus(0.8f, 0.3f, 40, 16, SHAPE_COLOR);
}

#define FMT(nm, fmt, desc, ...)                                                                   \
  {                                                                                               \
    .name = nm, .description = desc, .width = 128, .height = 96, .format = fmt, .depth_bits = 24, \
    .draw = draw_format_frame, .clear = {0.2f, 0.2f, 0.4f, 0.6f}, __VA_ARGS__                     \
  }

const scene formats_scenes[] = {
    FMT("format_rgba", OSMESA_RGBA,
        "OSMESA_RGBA buffer: bytes R, G, B, A per pixel, bottom row "
        "first (OSMesaMakeCurrent)."),
    FMT("format_bgra", OSMESA_BGRA, "OSMESA_BGRA buffer: bytes B, G, R, A per pixel."),
    FMT("format_argb", OSMESA_ARGB, "OSMESA_ARGB buffer: bytes A, R, G, B per pixel."),
    FMT("format_rgb", OSMESA_RGB,
        "OSMESA_RGB buffer: 3 bytes R, G, B per pixel, rows packed (Mesa 22's llvmpipe "
        "scrambles this format, so the reference is rendered as OSMESA_RGBA)."),
    FMT("format_bgr", OSMESA_BGR,
        "OSMESA_BGR buffer: 3 bytes B, G, R per pixel (Mesa 22 rejects OSMESA_BGR, so the "
        "reference is rendered as OSMESA_RGBA)."),
    FMT("format_y_down", OSMESA_RGBA,
        "OSMesaPixelStore(OSMESA_Y_UP, 0): row 0 of the buffer is the top of the image.",
        .y_down = 1),
    FMT("format_row_length", OSMESA_BGRA,
        "OSMesaPixelStore(OSMESA_ROW_LENGTH, 150): rows of a 128-pixel image are 150 pixels "
        "apart in the buffer.",
        .row_length = 150),
};
const int formats_scene_count = sizeof formats_scenes / sizeof formats_scenes[0];
