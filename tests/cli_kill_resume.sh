#!/usr/bin/env bash
# kill -9 at random moments (in the time loop, during checkpoint and snapshot writes),
# resume each time: the final state hash equals an uninterrupted run's and the record
# holds every sample exactly once. SIGTERM checkpoints and exits 143; resumed at another
# thread count, the run ends on the same hash. An existing output
# is never replaced without --force.
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$1" "$2"
args=(--set run.steps=30000 --set output.checkpoint_every=300 --set output.snapshot_every=1000 --set run.threads=2)

"$bin" pack "$config" -o pack.h5 > /dev/null 2>&1
args+=(--set packing.from=pack.h5)
"$bin" run "$config" -o ref.h5 "${args[@]}" > /dev/null 2>&1
ref=$(field ref.h5 state_hash)
echo "uninterrupted: $ref"

# Kills and the SIGTERM are triggered by progress (a new checkpoint in the run file), not by
# wall time, and land while the run is frozen (signal_mid_run), so the test means the same
# on a fast or a loaded machine. The moment is random: 0-2 checkpoints past the last kill,
# then wherever the run is when the poll sees it (in the time loop or in a write).
kills=0 last=0
"$bin" run "$config" -o k.h5 "${args[@]}" > /dev/null 2>&1 &
pid=$!
while [ "$kills" -lt 4 ]; do
  signal_mid_run k.h5 $((last + 300 * (RANDOM % 3))) "$pid" KILL || break
  kills=$((kills + 1))
  wait "$pid" 2> /dev/null || true
  last=$(steps_of k.h5)
  [ "$(field k.h5 complete)" = true ] && break
  "$bin" run "$config" -o k.h5 "${args[@]}" --resume > /dev/null 2>&1 &
  pid=$!
done
wait "$pid" 2> /dev/null || true
[ "$(field k.h5 complete)" = true ] || "$bin" run "$config" -o k.h5 "${args[@]}" --resume > /dev/null 2>&1
got=$(field k.h5 state_hash)
echo "after $kills kills and resumes: $got, record_ok $(field k.h5 record_ok), samples $(field k.h5 samples)"
[ "$got" = "$ref" ] || { echo "FAIL: hash differs"; "$bin" analyze k.h5; exit 1; }
[ "$(field k.h5 record_ok)" = true ] || { echo "FAIL: samples missing or repeated"; exit 1; }
[ "$(field k.h5 samples)" = "$(field ref.h5 samples)" ] || { echo "FAIL: sample count differs"; exit 1; }
[ "$kills" -ge 2 ] || { echo "FAIL: the run was killed only $kills times"; exit 1; }
ls k.h5.tmp* > /dev/null 2>&1 && { echo "FAIL: temporary files left behind"; exit 1; }

# SIGTERM: a checkpoint, exit code 143, and the resumed run ends on the same hash.
rm -f t.h5
"$bin" run "$config" -o t.h5 "${args[@]}" > term.txt 2>&1 &
pid=$!
signal_mid_run t.h5 0 "$pid" TERM || { echo "FAIL: the run ended before its first checkpoint"; cat term.txt; exit 1; }
rc=0
wait "$pid" || rc=$?
[ "$rc" = 143 ] || { echo "FAIL: SIGTERM gave exit code $rc, not 143"; cat term.txt; exit 1; }
grep -q "checkpoint written" term.txt || { echo "FAIL: no checkpoint message"; cat term.txt; exit 1; }
[ "$(field t.h5 complete)" = false ] || { echo "FAIL: run ended before SIGTERM; nothing tested"; exit 1; }
# Resumed at another thread count (2 before, 1 after): the default path keeps its bits.
"$bin" run "$config" -o t.h5 "${args[@]}" --set run.threads=1 --resume > /dev/null 2>&1
[ "$(field t.h5 state_hash)" = "$ref" ] || { echo "FAIL: hash after SIGTERM + resume at 1 thread differs"; exit 1; }

# No overwrite without --force; the file is untouched.
before=$(sha256sum ref.h5)
rc=0
"$bin" run "$config" -o ref.h5 "${args[@]}" > out.txt 2>&1 || rc=$?
[ "$rc" = 2 ] || { echo "FAIL: rerun over an existing output gave exit code $rc"; exit 1; }
grep -q -- "--force" out.txt || { echo "FAIL: message does not mention --force"; cat out.txt; exit 1; }
[ "$(sha256sum ref.h5)" = "$before" ] || { echo "FAIL: existing output changed"; exit 1; }
echo "PASS"
