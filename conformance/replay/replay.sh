#!/usr/bin/env bash
# Programs nobody here wrote, as the test (conformance/replay/README.md).
#
#   replay.sh [options] replay NAME   record NAME's trace on Mesa under Xvfb (apitrace), check
#                                     what it needs (needs.py), replay it with glretrace /
#                                     eglretrace on Mesa and on utahgl, compare fixed frames by
#                                     the conformance bar (demo-compare)
#   replay.sh [options] live NAME     run the program 5 s in a window on Mesa and on utahgl:
#                                     no crash, no hang, no GL error, not one flat colour; fps
#   replay.sh [options] report        the tables OUT/replay.md and OUT/live.md from the rows
#   replay.sh [options] names GROUP   the names of the list in GROUP (ci, full, beyond; or all)
#
# options: --build DIR (default <repo>/build), --dropin DIR (default <build>/dropin), --list
# FILE (default programs.txt here), --out DIR (default <build>/conformance/replay), --frames N
# and --seconds S (a recording stops after N frames or S seconds; default 300 and 20).
#
# Exit status: 0 when the result is what the list expects, 1 when not, 2 on an environment
# error, 77 (ctest's SKIP_RETURN_CODE) for an EGL program while <dropin>/libEGL.so.1 is absent.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
BUILD="$HERE/../../build" DROPIN="" LIST="$HERE/programs.txt" OUT=""
FRAMES=300            # a recording stops after FRAMES frames, cut to its first FRAMES frames
RECORD_SECONDS=20     # or after RECORD_SECONDS
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$2; shift 2 ;;
    --dropin) DROPIN=$2; shift 2 ;;
    --list) LIST=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --frames) FRAMES=$2; shift 2 ;;
    --seconds) RECORD_SECONDS=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { sed -n '2,18p' "$0" >&2; exit 2; }
BUILD=$(cd "$BUILD" && pwd)
DROPIN=${DROPIN:-$BUILD/dropin}
OUT=${OUT:-$BUILD/conformance/replay}

die() { echo "replay.sh: $*" >&2; exit 2; }

# The record, the replays and the live runs, and the window sizes (small: utahgl is a CPU
# renderer, and a replay draws a few hundred frames twice).
SNAPSHOTS=6           # frames compared, spread evenly over the cut trace
LIVE_SECONDS=5
REPLAY_GEOMETRY=320x240
LIVE_GEOMETRY=640x480
HACKS=/usr/libexec/xscreensaver
COMPARE=$BUILD/demos/demo-compare
SWAPCOUNT=$BUILD/conformance/replay/libreplay-swapcount.so

# ---------------------------------------------------------------------------------------------
# The list: name, API (glx, egl), group (ci, full, beyond), expectation (pass, differs,
# beyond), keys typed into the window while recording ("-": none), then the command:
# "@hack NAME ARGS" (an xscreensaver hack), "@demo NAME" (a lecture demo's freeglut + Mesa
# build, from <build>/demos/demos.tsv) or a program and its arguments.

NAME="" API="" GROUP="" EXPECT="" KEYS="" COMMAND=()
read_entry() {  # NAME
  local line
  line=$(awk -v n="$1" '$1 == n' "$LIST")
  [ -n "$line" ] || die "no program $1 in $LIST"
  read -r NAME API GROUP EXPECT KEYS rest <<<"$line"
  # shellcheck disable=SC2206  # the command is words
  local words=($rest)
  case ${words[0]} in
    @hack) COMMAND=("$HACKS/${words[1]}" "${words[@]:2}") ;;
    @demo)
      local demo
      demo=$(awk -F'\t' -v n="${words[1]}" '$1 == n {print $2 "\t" $5}' "$BUILD/demos/demos.tsv")
      [ -n "$demo" ] || die "no demo ${words[1]} in $BUILD/demos/demos.tsv"
      # shellcheck disable=SC2206
      COMMAND=(${demo%%$'\t'*} ${demo#*$'\t'})
      ;;
    *) COMMAND=("${words[@]}") ;;
  esac
  [ -x "${COMMAND[0]}" ] || command -v "${COMMAND[0]}" >/dev/null || die "${COMMAND[0]} not found"
}

