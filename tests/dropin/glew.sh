#!/usr/bin/env bash
# ctest dropin.glewinfo: Debian's GLEW tools (glew-utils), unmodified, on utahgl through
# <build>/dropin/libGL.so.1, under an Xvfb of their own. GLEW believes GL_VERSION and
# GL_EXTENSIONS and resolves every entry point with glXGetProcAddress, as GLEW-based
# programs do:
#   - glewinfo reports "OpenGL version 1.5 utahgl ... is supported";
#   - GL_VERSION_1_1 ... GL_VERSION_1_5 are OK with every entry point found, GL_VERSION_2_0
#     is MISSING (utahgl claims no more than it has);
#   - every extension GL_EXTENSIONS lists that GLEW knows is OK, entry points included, and
#     GLEW finds no extension that GL_EXTENSIONS does not list;
#   - visualinfo (GLEW's visual lister) names utahgl and lists visuals.
set -euo pipefail
dropin=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../glut/xvfb.sh
source "$here/../glut/xvfb.sh"
work=$(mktemp -d)
cleanup() {
  stop_xvfb
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

for tool in Xvfb xwininfo glewinfo visualinfo glxinfo; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed (scripts/setup-debian.sh)"; exit 77; }
done
XVFB_SCREEN=1024x768x24 start_xvfb 240 279 || fail "no Xvfb"
on_utahgl() { (cd "$work" && LD_LIBRARY_PATH=$dropin "$@"); }

on_utahgl glewinfo >"$work/glewinfo.txt" 2>&1 || fail "glewinfo: $(tail -5 "$work/glewinfo.txt")"
grep -E "^OpenGL version 1\.5 utahgl [0-9.]+ is supported" "$work/glewinfo.txt" ||
  fail "glewinfo does not see GL 1.5 on utahgl: $(grep -i 'version' "$work/glewinfo.txt")"

# Sections: "NAME:   STATUS" then "  glCommand:   OK|MISSING" lines.
awk '/^GL_[A-Za-z0-9_]+:/ { section = $1; sub(":", "", section); status[section] = $2
                             if (NF > 2) status[section] = status[section] " " $3 }
     /^  gl[A-Za-z0-9_]+:/ { if ($2 != "OK") missing[section] = missing[section] " " $1 }
     END { for (s in status) printf "%s\t%s\t%s\n", s, status[s], missing[s] }' \
  "$work/glewinfo.txt" | sort >"$work/sections.tsv"
status_of() { awk -F'\t' -v s="$1" '$1 == s { print $2 }' "$work/sections.tsv"; }
for v in 1_1 1_2 1_2_1 1_3 1_4 1_5; do
  line=$(awk -F'\t' -v s="GL_VERSION_$v" '$1 == s' "$work/sections.tsv")
  [ "$(status_of "GL_VERSION_$v")" = OK ] || fail "GL_VERSION_$v: $line"
  echo "GL_VERSION_$v: OK"
done
[ "$(status_of GL_VERSION_2_0)" = MISSING ] || fail "GL_VERSION_2_0: $(status_of GL_VERSION_2_0)"
echo "GL_VERSION_2_0: MISSING (as it must be)"

# GL_EXTENSIONS as the drop-in reports it (glxinfo on utahgl).
on_utahgl glxinfo >"$work/glxinfo.txt" 2>&1 || fail "glxinfo: $(tail -5 "$work/glxinfo.txt")"
sed -n '/^OpenGL extensions:/,/^$/p' "$work/glxinfo.txt" | tr ', ' '\n\n' | grep '^GL_' |
  sort -u >"$work/advertised.txt"
[ -s "$work/advertised.txt" ] || fail "glxinfo lists no GL extensions"
known=0
while read -r ext; do
  s=$(status_of "$ext")
  [ -n "$s" ] || continue  # an extension GLEW 2.2 does not know
  known=$((known + 1))
  [ "$s" = OK ] || fail "$ext is advertised but glewinfo says: $(awk -F'\t' -v s="$ext" '$1 == s' "$work/sections.tsv")"
done <"$work/advertised.txt"
echo "glewinfo: all $known advertised extensions GLEW knows are OK ($(wc -l <"$work/advertised.txt") advertised)"
# No extension is OK for GLEW that GL_EXTENSIONS does not list (GLEW reads the string).
extra=$(awk -F'\t' '$2 == "OK" && $1 !~ /^GL_VERSION_/ && $1 ~ /^GL_/ { print $1 }' "$work/sections.tsv" |
  grep -vxF -f "$work/advertised.txt" || true)
[ -z "$extra" ] || fail "glewinfo finds extensions utahgl does not advertise: $extra"

on_utahgl visualinfo >"$work/visualinfo.txt" 2>&1 || fail "visualinfo: $(tail -5 "$work/visualinfo.txt")"
grep -q "OpenGL vendor string: utahgl" "$work/visualinfo.txt" || fail "visualinfo did not load utahgl"
grep -q "OpenGL version string: 1.5 utahgl" "$work/visualinfo.txt" || fail "visualinfo: not GL 1.5"
visuals=$(grep -cE "^ \| +[0-9]+ \| " "$work/visualinfo.txt" || true)
echo "visualinfo lists $visuals visuals"
[ "$visuals" -gt 0 ] || fail "visualinfo lists no visuals: $(head -40 "$work/visualinfo.txt")"
echo PASS
