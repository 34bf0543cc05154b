#!/usr/bin/env bash
# One short run (pack + run + analyze on the small test system) under valgrind memcheck,
# with the generic-x86-64 build (valgrind cannot decode AVX-512). Fails on any error or
# definite leak. Usage: bench/memcheck.sh   (from the repository root; a few minutes)
set -euo pipefail
cmake --preset valgrind > /dev/null && cmake --build --preset valgrind > /dev/null
bin=$PWD/build/valgrind/granudrag cfg=$PWD/tests/data/small_run.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
vg=(valgrind --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite --quiet)
export OMP_NUM_THREADS=1  # libgomp's thread pool is reported as 'possibly lost' otherwise
"${vg[@]}" "$bin" pack "$cfg" -o "$work/p.h5" --set packing.max_iterations=300 > /dev/null
"${vg[@]}" "$bin" run "$cfg" -o "$work/r.h5" --set packing.from="$work/p.h5" --set run.steps=3000 \
  --set output.snapshot_every=1000 --set output.checkpoint_every=1000 > /dev/null
"${vg[@]}" "$bin" analyze "$work/r.h5" -o "$work/a.h5" > /dev/null
echo "memcheck: no errors, no definite leaks"
