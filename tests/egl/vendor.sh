#!/usr/bin/env bash
# ctest egl.glvnd-vendor: `vendor.sh <vendor json> <client>` runs the glvnd client
# (vendor.c) headless and under an Xvfb of its own, then xscreensaver's gears on the system's
# libEGL and libGL, all with __EGL_VENDOR_LIBRARY_FILENAMES naming utahgl's vendor only.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../glut/xvfb.sh"
json="$1"; client="$2"
export __EGL_VENDOR_LIBRARY_FILENAMES="$json"
env -u DISPLAY "$client"
trap 'stop_xvfb' EXIT
XVFB_SCREEN=640x480x24 start_xvfb 280 319
"$client" x11
gears=/usr/libexec/xscreensaver/gears
[ -x "$gears" ] || exit 0
"$gears" > /dev/null 2>&1 &
pid=$!
sleep 2
vendor="$(grep -c "libEGL_utahgl\.so\.0" "/proc/$pid/maps" 2> /dev/null || true)"
if kill -0 "$pid" 2> /dev/null; then alive=yes; kill "$pid"; else alive=no; fi
wait "$pid" 2> /dev/null || true
echo "gears through glvnd: libEGL_utahgl.so.0 mapped: $vendor, running after 2 s: $alive"
[ "$vendor" -gt 0 ] && [ "$alive" = yes ]
