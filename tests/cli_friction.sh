#!/usr/bin/env bash
# A frictional run with the bumpy wall and gravity through the command line: stopped by
# SIGTERM and resumed, it ends on the bits of the run made in one go (the spins and the
# contacts' histories travel in the run file's /restart), and `granudrag verify` reproduces
# its checkpoints from the packing. The SIGTERM is sent once the first checkpoint is seen,
# to the run frozen (signal_mid_run), so it lands mid-run on a fast machine too (with 3,000
# steps and a plain kill a fast CI machine once finished before the signal).
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$1" "$2"
fail() { echo "FAIL: $*"; cat out.txt 2> /dev/null || true; exit 1; }
args=(--set contact.friction=0.3 --set system.wall=bumpy --set system.phi=0.64
      --set 'drive.gravity=[0.0, -0.001, 0.0]' --set run.steps=20000 --set output.checkpoint_every=1000
      --set run.threads=2)
"$bin" pack "$config" -o pack.h5 --set system.wall=bumpy --set system.phi=0.64 > /dev/null
"$bin" run "$config" -o whole.h5 --set packing.from=pack.h5 "${args[@]}" > out.txt
whole=$(sed -n 's/^final state hash \([0-9a-f]*\).*/\1/p' out.txt)
[ -n "$whole" ] || fail "no final hash"

"$bin" run "$config" -o parts.h5 --set packing.from=pack.h5 "${args[@]}" > /dev/null 2>&1 &
pid=$!
signal_mid_run parts.h5 0 "$pid" TERM || fail "the run ended before its first checkpoint"
wait "$pid" || true
stopped=$(steps_of parts.h5)
[ "$stopped" -lt 20000 ] || fail "the run finished before it could be stopped"
"$bin" run "$config" -o parts.h5 --resume --set packing.from=pack.h5 "${args[@]}" > out.txt
resumed=$(sed -n 's/^final state hash \([0-9a-f]*\).*/\1/p' out.txt)
[ "$resumed" = "$whole" ] || fail "stopped at step $stopped and resumed: hash $resumed, in one go $whole"

rc=0; "$bin" verify whole.h5 --to-checkpoint last > out.txt || rc=$?
[ "$rc" = 0 ] || fail "verify exited $rc"
grep -q "checkpoint 20 of 20 (step 20000)" out.txt || fail "verify did not reach the last checkpoint"
echo "ok: stopped at step $stopped, resumed to $resumed; verified"
