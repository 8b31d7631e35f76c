// §5.4: every command a display list can hold, once. Each row
//   UTAHGL_LIST_OP(name, kKeeps, (parameters))
// gives the stored arguments (as the entry point converted them: glVertex3sv
// and its siblings all store one `vertex`) and names the hook
//   void exec_<name>(Context&, parameters)
// that executes the command, defined next to its entry points. From this table
// api/lists.h makes the op enum, the argument storage, the recording and the
// replay. To make a command listable: add its row, write exec_<name> (validation
// included: errors of compiled commands arise when the list executes) and let
// the entry point say UTAHGL_LISTED(name, arguments...). kChanges marks the
// commands that may change the current values of table 6.5 (EvalCoord does
// not: §5.1). Commands without a row execute at once, also while a list is being defined, as §5.4
// requires of the Get, Gen, Delete and Is commands, pixel store, client state and pointers,
// ReadPixels, Flush, Finish, RenderMode, Feedback/SelectBuffer, buffer objects and
// Gen/Delete/Is/GetQuery.
// So do the weak fallbacks of api/unimplemented.cpp: a command not implemented
// yet fails at once, also while a list is being defined, and is not compiled.
// clang-format off

// §2.6-2.10: Begin/End and the vertex commands (one row per sink).
UTAHGL_LIST_OP(begin, kKeeps, (GLenum mode))
UTAHGL_LIST_OP(end, kKeeps, ())
UTAHGL_LIST_OP(vertex, kKeeps, (const glm::vec4& position))
UTAHGL_LIST_OP(normal, kChanges, (const glm::vec3& normal))
UTAHGL_LIST_OP(color, kChanges, (const glm::vec4& color))
UTAHGL_LIST_OP(secondary_color, kChanges, (const glm::vec4& color))
UTAHGL_LIST_OP(tex_coord, kChanges, (GLenum target, const glm::vec4& coords))  // TexCoord: TEXTURE0
UTAHGL_LIST_OP(index, kChanges, (float index))
UTAHGL_LIST_OP(edge_flag, kChanges, (bool flag))
UTAHGL_LIST_OP(fog_coord, kChanges, (float coord))
UTAHGL_LIST_OP(rect, kKeeps, (float x1, float y1, float x2, float y2))

// §2.11: matrices, viewport, depth range.
UTAHGL_LIST_OP(matrix_mode, kKeeps, (GLenum mode))
UTAHGL_LIST_OP(load_identity, kKeeps, ())
UTAHGL_LIST_OP(load_matrix, kKeeps, (const glm::mat4& m))
UTAHGL_LIST_OP(mult_matrix, kKeeps, (const glm::mat4& m))
UTAHGL_LIST_OP(rotate, kKeeps, (float angle, float x, float y, float z))
UTAHGL_LIST_OP(translate, kKeeps, (float x, float y, float z))
UTAHGL_LIST_OP(scale, kKeeps, (float x, float y, float z))
UTAHGL_LIST_OP(frustum, kKeeps, (double l, double r, double b, double t, double n, double f))
UTAHGL_LIST_OP(ortho, kKeeps, (double l, double r, double b, double t, double n, double f))
UTAHGL_LIST_OP(push_matrix, kKeeps, ())
UTAHGL_LIST_OP(pop_matrix, kKeeps, ())
UTAHGL_LIST_OP(viewport, kKeeps, (GLint x, GLint y, GLsizei width, GLsizei height))
UTAHGL_LIST_OP(depth_range, kKeeps, (double n, double f))

// §2.14: lighting; `scalar` marks the glLightf-style forms, which take fewer names.
UTAHGL_LIST_OP(light, kKeeps, (GLenum light, GLenum pname, const glm::vec4& params, bool scalar))
UTAHGL_LIST_OP(light_model, kKeeps, (GLenum pname, const glm::vec4& params, bool scalar))
UTAHGL_LIST_OP(material, kKeeps, (GLenum face, GLenum pname, const glm::vec4& params, bool scalar))
UTAHGL_LIST_OP(color_material, kKeeps, (GLenum face, GLenum mode))
UTAHGL_LIST_OP(shade_model, kKeeps, (GLenum mode))

