#!/usr/bin/env bash
# The WebAssembly command line in node against the native one on one thread: Subdivision 43's
# generation G (default 9), bare and with --stats, alternating, the run's own time as each prints
# it (no process start), medians. WebAssembly twice: as node runs it by default, compiling each
# function as it is first called and again when it is hot, which the run's time then includes; and
# compiled whole before the run (--no-liftoff --no-wasm-lazy-compilation), as a page's worker runs
# it from its second run on. A native build of build-sse/ (-DANYGEO_ARCH=x86-64-v2: vectors of 4
# lanes, as WebAssembly's), where there is one, is timed too. Then the .wasm's size, raw and gzipped.
#   bench/bench_wasm.sh [repetitions] [generation]
set -euo pipefail
cd "$(dirname "$0")/.."
repetitions=${1:-7} generation=${2:-9}
rules=rules/q12_t9_p2_o10.rules
sides=(native wasm wasm-compiled)
[ -x build-sse/anygeo-run ] && sides+=(native-4-lanes)
command_of() {
  case $1 in
    native) echo build/anygeo-run ;;
    native-4-lanes) echo build-sse/anygeo-run ;;
    wasm) echo node build-wasm/anygeo-run.js ;;
    wasm-compiled) echo node --no-liftoff --no-wasm-lazy-compilation build-wasm/anygeo-run.js ;;
  esac
}
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)}'; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-8s' ""; for side in "${sides[@]}"; do printf ' %15s' "$side s"; done; printf '   (ratio to native)\n'
for mode in bare --stats; do
  flags=(); [ "$mode" = --stats ] && flags=(--stats)
  for ((r = 0; r < repetitions; ++r)); do
    for side in "${sides[@]}"; do
      read -ra command <<< "$(command_of "$side")"
      "${command[@]}" "$rules" -g "$generation" -j 1 "${flags[@]}" 2>&1 | grep -o 'in [0-9.]* s' | head -1 |
        cut -d' ' -f2 >> "$work/$side.$mode"
    done
  done
  printf '%-8s' "$mode"
  native=$(median < "$work/native.$mode")
  for side in "${sides[@]}"; do
    t=$(median < "$work/$side.$mode")
    awk -v t="$t" -v n="$native" 'BEGIN { printf " %8s (%4.2f)", t, t / n }'
  done
  echo
done
wasm_file=build-wasm/anygeo-run.wasm
echo "$wasm_file: $(stat -c %s "$wasm_file") bytes, $(gzip -9 -c "$wasm_file" | wc -c) gzipped"
