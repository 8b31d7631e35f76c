// §2.14, §3, §4 and table 6.x: everything glEnable/glDisable/glIsEnabled name.
// UTAHGL_CAP(enum, field of Context)
// clang-format off
UTAHGL_CAP(GL_LIGHTING, lighting.lighting)
UTAHGL_CAP(GL_COLOR_MATERIAL, lighting.color_material)
UTAHGL_CAP(GL_LIGHT0, lighting.light[0].enabled)
UTAHGL_CAP(GL_LIGHT1, lighting.light[1].enabled)
UTAHGL_CAP(GL_LIGHT2, lighting.light[2].enabled)
UTAHGL_CAP(GL_LIGHT3, lighting.light[3].enabled)
UTAHGL_CAP(GL_LIGHT4, lighting.light[4].enabled)
UTAHGL_CAP(GL_LIGHT5, lighting.light[5].enabled)
UTAHGL_CAP(GL_LIGHT6, lighting.light[6].enabled)
UTAHGL_CAP(GL_LIGHT7, lighting.light[7].enabled)
UTAHGL_CAP(GL_NORMALIZE, transform.normalize)
UTAHGL_CAP(GL_RESCALE_NORMAL, transform.rescale_normal)
UTAHGL_CAP(GL_CULL_FACE, polygon.cull_face)
UTAHGL_CAP(GL_DEPTH_TEST, depth.depth_test)
UTAHGL_CAP(GL_DITHER, color_buffer.dither)
// clang-format on