// §3-4 and §5.6: enables, hints, rasterization and whole-framebuffer state.
UTAHGL_LIST_OP(enable, kKeeps, (GLenum cap, bool on))
UTAHGL_LIST_OP(hint, kKeeps, (GLenum target, GLenum mode))
UTAHGL_LIST_OP(point_size, kKeeps, (float size))
UTAHGL_LIST_OP(point_parameter, kKeeps, (GLenum pname, const glm::vec3& params, bool scalar))
UTAHGL_LIST_OP(line_width, kKeeps, (float width))
UTAHGL_LIST_OP(line_stipple, kKeeps, (GLint factor, GLushort pattern))
UTAHGL_LIST_OP(cull_face, kKeeps, (GLenum mode))
UTAHGL_LIST_OP(front_face, kKeeps, (GLenum mode))
UTAHGL_LIST_OP(polygon_mode, kKeeps, (GLenum face, GLenum mode))
UTAHGL_LIST_OP(polygon_offset, kKeeps, (float factor, float units))
UTAHGL_LIST_OP(polygon_stipple, kKeeps, (const std::array<uint32_t, 32>& pattern))
UTAHGL_LIST_OP(sample_coverage, kKeeps, (float value, bool invert))
UTAHGL_LIST_OP(clip_plane, kKeeps, (GLenum plane, const glm::dvec4& equation))
UTAHGL_LIST_OP(depth_func, kKeeps, (GLenum func))
UTAHGL_LIST_OP(depth_mask, kKeeps, (GLboolean flag))
UTAHGL_LIST_OP(color_mask, kKeeps, (GLboolean r, GLboolean g, GLboolean b, GLboolean a))
UTAHGL_LIST_OP(clear_color, kKeeps, (float r, float g, float b, float a))
UTAHGL_LIST_OP(clear_depth, kKeeps, (double depth))
UTAHGL_LIST_OP(clear_index, kKeeps, (float index))
UTAHGL_LIST_OP(index_mask, kKeeps, (GLuint mask))
UTAHGL_LIST_OP(stencil_func, kKeeps, (GLenum func, GLint ref, GLuint mask))
UTAHGL_LIST_OP(stencil_op, kKeeps, (GLenum sfail, GLenum dpfail, GLenum dppass))
UTAHGL_LIST_OP(stencil_mask, kKeeps, (GLuint mask))
UTAHGL_LIST_OP(clear_stencil, kKeeps, (GLint s))
UTAHGL_LIST_OP(clear, kKeeps, (GLbitfield mask))
UTAHGL_LIST_OP(scissor, kKeeps, (GLint x, GLint y, GLsizei width, GLsizei height))
UTAHGL_LIST_OP(alpha_func, kKeeps, (GLenum func, float ref))
UTAHGL_LIST_OP(blend_func_separate, kKeeps, (GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha))
UTAHGL_LIST_OP(blend_equation, kKeeps, (GLenum mode))
UTAHGL_LIST_OP(blend_color, kKeeps, (float r, float g, float b, float a))
UTAHGL_LIST_OP(logic_op, kKeeps, (GLenum opcode))
UTAHGL_LIST_OP(fog, kKeeps, (GLenum pname, const glm::vec4& params, bool scalar))
UTAHGL_LIST_OP(clear_accum, kKeeps, (float r, float g, float b, float a))
UTAHGL_LIST_OP(accum, kKeeps, (GLenum op, float value))
UTAHGL_LIST_OP(draw_buffer, kKeeps, (GLenum buf))
UTAHGL_LIST_OP(read_buffer, kKeeps, (GLenum src))

// §5.1: evaluators. Map keeps its control points, copied when it is compiled.
UTAHGL_LIST_OP(map1, kKeeps, (GLenum target, float u1, float u2, GLint stride, GLint order, const std::vector<float>& points))
UTAHGL_LIST_OP(map2, kKeeps, (GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2, GLint vstride, GLint vorder, const std::vector<float>& points))
UTAHGL_LIST_OP(eval_coord1, kKeeps, (float u))
UTAHGL_LIST_OP(eval_coord2, kKeeps, (float u, float v))
UTAHGL_LIST_OP(eval_point1, kKeeps, (GLint i))
UTAHGL_LIST_OP(eval_point2, kKeeps, (GLint i, GLint j))
UTAHGL_LIST_OP(eval_mesh1, kKeeps, (GLenum mode, GLint i1, GLint i2))
UTAHGL_LIST_OP(eval_mesh2, kKeeps, (GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2))
UTAHGL_LIST_OP(map_grid1, kKeeps, (GLint un, float u1, float u2))
UTAHGL_LIST_OP(map_grid2, kKeeps, (GLint un, float u1, float u2, GLint vn, float v1, float v2))

// §2.13 and §3.7: the raster position and bitmaps; Bitmap keeps its image,
// unpacked when it is compiled (rows of ceil(width / 8) bytes, MSB first).
UTAHGL_LIST_OP(raster_pos, kKeeps, (const glm::vec4& position))
UTAHGL_LIST_OP(window_pos, kKeeps, (const glm::vec3& position))
UTAHGL_LIST_OP(bitmap, kKeeps, (GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove, const std::vector<uint8_t>& image))

// §3.6.3-3.6.5 and §4.3: pixel transfer, maps and zoom; DrawPixels keeps its
// image unpacked when it is compiled (before transfer), CopyPixels reads at execution.
UTAHGL_LIST_OP(pixel_transfer, kKeeps, (GLenum pname, double value))
UTAHGL_LIST_OP(pixel_map, kKeeps, (GLenum map, GLsizei size, const std::vector<float>& values))
UTAHGL_LIST_OP(pixel_zoom, kKeeps, (float x, float y))
UTAHGL_LIST_OP(draw_pixels, kKeeps, (GLsizei width, GLsizei height, GLenum format, GLenum type, const std::shared_ptr<const PixelGroups>& image))
UTAHGL_LIST_OP(copy_pixels, kKeeps, (GLint x, GLint y, GLsizei width, GLsizei height, GLenum type))

