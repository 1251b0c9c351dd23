#!/usr/bin/env bash
# The npm package as a user meets it: `npm pack` makes the tarball, an empty project installs it
# (offline: it depends on nothing), and a script there (use.mjs) imports it by name, with three.js
# beside it for the helper. Its files are the command line's byte for byte, for the cases that
# tests/wasm_same_bytes.sh runs; its statistics are the command line's figures; TypeScript
# checks a typed script (use.ts) against the package's declarations.
#   installed_package.sh NATIVE_ANYGEO_RUN SOURCE_DIR WORK_DIR
set -uo pipefail
native=$1 source=$2 work=$3
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$source/js/dist/anygeo-native.wasm" ] || fail "no WebAssembly module in js/dist: run scripts/build-wasm"
rm -rf "$work" && mkdir -p "$work/app" || exit 1

(cd "$source/js" && npm pack --silent --pack-destination "$work" > "$work/pack.txt") || fail "npm pack"
tarball="$work/$(tail -n 1 "$work/pack.txt")"
[ -f "$tarball" ] || fail "npm pack made no $tarball"
# What the tarball holds: the package's files and nothing of the build or the sources.
tar -tzf "$tarball" | sort > "$work/contents.txt"
for f in index.js index.d.ts catalog.d.ts three.js three.d.ts dist/anygeo-native.mjs dist/anygeo-native.wasm \
  dist/catalog.js package.json README.md; do
  grep -qx "package/$f" "$work/contents.txt" || fail "the tarball lacks $f"
done
grep -q "native.cpp\|node_modules\|CMakeLists" "$work/contents.txt" && fail "the tarball holds build files"

cd "$work/app" || exit 1
echo '{ "name": "app", "private": true, "type": "module" }' > package.json
npm install --offline --silent --no-audit --no-fund "$tarball" > install.txt 2>&1 || { cat install.txt; fail "npm install"; }
# three.js from the studio's page, as a user's own dependency.
ln -s "$source/studio/web/node_modules/three" node_modules/three
cp "$source/tests/npm/use.mjs" "$source/tests/npm/use.ts" .
node use.mjs "$work/js" "$source/examples/crown-hall/building.obj" || fail "the script over the package"
# The package README's example, as a reader would paste it.
sed -n '/^```js$/,/^```$/p' "$source/js/README.md" | sed '1d;$d' > readme.mjs
[ -s readme.mjs ] || fail "no js example in js/README.md"
node readme.mjs > readme.txt 2>&1 || { cat readme.txt; fail "js/README.md's example"; }
grep -qx "33560 [0-9]*" readme.txt || { cat readme.txt; fail "js/README.md's example printed no generation 6"; }

# The command line's files, run as use.mjs runs each case, named alike.
mkdir -p "$work/cli"
cli() {
  local name=$1 ext=$2; shift 2
  mkdir -p "$work/cli/$name"
  (cd "$source" && "$native" "$@" -o "$work/cli/$name/$name.$ext" --no-sync > "$work/cli-$name.txt" 2>&1) ||
    { cat "$work/cli-$name.txt"; fail "anygeo-run $name"; }
}
for ext in obj ply glb svg; do cli "sub43-g6-$ext" "$ext" rules/q12_t9_p2_o10.rules -g 6; done
cli chance obj examples/choices/weathered.rules -g 5 --seed 7
cli guarded ply examples/choices/adaptive.rules -g 5
cli any-polygon obj examples/choices/any_polygon.rules -g 4
cli facade glb examples/crown-hall/prototype-1.facade
cli mesh-start obj rules/q12_t9_p2_o10.rules --start examples/crown-hall/building.obj -g 2
cli welded obj rules/q12_t9_p2_o10.rules -g 5 --weld global
cli seed-past-2-53 obj examples/choices/weathered.rules -g 3 --seed 18446744073709551615
compared=0
for folder in "$work/cli"/*/; do
  name=$(basename "$folder")
  for file in "$folder"*; do
    cmp "$file" "$work/js/$name/$(basename "$file")" || fail "$name: $(basename "$file") differs from anygeo-run's"
    compared=$((compared + 1))
  done
  [ "$(ls "$folder" | wc -l)" = "$(ls "$work/js/$name" | wc -l)" ] || fail "$name: other files than anygeo-run's"
done

(cd "$source" && "$native" rules/q12_t9_p2_o10.rules -g 7 --stats --format json) > "$work/cli-stats.json" ||
  fail "anygeo-run --stats"
/usr/bin/python3 "$source/tests/same_statistics.py" "$work/cli-stats.json" "$work/js/sub43-g7-stats.json" || fail "the statistics differ"

# The declarations as a TypeScript user's compiler reads them, strictly.
"$source/js/node_modules/.bin/tsc" --noEmit --strict --target es2022 --module nodenext --moduleResolution nodenext \
  --skipLibCheck false use.ts || fail "use.ts against the package's declarations"
echo "$compared files the same as anygeo-run's"
