#!/usr/bin/env bash
# Runs Debian's prebuilt piglit GL 1.x tests (tests.txt) on Mesa (the system's libGL, llvmpipe)
# and on utahgl (LD_LIBRARY_PATH=<dropin>, whose libGL.so.1 is utahgl's GLX face and libEGL.so.1
# its EGL face) under private Xvfb servers, and prints one row per test: test, Mesa result,
# utahgl result, verdict. utahgl claims what it implements, GL 1.5: no version override.
#
#   pass             utahgl passes (and Mesa does)
#   expected-fail    utahgl fails, and expected-failures.txt names the missing feature
#   skip-on-mesa     Mesa does not pass: the test says nothing about utahgl, not counted
#   UNEXPECTED FAIL  Mesa passes, utahgl does not, and the test is not listed
#   UNEXPECTED PASS  listed as an expected failure but passes: the list must be updated
#   CRASH / TIMEOUT  utahgl died of a signal or hit the per-test timeout (and Mesa did not);
#                    never acceptable, even for a listed test
#
# Exit status: 0 when every row is pass, expected-fail or skip-on-mesa; 1 otherwise; 2 on a
# usage or environment error; 77 (ctest's SKIP_RETURN_CODE) when piglit is not installed.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() {
  cat <<EOF
usage: $0 [options]
  --build DIR      build directory (default: <repo>/build); results go to DIR/conformance/piglit
  --dropin DIR     directory holding utahgl's libGL.so.1 (default: <build>/dropin)
  --vendor DIR     run utahgl instead as glvnd's GLX vendor: the system's libGL.so.1 with
                   __GLX_VENDOR_LIBRARY_NAME=utahgl and DIR holding libGLX_utahgl.so.0
  --out DIR        where results and logs go (default: <build>/conformance/piglit)
  --list FILE      test list (default: tests.txt next to this script); repeatable, e.g. add
                   tests-slow.txt
  --expected FILE  expected failures (default: expected-failures.txt next to this script)
  --only REGEX     run only the tests whose command matches REGEX (bash =~)
  --jobs N         parallel workers, one Xvfb each (default: 2)
  --timeout S      per-test timeout in seconds (default: 30)
  --platform P     piglit's window system: glx (default) or x11_egl (EGL on X11, through
                   libEGL.so.1: utahgl's from --dropin)
  --display-base N first X display number tried for the workers' Xvfb servers (default 90;
                   taken numbers are skipped)
  --mesa-only      run Mesa only (to develop the list); the utahgl column reads not-run
  --utahgl-only    run utahgl only (make-list.py's probe); the Mesa column reads not-run and
                   the exit status is 0 whatever the results
EOF
}

BUILD="$HERE/../../build"
DROPIN="" VENDOR="" OUT="" ONLY="" MESA_ONLY=0 UTAHGL_ONLY=0 JOBS=2 TIMEOUT=30 PLATFORM=glx DISPLAY_BASE=90
LISTS=() EXPECTED="$HERE/expected-failures.txt"
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$2; shift 2 ;;
    --dropin) DROPIN=$2; shift 2 ;;
    --vendor) VENDOR=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --list) LISTS+=("$2"); shift 2 ;;
    --expected) EXPECTED=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --timeout) TIMEOUT=$2; shift 2 ;;
    --platform) PLATFORM=$2; shift 2 ;;
    --display-base) DISPLAY_BASE=$2; shift 2 ;;
    --mesa-only) MESA_ONLY=1; shift ;;
    --utahgl-only) UTAHGL_ONLY=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
[ ${#LISTS[@]} -gt 0 ] || LISTS=("$HERE/tests.txt")
case $PLATFORM in
  glx) FACE=libGL.so.1 ;;
  x11_egl) FACE=libEGL.so.1 ;;
  *) usage >&2; exit 2 ;;