is_hack() { [[ ${COMMAND[0]} == "$HACKS"/* ]]; }

# The hacks find their helpers (xscreensaver-getimage) on the PATH, as xscreensaver runs them.
export PATH="$HACKS:$PATH"

# A hack's window: the geometry, no pause between frames.
hack_args() {  # GEOMETRY
  if is_hack; then echo "-window -geometry $1 -delay 0"; fi
}

# ---------------------------------------------------------------------------------------------
# X: a private Xvfb on a free display (-displayfd), gone with the script.

XVFB_PID="" TMP=""
cleanup() {
  if [ -n "$XVFB_PID" ]; then kill "$XVFB_PID" 2>/dev/null || true; wait "$XVFB_PID" 2>/dev/null || true; fi
  if [ -n "$TMP" ]; then rm -rf "$TMP"; fi
}
trap cleanup EXIT

start_xvfb() {
  exec 3>"$TMP/display"
  Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp </dev/null >"$TMP/xvfb.log" 2>&1 &
  XVFB_PID=$!
  exec 3>&-
  for _ in $(seq 100); do [ -s "$TMP/display" ] && break; sleep 0.1; done
  [ -s "$TMP/display" ] || die "Xvfb did not start: $(cat "$TMP/xvfb.log")"
  export DISPLAY=":$(head -n1 "$TMP/display")"
}

# The id of the first viewable top-level window, empty when there is none yet.
top_window() {
  local id
  for id in $(xwininfo -root -children 2>/dev/null | awk '/^ +0x[0-9a-f]+ "/ {print $1}'); do
    if xwininfo -id "$id" 2>/dev/null | grep -q "Map State: IsViewable"; then echo "$id"; return; fi
  done
}

wait_window() {  # PID -> window id, or fails
  local id=""
  for _ in $(seq 100); do
    kill -0 "$1" 2>/dev/null || return 1
    id=$(top_window)
    [ -n "$id" ] && { echo "$id"; return 0; }
    sleep 0.1
  done
  return 1
}

# Command prefixes (env, which execs the program: a background one's $! is the program's).
mesa_env=(env LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe)
utahgl_env=(env LD_LIBRARY_PATH="$DROPIN")
# REPLAY_GL_VERSION (below) is claimed by utahgl too, through its version override.
[ -z "${REPLAY_GL_VERSION:-}" ] || utahgl_env+=(UTAHGL_GL_VERSION_OVERRIDE="$REPLAY_GL_VERSION")

need_egl_dropin() {
  if [ "$API" = egl ] && [ ! -e "$DROPIN/libEGL.so.1" ]; then
    echo "SKIP: $NAME creates its context with EGL and $DROPIN/libEGL.so.1 (utahgl's EGL face) is absent"
    write_row "$1" "| $NAME | $API | - | - | - | skipped: no utahgl libEGL.so.1 in the build | ${2:-} |"
    exit 77
  fi
}

# ---------------------------------------------------------------------------------------------
# Rows and tables

write_row() {  # KIND ROW
  mkdir -p "$OUT/$1"
  echo "$2" >"$OUT/$1/$NAME.row"
}

table() {  # KIND TITLE HEADER
  local rows=("$OUT/$1"/*.row) file="$OUT/$1.md"
  [ -e "${rows[0]}" ] || return 0
  {
    echo "# $2"
    echo
    echo "Written by conformance/replay/replay.sh on $(date -u '+%Y-%m-%d %H:%M UTC'); Mesa: $(mesa_version)."
    echo
    summary "$1" "${rows[@]}"
    echo
    echo "$3"
    sort "${rows[@]}"
  } >"$file.tmp"
  mv "$file.tmp" "$file"
}

# One line of counts over the rows: verdicts (replay) or passes and the fps ratios (live).
summary() {  # KIND ROWS...
  local kind=$1
  shift
  if [ "$kind" = replay ]; then
    awk -F'|' '{v = $7; gsub(/^ +| +$/, "", v); sub(/[ :(].*/, "", v); n[v]++; t++}
      END {printf "%d programs:", t; for (k in n) printf " %s %d,", k, n[k]; print ""}' "$@" | sed 's/,$//'
  else
    awk -F'|' '{v = $8; gsub(/^ +| +$/, "", v); sub(/[ :].*/, "", v); n[v]++; t++
        r = $6 + 0; if (r > 0) {s += log(r); c++; ratio[c] = r}}
      END {printf "%d hacks:", t; for (k in n) printf " %s %d,", k, n[k]
        if (c) printf " utahgl/Mesa fps ratio: geometric mean %.2f over %d", exp(s / c), c
        print ""}' "$@" | sed 's/,$//'
  fi
}

