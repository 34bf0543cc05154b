#!/usr/bin/env bash
# The thread contract under an OpenMP environment that would give fewer threads than asked
# (OMP_DYNAMIC=true, OMP_THREAD_LIMIT=1, both): `run` with run.threads=2 does not crash, says
# when the limit caps the count, and ends on the same state hash as the plain run (the
# default force path gives the same bits at any thread count).
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$1" "$2"
hash_of() { sed -n 's/^final state hash \([0-9a-f]*\);.*/\1/p' "$1"; }
"$bin" pack "$config" -o pack.h5 > /dev/null
args=(--set packing.from=pack.h5 --set run.threads=2 --set run.steps=2000)
"$bin" run "$config" -o plain.h5 "${args[@]}" > plain.txt 2> /dev/null
ref=$(hash_of plain.txt)
[ -n "$ref" ] || fail "no hash from the plain run"
for env in "OMP_DYNAMIC=true" "OMP_THREAD_LIMIT=1" "OMP_DYNAMIC=true OMP_THREAD_LIMIT=1"; do
  rc=0
  env $env "$bin" run "$config" -o e.h5 "${args[@]}" --force > out.txt 2> err.txt || rc=$?
  [ "$rc" = 0 ] || fail "$env: exit code $rc"
  [ "$(hash_of out.txt)" = "$ref" ] || fail "$env: hash $(hash_of out.txt), plain run $ref"
  case "$env" in *THREAD_LIMIT*) grep -q "OMP_THREAD_LIMIT = 1 caps the threads at 1" err.txt ||
    fail "$env: no note on the cap";; esac
  echo "$env: same hash $ref"
done
echo PASS
