// §2.8, tables 6.6-6.7: the client arrays, once.
// UTAHGL_CLIENT_ARRAY(enable enum, ArrayKind, pointer name)
// glEnableClientState/glDisableClientState set them, glIsEnabled reads them
// (glEnable of them is INVALID_ENUM), glGetPointerv returns the pointer.
// clang-format off
UTAHGL_CLIENT_ARRAY(GL_VERTEX_ARRAY, kVertexArray, GL_VERTEX_ARRAY_POINTER)
UTAHGL_CLIENT_ARRAY(GL_NORMAL_ARRAY, kNormalArray, GL_NORMAL_ARRAY_POINTER)
UTAHGL_CLIENT_ARRAY(GL_COLOR_ARRAY, kColorArray, GL_COLOR_ARRAY_POINTER)
UTAHGL_CLIENT_ARRAY(GL_TEXTURE_COORD_ARRAY, kTextureCoordArray, GL_TEXTURE_COORD_ARRAY_POINTER)
UTAHGL_CLIENT_ARRAY(GL_EDGE_FLAG_ARRAY, kEdgeFlagArray, GL_EDGE_FLAG_ARRAY_POINTER)
UTAHGL_CLIENT_ARRAY(GL_INDEX_ARRAY, kIndexArray, GL_INDEX_ARRAY_POINTER)
// clang-format on
