#!/usr/bin/env bash
# Four parts of one run under GNU Parallel (as on four machines, but on this one), merged with
# anygeo-merge: each merged file is the single run's, byte for byte (OBJ, PLY, DXF), and the
# merged statistics are the single run's figures. Exits 77 (skipped) without GNU Parallel.
#   split_run_under_parallel.sh ANYGEO_RUN ANYGEO_MERGE SOURCE_DIR WORK_DIR
set -euo pipefail
run=$1 merge=$2 source=$3 work=$4
command -v parallel >/dev/null || { echo "GNU Parallel is not installed (scripts/setup installs it)"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
sub43="$source/rules/q12_t9_p2_o10.rules"
crown="$sub43 --start $source/examples/crown-hall/building.obj"

# NAME, the run's arguments and the output's extension.
check() {
  local name=$1 arguments=$2 ext=$3
  "$run" $arguments -o "$name.whole.$ext" >/dev/null 2>&1
  parallel --halt now,fail=1 "$run" $arguments -j 1 --part {}/4 -o "$name.{}.$ext" '>/dev/null 2>&1' ::: 1 2 3 4
  "$merge" "$name.merged.$ext" "$name".{1..4}."$ext"
  cmp "$name.whole.$ext" "$name.merged.$ext"
}
check sub43_g7 "$sub43 -g 7" obj
check sub43_g7 "$sub43 -g 7" ply
check crown_g1 "$crown -g 1" dxf

# The statistics: the parts' JSON documents merged, against the single run's (times aside).
"$run" $sub43 -g 8 --stats --format json >whole.json
parallel --halt now,fail=1 "$run" $sub43 -g 8 -j 1 --stats --format json --part {}/4 '>' stats.{}.json ::: 1 2 3 4
"$merge" merged.json stats.{1..4}.json
/usr/bin/python3 - whole.json merged.json <<'PY'
import json, sys
docs = [json.load(open(f)) for f in sys.argv[1:]]
for d in docs:
    for g in d["generations"]:
        del g["cpu_ms"]
    del d["summary"]["seconds"], d["summary"]["peak_memory_mb"]
sys.exit(0 if docs[0] == docs[1] else "the merged statistics differ from the single run's")
PY
echo "four parts under GNU Parallel merged into the single run's OBJ, PLY, DXF and statistics"
