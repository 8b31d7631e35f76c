/* utahgl conformance suite: materials (§2.14.2 glMaterial) and colour material (§2.14.3). */
#include "scene.h"
#include "shapes.h"

static void lit_begin(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
}

/* A bowl tilted towards the eye: outside front faces below, inside back faces above. */
static void tilted_bowl(int flags) {
  sc_camera(3.4);
  glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
  shape_bowl(1.0f, 40, 12, flags);
}

/* --- material_emission -------------------------------------------------------------------- */
static void draw_material_emission(void) {
  static const float em[3][3] = {{0.0f, 0.0f, 0.0f}, {0.35f, 0.15f, 0.0f}, {0.0f, 0.2f, 0.45f}};
  lit_begin();
  for (int i = 0; i < 3; ++i) {
    sc_panel(i, 3, 1);
    sc_camera(3.2);
    sc_mat4(GL_FRONT, GL_EMISSION, em[i][0], em[i][1], em[i][2], 1.0f);
    shape_sphere(1.0f, 40, 20, 0);
  }
}

/* --- material_shininess ------------------------------------------------------------------- */
static void draw_material_shininess(void) {
  static const float sh[4] = {0.0f, 5.0f, 40.0f, 128.0f};
  lit_begin();
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.4f, 0.4f, 0.4f, 1.0f);
  sc_light4(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.8f, 0.6f, 1.0f);
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
  for (int i = 0; i < 4; ++i) {
    sc_panel(i, 4, 1);
    sc_camera(3.2);
    glMaterialf(GL_FRONT, GL_SHININESS, sh[i]);
    shape_sphere(1.0f, 40, 20, 0);
  }
}

/* --- material_front_back ------------------------------------------------------------------ */
static void draw_material_front_back(void) {
  lit_begin();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  sc_mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1.0f);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.4f, 0.3f, 1.0f);
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  sc_mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 1.0f);
  sc_mat4(GL_BACK, GL_DIFFUSE, 0.3f, 0.6f, 0.9f, 1.0f);
  sc_mat4(GL_BACK, GL_SPECULAR, 0.4f, 0.8f, 0.4f, 1.0f);
  sc_mat4(GL_BACK, GL_EMISSION, 0.1f, 0.0f, 0.15f, 1.0f);
  glMaterialf(GL_BACK, GL_SHININESS, 6.0f);
  tilted_bowl(0);
}

/* --- material_ambient_and_diffuse --------------------------------------------------------- */
static void draw_material_ambient_and_diffuse(void) {
  static const float c[3][3] = {{0.9f, 0.3f, 0.2f}, {0.3f, 0.8f, 0.3f}, {0.4f, 0.5f, 1.0f}};
  lit_begin();
  sc_light4(GL_LIGHT0, GL_AMBIENT, 0.45f, 0.45f, 0.45f, 1.0f);
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
  for (int i = 0; i < 3; ++i) {
    sc_panel(i, 3, 1);
    sc_camera(3.2);
    sc_mat4(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c[i][0], c[i][1], c[i][2], 1.0f);
    shape_sphere(1.0f, 40, 20, 0);
  }
}

/* --- colormaterial_* ---------------------------------------------------------------------- */
/* --- material_in_begin_end ---------------------------------------------------------------- */
/* A lit strip whose front diffuse and specular change between vertices, inside glBegin/glEnd:
 * each vertex is lit with the material in force when it was given (§2.6.3, §2.14.2). */
static void draw_material_in_begin_end(void) {
  lit_begin();
  sc_camera(3.0);
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  for (int row = 0; row < 8; ++row) {
    const float y0 = -1.2f + 0.3f * row, y1 = y0 + 0.3f;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 12; ++i) {
      const float x = -1.2f + 0.2f * i, t = i / 12.0f;
      sc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f * t, 0.3f + 0.05f * row, 0.9f * (1.0f - t), 1.0f);
      if (i == 6) glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
      glNormal3f(0.4f * (t - 0.5f), 0.3f * (row / 8.0f - 0.5f), 1.0f);
      glVertex3f(x, y0, 0.0f);
      glVertex3f(x, y1, 0.0f);
    }
    glEnd();
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  }
}

