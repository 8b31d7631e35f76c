#!/usr/bin/env python3
"""Generate include/GL/gl.h, include/GL/glext.h, the command table and the
extension aliases from the Khronos registry (Debian package khronos-api:
/usr/share/khronos-api/gl.xml).

The headers follow Mesa's split so legacy code compiles unchanged: gl.h holds
GL 1.0-1.3 and ARB_multitexture, glext.h holds GL 1.2-1.5 and the extensions
utahgl implements (prototypes under GL_GLEXT_PROTOTYPES).

Usage: glgen.py [--registry gl.xml] [--out DIR]   (DIR defaults to the repo)
"""
import argparse
import os
import xml.etree.ElementTree as ET

GL_H_FEATURES = ["GL_VERSION_1_0", "GL_VERSION_1_1", "GL_VERSION_1_2", "GL_VERSION_1_3"]
GL_H_EXTENSIONS = ["GL_ARB_multitexture"]
GLEXT_FEATURES = ["GL_VERSION_1_2", "GL_VERSION_1_3", "GL_VERSION_1_4", "GL_VERSION_1_5"]
# Extensions utahgl implements (and lists in GL_EXTENSIONS); extend as they land.
# Each is core GL 1.x state and behaviour under other names: its commands are
# exported as aliases of the core commands the registry names, or, for
# EXT_vertex_array's pointer commands, of the core command without their
# `count` parameter, which the core arrays do not keep (DROPPED_PARAMS).
# EXT_texture_object's Gen, Delete, Is and AreResident commands are no aliases
# in the registry (their GLX protocol differs) but are the core commands here,
# as in Mesa: an EXT command whose core namesake takes the same parameters is.
GLEXT_EXTENSIONS = ["GL_ARB_depth_texture", "GL_ARB_multisample", "GL_ARB_occlusion_query",
                    "GL_ARB_point_parameters", "GL_ARB_shadow",
                    "GL_ARB_texture_border_clamp", "GL_ARB_texture_compression",
                    "GL_ARB_texture_cube_map",
                    "GL_ARB_texture_env_add", "GL_ARB_texture_env_combine",
                    "GL_ARB_texture_env_crossbar", "GL_ARB_texture_env_dot3",
                    "GL_ARB_texture_mirrored_repeat", "GL_ARB_transpose_matrix",
                    "GL_ARB_vertex_buffer_object", "GL_ARB_window_pos",
                    "GL_EXT_abgr", "GL_EXT_bgra", "GL_EXT_blend_color", "GL_EXT_blend_func_separate",
                    "GL_EXT_blend_minmax", "GL_EXT_blend_subtract",
                    "GL_EXT_copy_texture", "GL_EXT_draw_range_elements",
                    "GL_EXT_fog_coord", "GL_EXT_multi_draw_arrays",
                    "GL_EXT_packed_pixels", "GL_EXT_point_parameters",
                    "GL_EXT_rescale_normal", "GL_EXT_secondary_color",
                    "GL_EXT_separate_specular_color", "GL_EXT_shadow_funcs",
                    "GL_EXT_stencil_wrap", "GL_EXT_subtexture", "GL_EXT_texture",
                    "GL_EXT_texture3D", "GL_EXT_texture_cube_map",
                    "GL_EXT_texture_env_add", "GL_EXT_texture_env_combine",
                    "GL_EXT_texture_lod_bias", "GL_EXT_texture_object",
                    "GL_EXT_vertex_array", "GL_IBM_texture_mirrored_repeat",
                    "GL_INGR_blend_func_separate", "GL_NV_blend_square",
                    "GL_NV_texgen_reflection",
                    "GL_SGIS_generate_mipmap", "GL_SGIS_texture_border_clamp",
                    "GL_SGIS_texture_edge_clamp", "GL_SGIS_texture_lod"]
