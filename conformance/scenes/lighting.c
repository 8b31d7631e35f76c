/* utahgl conformance suite: the lighting equation of §2.14.1 and the light model of §2.14.2.
 * Each parameter is varied across panels (one viewport each) of the same lit shape. */
#include "scene.h"
#include "shapes.h"

static void lit_begin(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
}

typedef void (*panel_setup)(int i);

/* n panels side by side, each a lit sphere; setup(i) runs after the camera is set, so the
 * lights it places are fixed in the world. */
static void sphere_row(int n, panel_setup setup) {
  lit_begin();
  for (int i = 0; i < n; ++i) {
    sc_panel(i, n, 1);
    sc_camera(3.2);
    setup(i);
    shape_sphere(1.0f, 40, 20, 0);
  }
}

/* n panels, each a grid seen from above at an angle (for spot lights and attenuation). */
static void floor_row(int n, panel_setup setup) {
  lit_begin();
  for (int i = 0; i < n; ++i) {
    sc_panel(i, n, 1);
    sc_camera(3.4);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    setup(i);
    shape_grid(-1.3f, -1.3f, 1.3f, 1.3f, 40, 40, 0);
  }
}

/* --- light_ambient ------------------------------------------------------------------------ */
static void ambient_setup(int i) {
  static const float amb[3][3] = {{0.0f, 0.0f, 0.0f}, {0.6f, 0.25f, 0.1f}, {0.1f, 0.3f, 0.7f}};
  sc_light4(GL_LIGHT0, GL_AMBIENT, amb[i][0], amb[i][1], amb[i][2], 1.0f);
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
  sc_light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
  sc_mat4(GL_FRONT, GL_AMBIENT, 0.9f, 0.8f, 0.7f, 1.0f);
}
static void draw_light_ambient(void) {
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (const GLfloat[4]){0.0f, 0.0f, 0.0f, 1.0f});
  sphere_row(3, ambient_setup);
}

/* --- light_diffuse ------------------------------------------------------------------------ */
static void diffuse_setup(int i) {
  static const float dif[3][3] = {{1.0f, 1.0f, 1.0f}, {1.0f, 0.45f, 0.2f}, {0.2f, 0.55f, 1.0f}};
  sc_light4(GL_LIGHT0, GL_DIFFUSE, dif[i][0], dif[i][1], dif[i][2], 1.0f);
  sc_light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.6f, 0.8f, 0.7f, 0.0f);
}
static void draw_light_diffuse(void) { sphere_row(3, diffuse_setup); }

/* --- light_specular ----------------------------------------------------------------------- */
static void specular_setup(int i) {
  static const float spe[3][3] = {{1.0f, 1.0f, 1.0f}, {1.0f, 0.8f, 0.2f}, {0.3f, 0.6f, 1.0f}};
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.35f, 0.35f, 0.35f, 1.0f);
  sc_light4(GL_LIGHT0, GL_SPECULAR, spe[i][0], spe[i][1], spe[i][2], 1.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1.0f, 0.0f);
  sc_mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
}
static void draw_light_specular(void) { sphere_row(3, specular_setup); }

/* --- light_directional -------------------------------------------------------------------- */
static void draw_light_directional(void) {
  static const float dir[3][3] = {{1.0f, 0.0f, 0.2f}, {0.0f, 1.0f, 1.0f}, {-1.0f, -1.0f, 0.5f}};
  lit_begin();
  sc_material_default(20.0f);
  for (int i = 0; i < 3; ++i) {
    sc_panel(i, 3, 1);
    sc_camera(4.0);
    sc_light4(GL_LIGHT0, GL_POSITION, dir[i][0], dir[i][1], dir[i][2], 0.0f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    shape_torus(1.0f, 0.42f, 48, 24, SHAPE_DOUBLE);
  }
}

/* --- light_positional --------------------------------------------------------------------- */
static void draw_light_positional(void) {
  lit_begin();
  sc_material_default(16.0f);
  /* A point light close above a wavy sheet. */
  sc_panel(0, 3, 1);
  sc_camera(3.4);
  glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.2f, 0.45f, 1.0f);
  shape_wave(0.15f, 3.0f, 40, 0);
  /* A point light close to a sphere, then the same point with w = 2. */
  sc_panel(1, 3, 1);
  sc_camera(3.2);
  sc_light4(GL_LIGHT0, GL_POSITION, 1.1f, 0.8f, 1.3f, 1.0f);
  shape_sphere(1.0f, 40, 20, 0);
  sc_panel(2, 3, 1);
  sc_camera(3.2);
  sc_light4(GL_LIGHT0, GL_POSITION, 2.2f, 1.6f, 2.6f, 2.0f);
  shape_sphere(1.0f, 40, 20, 0);
}

