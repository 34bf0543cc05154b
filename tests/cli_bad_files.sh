#!/usr/bin/env bash
# Bad files and paths: each ends with exit code 2 and one message naming the file or key,
# and leaves existing files as they were. Usage: cli_bad_files.sh BIN CONFIG
set -u
bin=$(realpath "$1") config=$(realpath "$2") failed=0 n=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
expect() {  # expect WORD-IN-MESSAGE command...
  local word=$1; shift
  n=$((n + 1))
  "$@" > out 2> err; local rc=$?
  if [ "$rc" -ne 2 ] || ! grep -q -- "$word" err || [ "$(wc -l < err)" -ne 1 ]; then
    echo "FAIL ($*): exit $rc, stderr: $(cat err)"; failed=$((failed + 1))
  fi
}
"$bin" pack "$config" -o pack.h5 > /dev/null 2>&1 || { echo "cannot make a packing"; exit 1; }
"$bin" pack "$config" -o other.h5 --set system.radius=4.5 > /dev/null 2>&1
head -c 3000 pack.h5 > truncated.h5
echo "not hdf5" > text.h5

expect "system.radius" "$bin" run "$config" -o r.h5 --set packing.from=other.h5
expect "packing.from" "$bin" run "$config" -o r.h5 --set packing.from=missing.h5
expect "truncated.h5" "$bin" run "$config" -o r.h5 --set packing.from=truncated.h5
"$bin" export-lammps pack.h5 -o good.data > /dev/null 2>&1
awk '/^Atoms/ {a = 1} a && NF >= 7 && ++k == 3 {$NF = ""} {print}' good.data > short.data
expect "short.data:" "$bin" run "$config" -o r.h5 --set packing.from=short.data  # a line lacks a column
expect "text.h5" "$bin" export-lammps text.h5 -o x.data
expect "text.h5" "$bin" analyze text.h5
expect "pack.h5" "$bin" analyze pack.h5                      # a packing is not a run
expect "no-such-folder" "$bin" pack "$config" -o no-such-folder/p.h5
expect "pack.h5" "$bin" pack "$config" -o pack.h5             # exists, no --force
# Folders that cannot be written: /proc refuses new files even to root; a read-only
# folder refuses them to everybody else. Both are found before any work is done.
expect "/proc" "$bin" pack "$config" -o /proc/p.h5
expect "/proc" "$bin" run "$config" -o /proc/r.h5 --set packing.from=pack.h5
if [ "$(id -u)" -ne 0 ]; then
  mkdir ro && chmod 555 ro
  expect "ro/r.h5" "$bin" run "$config" -o ro/r.h5 --set packing.from=pack.h5
fi
expect "r.h5" "$bin" run "$config" -o r.h5 --resume            # nothing to resume
"$bin" run "$config" -o r.h5 --set packing.from=pack.h5 --set run.steps=500 > /dev/null 2>&1
before=$(sha256sum r.h5 pack.h5)
expect "drive.force" "$bin" run "$config" -o r.h5 --set packing.from=pack.h5 --set run.steps=900 \
  --set drive.force=0.7 --resume                               # resume with other physics
expect "run.steps" "$bin" run "$config" -o r.h5 --set packing.from=pack.h5 --set run.steps=100 --resume
# A numerical fault (here an overlap limit below the packing's overlaps) stops the run with
# exit code 3 and a diagnostic, before anything is written.
n=$((n + 1))
rc=0
"$bin" run "$config" -o fault.h5 --set packing.from=pack.h5 --set engine.max_overlap=1e-9 > out 2> err || rc=$?
if [ "$rc" -ne 3 ] || ! grep -q "engine.max_overlap" err || [ -e fault.h5 ]; then
  echo "FAIL (numerical fault): exit $rc, stderr: $(cat err)"; failed=$((failed + 1))
fi
[ "$(sha256sum r.h5 pack.h5)" = "$before" ] || { echo "FAIL: existing files changed"; failed=$((failed + 1)); }
ls ./*.tmp* > /dev/null 2>&1 && { echo "FAIL: temporary files left"; failed=$((failed + 1)); }
echo "$((n - failed)) of $n passed"
[ "$failed" -eq 0 ]
