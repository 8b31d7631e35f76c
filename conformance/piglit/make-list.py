#!/usr/bin/env python3
"""Builds tests-full.txt, the whole piglit GL 1.x list, from piglit's quick profile.

  1. Select: every test of the quick profile (tests/quick_gl.xml.gz of Debian's piglit) in the
     groups spec@!opengl 1.0 ... 1.5 and spec@<extension> for the extensions that GL 1.1-1.5
     promoted to core (PROMOTED below; the profile has groups for some of them only),
     multisample variants included.
  2. Probe: run every selected test once on utahgl (run.sh --utahgl-only), which claims
     exactly GL 1.5 and extensions contained in it.
  3. Filter by the rule BEYOND_GL_1_5 (and leave out the few tests of EXCLUDED, by name): a test that piglit itself skips on utahgl, saying it
     needs a GL version above 1.5, GLSL, an extension GL 1.5 does not contain, or a command GL
     1.5 does not have, needs more than GL 1.5. It leaves the list; tests-full.txt names it with
     the rule and piglit's words.

Every other test is in the list, whatever its result: run.sh compares it with Mesa, and a
failure must be fixed or explained in expected-failures.txt.

Usage: make-list.py --build DIR [--profile quick_gl.xml.gz] [--jobs N] [--display-base N]
                    [--out tests-full.txt] [--select-only] [--from-results DIR]
"""
import argparse
import ast
import gzip
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
PROFILE = "/usr/lib/x86_64-linux-gnu/piglit/tests/quick_gl.xml.gz"
GL_XML = "/usr/share/khronos-api/gl.xml"
PIGLIT_BIN = os.environ.get("PIGLIT_BIN", "/usr/lib/x86_64-linux-gnu/piglit/bin")

VERSION_GROUPS = re.compile(r"^!opengl 1\.[0-5]$")
# Extensions GL 1.1-1.5 made core (appendices C-G of the GL 1.5 specification), by group name.
PROMOTED = {
    # 1.1
    "ext_blend_logic_op", "ext_copy_texture", "ext_polygon_offset", "ext_subtexture",
    "ext_texture", "ext_texture_object", "ext_vertex_array",
    # 1.2
    "ext_bgra", "ext_draw_range_elements", "ext_packed_pixels", "ext_rescale_normal",
    "ext_separate_specular_color", "ext_texture3d", "sgis_texture_edge_clamp",
    "sgis_texture_lod",
    # 1.3
    "arb_multisample", "arb_multitexture", "arb_texture_border_clamp",
    "arb_texture_compression", "arb_texture_cube_map", "arb_texture_env_add",
    "arb_texture_env_combine", "arb_texture_env_dot3", "arb_transpose_matrix",
    # 1.4
    "arb_depth_texture", "arb_point_parameters", "arb_shadow", "arb_texture_env_crossbar",
    "arb_texture_mirrored_repeat", "arb_window_pos", "ext_blend_color",
    "ext_blend_func_separate", "ext_blend_minmax", "ext_blend_subtract", "ext_fog_coord",
    "ext_multi_draw_arrays", "ext_secondary_color", "ext_stencil_wrap",
    "ext_texture_lod_bias", "nv_blend_square", "sgis_generate_mipmap",
    # 1.5
    "arb_occlusion_query", "arb_vertex_buffer_object", "ext_shadow_funcs",
    # the EXT forms of promoted ARB extensions that utahgl advertises
    "ext_texture_env_combine", "ext_texture_env_add", "ext_texture_cube_map",
    "ext_point_parameters",
}
# Extensions whose whole functionality GL 1.5 contains: the promoted ones under every name
# they go by, as Mesa and GLEW spell them. A test that needs one of these is a GL 1.5 test.
CONTAINED = {
    "GL_ARB_depth_texture", "GL_ARB_multisample", "GL_ARB_multitexture",
    "GL_ARB_occlusion_query", "GL_ARB_point_parameters", "GL_ARB_shadow",
    "GL_ARB_texture_border_clamp", "GL_ARB_texture_compression", "GL_ARB_texture_cube_map",
    "GL_ARB_texture_env_add", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3", "GL_ARB_texture_mirrored_repeat", "GL_ARB_transpose_matrix",
    "GL_ARB_vertex_buffer_object", "GL_ARB_window_pos", "GL_EXT_bgra", "GL_EXT_blend_color",
    "GL_EXT_blend_func_separate", "GL_EXT_blend_logic_op", "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract", "GL_EXT_copy_texture", "GL_EXT_draw_range_elements",
    "GL_EXT_fog_coord", "GL_EXT_multi_draw_arrays", "GL_EXT_packed_pixels",
    "GL_EXT_point_parameters", "GL_EXT_polygon_offset", "GL_EXT_rescale_normal",
    "GL_EXT_secondary_color", "GL_EXT_separate_specular_color", "GL_EXT_shadow_funcs",
    "GL_EXT_stencil_wrap", "GL_EXT_subtexture", "GL_EXT_texture", "GL_EXT_texture3D",
    "GL_EXT_texture_cube_map", "GL_EXT_texture_edge_clamp", "GL_EXT_texture_env_add",
    "GL_EXT_texture_env_combine", "GL_EXT_texture_lod_bias", "GL_EXT_texture_object",
    "GL_EXT_vertex_array", "GL_IBM_texture_mirrored_repeat", "GL_INGR_blend_func_separate",
    "GL_NV_blend_square", "GL_NV_texgen_reflection", "GL_SGIS_generate_mipmap",
    "GL_SGIS_texture_border_clamp", "GL_SGIS_texture_edge_clamp", "GL_SGIS_texture_lod",
}

