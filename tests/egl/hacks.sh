#!/usr/bin/env bash
# ctest egl.xscreensaver-hacks: `hacks.sh <dropin dir> <hack>...` runs each of Debian's
# xscreensaver GL hacks (they create their contexts with EGL) for a few seconds in its own
# window on utahgl's drop-in libEGL.so.1 and libGL.so.1, under an Xvfb of its own. Each must
# load utahgl's libraries, still be running when stopped (no crash, no exit), print no GL
# error, and show more than a flat colour.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../glut/xvfb.sh"
dropin="$1"; shift
work="$(mktemp -d)"
trap 'stop_xvfb; rm -rf "$work"' EXIT
XVFB_SCREEN=640x480x24 start_xvfb 240 279
failed=0
for hack in "$@"; do
  exe="/usr/libexec/xscreensaver/$hack"
  LD_LIBRARY_PATH="$dropin" "$exe" > "$work/$hack.log" 2>&1 &
  pid=$!
  # Two looks at the screen: some hacks (morph3d, pipes) blank their window a
  # few seconds in, on Mesa as on utahgl.
  sleep 1.5
  xwd -root -silent > "$work/$hack.1.xwd" 2> /dev/null || true
  sleep 1.5
  xwd -root -silent > "$work/$hack.2.xwd" 2> /dev/null || true
  loaded="$(grep -c "$dropin/lib\(EGL\|GL\)\.so\.1" "/proc/$pid/maps" 2> /dev/null || true)"
  if kill -0 "$pid" 2> /dev/null; then alive=yes; kill "$pid"; else alive=no; fi
  wait "$pid" 2> /dev/null || true
  colours="$(python3 - "$work/$hack".*.xwd << 'PY'
import struct, sys
most = 0
for name in sys.argv[1:]:
    d = open(name, 'rb').read()
    header, ncolours = struct.unpack('>I', d[0:4])[0], struct.unpack('>I', d[76:80])[0]
    pixels = d[header + 12 * ncolours:]
    most = max(most, len({pixels[i:i + 4] for i in range(0, len(pixels) - 3, 4)}))
print(most)
PY
)"
  errors="$(grep -ci "gl error\|error\|abort\|segmentation" "$work/$hack.log" || true)"
  echo "$hack: utahgl libraries mapped: $loaded, running after 3 s: $alive, colours on screen: $colours, error lines: $errors"
  if [ "$loaded" -lt 2 ] || [ "$alive" != yes ] || [ "$colours" -lt 16 ] || [ "$errors" -ne 0 ]; then
    sed 's/^/  | /' "$work/$hack.log"
    failed=1
  fi
done
exit "$failed"
