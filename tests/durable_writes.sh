#!/usr/bin/env bash
# Writes that survive a kill and a power cut, checked as a user of a cluster would meet them:
#  - the order of the calls under strace: the temporary synced, renamed over the target, the
#    folder synced;
#  - a run killed with SIGKILL in the middle of a large PLY, OBJ, DXF and --part write leaves the
#    old target as it was, and the next write into the folder removes what it left, saying so;
#  - SIGTERM and SIGINT leave no temporary at all.
#   durable_writes.sh ANYGEO_RUN SOURCE_DIR WORK_DIR
set -uo pipefail
run=$1 source=$2 work=$3
sub43="$source/rules/q12_t9_p2_o10.rules"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
# LeakSanitizer cannot run under ptrace: a sanitizer build's traced runs check no leaks.
traced() { ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" strace -f -y -e trace=fsync,rename,renameat,renameat2 "$@"; }
temporaries() { find . -maxdepth 1 -name '.*.tmp-*' | sort; }

# The temporary appears at once (an unwritable path fails before any work) and grows as the run
# writes: wait until it holds a megabyte, then send the signal.
kill_mid_write() {
  local signal=$1 target=$2; shift 2
  "$run" "$sub43" "$@" -o "$target" >/dev/null 2>&1 &
  local pid=$! size=0
  for _ in $(seq 2000); do
    size=$(find . -maxdepth 1 -name ".$target.anygeo.*" -printf '%s\n' 2>/dev/null | sort -n | tail -1)
    [ "${size:-0}" -gt 1000000 ] && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.01
  done
  [ "${size:-0}" -gt 1000000 ] || fail "$target: the run ended before it had written a megabyte"
  kill -"$signal" $pid
  wait $pid 2>/dev/null
}

# strace: fsync of the temporary, then its rename over the target, then fsync of the folder.
command -v strace >/dev/null || fail "strace is not installed (scripts/setup installs it)"
traced -o calls.txt "$run" "$sub43" -g 3 -o durable.obj >traced.out 2>&1 ||
  fail "the traced run failed"
folder=$(pwd -P)
grep -n "" calls.txt | grep -E "fsync\(|rename" > order.txt
synced=$(grep -m1 -n "fsync([0-9]*<$folder/\.durable\.obj\.anygeo\.[0-9]*@.*\.tmp-" order.txt | cut -d: -f1)
renamed=$(grep -m1 -n "rename.*\.durable\.obj\.anygeo\..*durable\.obj\"" order.txt | cut -d: -f1)
folder_synced=$(grep -n "fsync([0-9]*<$folder>)" order.txt | cut -d: -f1 | tail -1)
[ -n "$synced" ] && [ -n "$renamed" ] && [ -n "$folder_synced" ] || { cat calls.txt; fail "a call is missing"; }
[ "$synced" -lt "$renamed" ] && [ "$renamed" -lt "$folder_synced" ] || { cat order.txt; fail "the calls are out of order"; }
echo "ok: fsync of the temporary, rename, fsync of the folder"
rm -f calls.txt order.txt durable.obj

# SIGKILL: the old target stays, a temporary stays, the next write removes it and says so.
for case in "ply -g 9" "obj -g 9" "dxf -g 8" "ply -g 9 --part 2/4"; do
  set -- $case
  ext=$1; shift
  target="killed.$ext"
  echo "the old file" > "$target"
  kill_mid_write KILL "$target" "$@"
  [ "$(cat "$target")" = "the old file" ] || fail "$target ($*): the target changed"
  [ -n "$(temporaries)" ] || fail "$target ($*): SIGKILL left no temporary, so this checks nothing"
  "$run" "$sub43" -g 2 -o next.obj > next.out 2> next.err || fail "the next run failed"
  grep -q "^anygeo: removed \.$target\.anygeo\.[0-9]*@.*, left by process [0-9]*, which is gone$" next.err ||
    { cat next.err; fail "$target: the next run did not say what it removed"; }
  [ -z "$(temporaries)" ] || { temporaries; fail "$target: temporaries left after the next run"; }
  [ -f "$target.part" ] && fail "$target: a killed part wrote its manifest"
  echo "ok: SIGKILL in a $ext write ($*): the old file stays; the next write removed the temporary"
done

# SIGTERM and SIGINT: nothing left at all, the old target as it was.
for signal in TERM INT; do
  echo "the old file" > signalled.ply
  kill_mid_write $signal signalled.ply -g 9
  [ "$(cat signalled.ply)" = "the old file" ] || fail "SIG$signal: the target changed"
  [ -z "$(temporaries)" ] || { temporaries; fail "SIG$signal left a temporary"; }
  echo "ok: SIG$signal in a PLY write leaves nothing"
done

# Another live process's temporary is never touched, nor one of another host's (a folder shared
# over NFS), whose process ids mean nothing here.
sleep 30 &
alive=$!
host=$(hostname)
live=".theirs.obj.anygeo.$alive@$host.tmp-abcdef" remote=".remote.obj.anygeo.999999@another-host.tmp-abcdef"
# And names that only look like ours: no process id, or not a number.
odd1=".odd.obj.anygeo.@$host.tmp-abcdef" odd2=".odd.obj.anygeo.12ab@$host.tmp-abcdef"
touch "$live" "$remote" "$odd1" "$odd2"
"$run" "$sub43" -g 1 -o next2.obj > /dev/null 2> next2.err || fail "the run beside them failed"
kill $alive
[ -f "$live" ] || fail "a live process's temporary was removed"
[ -f "$remote" ] || fail "another host's temporary was removed"
[ -f "$odd1" ] && [ -f "$odd2" ] || fail "a file whose name has no process id was removed"
grep -q "removed" next2.err && { cat next2.err; fail "the run beside them removed something"; }
rm -f "$live" "$remote" "$odd1" "$odd2"
echo "ok: a live process's temporary stays, and another host's, and a name without a process id"

# --no-sync: a scratch output is renamed into place without waiting for the disk.
traced -o scratch.txt "$run" "$sub43" -g 3 --no-sync -o scratch.obj \
  >scratch.out 2>&1 || fail "the scratch run failed"
grep -q "rename.*scratch\.obj\"" scratch.txt || { cat scratch.txt; fail "--no-sync: no rename"; }
grep -q "fsync(" scratch.txt && { cat scratch.txt; fail "--no-sync synced"; }
[ -s scratch.obj ] || fail "--no-sync wrote nothing"
echo "ok: --no-sync renames without syncing"