mesa_version() {
  dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null || echo unknown
}

report() {
  table replay "apitrace replays: utahgl against Mesa (llvmpipe)" \
    "| program | API | frames compared | worst within 2 | max diff | verdict | notes |
|---|---|---|---|---|---|---|"
  table live "The programs live: utahgl against Mesa (llvmpipe), ${LIVE_SECONDS} s, ${LIVE_GEOMETRY}" \
    "| program | API | Mesa fps | utahgl fps | utahgl / Mesa | colours | verdict | notes |
|---|---|---|---|---|---|---|---|"
}

# The verdict against the list's expectation: 0 when they agree.
judge() {  # RESULT (pass, differs, beyond, fail)
  case "$1/$EXPECT" in
    pass/pass | differs/differs | beyond/beyond) return 0 ;;
    *) echo "$NAME: $1, the list expects $EXPECT"; return 1 ;;
  esac
}

# ---------------------------------------------------------------------------------------------
# replay

# GL_EXTENSIONS of utahgl, once per output folder.
utahgl_extensions() {
  local file="$TMP/utahgl-extensions.txt"
  if [ ! -s "$file" ]; then
    "${utahgl_env[@]}" glxinfo -display "$DISPLAY" -l 2>/dev/null | gl_extensions >"$file.tmp"
    [ -s "$file.tmp" ] || die "no GL_EXTENSIONS from utahgl's libGL.so.1 in $DROPIN"
    mv "$file.tmp" "$file"
  fi
  echo "$file"
}

gl_extensions() {  # glxinfo output -> one extension a line
  awk '/^OpenGL extensions:/ {on = 1; next} on && /^ +GL_/ {print; next} {on = 0}' |
    tr -d ' ' | tr ',' '\n' | grep . || true
}

# The recording runs on Mesa told to advertise what utahgl does: utahgl's GL_VERSION and, of
# Mesa's extensions, only those utahgl has, so that a program takes the path it takes on
# utahgl. Mesa keeps some it cannot disable (it warns; disabling them anyway breaks the
# others): needs.py still checks every call and enum of the trace. REPLAY_GL_VERSION, when
# set, is claimed instead of utahgl's version, by Mesa and by utahgl (UTAHGL_GL_VERSION_OVERRIDE:
# to run programs for a version to come).
record_overrides() {
  local file="$TMP/mesa-overrides.txt"
  if [ ! -s "$file" ]; then
    local version disable
    version=${REPLAY_GL_VERSION:-$("${utahgl_env[@]}" glxinfo -display "$DISPLAY" 2>/dev/null |
      sed -nE 's/^OpenGL version string: ([0-9]+\.[0-9]+).*/\1/p')}
    [ -n "$version" ] || die "no GL_VERSION from utahgl's libGL.so.1 in $DROPIN"
    disable=$("${mesa_env[@]}" glxinfo -display "$DISPLAY" -l 2>/dev/null | gl_extensions |
      grep -vxF -f "$(utahgl_extensions)" | sed 's/^/-/' | tr '\n' ' ')
    local kept
    kept=$("${mesa_env[@]}" MESA_GL_VERSION_OVERRIDE="$version" MESA_EXTENSION_OVERRIDE="$disable" \
      glxinfo -display "$DISPLAY" -l 2>&1 | sed -nE "s/^Warning: extension '(.*)' cannot be disabled/-\1/p")
    [ -z "$kept" ] || disable=$(tr ' ' '\n' <<<"$disable" | grep -vxF -f <(echo "$kept") | tr '\n' ' ')
    printf '%s\n%s\n' "$version" "$disable" >"$file.tmp"
    mv "$file.tmp" "$file"
  fi
  echo "MESA_GL_VERSION_OVERRIDE=$(sed -n 1p "$file")"
  echo "MESA_EXTENSION_OVERRIDE=$(sed -n 2p "$file")"
}

