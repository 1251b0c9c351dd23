#!/usr/bin/env bash
# anygeo-studio as people start it, beside tests/studio_busy_port.sh: a path that is not a workspace
# is one error and a non-zero exit; --open hands the URL it prints to xdg-open, and says what to do
# where there is none; Ctrl-C ends it at once; it removes the scratch folders of studios gone.
#   studio_command_line.sh ANYGEO_STUDIO SOURCE_DIR WORK_DIR
set -uo pipefail
studio=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work/bin" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# The studio on `args` (with PATH as $studio_path says), until it prints its URL; its pid in $pid
# and its URL in $url.
start() {
  PATH="$studio_path" "$studio" "$@" > studio.out 2>&1 &
  pid=$!
  for _ in $(seq 200); do grep -q 'http://' studio.out && break; sleep 0.05; done
  url=$(sed -n 's|^anygeo-studio: serving .* at \(http://[^ ]*\)$|\1|p' studio.out)
  [ -n "$url" ] || { cat studio.out; fail "no URL printed for $*"; }
}

echo "not rules" > notes.txt
for bad in notes.txt missing; do
  "$studio" "$bad" --port 0 > out.txt 2>&1 && fail "$bad was served"
  [ "$(wc -l < out.txt)" = 1 ] && grep -q "^anygeo-studio: .*$bad" out.txt || { cat out.txt; fail "$bad: not one error naming it"; }
done
echo "ok: a path that is not a workspace"

# An xdg-open of the test's own notes the URL it is given.
printf '#!/bin/sh\necho "$1" > "%s/opened.txt"\n' "$work" > bin/xdg-open && chmod +x bin/xdg-open
studio_path="$work/bin:$PATH" start "$source/rules" --port 0 --open
for _ in $(seq 100); do [ -s opened.txt ] && break; sleep 0.05; done
[ "$(cat opened.txt 2>/dev/null)" = "$url" ] || fail "xdg-open was given '$(cat opened.txt 2>/dev/null)', not $url"
kill -INT $pid
for _ in $(seq 100); do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
kill -0 $pid 2>/dev/null && { kill -9 $pid; fail "Ctrl-C did not end the studio within 5 s"; }
echo "ok: --open hands the URL to xdg-open, and Ctrl-C ends the studio"

# No xdg-open at all: the page's address, to open by hand.
rm bin/xdg-open
studio_path="$work/bin" start "$source/rules" --port 0 --open
for _ in $(seq 100); do grep -q "could not run xdg-open" studio.out && break; sleep 0.05; done
grep -qx "anygeo-studio: could not run xdg-open; open $url yourself" studio.out || { cat studio.out; fail "no word of the missing xdg-open"; }
kill -TERM $pid
wait $pid 2>/dev/null
echo "ok: without xdg-open it says where to go"

# A studio killed while it sent an export left its scratch folder: the next one removes it, and
# leaves a running process's alone.
mkdir -p tmp && sleep 0 &
wait $!
gone=$!
mkdir -p "tmp/anygeo-studio-$gone-3" "tmp/anygeo-studio-$$-0" && touch "tmp/anygeo-studio-$gone-3/q3_t5.g9.obj"
TMPDIR="$work/tmp" studio_path=$PATH start "$source/rules" --port 0
kill -TERM $pid
wait $pid 2>/dev/null
[ -e "tmp/anygeo-studio-$gone-3" ] && fail "the scratch folder of process $gone, which is gone, stayed"
[ -d "tmp/anygeo-studio-$$-0" ] || fail "a running process's scratch folder was removed"
grep -qx "anygeo-studio: removed $work/tmp/anygeo-studio-$gone-3, left by process $gone, which is gone" studio.out ||
  { cat studio.out; fail "the removal was not said"; }
echo "ok: the scratch folders of studios gone are removed"
