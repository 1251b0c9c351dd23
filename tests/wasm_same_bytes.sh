#!/usr/bin/env bash
# The WebAssembly build against the native one, as a user of each would run them: the same command
# line, the same file bytes (OBJ, PLY, glTF, SVG, STL, 3MF, a cut sheet) and the same statistics,
# for Subdivision 43, a chance file with --seed, a guarded file, a <P...> rule, a facade and a mesh
# start. float32 in wasm is IEEE arithmetic, and the build without threads runs the same
# pipeline, so nothing may differ. Also: the formats the wasm build leaves out are refused with a
# message that says so.
#   wasm_same_bytes.sh NATIVE_ANYGEO_RUN WASM_ANYGEO_RUN_JS SOURCE_DIR WORK_DIR
set -uo pipefail
native=$1 wasm_js=$2 source=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$wasm_js" ] || fail "no WebAssembly build at $wasm_js: run scripts/build-wasm"
wasm() { node "$wasm_js" "$@"; }
compared=0

# One case: the same arguments to both, each writing the same name in a folder of its own (a file
# names its neighbours: an OBJ its .mtl), every file compared byte for byte.
same() {
  local name=$1 ext=$2; shift 2
  mkdir -p "native/$name" "wasm/$name"
  (cd "native/$name" && "$native" "$@" -o "$name.$ext" --no-sync > run.txt 2>&1) || { cat "native/$name/run.txt"; fail "native $name"; }
  (cd "wasm/$name" && wasm "$@" -o "$name.$ext" --no-sync > run.txt 2>&1) || { cat "wasm/$name/run.txt"; fail "wasm $name"; }
  [ -s "native/$name/$name.$ext" ] || fail "$name: an empty .$ext"
  for file in "native/$name"/*; do
    [ "$(basename "$file")" = run.txt ] && continue
    cmp "$file" "wasm/$name/$(basename "$file")" || fail "$name: $(basename "$file") differs"
  done
  compared=$((compared + 1))
}
# The statistics' table, every figure as printed (the times left out, which are the machines').
same_stats() {
  local name=$1; shift
  "$native" "$@" --stats --format json > "native-$name.json" || fail "native $name --stats"
  wasm "$@" --stats --format json > "wasm-$name.json" || fail "wasm $name --stats"
  /usr/bin/python3 "$source/tests/same_statistics.py" "native-$name.json" "wasm-$name.json" || fail "$name: the statistics differ"
  compared=$((compared + 1))
}

sub43="$source/rules/q12_t9_p2_o10.rules"
for ext in obj ply glb svg; do same "sub43-g6-$ext" "$ext" "$sub43" -g 6; done
same_stats sub43-g7 "$sub43" -g 7
same chance obj "$source/examples/choices/weathered.rules" -g 5 --seed 7
same_stats chance "$source/examples/choices/weathered.rules" -g 5 --seed 7
same guarded ply "$source/examples/choices/adaptive.rules" -g 5
same any-polygon obj "$source/examples/choices/any_polygon.rules" -g 4
same facade glb "$source/examples/crown-hall/prototype-1.facade"
same mesh-start obj "$sub43" --start "$source/examples/crown-hall/building.obj" -g 2
same welded obj "$sub43" -g 5 --weld global
# Solids, frames and cut sheets: the shells' geometry in double, the facets' normals in vectors.
same shells stl "$sub43" -g 5 --solid 0.02
same frames stl "$sub43" -g 5 --solid 0.02 --frame-width 0.002
same ascii stl "$sub43" -g 4 --solid 0.02 --ascii-stl
same facade-frames 3mf "$source/examples/crown-hall/prototype-1.facade" --base -0.2 --frame-width 0.01
same cut-sheet obj "$sub43" -g 5 --frame-width 0.002 --cut-sheet cut.svg

# What the wasm build has no library for is refused before any work, and says why.
wasm "$sub43" -g 3 -o picture.png > png.txt 2>&1 && fail "the wasm build wrote a PNG"
grep -q "this build of anygeo writes no PNG (it is drawn with Cairo" png.txt || { cat png.txt; fail "no reason for the PNG"; }
wasm "$sub43" -g 3 -o drawing.dxf > dxf.txt 2>&1 && fail "the wasm build wrote a DXF"
grep -q "writes no DXF (it is written with dxflib" dxf.txt || { cat dxf.txt; fail "no reason for the DXF"; }
[ -e picture.png ] || [ -e drawing.dxf ] && fail "a refused output left a file"
echo "$compared passed, 0 failed"
