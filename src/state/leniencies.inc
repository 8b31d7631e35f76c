// Mesa's harmless leniencies: calls GL 1.5 makes an error that Mesa (and the
// vendor drivers) accept with one plain meaning. utahgl does what Mesa does
// unless UTAHGL_STRICT=1, which restores the spec's error for each. One table
// for the strict switch (state/leniency.h), the tests (tests/api/leniency_test.cpp)
// and the README table, which a test compares with these rows.
// UTAHGL_LENIENCY(id, section, rule relaxed, what utahgl does by default, what UTAHGL_STRICT=1 does)
// clang-format off
UTAHGL_LENIENCY(kEnableClientArray, "§2.8",
    "glEnable / glDisable take no client array (VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY, INDEX_ARRAY, TEXTURE_COORD_ARRAY, EDGE_FLAG_ARRAY, FOG_COORDINATE_ARRAY, SECONDARY_COLOR_ARRAY)",
    "as glEnableClientState / glDisableClientState (TEXTURE_COORD_ARRAY of the client active unit); compiled into display lists as Mesa does",
    "INVALID_ENUM")
UTAHGL_LENIENCY(kScalarLight, "§2.14.2",
    "glLight{if} take no vector parameter (AMBIENT, DIFFUSE, SPECULAR, POSITION, SPOT_DIRECTION)",
    "as glLight{if}v with (v, 0, 0, 0): integer colours mapped as the iv form maps them",
    "INVALID_ENUM")
UTAHGL_LENIENCY(kScalarLightModel, "§2.14.2",
    "glLightModel{if} take no vector parameter (LIGHT_MODEL_AMBIENT)",
    "as glLightModel{if}v with (v, 0, 0, 0): an integer mapped as the iv form maps it",
    "INVALID_ENUM")
UTAHGL_LENIENCY(kScalarTexGen, "§2.11.4",
    "glTexGen{ifd} take no plane (OBJECT_PLANE, EYE_PLANE)",
    "as glTexGen{ifd}v with the plane (v, 0, 0, 0)",
    "INVALID_ENUM")
UTAHGL_LENIENCY(kScalarTexEnv, "§3.8.13",
    "glTexEnv{if} take no TEXTURE_ENV_COLOR",
    "the colour (v, 0, 0, 0), an integer converted as a float (not mapped), then clamped to [0, 1]",
    "INVALID_ENUM")
UTAHGL_LENIENCY(kScalarFog, "§3.10",
    "glFog{if} take no FOG_COLOR",
    "the colour (v, 0, 0, 0), an integer converted as a float (not mapped), then clamped to [0, 1]",
    "INVALID_ENUM")
UTAHGL_LENIENCY(kScalarPointParameter, "§3.3",
    "glPointParameter{if} take no POINT_DISTANCE_ATTENUATION",
    "the coefficients (v, 0, 0)",
    "INVALID_ENUM")
UTAHGL_LENIENCY(kEglRenderableType, "EGL 1.5 §3.4.1",
    "eglChooseConfig matches every bit of EGL_RENDERABLE_TYPE and EGL_CONFORMANT (default EGL_OPENGL_ES_BIT), and utahgl's configurations render OpenGL only",
    "only the EGL_OPENGL_BIT of the request counts, as every configuration of Mesa's has the OpenGL ES bits too (xscreensaver's hacks ask for EGL_OPENGL_ES_BIT, then bind OpenGL)",
    "no configuration for a request with another API's bit, or none")
// clang-format on
