#!/usr/bin/env bash
# anygeo-studio twice on one port: the first serves (and says where), the second says the port is
# in use and exits non-zero, at once.
#   studio_busy_port.sh ANYGEO_STUDIO FOLDER WORK_DIR
set -uo pipefail
studio=$1 folder=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$studio" "$folder" --port 0 >"$work/first.out" 2>&1 &
first=$!
trap 'kill $first 2>/dev/null' EXIT
for _ in $(seq 100); do grep -q 'http://' "$work/first.out" && break; sleep 0.05; done
port=$(sed -n 's|^anygeo-studio: serving .* at http://127.0.0.1:\([0-9]*\)/$|\1|p' "$work/first.out")
[ -n "$port" ] || { echo "the first studio printed no URL:"; cat "$work/first.out"; exit 1; }
timeout 10 "$studio" "$folder" --port "$port" >"$work/second.out" 2>&1
status=$?
cat "$work/second.out"
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || { echo "the second studio exited with $status"; exit 1; }
grep -q "^anygeo-studio: cannot listen on 127.0.0.1:$port: the port is in use" "$work/second.out" || exit 1
kill -0 $first || { echo "the first studio stopped"; exit 1; }