# While recording: the list's keys (xdotool names, "a,b,c") typed into the window 4 times, or
# with "expose", the window unmapped and mapped 8 times (a program that draws only on Expose
# then draws again: its first frame is not compared, see snapshot_calls).
drive_window() {  # PID
  local id
  id=$(wait_window "$1") || return 0
  sleep 0.5
  if [ "$KEYS" = expose ]; then
    for _ in $(seq 8); do
      xdotool windowunmap --sync "$id" 2>/dev/null || true
      xdotool windowmap --sync "$id" 2>/dev/null || true
      sleep 0.1
    done
  else
    xdotool windowfocus --sync "$id" 2>/dev/null || true
    local keys
    IFS=, read -r -a keys <<<"$KEYS"
    for _ in 1 2 3 4; do xdotool key --delay 40 "${keys[@]}" 2>/dev/null || true; done
  fi
  sleep 0.5
}

record() {  # TRACE
  local api=gl
  [ "$API" = egl ] && api=egl
  local overrides
  mapfile -t overrides < <(record_overrides)
  # shellcheck disable=SC2046  # hack_args is words
  # timeout: its own process group, to which it passes the TERM that ends the recording
  # (apitrace's wrapper would not pass it to the program).
  # In TMP: programs that start others (the hacks' image grabber) trace them to the cwd.
  (cd "$TMP" && exec "${mesa_env[@]}" "${overrides[@]}" LD_PRELOAD="$SWAPCOUNT" \
    REPLAY_SWAPS="$TMP/record-swaps" timeout -k 5 120 apitrace trace --api "$api" -o "$TMP/full.trace" "${COMMAND[@]}" \
    $(hack_args "$REPLAY_GEOMETRY") </dev/null >"${1%/*}/record.log" 2>&1) &
  local pid=$!
  if [ "$KEYS" != - ]; then
    drive_window "$pid"
  else
    for _ in $(seq $((RECORD_SECONDS * 10))); do
      kill -0 "$pid" 2>/dev/null || break
      [ "$(swaps_in "$TMP/record-swaps")" -gt "$FRAMES" ] && break
      sleep 0.1
    done
  fi
  kill -TERM "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  [ -s "$TMP/full.trace" ] || { tail -5 "${1%/*}/record.log"; return 1; }
  apitrace trim --frames="0-$((FRAMES - 1))" -o "$1" "$TMP/full.trace" >/dev/null 2>&1
}

# The call numbers of SNAPSHOTS swaps spread over the trace, the last included. The first frame
# is left out when there are others: glretrace resizes its window to the traced size at the
# first glViewport, and llvmpipe draws that frame in the stale size (the window's first
# 32x32), a difference of Mesa's replay, not of the program.
snapshot_calls() {  # DUMP
  grep -E '^[0-9]+ (glX|egl)SwapBuffers\(' "$1" | awk -v n="$SNAPSHOTS" '
    {call[NR] = $1}
    END {
      if (NR == 0) exit
      first = NR > 1 ? 2 : 1
      last = -1
      for (i = 0; i < n; i++) {
        k = (n == 1) ? NR : first + int(i * (NR - first) / (n - 1) + 0.5)
        if (k != last) { printf "%s%s", (out++ ? "," : ""), call[k]; last = k }
      }
    }'
}

swaps_in() {  # the swap counter's file: its count (0 before the first)
  if [ -s "$1" ]; then od -An -t d8 -N 8 "$1" | tr -d ' '; else echo 0; fi
}

frames_in() {  # CALLS
  awk '$2 ~ /SwapBuffers$/ {n += $1} END {print n + 0}' "$1"
}

# The GL errors glretrace saw, one "call name: error" a line, without the call numbers' noise.
gl_errors() {  # LOG
  grep -E 'glGetError\(' "$1" | sed -E 's/^[0-9]+: //' | sort | uniq -c | sort -rn || true
}

retrace() {  # WHO(mesa|utahgl) TRACE CALLS DIR
  local tool=glretrace
  [ "$API" = egl ] && tool=eglretrace
  mkdir -p "$4"
  local -n prefix="${1}_env"
  local preload=()
  # eglretrace's snapshots look glX functions up in the global scope, where Mesa's libGL.so.1
  # is; utahgl's is there only as a dependency of its libEGL.so.1, so it is preloaded.
  [ "$1/$API" = utahgl/egl ] && preload=(LD_PRELOAD="$DROPIN/libGL.so.1")
  "${prefix[@]}" "${preload[@]}" timeout 300 "$tool" -s "$4/" -S "$3" "$2" >"$4.log" 2>&1
}

cmd_replay() {
  [ -e "$SWAPCOUNT" ] || die "$SWAPCOUNT not built (cmake --build <build> --target replay-swapcount)"
  [ -x "$COMPARE" ] || die "$COMPARE not built (cmake --build <build> --target demo-compare)"
  local dir="$OUT/traces/$NAME" trace
  rm -rf "$dir"
  mkdir -p "$dir"
  trace="$dir/$NAME.trace"
  start_xvfb
  if ! record "$trace"; then
    write_row replay "| $NAME | $API | 0 | - | - | FAIL: no trace recorded on Mesa | |"
    judge fail
    return
  fi
  apitrace dump --color=never "$trace" >"$dir/dump.txt"
  local needs calls
  needs=$("$HERE/needs.py" "$dir/dump.txt" "$(utahgl_extensions)" || true)
  # What the trace calls, kept (the dump itself is large).
  sed -nE 's/^[0-9]+ ([A-Za-z0-9_]+)\(.*/\1/p' "$dir/dump.txt" | sort | uniq -c | sort -rn >"$dir/calls.txt"
  if [ -n "$needs" ]; then
    echo "$needs" >"$dir/needs.txt"
    rm -f "$dir/dump.txt"
    local summary
    summary=$(awk '{print $3}' <<<"$needs" | sort | uniq -c | sort -rn | awk '{printf "%s%s (%s)", (NR > 1 ? ", " : ""), $2, $1}')
    echo "$NAME needs more than utahgl advertises:"
    echo "$needs"
    write_row replay "| $NAME | $API | - | - | - | beyond: needs $summary | not replayed on utahgl |"
    judge beyond
    return
  fi
  calls=$(snapshot_calls "$dir/dump.txt")
  rm -f "$dir/dump.txt"
  need_egl_dropin replay "recorded on Mesa ($(frames_in "$dir/calls.txt") frames): needs only what utahgl advertises"
  if [ -z "$calls" ]; then
    write_row replay "| $NAME | $API | 0 | - | - | FAIL: the trace has no frame | |"
    judge fail
    return
  fi
  local status=0 notes=""
  retrace mesa "$trace" "$calls" "$dir/mesa" || { status=$?; notes="Mesa replay failed ($status)"; }
  retrace utahgl "$trace" "$calls" "$dir/utahgl" || { status=$?; notes="utahgl replay failed ($status): $(tail -1 "$dir/utahgl.log")"; }
  # Errors on utahgl that Mesa's replay of the same calls did not raise.
  local errors
  errors=$(comm -13 <(gl_errors "$dir/mesa.log" | awk '{$1 = ""; print}' | sort) \
                    <(gl_errors "$dir/utahgl.log" | awk '{$1 = ""; print}' | sort))
  local frames=0 worst=100 max=0 failed=0 line
  for png in "$dir/mesa"/*.png; do
    [ -e "$png" ] || continue
    local shot="$dir/utahgl/${png##*/}"
    if [ ! -s "$shot" ]; then failed=$((failed + 1)); continue; fi
    line=$("$COMPARE" "$shot" "$png" "${shot%.png}-diff.png" || true)
    echo "frame ${png##*/}: $line"
    frames=$((frames + 1))
    local w2 mx
    w2=$(sed -nE 's/.*within2 ([0-9.]+)%.*/\1/p' <<<"$line")
    mx=$(sed -nE 's/.* max ([0-9]+).*/\1/p' <<<"$line")
    [ -n "$w2" ] || { failed=$((failed + 1)); continue; }
    [[ $line == PASS* ]] || failed=$((failed + 1))
    worst=$(awk -v a="$worst" -v b="$w2" 'BEGIN {print (b < a) ? b : a}')
    [ "$mx" -gt "$max" ] && max=$mx
  done
  local expected
  expected=$(tr ',' '\n' <<<"$calls" | wc -l)
  [ "$frames" -eq "$expected" ] || notes="${notes:+$notes; }$((expected - frames)) of $expected snapshots missing"
  [ -z "$errors" ] || notes="${notes:+$notes; }GL errors on utahgl only: $(tr '\n' ';' <<<"$errors" | sed 's/  */ /g')"
  local result=pass verdict=pass
  if [ "$status" -ne 0 ] || [ "$frames" -ne "$expected" ] || [ -n "$errors" ]; then
    result=fail verdict=FAIL
  elif [ "$failed" -gt 0 ]; then
    result=differs verdict="differs in $failed of $frames frames"
  fi
  [ "$EXPECT" = differs ] && [ "$result" = differs ] && verdict="$verdict (documented)"
  notes="$(frames_in "$dir/calls.txt") frames traced${notes:+; $notes}"
  echo "$NAME: $frames frames, worst within 2 $worst%, max $max: $verdict ($notes)"
  write_row replay "| $NAME | $API | $frames | $worst% | $max | $verdict | ${notes//|//} |"
  judge "$result"
}

