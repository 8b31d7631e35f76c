#!/usr/bin/env bash
# ctest conformance.threads-identical: every scene renders the same bytes on
# utahgl with one raster thread and with several (ARCHITECTURE: output is
# identical for any thread count).
set -euo pipefail
driver="$1"; work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
count=0
for scene in $("$driver" --list); do
  UTAHGL_THREADS=1 "$driver" "$scene" "$work/one.raw" >/dev/null
  UTAHGL_THREADS=3 "$driver" "$scene" "$work/three.raw" >/dev/null
  cmp -s "$work/one.raw" "$work/three.raw" || { echo "differs with threads: $scene"; exit 1; }
  count=$((count + 1))
done
echo "$count scenes identical with 1 and 3 raster threads"
