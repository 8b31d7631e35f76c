#!/usr/bin/env bash
# `xvfb-run.sh <command>...`: the command under an Xvfb of its own (ctest egl.atexit).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../glut/xvfb.sh"
trap 'stop_xvfb' EXIT
start_xvfb 320 359
"$@"
