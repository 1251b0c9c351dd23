#!/usr/bin/env bash
# Outputs that cannot be written, as users meet them: a target that is a folder or a link to one,
# a folder that is missing or not writable, a full disk in the middle of a write (every format),
# a read-only file system. Each is one error line naming the path, a non-zero exit, the old file
# as it was and no temporary left. A link to a file stays a link, and names with spaces, quotes
# or a leading dash are written like any other.
#   bad_targets.sh ANYGEO_RUN SOURCE_DIR WORK_DIR
set -uo pipefail
run=$1 source=$2 work=$3
sub43="$source/rules/q12_t9_p2_o10.rules"
small="$source/rules/q3_t5.rules"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
temporaries() { find "${1:-.}" -name '.*.tmp-*'; }

# A run that must fail: its exit, and its one error line, which must match `expected`.
refused() {
  local expected=$1; shift
  "$@" > out.txt 2> err.txt && fail "$* succeeded"
  local errors
  errors=$(grep -c '^anygeo-run: ' err.txt)
  [ "$errors" = 1 ] || { cat err.txt; fail "$*: $errors error lines, not one"; }
  grep -qx "anygeo-run: $expected" err.txt || { cat err.txt; fail "$*: expected 'anygeo-run: $expected'"; }
}

# A folder, and a link to one, as the target: refused before any work, with a clear reason.
mkdir folder.ply && ln -s folder.ply link.obj
refused "folder.ply: is a folder; give the name of a file to write" "$run" "$sub43" -g 9 -o folder.ply
refused "link.obj: is a folder; give the name of a file to write" "$run" "$sub43" -g 9 -o link.obj
grep -q "in [0-9.]* s" err.txt && fail "a target that is a folder was refused only after the run"
[ -z "$(ls -A folder.ply)" ] && [ -L link.obj ] || fail "the folder or the link changed"
echo "ok: a folder or a link to one as the target"

# A link to a file stays a link: the file it leads to is the one replaced.
mkdir real && echo "the old file" > real/out.ply && ln -s real/out.ply linked.ply
"$run" "$small" -g 3 -o linked.ply > /dev/null 2>&1 || fail "writing through a link failed"
"$run" "$small" -g 3 -o direct.ply > /dev/null 2>&1 || fail "the direct write failed"
[ -L linked.ply ] || fail "the link was replaced by a file"
cmp -s real/out.ply direct.ply || fail "the file the link leads to is not what a direct write makes"
# A link in another folder leads from that folder; links that lead round in a loop are an error.
mkdir -p sub/deeper && echo "the old file" > sub/deeper/real.ply && ln -s deeper/real.ply sub/link.ply
"$run" "$small" -g 3 -o sub/link.ply > /dev/null 2>&1 || fail "writing through sub/link.ply failed"
[ -L sub/link.ply ] && cmp -s sub/deeper/real.ply direct.ply || fail "sub/link.ply: not its own folder's deeper/real.ply replaced"
ln -s loop2.ply loop1.ply && ln -s loop1.ply loop2.ply
refused "loop1.ply: cannot write: Too many levels of symbolic links" "$run" "$small" -g 3 -o loop1.ply
echo "ok: a link to a file stays a link and its file is replaced, from the link's own folder; a loop is an error"

refused "missing/out.ply: cannot create: No such file or directory" "$run" "$small" -g 3 -o missing/out.ply
echo "ok: a missing folder"

# A folder that cannot be written. Root writes anywhere: it runs as nobody instead, where nobody
# can reach the build and this folder (not under a private home, say).
mkdir locked && echo "the old file" > locked/out.ply && chmod 555 locked
as_user=()
[ "$(id -u)" = 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
if "${as_user[@]}" test -x "$run" -a -r "$small" -a -r locked/out.ply 2>/dev/null; then
  refused "locked/out.ply: cannot create: Permission denied" "${as_user[@]}" "$run" "$small" -g 3 -o locked/out.ply
  [ "$(cat locked/out.ply)" = "the old file" ] || fail "the unwritable folder's file changed"
  echo "ok: a folder that cannot be written"
else
  echo "skipped: a folder that cannot be written (the user nobody cannot reach $run or this folder)"
fi

# Odd names: spaces, both quotes, a leading dash. The same bytes as a plain name's.
for name in "with space 'single' \"double\".ply" "-dash.ply"; do
  "$run" "$small" -g 3 -o "$name" > out.txt 2> err.txt || { cat err.txt; fail "'$name' was not written"; }
  grep -qF "wrote $name: 161 faces" out.txt err.txt || { cat out.txt err.txt; fail "'$name': not named as given"; }
  cmp -s "./$name" direct.ply || fail "'$name' holds other bytes than a plain name's file"
done
echo "ok: names with spaces, quotes and a leading dash"

# A full disk in the middle of a write, and a read-only file system: a small file system of the
# test's own, mounted in a namespace of its own, where the machine allows one.
if ! unshare -rm true 2>/dev/null; then
  echo "skipped: a full disk and a read-only file system need 'unshare -rm' (user and mount namespaces), which this machine does not allow"
  exit 0
fi
cat > in_namespace.sh <<'EOF'
set -u
run=$1 sub43=$2 folder=$3 mode=$4 format=$5
mkdir -p "$folder" && mount -t tmpfs -o size=1m none "$folder" || exit 90
echo "the old file" > "$folder/out.$format"
[ "$mode" = ro ] && { mount -o remount,ro "$folder" || exit 91; }
"$run" "$sub43" -g 7 -o "$folder/out.$format"
status=$?
[ "$(cat "$folder/out.$format")" = "the old file" ] || { echo "the old file changed" >&2; exit 92; }
[ -z "$(find "$folder" -name '.*.tmp-*')" ] || { echo "a temporary was left" >&2; exit 93; }
exit $status
EOF
for format in ply obj dxf glb svg png; do
  unshare -rm bash in_namespace.sh "$run" "$sub43" "$PWD/full" full "$format" > out.txt 2> err.txt
  status=$?
  [ $status -ge 90 ] && { cat err.txt; fail "$format on a full disk: the check itself failed ($status)"; }
  [ $status = 0 ] && fail "$format on a full disk: the run succeeded"
  [ "$(grep -c '^anygeo-run: ' err.txt)" = 1 ] || { cat err.txt; fail "$format on a full disk: not one error line"; }
  grep -qE "^anygeo-run: $PWD/full/out\.$format: cannot write: (No space left on device|the file came out short \(is the disk full\?\))$" err.txt ||
    { cat err.txt; fail "$format on a full disk: the error does not say why"; }
done
echo "ok: a full disk in the middle of a PLY, OBJ, DXF, GLB, SVG and PNG"
unshare -rm bash in_namespace.sh "$run" "$sub43" "$PWD/readonly" ro ply > out.txt 2> err.txt
status=$?
[ $status -ge 90 ] && { cat err.txt; fail "the read-only check itself failed ($status)"; }
grep -qx "anygeo-run: $PWD/readonly/out.ply: cannot create: Read-only file system" err.txt ||
  { cat err.txt; fail "a read-only file system: the error does not say why"; }
echo "ok: a read-only file system"
[ -z "$(temporaries)" ] || fail "temporaries were left: $(temporaries)"
