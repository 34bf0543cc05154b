#!/usr/bin/env bash
# `granudrag verify`: a run is verified by a second process (at its own thread count and at
# another), a run resumed after SIGTERM verifies to its last checkpoint, a run file whose
# packing was swapped is refused (exit 2), and one whose recorded hash was altered is
# reported as not reproduced (exit 1) at that checkpoint.
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$1" "$2"
fail() { echo "FAIL: $*"; cat out.txt 2> /dev/null || true; exit 1; }  # with the last output
args=(--set run.steps=4000 --set output.checkpoint_every=1000 --set run.threads=2)
"$bin" pack "$config" -o pack.h5 > /dev/null
"$bin" pack "$config" -o other.h5 --set run.seed=2 > /dev/null
"$bin" run "$config" -o run.h5 --set packing.from=pack.h5 "${args[@]}" > /dev/null

rc=0; "$bin" verify run.h5 > out.txt || rc=$?
[ "$rc" = 0 ] || fail "verify exited $rc"
grep -q "^reproduced: the state at checkpoint 1 of 4 (step 1000)" out.txt || fail "no 'reproduced' at checkpoint 1"
rc=0; "$bin" verify run.h5 --to-checkpoint last --threads 1 > out.txt || rc=$?
[ "$rc" = 0 ] || fail "verify --threads 1 exited $rc"
grep -q "promises the same bits at any thread count" out.txt || fail "no statement on thread counts"
grep -q "checkpoint 4 of 4 (step 4000)" out.txt || fail "did not run to the last checkpoint"
rc=0; "$bin" verify run.h5 --steps 3000 > out.txt || rc=$?
[ "$rc" = 0 ] && grep -q "checkpoint 3 of 4" out.txt || fail "--steps 3000"
rc=0; "$bin" verify run.h5 --steps 3001 > out.txt 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "no checkpoint recorded at that step" out.txt || fail "--steps 3001 gave $rc"

# The packing found beside the run file when its recorded path is gone.
mkdir elsewhere && cp run.h5 pack.h5 elsewhere/ && (cd elsewhere && mkdir sub && mv run.h5 sub/ && mv pack.h5 sub/ &&
  "$bin" verify sub/run.h5 > ../out.txt) || fail "packing beside the run file not found"

# A swapped packing is refused, naming both initial hashes.
rc=0; "$bin" verify run.h5 --packing other.h5 > out.txt 2>&1 || rc=$?
[ "$rc" = 2 ] || fail "a swapped packing gave exit code $rc"
grep -q "it is not this run's packing" out.txt || fail "no message for the swapped packing"

# An altered hash at checkpoint 2: reproduced through 1, not at 2.
if /usr/bin/python3 -c "import h5py" 2> /dev/null; then
  cp run.h5 altered.h5
  /usr/bin/python3 -c "
import h5py, numpy as np
with h5py.File('altered.h5', 'r+') as f:
    h = f['checkpoints/state_hash'][:]
    h[1] ^= np.uint64(1)
    f['checkpoints/state_hash'][...] = h"
  rc=0; "$bin" verify altered.h5 --to-checkpoint 3 > out.txt || rc=$?
  [ "$rc" = 1 ] || fail "an altered hash gave exit code $rc"
  grep -q "checkpoint 1, step 1000: .* reproduced" out.txt || fail "checkpoint 1 not reported reproduced"
  grep -q "NOT reproduced: at checkpoint 2 (step 2000)" out.txt || fail "the difference not named at checkpoint 2"
fi

# A run stopped by SIGTERM and resumed (at another thread count) verifies to its end.
"$bin" run "$config" -o t.h5 --set packing.from=pack.h5 "${args[@]}" --set run.steps=40000 > term.txt 2>&1 &
pid=$!
signal_mid_run t.h5 0 "$pid" TERM || true
wait "$pid" || true
"$bin" run "$config" -o t.h5 --set packing.from=pack.h5 "${args[@]}" --set run.steps=6000 --set run.threads=1 --resume > /dev/null
rc=0; "$bin" verify t.h5 --to-checkpoint last > out.txt || rc=$?
[ "$rc" = 0 ] || fail "verify of the resumed run exited $rc"
grep -q "the run wrote checkpoints at" out.txt || fail "the resumed run's thread counts not reported"
echo PASS
