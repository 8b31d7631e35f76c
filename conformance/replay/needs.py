#!/usr/bin/env python3
"""needs.py DUMP EXTENSIONS: what a trace needs beyond what utahgl advertises.

DUMP is `apitrace dump --color=never` of a trace; EXTENSIONS the GL_EXTENSIONS string utahgl
returns (a file). The GL calls and enums of the trace are looked up in the system's Khronos
headers (<GL/gl.h>, <GL/glext.h>): each must belong to GL 1.0-1.5 (without the optional
imaging subset) or to an advertised extension. Enums are compared by value, so that a name
apitrace picks from an extension for a core value is not counted. Prints one line per need
("function glFoo GL_VERSION_2_0", "enum GL_BAR GL_EXT_bar") and exits 1 when there is any.
Window-system calls (glX*, egl*) are not GL and are not checked here: the replay runs them."""
import re
import sys

HEADERS = ["/usr/include/GL/gl.h", "/usr/include/GL/glext.h"]
CORE = {"core", "GL_VERSION_1_2", "GL_VERSION_1_3", "GL_VERSION_1_4", "GL_VERSION_1_5"}


def read_headers():
    """name -> (value or None for a function, block): block is 'core', GL_VERSION_x_y or the
    extension that defines it (gl.h's imaging subset: GL_ARB_imaging)."""
    table = {}
    for path in HEADERS:
        block, outer = "core", "core"
        lines = open(path, encoding="latin-1").read().splitlines()
        for i, line in enumerate(lines):
            m = re.match(r"#ifndef (GL_[A-Za-z0-9_]+)\s*$", line)
            if m and i + 1 < len(lines) and lines[i + 1].startswith("#define " + m.group(1)):
                block = m.group(1)
                continue
            if re.match(r"#endif /\* (GL_[A-Za-z0-9_]+) \*/", line):
                block = outer
                continue
            if path.endswith("gl.h"):  # gl.h's sections are comments, not #ifndef blocks
                if re.match(r"\s*\* GL_ARB_imaging\s*$", line):
                    block = outer = "GL_ARB_imaging"
                elif re.match(r"\s*\* OpenGL 1\.3\s*$", line):
                    block = outer = "core"
            m = re.match(r"#define (GL_[A-Za-z0-9_]+)\s+(0x[0-9A-Fa-f]+|[0-9]+)", line)
            if m and m.group(1) != block:
                table.setdefault(m.group(1), (int(m.group(2), 0), block))
            m = re.search(r"APIENTRY (gl[A-Za-z0-9_]+)\s*\(", line)
            if m and line.startswith("GLAPI"):
                table.setdefault(m.group(1), (None, block))
    return table


def main():
    dump, ext_file = sys.argv[1], sys.argv[2]
    extensions = set(open(ext_file).read().split())
    allowed = CORE | extensions
    table = read_headers()
    values = {v for v, b in table.values() if v is not None and b in allowed}
    needs = set()
    call = re.compile(r"^\d+ (gl[A-Za-z0-9_]*)\((.*)$")
    for line in open(dump, encoding="utf-8", errors="replace"):
        m = call.match(line)
        if not m or m.group(1).startswith(("glX", "egl")):
            continue
        name, rest = m.group(1), re.sub(r'"(\\.|[^"\\])*"', '""', m.group(2))
        _, block = table.get(name, (None, "unknown"))
        if block not in allowed:
            needs.add(f"function {name} {block}")
        for token in re.findall(r"\bGL_[A-Za-z0-9_]+\b", rest):
            value, block = table.get(token, (None, "unknown"))
            if value is None or value not in values:
                needs.add(f"enum {token} {block}")
    for need in sorted(needs):
        print(need)
    sys.exit(1 if needs else 0)


main()