esac
[[ "$DISPLAY_BASE" =~ ^[0-9]+$ ]] || { usage >&2; exit 2; }
DROPIN=${DROPIN:-$BUILD/dropin}
# How utahgl is reached: the drop-in libGL.so.1, or the system's with utahgl as its vendor.
UTAHGL_LIB=$DROPIN/$FACE UTAHGL_ENV=(LD_LIBRARY_PATH="$DROPIN")
if [ -n "$VENDOR" ]; then
  UTAHGL_LIB=$VENDOR/libGLX_utahgl.so.0
  UTAHGL_ENV=(LD_LIBRARY_PATH="$VENDOR" __GLX_VENDOR_LIBRARY_NAME=utahgl)
fi
OUT=${OUT:-$BUILD/conformance/piglit}

PIGLIT_BIN=${PIGLIT_BIN:-/usr/lib/x86_64-linux-gnu/piglit/bin}
if [ ! -x "$PIGLIT_BIN/gl-1.0-readpixsanity" ]; then
  echo "piglit is not installed ($PIGLIT_BIN): apt-get install piglit; skipping" >&2
  exit 77
fi
for tool in Xvfb timeout; do
  command -v "$tool" >/dev/null || { echo "$tool not found (scripts/setup-debian.sh)" >&2; exit 2; }
done