/* --- light_spot_direction ----------------------------------------------------------------- */
static void draw_light_spot_direction(void) {
  static const float col[3][3] = {{1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.3f, 0.3f, 1.0f}};
  static const float dir[3][3] = {{-0.6f, 0.5f, -1.0f}, {0.6f, 0.4f, -1.0f}, {0.0f, -0.6f, -1.0f}};
  lit_begin();
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (const GLfloat[4]){0.1f, 0.1f, 0.1f, 1.0f});
  sc_camera(3.6);
  glRotatef(-45.0f, 1.0f, 0.0f, 0.0f);
  for (int i = 0; i < 3; ++i) {
    GLenum l = GL_LIGHT0 + (GLenum)i;
    glEnable(l);
    sc_light4(l, GL_DIFFUSE, col[i][0], col[i][1], col[i][2], 1.0f);
    sc_light4(l, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    sc_light4(l, GL_POSITION, 0.0f, 0.0f, 1.2f, 1.0f);
    glLightfv(l, GL_SPOT_DIRECTION, dir[i]);
    glLightf(l, GL_SPOT_CUTOFF, 28.0f);
    glLightf(l, GL_SPOT_EXPONENT, 2.0f);
  }
  shape_grid(-1.4f, -1.4f, 1.4f, 1.4f, 56, 56, 0);
}

/* --- light_spot_exponent / light_spot_cutoff ---------------------------------------------- */
static void spot_common(void) {
  sc_light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 1.0f);
  sc_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.15f, 0.1f, -1.0f, 0.0f);
}
static void exponent_setup(int i) {
  static const float e[3] = {0.0f, 8.0f, 60.0f};
  spot_common();
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 55.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, e[i]);
}
static void draw_light_spot_exponent(void) { floor_row(3, exponent_setup); }

static void cutoff_setup(int i) {
  static const float c[3] = {18.0f, 40.0f, 180.0f};
  spot_common();
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, c[i]);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0f);
}
static void draw_light_spot_cutoff(void) { floor_row(3, cutoff_setup); }

/* --- light_atten_* ------------------------------------------------------------------------ */
static GLenum g_atten_pname;
static void atten_setup(int i) {
  static const float k[3][3] = {{0.5f, 1.0f, 2.5f}, {0.4f, 1.0f, 2.5f}, {0.5f, 1.5f, 4.0f}};
  int which = g_atten_pname == GL_CONSTANT_ATTENUATION ? 0
              : g_atten_pname == GL_LINEAR_ATTENUATION ? 1
                                                       : 2;
  sc_light4(GL_LIGHT0, GL_AMBIENT, 0.25f, 0.1f, 0.0f, 1.0f);
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.55f, 1.0f);
  sc_light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.3f, 0.5f, 1.0f);
  /* The other two coefficients stay at a small value so the frame is not saturated. */
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, which == 0 ? k[0][i] : 0.2f);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, which == 1 ? k[1][i] : 0.0f);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, which == 2 ? k[2][i] : 0.0f);
}
static void draw_light_atten_constant(void) {
  g_atten_pname = GL_CONSTANT_ATTENUATION;
  floor_row(3, atten_setup);
}
static void draw_light_atten_linear(void) {
  g_atten_pname = GL_LINEAR_ATTENUATION;
  floor_row(3, atten_setup);
}
static void draw_light_atten_quadratic(void) {
  g_atten_pname = GL_QUADRATIC_ATTENUATION;
  floor_row(3, atten_setup);
}

/* --- light_eight -------------------------------------------------------------------------- */
static void draw_light_eight(void) {
  static const float pos[8][4] = {{-1.0f, 0.0f, 0.3f, 0.0f}, {1.0f, 0.0f, 0.3f, 0.0f},
                                  {0.0f, 1.0f, 0.4f, 0.0f},  {0.0f, -1.0f, 0.4f, 0.0f},
                                  {1.4f, 1.4f, 1.4f, 1.0f},  {-1.4f, -1.4f, 1.4f, 1.0f},
                                  {0.0f, 0.0f, 2.5f, 1.0f},  {-1.5f, 1.5f, 0.5f, 1.0f}};
  static const float col[8][3] = {{0.5f, 0.0f, 0.0f}, {0.0f, 0.4f, 0.0f}, {0.0f, 0.0f, 0.6f},
                                  {0.4f, 0.4f, 0.0f}, {0.0f, 0.4f, 0.4f}, {0.4f, 0.0f, 0.4f},
                                  {0.3f, 0.3f, 0.3f}, {0.6f, 0.3f, 0.1f}};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  sc_camera(3.2);
  sc_material_default(24.0f);
  for (int i = 0; i < 8; ++i) {
    GLenum l = GL_LIGHT0 + (GLenum)i;
    glEnable(l);
    sc_light4(l, GL_DIFFUSE, col[i][0], col[i][1], col[i][2], 1.0f);
    sc_light4(l, GL_SPECULAR, col[i][0], col[i][1], col[i][2], 1.0f);
    glLightfv(l, GL_POSITION, pos[i]);
  }
  /* Light 7 is a spot aimed at the sphere's upper left. */
  sc_light4(GL_LIGHT7, GL_SPOT_DIRECTION, 1.0f, -1.0f, -0.3f, 0.0f);
  glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 25.0f);
  glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 4.0f);
  shape_sphere(1.0f, 48, 24, 0);
}

