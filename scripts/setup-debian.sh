#!/usr/bin/env bash
# Installs everything utahgl builds, tests and compares against, from Debian 12 packages.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake ninja-build pkg-config python3 clang-format
  libglm-dev                          # vector and matrix math
  libopenimageio-dev openimageio-tools # image files and diffs (conformance)
  libosmesa6-dev                      # Mesa's OSMesa: the reference (conformance, bench)
  libgtest-dev libgmock-dev           # unit tests
  libbenchmark-dev                    # benchmarks
  khronos-api                         # gl.xml, for regenerating the headers
  libglu1-mesa-dev                    # Mesa's libGLU: the reference for utahglu (conformance)
  freeglut3-dev                       # freeglut + Mesa: the reference for the demos and utahglut
  libglfw3-dev libx11-dev             # utahglut's windows
  libxext-dev x11proto-dev libglx-dev # the GLX face: MIT-SHM, GLX error codes, <GL/glx.h>
  mesa-utils                          # glxinfo, glxgears: unmodified clients of dropin/libGL.so.1
  xfonts-base xfonts-75dpi xfonts-100dpi hershey-fonts-data # GLUT bitmap and stroke font data
  xvfb x11-apps netpbm                # windowed tests: X server, xwd screenshots, xwdtopnm
  x11-utils                           # xwininfo: finding the demo windows (demos/demos.sh)
  libglvnd-core-dev                   # glvnd/libglxabi.h: the GLX vendor libGLX_utahgl.so.0
  libgl-dev libopengl-dev             # glvnd's libGL, libGLX + libOpenGL: the vendor's test clients
  libegl-dev libegl-mesa0             # <EGL/egl.h> for the EGL face; Mesa's EGL: the reference of the EGL replays
  piglit mesa-utils                   # piglit's GL 1.x tests through the GLX drop-in (conformance/piglit); glxinfo
  glew-utils                          # glewinfo, visualinfo: GLEW programs on the drop-in (dropin.glewinfo)
  apitrace xscreensaver-gl xscreensaver-gl-extra xscreensaver-data xdotool # replays, hacks live (conformance/replay)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