static void color_material_light(void) {
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (const GLfloat[4]){0.3f, 0.3f, 0.3f, 1.0f});
  sc_light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
  sc_light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.0f, 0.9f, 0.0f);
  glEnable(GL_LIGHT1); /* from below, for the outside of the bowl */
  sc_light4(GL_LIGHT1, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
  sc_light4(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  sc_light4(GL_LIGHT1, GL_POSITION, -0.3f, -1.0f, 0.7f, 0.0f);
}

/* Resets both materials to neutral ones; only the tracked parameter of the selected face
 * should then follow the vertex colours. */
static void neutral_materials(void) {
  glDisable(GL_COLOR_MATERIAL);
  sc_mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.25f, 0.25f, 0.25f, 1.0f);
  sc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
  sc_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
  sc_mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
}

/* Panels glColorMaterial(GL_FRONT, mode) and glColorMaterial(GL_FRONT_AND_BACK, mode) for a
 * bowl whose vertices carry colours; two-sided lighting shows which faces track the colour. */
static void draw_color_material(GLenum mode) {
  static const GLenum faces[2] = {GL_FRONT, GL_FRONT_AND_BACK};
  lit_begin();
  color_material_light();
  for (int i = 0; i < 2; ++i) {
    sc_panel(i, 2, 1);
    neutral_materials();
    glColorMaterial(faces[i], mode);
    glEnable(GL_COLOR_MATERIAL);
    tilted_bowl(SHAPE_COLOR);
  }
  glDisable(GL_COLOR_MATERIAL);
}
static void draw_colormaterial_ambient(void) { draw_color_material(GL_AMBIENT); }
static void draw_colormaterial_diffuse(void) { draw_color_material(GL_DIFFUSE); }
static void draw_colormaterial_specular(void) { draw_color_material(GL_SPECULAR); }
static void draw_colormaterial_emission(void) { draw_color_material(GL_EMISSION); }
static void draw_colormaterial_ambient_and_diffuse(void) {
  draw_color_material(GL_AMBIENT_AND_DIFFUSE);
}

/* colormaterial_back: glColorMaterial(GL_BACK, mode) for the five modes. Mesa 22 lights back
 * faces wrongly whenever their material comes from a vertex attribute (colour material on
 * GL_BACK alone, or glMaterial(GL_BACK) between glBegin and glEnd): green and blue come out
 * as 0 (llvmpipe) or other wrong values (softpipe); EMISSION alone is right. The reference is
 * drawn in two culled passes that §2.14.3 makes equivalent: the front faces with no colour
 * material, then the back faces with glColorMaterial(GL_FRONT_AND_BACK, mode), which Mesa
 * gets right and which sets the same back material. */
static const GLenum k_modes[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
                                  GL_AMBIENT_AND_DIFFUSE};
