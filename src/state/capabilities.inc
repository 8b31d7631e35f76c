// §2.14, §3, §4 and table 6.x: everything glEnable/glDisable/glIsEnabled name.
// UTAHGL_CAP(enum, field of Context, dirty bits the change raises)
// clang-format off
UTAHGL_CAP(GL_LIGHTING, lighting.lighting, kDirtyLighting)
UTAHGL_CAP(GL_COLOR_MATERIAL, lighting.color_material, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT0, lighting.light[0].enabled, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT1, lighting.light[1].enabled, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT2, lighting.light[2].enabled, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT3, lighting.light[3].enabled, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT4, lighting.light[4].enabled, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT5, lighting.light[5].enabled, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT6, lighting.light[6].enabled, kDirtyLighting)
UTAHGL_CAP(GL_LIGHT7, lighting.light[7].enabled, kDirtyLighting)
UTAHGL_CAP(GL_NORMALIZE, transform.normalize, kDirtyMatrices)
UTAHGL_CAP(GL_RESCALE_NORMAL, transform.rescale_normal, kDirtyMatrices)
UTAHGL_CAP(GL_CULL_FACE, polygon.cull_face, kDirtyFragment)
UTAHGL_CAP(GL_DEPTH_TEST, depth.depth_test, kDirtyFragment)
UTAHGL_CAP(GL_DITHER, color_buffer.dither, kDirtyFragment)
// clang-format on
