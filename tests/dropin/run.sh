#!/usr/bin/env bash
# ctest dropin.osmesa: a program linked against Mesa's libOSMesa, run with
# LD_LIBRARY_PATH=<build>/dropin, is rendered by utahgl and gives the same
# bytes as the same program linked with -lutahgl.
set -euo pipefail
mesa_build="$1"; utahgl_build="$2"; dropin="$3"; work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
renderer="$(LD_LIBRARY_PATH="$dropin" "$mesa_build" "$work/dropin.raw")"
echo "through dropin/: $renderer"
case "$renderer" in utahgl*) ;; *) echo "dropin/ did not load utahgl"; exit 1 ;; esac
"$utahgl_build" "$work/linked.raw" >/dev/null
cmp "$work/dropin.raw" "$work/linked.raw"
echo "identical images"