# Names the registry lacks that Mesa, GLEW and vendor drivers use for a GL 1.x feature:
# GL_EXT_texture_edge_clamp is SGIS_texture_edge_clamp (CLAMP_TO_EDGE, 0x812F, core in 1.2).
UNREGISTERED_EXTENSIONS = ["GL_EXT_texture_edge_clamp"]
# Everything GL_EXTENSIONS names: gl.h's extensions (Mesa's split) and glext.h's.
IMPLEMENTED_EXTENSIONS = sorted(GL_H_EXTENSIONS + GLEXT_EXTENSIONS)
ADVERTISED_EXTENSIONS = sorted(IMPLEMENTED_EXTENSIONS + UNREGISTERED_EXTENSIONS)
# The entry points the library exports (every GL 1.x command).
EXPORTED_FEATURES = ["GL_VERSION_1_0", "GL_VERSION_1_1", "GL_VERSION_1_2",
                     "GL_VERSION_1_3", "GL_VERSION_1_4", "GL_VERSION_1_5"]

BASIC_TYPES = """typedef unsigned int GLenum;
typedef unsigned char GLboolean;
typedef unsigned int GLbitfield;
typedef void GLvoid;
typedef signed char GLbyte;
typedef short GLshort;
typedef int GLint;
typedef unsigned char GLubyte;
typedef unsigned short GLushort;
typedef unsigned int GLuint;
typedef int GLsizei;
typedef float GLfloat;
typedef float GLclampf;
typedef double GLdouble;
typedef double GLclampd;
"""

EXT_TYPES = """#include <stddef.h>
#ifndef GLEXT_64_TYPES_DEFINED
#define GLEXT_64_TYPES_DEFINED
#include <stdint.h>
#endif
typedef ptrdiff_t GLsizeiptr;
typedef ptrdiff_t GLintptr;
typedef ptrdiff_t GLsizeiptrARB;
typedef ptrdiff_t GLintptrARB;
typedef char GLchar;
"""


class Registry:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.enums = {}
        for e in root.iter("enum"):
            if e.get("value") is not None and e.get("api") in (None, "gl"):
                self.enums.setdefault(e.get("name"), e.get("value"))
        self.commands = {}
        self.aliases = {}
        for c in root.find("commands").findall("command"):
            proto = c.find("proto")
            name = proto.find("name").text
            if c.find("alias") is not None:
                self.aliases[name] = c.find("alias").get("name")
            self.commands[name] = (self._decl(proto, strip_name=True),
                                   [(self._decl(p), p.find("name").text, p.find("ptype"))
                                    for p in c.findall("param")])
        self.features = {}
        for f in root.findall("feature"):
            if f.get("api") == "gl":
                self.features[f.get("name")] = f
        self.extensions = {x.get("name"): x for x in root.find("extensions").findall("extension")}

    @staticmethod
    def _decl(node, strip_name=False):
        text = node.text or ""
        for child in node:
            if child.tag == "name" and strip_name:
                text += child.tail or ""
                continue
            text += (child.text or "") + (child.tail or "")
        return " ".join(text.split())

    def required(self, block):
        enums, commands = [], []
        for req in block.findall("require"):
            if req.get("profile") == "core" or req.get("api") not in (None, "gl"):
                continue
            enums += [e.get("name") for e in req.findall("enum")]
            commands += [c.get("name") for c in req.findall("command")]
        return enums, commands

    def signature(self, name):
        ret, params = self.commands[name]
        plist = ", ".join(p[0] for p in params) or "void"
        return ret, plist


def emit_block(reg, guard, block, out, prototypes_guard):
    enums, commands = reg.required(block)
    out.append(f"#ifndef {guard}\n#define {guard} 1")
    for e in enums:
        out.append(f"#define {e} {reg.enums[e]}")
    if commands:
        for c in commands:
            ret, plist = reg.signature(c)
            out.append(f"typedef {ret} (APIENTRYP PFN{c.upper()}PROC) ({plist});")
        if prototypes_guard:
            out.append(f"#ifdef {prototypes_guard}")
        for c in commands:
            ret, plist = reg.signature(c)
            out.append(f"GLAPI {ret} APIENTRY {c} ({plist});")
        if prototypes_guard:
            out.append("#endif")
    out.append(f"#endif /* {guard} */\n")


PREAMBLE = """/* Generated by tools/glgen.py from the Khronos registry; do not edit. */
#ifndef APIENTRY
#define APIENTRY
#endif
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY APIENTRY
#endif
"""


