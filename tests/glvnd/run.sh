#!/usr/bin/env bash
# ctest glvnd.*: unmodified clients of glvnd's libGL.so.1, and of its split libGLX.so.0 +
# libOpenGL.so.0, with utahgl selected as the GLX vendor (__GLX_VENDOR_LIBRARY_NAME=utahgl,
# LD_LIBRARY_PATH=<build>/glvnd), each under an Xvfb of its own.
#
#   run.sh same-image VENDOR DROPIN CLIENT_GL CLIENT_GLX
#       the scene through the vendor from both clients is, byte for byte, the scene
#       through the drop-in libGL.so.1
#   run.sh MODE VENDOR CLIENT_GL CLIENT_GLX     (MODE: procs, threads, bad-input)
#       client.c's MODE through the vendor, from both clients
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../glut/xvfb.sh
source "$here/../glut/xvfb.sh"
mode=$1 vendor=$2
shift 2
work=$(mktemp -d)
trap 'stop_xvfb; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# The second screen (16-bit) has no utahgl configuration: bad-input's screen without utahgl.
XVFB_SCREEN="640x480x24 -screen 1 320x240x16" start_xvfb 280 319 || fail "no Xvfb"
on_vendor() { LD_LIBRARY_PATH=$vendor __GLX_VENDOR_LIBRARY_NAME=utahgl "$@"; }
# The clients must load the system's glvnd libraries, not a drop-in under the vendor's folder.
for client in "${@: -2}"; do
  libs=$(on_vendor ldd "$client")
  grep -Eq "lib(GL|GLX)\.so\.[01] => /(usr/)?lib/" <<<"$libs" || fail "$client: not glvnd's: $libs"
done

case $mode in
  same-image)
    dropin=$1 client_gl=$2 client_glx=$3
    by_dropin=$(LD_LIBRARY_PATH=$dropin "$client_gl" scene "$work/dropin.ppm")
    by_gl=$(on_vendor "$client_gl" scene "$work/gl.ppm")
    by_glx=$(on_vendor "$client_glx" scene "$work/glx.ppm")
    printf 'drop-in libGL.so.1:           %s\n' "$by_dropin"
    printf 'vendor, glvnd libGL.so.1:     %s\n' "$by_gl"
    printf 'vendor, libGLX + libOpenGL:   %s\n' "$by_glx"
    for r in "$by_dropin" "$by_gl" "$by_glx"; do [[ $r == utahgl* ]] || fail "rendered by '$r'"; done
    cmp "$work/dropin.ppm" "$work/gl.ppm" || fail "through libGL.so.1 the image differs"
    cmp "$work/dropin.ppm" "$work/glx.ppm" || fail "through libGLX + libOpenGL the image differs"
    echo "identical images ($(stat -c %s "$work/dropin.ppm") bytes)"
    ;;
  procs | threads | bad-input)
    for client in "$@"; do on_vendor "$client" "$mode" || fail "$client $mode"; done
    ;;
  *) fail "usage: run.sh same-image|procs|threads|bad-input VENDOR ..." ;;
esac
echo PASS