# Forks are slow on a loaded machine: the per-test work uses bash builtins only.
trim() {
  local s=${1#"${1%%[![:space:]]*}"}
  echo "${s%"${s##*[![:space:]]}"}"
}

# The tests: one command a line, '#' comments and blank lines ignored.
TESTS=()
while IFS= read -r line; do
  line=$(trim "${line%%#*}")
  [ -n "$line" ] || continue
  if [ -n "$ONLY" ] && ! [[ "$line" =~ $ONLY ]]; then continue; fi
  [ -x "$PIGLIT_BIN/${line%% *}" ] || { echo "not a piglit binary: $line" >&2; exit 2; }
  TESTS+=("$line")
done < <(cat "${LISTS[@]}")
[ ${#TESTS[@]} -gt 0 ] || { echo "no tests selected" >&2; exit 2; }

# Expected failures: "<command> | <missing feature> | issue <N>".
declare -A EXPECT
if [ -f "$EXPECTED" ]; then
  while IFS= read -r line; do
    [[ "$line" =~ ^[[:space:]]*(#|$) ]] && continue
    cmd=$(trim "${line%% | *}")
    why=${line#* | }
    [ "$why" != "$line" ] || { echo "$EXPECTED: no feature named: $line" >&2; exit 2; }
    EXPECT[$cmd]=$why
  done <"$EXPECTED"
fi

# OUT may be CMake's binary directory for conformance/piglit: only what this script writes goes.
rm -rf "$OUT/logs" "$OUT/results.md" "$OUT/results.tsv"
mkdir -p "$OUT/logs/mesa" "$OUT/logs/utahgl"
WORK=$(mktemp -d)
XPIDS=() WPIDS=()
cleanup() {
  # A worker's running test (its timeout process) first, then the worker, then the servers.
  for pid in "${WPIDS[@]}"; do pkill -P "$pid" 2>/dev/null || true; done
  for pid in "${WPIDS[@]}" "${XPIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  rm -rf "$WORK"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# One Xvfb per worker: each worker runs its tests one at a time, so no window of another test
# ever covers one that reads its front buffer.
free_display() {
  local n=$1
  while [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; do n=$((n + 1)); done
  echo "$n"
}
# start_xvfb N: true once Xvfb :N accepts connections; false when it died (number taken by a
# server that started meanwhile) or never got ready.
start_xvfb() {
  Xvfb ":$1" -screen 0 1280x1024x24 -nolisten tcp >"$WORK/xvfb$1.log" 2>&1 &
  XPIDS+=($!)
  for _ in $(seq 100); do
    [ -e "/tmp/.X11-unix/X$1" ] && return 0
    kill -0 "${XPIDS[-1]}" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}
DISPLAYS=()
n=$DISPLAY_BASE
for ((w = 0; w < JOBS; w++)); do
  for ((try = 0; ; try++)); do
    n=$(free_display "$n")
    start_xvfb "$n" && break
    [ "$try" -lt 10 ] || { echo "Xvfb :$n did not start:" >&2; cat "$WORK/xvfb$n.log" >&2; exit 2; }
    n=$((n + 1))
  done
  DISPLAYS+=("$n")
  n=$((n + 1))
done

# utahgl must really be the library (libGL.so.1, or libEGL.so.1 for x11_egl) that
# LD_LIBRARY_PATH brings in: otherwise the utahgl column would silently be Mesa's.
UTAHGL=ok MESA=ok
[ "$UTAHGL_ONLY" = 0 ] || MESA=not-run
if [ "$MESA_ONLY" = 1 ]; then
  UTAHGL=not-run
elif [ ! -e "$UTAHGL_LIB" ]; then
  echo "no $UTAHGL_LIB (build target utahgl_glx or the EGL face): every utahgl result reads no-dropin" >&2
  UTAHGL=no-dropin
else
  info=(glxinfo -B) query='renderer string'
  [ "$PLATFORM" = glx ] || info=(eglinfo) query='vendor'
  if command -v "${info[0]}" >/dev/null; then
    renderer=$(env DISPLAY=":${DISPLAYS[0]}" "${UTAHGL_ENV[@]}" timeout 20 "${info[@]}" 2>&1 |
      grep -i "$query" || true)
    if ! grep -qi utahgl <<<"$renderer"; then
      echo "${UTAHGL_ENV[*]} ${info[*]} does not name utahgl: '$renderer'" >&2
      exit 2
    fi
  fi
fi


# run_one DRIVER DISPLAY COMMAND: writes logs/DRIVER/<slug>.txt and prints "result seconds".
run_one() {
  local driver=$1 display=$2 cmd=$3 log rc result="" start end line
  log="$OUT/logs/$driver/${cmd//[^A-Za-z0-9_.=-]/_}.txt"
  local -a argv env=(DISPLAY=":$display" PIGLIT_PLATFORM="$PLATFORM")
  read -ra argv <<<"$cmd"
  [ "$driver" = utahgl ] && env+=("${UTAHGL_ENV[@]}")
  start=$EPOCHREALTIME
  rc=0
  env -u LD_LIBRARY_PATH -u LD_PRELOAD "${env[@]}" timeout -k 5 "$TIMEOUT" \
    "$PIGLIT_BIN/${argv[0]}" "${argv[@]:1}" -auto >"$log" 2>&1 </dev/null || rc=$?
  end=$EPOCHREALTIME
  while IFS= read -r line; do
    [[ "$line" =~ \"result\":\ *\"([a-z]+)\" ]] && result=${BASH_REMATCH[1]}
  done <"$log"
  if [ "$rc" = 124 ] || [ "$rc" = 137 ]; then
    result=timeout
  elif [ "$rc" -gt 128 ]; then
    result="crash(SIG$(kill -l $((rc - 128)) 2>/dev/null || echo $((rc - 128))))"
  elif [ -z "$result" ]; then
    result=fail # exited normally without a result line (e.g. "requires 2 texture units")
  fi
  echo "rc=$rc" >>"$log"
  local us=$((${end/./} - ${start/./}))
  printf '%s %d.%d\n' "$result" $((us / 1000000)) $((us / 100000 % 10))
}

# The jobs, "index driver", striped over the workers (worker w runs jobs w, w + JOBS, ...; a
# shared queue would cost forks per job). The drivers alternate in order so that each worker
# gets both drivers' share of the tests.
JOBLIST=()
for i in "${!TESTS[@]}"; do
  if [ "$UTAHGL" != ok ]; then JOBLIST+=("$i mesa")
  elif [ "$MESA" != ok ]; then JOBLIST+=("$i utahgl")
  elif [ $((i % 2)) = 0 ]; then JOBLIST+=("$i mesa" "$i utahgl")
  else JOBLIST+=("$i utahgl" "$i mesa")
  fi
done
worker() {
  local w=$1 k i driver
  for ((k = w; k < ${#JOBLIST[@]}; k += JOBS)); do
    read -r i driver <<<"${JOBLIST[$k]}"
    run_one "$driver" "${DISPLAYS[$w]}" "${TESTS[$i]}" >"$WORK/$driver.$i"
  done
}
T0=$(date +%s)
for w in "${!DISPLAYS[@]}"; do
  worker "$w" &
  WPIDS+=($!)
done
wait "${WPIDS[@]}"
ELAPSED=$(($(date +%s) - T0))

verdict() { # mesa utahgl listed: sets v
  [ "$1" != not-run ] && [ "$2" != not-run ] || { v=not-compared; return; }
  case "$2" in
    crash*) v=CRASH ;;
    timeout) v=TIMEOUT; [ "$1" != timeout ] || v=skip-on-mesa ;;  # Mesa too: no evidence
    *) if [ "$1" != pass ]; then v=skip-on-mesa
       elif [ "$2" = pass ]; then v=pass; [ "$3" = 0 ] || v="UNEXPECTED PASS"
       else v="UNEXPECTED FAIL"; [ "$3" = 0 ] || v=expected-fail
       fi ;;
  esac
}

declare -A COUNT=() REASON=()
MESA_PASS=0 UTAHGL_PASS=0
width=4
for t in "${TESTS[@]}"; do [ ${#t} -le "$width" ] || width=${#t}; done
row() { printf '%-*s  %-14s  %-14s  %s\n' "$width" "$@"; }
{
  echo "| test | Mesa | utahgl | verdict | missing feature |"
  echo "|---|---|---|---|---|"
} >"$OUT/results.md"
: >"$OUT/results.tsv"
row test Mesa utahgl verdict
for i in "${!TESTS[@]}"; do
  t=${TESTS[$i]}
  if [ "$MESA" = ok ]; then read -r mesa msec <"$WORK/mesa.$i"; else mesa=$MESA msec=0; fi
  if [ "$UTAHGL" = ok ]; then read -r utahgl usec <"$WORK/utahgl.$i"; else utahgl=$UTAHGL usec=0; fi
  listed=0 why=""
  if [ -n "${EXPECT[$t]+x}" ]; then listed=1 why=${EXPECT[$t]}; fi
  verdict "$mesa" "$utahgl" "$listed"
  COUNT[$v]=$((${COUNT[$v]:-0} + 1))
  [ "$mesa" != pass ] || MESA_PASS=$((MESA_PASS + 1))
  [ "$utahgl" != pass ] || UTAHGL_PASS=$((UTAHGL_PASS + 1))
  # Expected failures by their reason: the last field of the line ("beyond GL 1.5", ...).
  [ "$v" != expected-fail ] || REASON[${why##* | }]=$((${REASON[${why##* | }]:-0} + 1))
  row "$t" "$mesa" "$utahgl" "$v"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$t" "$mesa" "$msec" "$utahgl" "$usec" "$v" "$why" >>"$OUT/results.tsv"
  echo "| \`$t\` | $mesa | $utahgl | $v | $why |" >>"$OUT/results.md"
done

bad=$((${COUNT[UNEXPECTED FAIL]:-0} + ${COUNT[UNEXPECTED PASS]:-0} + ${COUNT[CRASH]:-0} + ${COUNT[TIMEOUT]:-0}))
summary="piglit: ${#TESTS[@]} tests: ${COUNT[pass]:-0} pass, ${COUNT[expected-fail]:-0} expected fail, \
${COUNT[UNEXPECTED FAIL]:-0} unexpected fail, ${COUNT[UNEXPECTED PASS]:-0} unexpected pass, \
${COUNT[CRASH]:-0} crash, ${COUNT[TIMEOUT]:-0} timeout, ${COUNT[skip-on-mesa]:-0} skipped (Mesa does not pass); \
${ELAPSED} s on $JOBS workers ($PLATFORM); Mesa passes $MESA_PASS, utahgl $UTAHGL_PASS"
reasons=""
for r in "${!REASON[@]}"; do reasons+="${reasons:+; }${REASON[$r]} $r"; done
[ -z "$reasons" ] || summary+=$'\n'"expected failures by reason: $reasons"
echo
echo "$summary"
echo "results: $OUT/results.md, logs: $OUT/logs/{mesa,utahgl}/"
printf '\n%s\n' "$summary" >>"$OUT/results.md"
[ "$bad" = 0 ] || [ "$UTAHGL_ONLY" = 1 ]
