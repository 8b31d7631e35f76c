#!/usr/bin/env bash
# ctest glx.*: runs the GLX client (GoogleTest, `run.sh client <exe> <libGL> <filter>`) or the
# glXUseXFont comparison with Mesa (`run.sh xfont-vs-mesa <utahgl exe> <mesa exe>`) under an
# Xvfb of its own.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../glut/xvfb.sh"
mode="$1"; shift
work="$(mktemp -d)"
trap 'stop_xvfb; rm -rf "$work"' EXIT
# The size the GLX tests assume: windows side by side, nothing off screen.
XVFB_SCREEN=1280x1024x24 start_xvfb 200 239
case "$mode" in
  client)
    exe="$1"; lib="$2"; filter="$3"
    # Every name the drop-in exports, for GetProcAddress.EveryExportedName.
    nm -D --defined-only "$lib" | awk '$2 ~ /^[TW]$/ { print $3 }' | sed 's/@.*//' > "$work/exports"
    GLXTEST_EXPORTS="$work/exports" "$exe" --gtest_filter="$filter"
    ;;
  xfont-vs-mesa)
    utahgl="$1"; mesa="$2"
    echo "utahgl: $("$utahgl" "$work/utahgl.ppm")"
    echo "mesa:   $("$mesa" "$work/mesa.ppm")"
    python3 "$here/compare_ppm.py" "$work/mesa.ppm" "$work/utahgl.ppm"
    ;;
  multisample-vs-mesa)
    utahgl="$1"; mesa="$2"
    echo "utahgl: $("$utahgl" "$work/utahgl.ppm")"
    echo "mesa:   $("$mesa" "$work/mesa.ppm")"
    python3 "$here/compare_multisample.py" "$work/mesa.ppm" "$work/utahgl.ppm"
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
