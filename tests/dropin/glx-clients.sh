#!/usr/bin/env bash
# ctest dropin.glxinfo / dropin.glxgears: Debian's mesa-utils, unmodified, on
# utahgl through <build>/dropin/libGL.so.1, under an Xvfb of their own.
#
#   glx-clients.sh glxinfo DROPIN    glxinfo -B and glxinfo name utahgl, direct rendering
#   glx-clients.sh glxgears DROPIN   glxgears reports utahgl, draws its three gears and
#                                    counts frames
#   glx-clients.sh CLIENT VENDOR vendor   the same through the system's glvnd libGL.so.1, with
#                                    utahgl as its GLX vendor (VENDOR holds libGLX_utahgl.so.0)
set -euo pipefail
what=$1 dropin=$2 how=${3:-dropin}
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../glut/xvfb.sh
source "$here/../glut/xvfb.sh"
work=$(mktemp -d) client_pid=""
cleanup() {
  [ -z "$client_pid" ] || kill "$client_pid" 2>/dev/null || true
  stop_xvfb
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

for tool in Xvfb glxinfo glxgears xwd xwdtopnm xwininfo; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed (scripts/setup-debian.sh)"; exit 77; }
done
# Xvfb loads the system libGL itself: LD_LIBRARY_PATH is for the clients only.
XVFB_SCREEN=1024x768x24 start_xvfb 240 279 || fail "no Xvfb"
on_utahgl() { LD_LIBRARY_PATH=$dropin "$@"; }
if [ "$how" = vendor ]; then
  on_utahgl() { LD_LIBRARY_PATH=$dropin __GLX_VENDOR_LIBRARY_NAME=utahgl "$@"; }
  libs=$(on_utahgl ldd "$(command -v "$what")")
  grep -Eq "libGL\.so\.1 => /(usr/)?lib/" <<<"$libs" || fail "$what does not load the system's libGL.so.1"
fi

case $what in
  glxinfo)
    on_utahgl glxinfo -B >"$work/b.txt" 2>&1 || fail "glxinfo -B: $(cat "$work/b.txt")"
    cat "$work/b.txt"
    grep -q "direct rendering: Yes" "$work/b.txt" || fail "not direct rendering"
    grep -q "OpenGL vendor string: utahgl" "$work/b.txt" || fail "glxinfo -B did not load utahgl"
    on_utahgl glxinfo >"$work/full.txt" 2>&1 || fail "glxinfo: $(tail -5 "$work/full.txt")"
    grep -q "client glx vendor string: utahgl" "$work/full.txt" || fail "no utahgl GLX client string"
    grep -q "server glx vendor string: utahgl" "$work/full.txt" || fail "no utahgl GLX server string"
    grep -q "GLX_ARB_create_context" "$work/full.txt" || fail "no GLX extensions listed"
    visuals=$(grep -c "^0x" "$work/full.txt" || true)
    echo "glxinfo lists $visuals visuals and FBConfigs"
    [ "$visuals" -gt 0 ] || fail "glxinfo lists no visuals"
    ;;
  glxgears)
    # A fresh Xvfb up to three times when the client cannot reach it: the machine is shared,
    # and an X server can vanish under us (seen once: "couldn't open display :241", as in
    # demos.sh). A glxgears that fails otherwise fails at once.
    for attempt in 1 2 3; do
      on_utahgl glxgears -info >"$work/gears.txt" 2>&1 &
      client_pid=$!
      id=""
      for _ in $(seq 100); do
        id=$(xwininfo -root -children 2>/dev/null | awk '/"glxgears"/ {print $1; exit}') || true
        [ -n "$id" ] && break
        kill -0 "$client_pid" 2>/dev/null || break
        sleep 0.1
      done
      [ -n "$id" ] && break
      grep -q "couldn't open display" "$work/gears.txt" && [ "$attempt" -lt 3 ] ||
        fail "no glxgears window: $(cat "$work/gears.txt")"
      echo "glx-clients.sh: attempt $attempt: $(cat "$work/gears.txt"); a fresh Xvfb" >&2
      wait "$client_pid" 2>/dev/null || true
      client_pid=""
      stop_xvfb
      XVFB_SCREEN=1024x768x24 start_xvfb 240 279 || fail "no Xvfb"
    done
    sleep 1
    xwd -id "$id" -silent | xwdtopnm 2>/dev/null >"$work/gears.ppm"
    sleep 5.5  # glxgears prints its frame rate every 5 s
    kill "$client_pid"
    wait "$client_pid" 2>/dev/null || true
    client_pid=""
    cat "$work/gears.txt"
    grep -q "GL_RENDERER *= utahgl" "$work/gears.txt" || fail "glxgears did not load utahgl"
    grep -Eq "[0-9]+ frames in [0-9.]+ seconds" "$work/gears.txt" || fail "glxgears counted no frames"
    # The red, green and blue gears: pixels where one channel clearly dominates.
    read -r red green blue < <(pnmnoraw "$work/gears.ppm" | awk 'NR > 3 {
        for (i = 1; i <= NF; i += 3) {
          r = $i; g = $(i + 1); b = $(i + 2)
          if (r > 100 && g < r / 2 && b < r / 2) nr++
          if (g > 100 && r < g / 2 && b < g / 2) ng++
          if (b > 100 && r < b / 2 && g < b / 2) nb++
        }
      } END { print nr + 0, ng + 0, nb + 0 }')
    echo "gear pixels: red $red, green $green, blue $blue"
    [ "$red" -gt 2000 ] && [ "$green" -gt 500 ] && [ "$blue" -gt 500 ] || fail "the gears are not drawn"
    ;;
  *) fail "usage: glx-clients.sh glxinfo|glxgears DROPIN" ;;
esac
echo PASS