/* --- light_fixed_world / light_moves_with_eye --------------------------------------------- */
static void world_objects(void) {
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.7f, 0.6f, 1.0f);
  shape_grid(-2.0f, -2.0f, 2.0f, 2.0f, 32, 32, 0);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.3f, 1.0f);
  glPushMatrix();
  glTranslatef(-0.7f, -0.5f, 0.5f);
  shape_sphere(0.5f, 32, 16, 0);
  glPopMatrix();
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.6f, 0.9f, 1.0f);
  glPushMatrix();
  glTranslatef(0.8f, 0.4f, 0.6f);
  shape_sphere(0.6f, 32, 16, 0);
  glPopMatrix();
}
static void draw_light_world_or_eye(int fixed_in_world) {
  static const double eye[2][3] = {{0.0, -4.5, 3.5}, {4.0, 2.0, 3.5}};
  lit_begin();
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
  for (int i = 0; i < 2; ++i) {
    sc_panel(i, 2, 1);
    sc_camera(0.0);
    if (!fixed_in_world) {
      /* Identity modelview: the light is given in eye coordinates, up and left of the eye. */
      sc_light4(GL_LIGHT0, GL_POSITION, -1.5f, 1.5f, 0.0f, 1.0f);
    }
    sc_look_at(eye[i][0], eye[i][1], eye[i][2], 0.0, 0.0, 0.3, 0.0, 0.0, 1.0);
    if (fixed_in_world) {
      /* After the viewing transform: the light stays at the same world point. */
      sc_light4(GL_LIGHT0, GL_POSITION, 1.5f, -1.0f, 2.0f, 1.0f);
    }
    world_objects();
  }
}
static void draw_light_fixed_world(void) { draw_light_world_or_eye(1); }
static void draw_light_moves_with_eye(void) { draw_light_world_or_eye(0); }

/* --- light_local_viewer ------------------------------------------------------------------- */
static void draw_light_local_viewer(void) {
  lit_begin();
  sc_light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.5f, 1.0f, 0.0f);
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.3f, 0.3f, 0.4f, 1.0f);
  sc_light4(GL_LIGHT0, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
  sc_mat4(GL_FRONT, GL_SPECULAR, 1.0f, 0.9f, 0.7f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  for (int i = 0; i < 2; ++i) {
    sc_panel(i, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, i);
    sc_camera(3.0);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    shape_grid(-1.2f, -1.2f, 1.2f, 1.2f, 40, 40, 0);
    glTranslatef(0.45f, 0.3f, 0.4f);
    shape_sphere(0.35f, 32, 16, 0);
  }
}

/* --- light_two_sided ---------------------------------------------------------------------- */
static void draw_light_two_sided(void) {
  lit_begin();
  sc_light4(GL_LIGHT0, GL_POSITION, 0.2f, 1.0f, 0.8f, 0.0f);
  sc_material_default(20.0f);
  for (int i = 0; i < 2; ++i) {
    sc_panel(i, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1 - i);
    sc_camera(3.4);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    shape_bowl(1.0f, 40, 12, 0);
  }
}

/* --- light_separate_specular -------------------------------------------------------------- */
static void draw_light_separate_specular(void) {
  lit_begin();
  sc_light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.5f, 0.4f, 1.0f);
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 1.0f, 1.0f);
  /* A negative emission makes the primary colour negative over part of the sphere, so
   * clamping it before (separate) or after (single) adding the specular term differs. */
  sc_mat4(GL_FRONT, GL_EMISSION, -0.7f, -0.55f, -0.45f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 6.0f);
  for (int i = 0; i < 2; ++i) {
    sc_panel(i, 2, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  i == 0 ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
    sc_camera(3.2);
    shape_sphere(1.0f, 40, 20, 0);
  }
}

/* --- light_global_ambient ----------------------------------------------------------------- */
static void global_setup(int i) {
  static const float ga[3][3] = {{0.0f, 0.0f, 0.0f}, {0.2f, 0.2f, 0.2f}, {0.5f, 0.25f, 0.6f}};
  if (i != 1)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (const GLfloat[4]){ga[i][0], ga[i][1], ga[i][2], 1.0f});
  sc_light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
  sc_light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.5f, 0.6f, 0.0f);
  sc_mat4(GL_FRONT, GL_AMBIENT, 0.4f, 0.9f, 0.6f, 1.0f);
}
static void draw_light_global_ambient(void) {
  /* Panel 1 keeps the default global ambient (0.2, 0.2, 0.2, 1); panel 2 is drawn after
   * panel 0 changed it, so panel 1 must come first. */
  lit_begin();
  static const int order[3] = {1, 0, 2};
  for (int k = 0; k < 3; ++k) {
    int i = order[k];
    sc_panel(i, 3, 1);
    sc_camera(3.2);
    global_setup(i);
    shape_sphere(1.0f, 40, 20, 0);
  }
}

