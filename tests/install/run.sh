#!/usr/bin/env bash
# ctest install.consumer: install utahgl into a scratch prefix, then build and
# run a consumer through find_package(utahgl) and through pkg-config; the glvnd GLX vendor
# is in the libdir, exports only __glx_Main and, from there, serves glxinfo.
set -euo pipefail
build="$1"; src="$2"; work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
libdir="$(dirname "$(find "$work/prefix" -name 'libutahgl.so.1' | head -1)")"
cmake -S "$src" -B "$work/cmake" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/cmake" >/dev/null
LD_LIBRARY_PATH="$libdir" "$work/cmake/consumer"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
cc -o "$work/pc" "$src/consumer.c" $(pkg-config --cflags --libs utahgl)
LD_LIBRARY_PATH="$libdir" "$work/pc"
LD_LIBRARY_PATH="$libdir" "$work/cmake/glu_consumer"
cc -o "$work/pcglu" "$src/glu_consumer.c" $(pkg-config --cflags --libs utahglu)
LD_LIBRARY_PATH="$libdir" "$work/pcglu"

vendor="$libdir/libGLX_utahgl.so.0"
[ -e "$vendor" ] || { echo "libGLX_utahgl.so.0 is not in the libdir $libdir"; exit 1; }
exports=$(nm -D --defined-only "$vendor" | awk '$2 ~ /^[TWDBR]$/ { print $3 }')
[ "$exports" = __glx_Main ] || { echo "the vendor exports more than __glx_Main: $exports"; exit 1; }
if command -v Xvfb >/dev/null && command -v glxinfo >/dev/null; then
  # shellcheck source=../glut/xvfb.sh
  source "$(dirname "$0")/../glut/xvfb.sh"
  trap 'stop_xvfb; rm -rf "$work"' EXIT
  start_xvfb 320 339
  LD_LIBRARY_PATH="$libdir" __GLX_VENDOR_LIBRARY_NAME=utahgl glxinfo -B | grep "OpenGL vendor string: utahgl"
fi
