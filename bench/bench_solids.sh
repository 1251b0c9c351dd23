#!/usr/bin/env bash
# Solids against the mesh they are made from: Subdivision 43's generation G (default 7) as a binary
# STL of shells (--solid) and of frames (--frame-width), against today's OBJ of the same generation,
# and the STL's rate against dd writing as many bytes into the same folder. Alternating, wall clock
# of the whole command (the file committed, synced), medians; then the peak memory of generation 10
# as STL, which streams as the other writers do.
#   bench/bench_solids.sh [repetitions] [generation]
#   SKIP_G10=1 bench/bench_solids.sh ...   (the rates alone, without generation 10's half minute)
set -euo pipefail
cd "$(dirname "$0")/.."
repetitions=${1:-5} generation=${2:-7}
rules=rules/q12_t9_p2_o10.rules
work=$(mktemp -d -p "${TMPDIR:-/tmp}")
trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)}'; }
seconds() { local start end; start=$(date +%s.%N); "$@" > /dev/null 2>&1; end=$(date +%s.%N); echo "$end - $start" | bc -l; }
for ((r = 0; r < repetitions; ++r)); do
  seconds build/anygeo-run "$rules" -g "$generation" -o "$work/g.obj" >> "$work/obj"
  seconds build/anygeo-run "$rules" -g "$generation" --solid 0.02 -o "$work/g.stl" >> "$work/stl"
  seconds build/anygeo-run "$rules" -g "$generation" --solid 0.02 --frame-width 0.001 -o "$work/f.stl" >> "$work/frames"
  bytes=$(stat -c %s "$work/g.stl")
  seconds dd if=/dev/zero of="$work/dd.bin" bs=1M count=$(((bytes + 1048575) / 1048576)) conv=fsync >> "$work/dd"
done
obj=$(median < "$work/obj") stl=$(median < "$work/stl") frames=$(median < "$work/frames") dd=$(median < "$work/dd")
bytes=$(stat -c %s "$work/g.stl")
megabytes=$(echo "$bytes / 1000000" | bc -l)
printf 'generation %s: OBJ %.3f s; STL of shells %.3f s (%.2fx OBJ), of frames %.3f s (%.2fx OBJ)\n' \
  "$generation" "$obj" "$stl" "$(echo "$stl / $obj" | bc -l)" "$frames" "$(echo "$frames / $obj" | bc -l)"
printf 'STL %.0f MB: %.0f MB/s; dd %.0f MB/s; STL at %.2fx dd'"'"'s rate\n' "$megabytes" \
  "$(echo "$megabytes / $stl" | bc -l)" "$(echo "$megabytes / $dd" | bc -l)" "$(echo "$dd / $stl" | bc -l)"
[ -n "${SKIP_G10:-}" ] || /usr/bin/time -f 'generation 10 as STL: peak memory %M kB, %e s' \
  build/anygeo-run "$rules" -g 10 --max-faces 40000000 --solid 0.001 -o "$work/g10.stl" > /dev/null