#define LIT(nm, w, h, fn, desc)                                                      \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene lighting_scenes[] = {
    LIT("light_ambient", 288, 96, draw_light_ambient,
        "Light ambient colour a_cli times material ambient is added over the whole sphere, lit or "
        "not (§2.14.1); panels: light ambient black, orange, blue, no global ambient."),
    LIT("light_diffuse", 288, 96, draw_light_diffuse,
        "Diffuse term (n.VP) d_cm d_cli with a directional light of three diffuse colours "
        "(§2.14.1)."),
    LIT("light_specular", 288, 96, draw_light_specular,
        "Specular term (n.h)^s s_cm s_cli for three light specular colours, shininess 12 "
        "(§2.14.1)."),
    LIT("light_directional", 288, 96, draw_light_directional,
        "Directional lights (position w = 0) from three directions on a torus (§2.14.1: VP is "
        "the position's direction)."),
    LIT("light_positional", 288, 96, draw_light_positional,
        "Positional lights (w != 0) close to a wavy sheet and a sphere; the last panel gives the "
        "same point with w = 2 (§2.14.1)."),
    LIT("light_spot_direction", 128, 128, draw_light_spot_direction,
        "Three spot lights from one point aimed in different directions at a floor: spot "
        "direction is transformed by the modelview's upper 3x3 (§2.14.1, §2.14.2)."),
    LIT("light_spot_exponent", 288, 96, draw_light_spot_exponent,
        "Spot exponent 0, 8 and 60 with cutoff 55 on a floor: (-VP.s)^exponent (§2.14.1)."),
    LIT("light_spot_cutoff", 288, 96, draw_light_spot_cutoff,
        "Spot cutoff 18, 40 and 180 (not a spot): zero light outside the cone, evaluated per "
        "vertex (§2.14.1)."),
    LIT("light_atten_constant", 288, 96, draw_light_atten_constant,
        "Constant attenuation k0 = 0.5, 1, 2.5 of a positional light, ambient included "
        "(§2.14.1)."),
    LIT("light_atten_linear", 288, 96, draw_light_atten_linear,
        "Linear attenuation k1 = 0.4, 1, 2.5 over a floor: 1/(k0 + k1 d) (§2.14.1)."),
    LIT("light_atten_quadratic", 288, 96, draw_light_atten_quadratic,
        "Quadratic attenuation k2 = 0.5, 1.5, 4 over a floor: 1/(k0 + k2 d^2) (§2.14.1)."),
    LIT("light_eight", 128, 128, draw_light_eight,
        "Eight lights at once (GL_MAX_LIGHTS = 8): directional, positional and one spot, each "
        "coloured, summed per §2.14.1."),
    LIT("light_fixed_world", 256, 128, draw_light_fixed_world,
        "A light given after the viewing transform stays fixed in the world when the eye moves "
        "(§2.14.2: positions are transformed by the current modelview)."),
    LIT("light_moves_with_eye", 256, 128, draw_light_moves_with_eye,
        "A light given with identity modelview moves with the eye (a headlight) (§2.14.2)."),
    LIT("light_local_viewer", 256, 128, draw_light_local_viewer,
        "GL_LIGHT_MODEL_LOCAL_VIEWER false (left: v = (0,0,1)) versus true (right: v towards the "
        "eye) on a floor and a sphere (§2.14.1)."),
    LIT("light_two_sided", 256, 128, draw_light_two_sided,
        "GL_LIGHT_MODEL_TWO_SIDE on (left: back faces lit with flipped normals) and off (right) "
        "for the inside of a bowl (§2.14.1, §2.14.3)."),
    LIT("light_separate_specular", 256, 128, draw_light_separate_specular,
        "GL_LIGHT_MODEL_COLOR_CONTROL SINGLE_COLOR (left) vs SEPARATE_SPECULAR_COLOR (right) with "
        "negative emission: primary and secondary colours are clamped separately (§2.14.1, "
        "§3.9)."),
    LIT("light_global_ambient", 288, 96, draw_light_global_ambient,
        "GL_LIGHT_MODEL_AMBIENT a_cs times material ambient: black, the default 0.2, purple "
        "(§2.14.1)."),
};
const int lighting_scene_count = sizeof lighting_scenes / sizeof lighting_scenes[0];