// §3.8.1-3.8.2 (api/texture_image.cpp): texture images, `dims` 1, 2 or 3 for
// the TexImage1D/2D/3D forms. TexImage and TexSubImage keep their images
// unpacked when they are compiled (before transfer, stacked image after image;
// null: no data); the Copy commands read the framebuffer at execution; proxy
// targets execute at once and are not compiled (§5.4).
UTAHGL_LIST_OP(tex_image, kKeeps, (GLenum target, GLint dims, GLint level, GLint internal_format, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format, GLenum type, const std::shared_ptr<const PixelGroups>& image))
UTAHGL_LIST_OP(tex_sub_image, kKeeps, (GLenum target, GLint dims, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type, const std::shared_ptr<const PixelGroups>& image))
UTAHGL_LIST_OP(copy_tex_image, kKeeps, (GLenum target, GLint dims, GLint level, GLenum internal_format, GLint x, GLint y, GLsizei width, GLsizei height, GLint border))
UTAHGL_LIST_OP(copy_tex_sub_image, kKeeps, (GLenum target, GLint dims, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width, GLsizei height))
// §3.8.3 (api/texture_compressed.cpp): CompressedTexImage and
// CompressedTexSubImage. No specific compressed format exists, so every call
// fails when it executes and its data is never read: none is kept.
UTAHGL_LIST_OP(compressed_tex_image, kKeeps, (GLenum target, GLint dims, GLint level, GLenum internal_format, GLsizei width, GLsizei height, GLsizei depth, GLint border, GLsizei image_size))
UTAHGL_LIST_OP(compressed_tex_sub_image, kKeeps, (GLenum target, GLint dims, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLsizei image_size))

// §5.2-5.3: the name stack and feedback pass-through (RenderMode and the
// buffer commands execute at once).
UTAHGL_LIST_OP(init_names, kKeeps, ())
UTAHGL_LIST_OP(load_name, kKeeps, (GLuint name))
UTAHGL_LIST_OP(push_name, kKeeps, (GLuint name))
UTAHGL_LIST_OP(pop_name, kKeeps, ())
UTAHGL_LIST_OP(pass_through, kKeeps, (float token))

// §4.1.6: occlusion queries (Gen, Delete, Is and GetQuery execute at once).
UTAHGL_LIST_OP(begin_query, kKeeps, (GLenum target, GLuint id))
UTAHGL_LIST_OP(end_query, kKeeps, (GLenum target))

// §3.8.12-3.8.13, §2.11.4, §2.7: texture objects (GenTextures, DeleteTextures,
// IsTexture and AreTexturesResident execute at once), parameters, environments,
// coordinate generation and the active unit; `scalar` marks the glTexParameterf-style
// forms. BindTexture keeps the name, so a list binds whatever it names when it runs.
UTAHGL_LIST_OP(active_texture, kKeeps, (GLenum texture))
UTAHGL_LIST_OP(bind_texture, kKeeps, (GLenum target, GLuint texture))
UTAHGL_LIST_OP(prioritize_textures, kKeeps, (GLsizei n, const std::vector<GLuint>& textures, const std::vector<float>& priorities))
UTAHGL_LIST_OP(tex_parameter, kKeeps, (GLenum target, GLenum pname, const glm::vec4& params, bool scalar))
UTAHGL_LIST_OP(tex_env, kKeeps, (GLenum target, GLenum pname, const glm::vec4& params, bool scalar))
UTAHGL_LIST_OP(tex_gen, kKeeps, (GLenum coord, GLenum pname, const glm::dvec4& params, bool scalar))

// §5.4: lists calling lists; names offset by LIST_BASE when they execute.
UTAHGL_LIST_OP(call_list, kChanges, (GLuint list))
UTAHGL_LIST_OP(call_lists, kChanges, (GLsizei n, GLenum type, const std::vector<GLuint>& lists))
UTAHGL_LIST_OP(list_base, kKeeps, (GLuint base))

// §6.1.14: the server attribute stack; PopAttrib may restore the current values.
UTAHGL_LIST_OP(push_attrib, kKeeps, (GLbitfield mask))
UTAHGL_LIST_OP(pop_attrib, kChanges, ())

// What compiling makes of geometry (api/lists.cpp): an array draw's errors,
// which arise at execution, and one prebuilt batch per Begin/End sequence or
// array draw, drawn as glEnd draws.
UTAHGL_LIST_OP(array_draw, kKeeps, (GLenum error))
UTAHGL_LIST_OP(draw, kKeeps, (const std::unique_ptr<PrebuiltDraw>& draw))
// clang-format on
