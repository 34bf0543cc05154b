#!/usr/bin/env bash
# A full disk (a 3 MB tmpfs) ends a run with one clear message naming the last good
# checkpoint, leaves no temporary file, and the checkpoint resumes elsewhere to the
# uninterrupted hash. Skipped (77) where a tmpfs cannot be mounted.
set -u
source "$(dirname "$0")/cli_lib.sh"  # field
bin=$(realpath "$1") config=$(realpath "$2")
work=$(mktemp -d)
tiny=$work/tiny
mkdir -p "$tiny"
mount -t tmpfs -o size=3M tmpfs "$tiny" 2> /dev/null || {
  echo "SKIP: cannot mount a tmpfs (needs root with CAP_SYS_ADMIN; unprivileged containers and non-root CI skip this test)"
  rm -rf "$work"
  exit 77
}
trap 'umount "$tiny"; rm -rf "$work"' EXIT
cd "$work"
args=(--set run.steps=20000 --set output.checkpoint_every=1000 --set output.snapshot_every=500)
"$bin" pack "$config" -o pack.h5 > /dev/null 2>&1
args+=(--set packing.from="$work/pack.h5")
"$bin" run "$config" -o ref.h5 "${args[@]}" > /dev/null 2>&1
rc=0
"$bin" run "$config" -o "$tiny/run.h5" "${args[@]}" > /dev/null 2> err || rc=$?
msg=$(grep "granudrag: error" err)
echo "exit $rc: $msg"
[ "$rc" = 1 ] || { echo "FAIL: exit code $rc"; exit 1; }
grep -q "still holds the one of step" <<< "$msg" || { echo "FAIL: message does not name the checkpoint"; exit 1; }
ls "$tiny"/*.tmp* > /dev/null 2>&1 && { echo "FAIL: temporary file left on the full disk"; exit 1; }
cp "$tiny/run.h5" moved.h5
"$bin" run "$config" -o moved.h5 "${args[@]}" --resume > /dev/null 2>&1 || { echo "FAIL: resume"; exit 1; }
[ "$(field moved.h5 state_hash)" = "$(field ref.h5 state_hash)" ] || { echo "FAIL: hash differs after resume"; exit 1; }
[ "$(field moved.h5 record_ok)" = true ] || { echo "FAIL: record"; exit 1; }
echo PASS