# ---------------------------------------------------------------------------------------------
# live

# One run: LIVE_SECONDS in a window, swaps counted, the window captured near the end. Prints
# "status fps colours recent" (recent: 1 when the last swap is within 1 s of the capture).
live_run() {  # WHO(mesa|utahgl) LOG
  local swaps="$TMP/swaps-$1"
  rm -f "$swaps"
  local -n prefix="${1}_env"
  # shellcheck disable=SC2046
  (cd "$TMP" && exec "${prefix[@]}" LD_PRELOAD="$SWAPCOUNT" REPLAY_SWAPS="$swaps" timeout -k 2 60 \
    "${COMMAND[@]}" $(hack_args "$LIVE_GEOMETRY") </dev/null >"$2" 2>&1) &
  local pid=$! id=""
  id=$(wait_window "$pid") || true
  sleep "$((LIVE_SECONDS - 1))"
  local colours=0
  if [ -n "$id" ] && kill -0 "$pid" 2>/dev/null; then
    xwd -id "$id" -silent 2>/dev/null | xwdtopnm 2>/dev/null >"$TMP/$1.ppm" || true
    if [ -s "$TMP/$1.ppm" ]; then
      colours=$(ppmhist -noheader <"$TMP/$1.ppm" | wc -l)
      pnmtopng <"$TMP/$1.ppm" >"${2%.log}.png" 2>/dev/null || true
    fi
  fi
  sleep 1
  local status=running now
  now=$(python3 -c 'import time; print(time.monotonic_ns())')  # the counter's clock
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 30); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  else
    wait "$pid" 2>/dev/null && status="exited(0)" || status="exited($?)"
  fi
  [ -n "$id" ] || status="$status,no-window"
  local count=0 first=0 last=0
  if [ -s "$swaps" ]; then read -r count first last <<<"$(od -An -t d8 -v "$swaps" | tr -s ' \n' ' ')"; fi
  local fps=0 recent=0
  [ "$count" -gt 1 ] && fps=$(awk -v c="$count" -v a="$first" -v b="$last" 'BEGIN {printf "%.1f", (c - 1) / ((b - a) / 1e9)}')
  # No hang: a frame within the last 1.5 s, or within 3 frame times for a slow program.
  if [ "$count" -gt 0 ]; then
    local limit=1500000000
    [ "$count" -gt 1 ] && limit=$((limit + 3 * (last - first) / (count - 1)))
    [ $((now - last)) -lt "$limit" ] && recent=1
  fi
  echo "$status $fps $colours $recent"
}