def gl_h(reg):
    out = ["#ifndef __gl_h_\n#define __gl_h_\n#define __GL_H__\n", PREAMBLE,
           "#ifdef __cplusplus\nextern \"C\" {\n#endif\n", BASIC_TYPES]
    for f in GL_H_FEATURES:
        emit_block(reg, f, reg.features[f], out, None)
    for x in GL_H_EXTENSIONS:
        emit_block(reg, x, reg.extensions[x], out, None)
    out.append("#ifdef __cplusplus\n}\n#endif\n")
    out.append("#if !defined(GL_GLEXT_LEGACY)\n#include <GL/glext.h>\n#endif\n")
    out.append("#endif /* __gl_h_ */")
    return "\n".join(out) + "\n"


def glext_h(reg):
    out = ["#ifndef __gl_glext_h_\n#define __gl_glext_h_ 1\n", PREAMBLE,
           "#ifdef __cplusplus\nextern \"C\" {\n#endif\n", EXT_TYPES]
    for f in GLEXT_FEATURES:
        emit_block(reg, f, reg.features[f], out, "GL_GLEXT_PROTOTYPES")
    for x in GLEXT_EXTENSIONS:
        emit_block(reg, x, reg.extensions[x], out, "GL_GLEXT_PROTOTYPES")
    out.append("#ifdef __cplusplus\n}\n#endif\n#endif /* __gl_glext_h_ */")
    return "\n".join(out) + "\n"


def command_table(reg):
    """X-macro of every exported command:
    UTAHGL_COMMAND(return type, name, (parameter declarations), (argument names),
                   1 if the first parameter is a GLenum else 0)"""
    out = ["/* Generated by tools/glgen.py from the Khronos registry; do not edit. */",
           "// clang-format off"]
    seen = set()
    for f in EXPORTED_FEATURES:
        for c in reg.required(reg.features[f])[1]:
            if c in seen:
                continue
            seen.add(c)
            ret, plist = reg.signature(c)
            params = reg.commands[c][1]
            args = ", ".join(p[1] for p in params)
            first_enum = int(bool(params) and params[0][2] is not None
                             and params[0][2].text == "GLenum")
            out.append(f"UTAHGL_COMMAND({ret}, {c}, ({plist}), ({args}), {first_enum})")
    return "\n".join(out) + "\n"


# Parameters of an extension command its core form lacks; the alias ignores them.
DROPPED_PARAMS = ("count",)


def alias_target(reg, c, core):
    """The core command `c` aliases and the argument names to pass it."""
    args = [p[1] for p in reg.commands[c][1]]
    target = reg.aliases.get(c)
    if target in core:
        return target, args
    target = c[:-3] if c.endswith("EXT") else None
    kept = [a for a in args if a not in DROPPED_PARAMS]
    if target in core and kept == [p[1] for p in reg.commands[target][1]]:
        return target, kept
    return None, args


def alias_table(reg):
    """X-macro of the extension commands utahgl exports as the core ones:
    UTAHGL_ALIAS(return type, name, core name, (parameter declarations), (argument names)),
    and UTAHGL_EXTENSIONS, the GL_EXTENSIONS string."""
    out = ["/* Generated by tools/glgen.py from the Khronos registry; do not edit. */",
           "// clang-format off"]
    core = {c for f in EXPORTED_FEATURES for c in reg.required(reg.features[f])[1]}
    for x in IMPLEMENTED_EXTENSIONS:
        for c in reg.required(reg.extensions[x])[1]:
            target, args = alias_target(reg, c, core)
            if target is None:
                raise SystemExit(f"glgen: {x} command {c} is no alias of a GL 1.x command")
            ret, plist = reg.signature(c)
            out.append(f"UTAHGL_ALIAS({ret}, {c}, {target}, ({plist}), ({', '.join(args)}))")
    out.append(f'#define UTAHGL_EXTENSIONS "{" ".join(ADVERTISED_EXTENSIONS)}"')
    return "\n".join(out) + "\n"


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser()
    ap.add_argument("--registry", default="/usr/share/khronos-api/gl.xml")
    ap.add_argument("--out", default=here)
    a = ap.parse_args()
    reg = Registry(a.registry)
    files = {
        "include/GL/gl.h": gl_h(reg),
        "include/GL/glext.h": glext_h(reg),
        "src/api/generated/gl_commands.inc": command_table(reg),
        "src/api/generated/gl_aliases.inc": alias_table(reg),
    }
    for rel, text in files.items():
        path = os.path.join(a.out, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as fh:
            fh.write(text)


if __name__ == "__main__":
    main()