# Tests left out by name, each for a reason piglit's output cannot show (it crashes first).
EXCLUDED = {
    "getteximage-targets CUBE":
        "reads into a GL_PIXEL_PACK_BUFFER (GL 2.1) without checking for it: on GL 1.5 the "
        "buffer offset it passes is a client pointer, which glGetTexImage writes through "
        "(SIGSEGV); its 1D and 2D variants skip first, on glMapBufferRange",
}

BEYOND_GL_1_5 = ('piglit skips the test on utahgl (GL 1.5) and names what it lacks: a GL '
                 'version above 1.5, GLSL, an extension GL 1.5 does not contain, or a command '
                 'GL 1.5 does not have')


def gl15_commands():
    root = ET.parse(GL_XML).getroot()
    names = set()
    for f in root.findall("feature"):
        if f.get("api") == "gl" and re.match(r"GL_VERSION_1_[0-5]$", f.get("name")):
            names |= {c.get("name") for r in f.findall("require") for c in r.findall("command")}
    return names


def beyond(output, commands):
    """What a skipped test's output says it needs beyond GL 1.5, or None."""
    for line in output.splitlines():
        m = re.search(r"\b(?:OpenGL|GL)(?: version)? (\d+)(?:\.(\d+))?", line)
        if m and (int(m.group(1)), int(m.group(2) or 0)) > (1, 5):
            return line.strip()
        m = re.search(r'Function "(\w+)" not supported', line)
        if m and m.group(1) not in commands:
            return line.strip()
        if re.search(r"\bGLSL\b", line):
            return line.strip()
        names = re.findall(r"\b(?:GL|GLX)_[A-Z0-9]+_\w+", line)
        if names and re.search(r"requires?|required|not supported", line) and \
                not set(names) & CONTAINED:
            return line.strip()
    return None


def select(profile):
    tests = []
    for t in ET.parse(gzip.open(profile)).getroot():
        parts = t.get("name").split("@")
        if parts[0] != "spec" or t.get("type") != "gl":
            continue
        if not (VERSION_GROUPS.match(parts[1]) or parts[1] in PROMOTED):
            continue
        opts = {o.get("name"): o.get("value") for o in t.findall("option")}
        argv = ast.literal_eval(opts["command"])
        tests.append((parts[1], t.get("name"), " ".join(a for a in argv if a)))
    return tests


def installed(tests):
    """The tests whose binary Debian's piglit package ships, and the others."""
    have = [t for t in tests if os.access(os.path.join(PIGLIT_BIN, t[2].split()[0]), os.X_OK)]
    return have, [t for t in tests if t not in have]