cmd_live() {
  need_egl_dropin live
  [ -e "$SWAPCOUNT" ] || die "$SWAPCOUNT not built (cmake --build <build> --target replay-swapcount)"
  local dir="$OUT/live-logs"
  mkdir -p "$dir"
  start_xvfb
  local m u
  read -r m_status m_fps m_colours _ < <(live_run mesa "$dir/$NAME-mesa.log")
  read -r u_status u_fps u_colours u_recent < <(live_run utahgl "$dir/$NAME-utahgl.log")
  # The machine is shared and an X server can vanish under us (demos/demos.sh saw it too):
  # then the run is redone once on a fresh one, never counted as the program's failure.
  if grep -q "Can't open display" "$dir/$NAME-utahgl.log" || ! kill -0 "$XVFB_PID" 2>/dev/null; then
    echo "$NAME: the X server went away; the utahgl run again on a fresh one"
    kill "$XVFB_PID" 2>/dev/null || true
    start_xvfb
    read -r u_status u_fps u_colours u_recent < <(live_run utahgl "$dir/$NAME-utahgl.log")
  fi
  local problems=()
  [ "$u_status" = running ] || problems+=("utahgl: $u_status: $(tail -c 300 "$dir/$NAME-utahgl.log" | tr '\n|' '  ')")
  [ "$u_recent" = 1 ] || problems+=("utahgl: no frame in its last 1.5 s and 3 frame times (a hang?)")
  if [ "$u_colours" -eq 0 ]; then
    problems+=("utahgl: its window could not be captured")
  elif [ "$u_colours" -eq 1 ]; then
    problems+=("utahgl: the window is one flat colour")
  fi
  if grep -qiE 'GL error|gl_error|utahgl: .*GL_INVALID|GL_OUT_OF_MEMORY' "$dir/$NAME-utahgl.log"; then
    problems+=("utahgl: GL error: $(grep -m1 -iE 'GL error|gl_error|GL_INVALID|GL_OUT_OF' "$dir/$NAME-utahgl.log" | tr '|' ' ')")
  fi
  local ratio="-"
  [ "$m_fps" != 0 ] && ratio=$(awk -v u="$u_fps" -v m="$m_fps" 'BEGIN {printf "%.2f", u / m}')
  local notes="" verdict=pass result=pass
  [ "$m_status" = running ] || notes="Mesa: $m_status"
  if [ ${#problems[@]} -gt 0 ]; then
    verdict="FAIL: ${problems[*]}" result=fail
  fi
  echo "$NAME live: Mesa $m_fps fps ($m_colours colours), utahgl $u_fps fps ($u_colours colours), ratio $ratio: $verdict"
  write_row live "| $NAME | $API | $m_fps | $u_fps | $ratio | $u_colours | $verdict | $notes |"
  # Live, a hack runs or it does not: the list's "differs" (pictures) still has to run.
  [ "$EXPECT" = beyond ] && { echo "$NAME needs more than GL 1.5: not run live"; return 1; }
  [ "$result" = pass ]
}

# ---------------------------------------------------------------------------------------------

case "$1" in
  replay | live)
    [ $# -eq 2 ] || die "usage: $0 $1 NAME"
    TMP=$(mktemp -d)
    read_entry "$2"
    mkdir -p "$OUT"
    status=0
    "cmd_$1" || status=$?
    report
    exit "$status"
    ;;
  report) report ;;
  names)
    awk -v g="${2:-all}" '!/^#/ && NF && (g == "all" || $3 == g) {print $1}' "$LIST" ;;
  *) die "unknown command $1" ;;
esac
