#!/usr/bin/env bash
# Set up, build and run every test: unit tests and the conformance scenes.
# --sanitize builds with ASan + UBSan in build-sanitize/ instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
dir=build
opts=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-sanitize
  opts=(-DCMAKE_BUILD_TYPE=Debug -DUTAHGL_SANITIZE=ON -DUTAHGL_BENCH=OFF)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1
fi
cmake -S . -B "$dir" -G Ninja "${opts[@]}"
cmake --build "$dir" -j"$(nproc)"
# The long suites run on request: ctest -L piglit-full (the whole piglit GL 1.x list),
# -L replay-full, -L hacks-full (label full: every replay and live hack).
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" -LE '^(full|piglit-full)$'