static void colormaterial_back(int reference) {
  lit_begin();
  color_material_light();
  for (int i = 0; i < 5; ++i) {
    sc_panel(i, 5, 1);
    if (!reference) {
      neutral_materials();
      glColorMaterial(GL_BACK, k_modes[i]);
      glEnable(GL_COLOR_MATERIAL);
      tilted_bowl(SHAPE_COLOR);
      continue;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    neutral_materials();
    tilted_bowl(SHAPE_COLOR);
    glCullFace(GL_FRONT);
    glColorMaterial(GL_FRONT_AND_BACK, k_modes[i]);
    glEnable(GL_COLOR_MATERIAL);
    tilted_bowl(SHAPE_COLOR);
    glDisable(GL_CULL_FACE);
  }
  glDisable(GL_COLOR_MATERIAL);
}
static void draw_colormaterial_back(void) { colormaterial_back(0); }
static void reference_colormaterial_back(void) { colormaterial_back(1); }

#define MAT(nm, w, h, fn, desc)                                                      \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene material_scenes[] = {
    MAT("material_emission", 288, 96, draw_material_emission,
        "Material emission e_cm is added unlit: none, orange, blue (§2.14.1)."),
    MAT("material_shininess", 384, 96, draw_material_shininess,
        "Specular exponent s_rm 0, 5, 40 and 128 (the range's ends included) (§2.14.1, "
        "§2.14.2)."),
    MAT("material_front_back", 128, 128, draw_material_front_back,
        "Separate GL_FRONT and GL_BACK materials (ambient, diffuse, specular, emission, "
        "shininess) with two-sided lighting on a bowl (§2.14.2, §2.14.1)."),
    MAT("material_in_begin_end", 128, 128, draw_material_in_begin_end,
        "glMaterial between glBegin and glEnd changes the front diffuse colour and shininess "
        "from the next vertex on, within one quad strip (§2.6.3, §2.14.2)."),
    MAT("material_ambient_and_diffuse", 288, 96, draw_material_ambient_and_diffuse,
        "glMaterial(GL_AMBIENT_AND_DIFFUSE) sets both material colours at once (§2.14.2)."),
    MAT("colormaterial_ambient", 192, 96, draw_colormaterial_ambient,
        "glColorMaterial(FRONT (left) | FRONT_AND_BACK (right), AMBIENT): the current colour "
        "tracks the ambient of the chosen faces only, on a two-sided bowl (§2.14.3)."),
    MAT("colormaterial_diffuse", 192, 96, draw_colormaterial_diffuse,
        "glColorMaterial(FRONT | FRONT_AND_BACK, DIFFUSE) on a two-sided bowl (§2.14.3)."),
    MAT("colormaterial_specular", 192, 96, draw_colormaterial_specular,
        "glColorMaterial(FRONT | FRONT_AND_BACK, SPECULAR) on a two-sided bowl (§2.14.3)."),
    MAT("colormaterial_emission", 192, 96, draw_colormaterial_emission,
        "glColorMaterial(FRONT | FRONT_AND_BACK, EMISSION) on a two-sided bowl (§2.14.3)."),
    MAT("colormaterial_ambient_and_diffuse", 192, 96, draw_colormaterial_ambient_and_diffuse,
        "glColorMaterial(FRONT | FRONT_AND_BACK, AMBIENT_AND_DIFFUSE), the default mode "
        "(§2.14.3)."),
    {.name = "colormaterial_back",
     .description =
         "glColorMaterial(GL_BACK, mode) for AMBIENT, DIFFUSE, SPECULAR, EMISSION and "
         "AMBIENT_AND_DIFFUSE: only the inside (back faces) tracks the colour (§2.14.3). Mesa 22 "
         "gets green and blue wrong here except for EMISSION, so the reference is drawn in two "
         "culled passes, back faces with glColorMaterial(FRONT_AND_BACK, mode).",
     .width = 400,
     .height = 80,
     .format = OSMESA_RGBA,
     .depth_bits = 24,
     .draw = draw_colormaterial_back,
     .clear = SCENE_BG,
     .reference_draw = reference_colormaterial_back},
    {.name = "colormaterial_back_direct",
     .description = "colormaterial_back as Mesa draws it directly: glColorMaterial(GL_BACK, "
                    "mode) for AMBIENT, DIFFUSE, SPECULAR, EMISSION, AMBIENT_AND_DIFFUSE "
                    "(§2.14.3).",
     .width = 400,
     .height = 80,
     .format = OSMESA_RGBA,
     .depth_bits = 24,
     .draw = draw_colormaterial_back,
     .clear = SCENE_BG,
     .deviation = "Mesa 22 lights back faces wrongly when their material comes from a vertex "
                  "attribute (glColorMaterial on GL_BACK alone, or glMaterial(GL_BACK) inside "
                  "glBegin/glEnd): green and blue are 0 on llvmpipe and wrong on softpipe, for "
                  "every mode but EMISSION. By §2.14.3 the inside of each bowl must equal the "
                  "inside drawn with glColorMaterial(GL_FRONT_AND_BACK, mode); utahgl follows "
                  "the specification, and colormaterial_back checks it against such a "
                  "reference."},
};
const int material_scene_count = sizeof material_scenes / sizeof material_scenes[0];