def slug(command):
    return re.sub(r"[^A-Za-z0-9_.=-]", "_", command) + ".txt"


def read_results(out, tests):
    """utahgl's result and output for each test of a run.sh run into `out`."""
    results = {}
    with open(os.path.join(out, "results.tsv")) as f:
        for row in f:
            fields = row.rstrip("\n").split("\t")
            results[fields[0]] = fields[3]
    probed = {}
    for _, _, c in tests:
        with open(os.path.join(out, "logs", "utahgl", slug(c)), errors="replace") as f:
            probed[c] = (results.get(c, "fail"), f.read())
    return probed


def probe(tests, args):
    """Runs every test once on utahgl: {command: (result, output)}."""
    with tempfile.TemporaryDirectory() as work:
        listing = os.path.join(work, "probe.txt")
        with open(listing, "w") as f:
            f.writelines(c + "\n" for _, _, c in tests)
        subprocess.run([os.path.join(HERE, "run.sh"), "--build", args.build, "--list", listing,
                        "--out", os.path.join(work, "out"), "--utahgl-only",
                        "--jobs", str(args.jobs), "--timeout", str(args.timeout),
                        "--display-base", str(args.display_base)], check=True)
        return read_results(os.path.join(work, "out"), tests)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"))
    ap.add_argument("--profile", default=PROFILE)
    ap.add_argument("--out", default=os.path.join(HERE, "tests-full.txt"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=60)
    ap.add_argument("--display-base", type=int, default=90)
    ap.add_argument("--select-only", action="store_true",
                    help="print the selected commands, no probe")
    ap.add_argument("--from-results", metavar="DIR",
                    help="take utahgl's results from a run.sh --out DIR run of the selected "
                         "tests (e.g. of --select-only's list) instead of probing")
    args = ap.parse_args()

    tests, absent = installed(select(args.profile))
    excluded = [t for t in tests if t[2] in EXCLUDED]
    tests = [t for t in tests if t[2] not in EXCLUDED]
    if args.select_only:
        for group, name, command in tests:
            print(f"{command}\t{name}")
        return
    commands = gl15_commands()
    probed = read_results(args.from_results, tests) if args.from_results else probe(tests, args)
    kept, dropped = [], []
    for group, name, command in tests:
        result, output = probed[command]
        why = beyond(output, commands) if result == "skip" else None
        (dropped if why else kept).append((group, command, why))

    groups = sorted({g for g, _, _ in tests})
    lines = [
        "# Generated by make-list.py from piglit's quick profile; do not edit, re-run it:",
        "#   conformance/piglit/make-list.py --build build",
        f"# {len(tests) + len(absent) + len(excluded)} tests of the groups " +
        ", ".join(f"spec@{g}" for g in groups) +
        f"; {len(absent)} not installed, {len(excluded)} excluded by name (below);",
        f"# {len(kept)} kept, {len(dropped)} left out by the rule \"{BEYOND_GL_1_5}\".",
        "# One test a line, the command as the profile runs it (run.sh adds -auto).",
        "",
    ]
    group = None
    for g, command, _ in kept:
        if g != group:
            lines += ([""] if group else []) + [f"# {g}"]
            group = g
        lines.append(command)
    lines += ["", "# Left out, not in Debian's piglit package: " +
              (", ".join(c for _, _, c in absent) or "none")]
    lines += ["", "# Excluded by name: command | why"]
    lines += [f"#   {c} | {EXCLUDED[c]}" for _, _, c in excluded]
    lines += ["", f"# Left out, beyond GL 1.5 (the rule above): command | what piglit printed"]
    lines += [f"#   {command} | {why}" for _, command, why in dropped]
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"make-list.py: {len(tests)} selected, {len(kept)} kept, {len(dropped)} beyond GL 1.5 "
          f"-> {args.out}")
    for _, command, why in dropped:
        print(f"  beyond GL 1.5: {command} | {why}")


if __name__ == "__main__":
    sys.exit(main())
