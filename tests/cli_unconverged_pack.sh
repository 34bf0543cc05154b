#!/usr/bin/env bash
# A packing whose energy minimisation stops at packing.max_iterations before its tolerance:
# `pack` writes it with converged = 0 and a warning naming the residual force, and `run`
# from it (or minimising it itself) warns the same way and still runs to the end.
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$1" "$2"
"$bin" pack "$config" -o pack.h5 --set packing.max_iterations=50 > out.txt 2> err.txt || fail "pack exited $?"
cat err.txt
grep -q "NOT converged" out.txt || fail "the report does not say NOT converged"
grep -q "warning: the packing is not converged" err.txt || fail "no warning from pack"
grep -q "after 50 iterations" err.txt || fail "the warning does not name the iterations"
if /usr/bin/python3 -c "import h5py" 2> /dev/null; then
  c=$(/usr/bin/python3 -c "import h5py; print(int(h5py.File('pack.h5')['packing'].attrs['converged']))")
  [ "$c" = 0 ] || fail "the pack file says converged = $c"
fi
"$bin" run "$config" -o run.h5 --set packing.from=pack.h5 --set run.steps=200 > rout.txt 2> rerr.txt ||
  fail "run from the unconverged packing exited $?"
grep -q "warning: the packing is not converged" rerr.txt || fail "no warning from run"
"$bin" run "$config" -o run2.h5 --set packing.max_iterations=50 --set run.steps=200 > /dev/null 2> rerr2.txt ||
  fail "run minimising its own packing exited $?"
grep -q "warning: the packing is not converged" rerr2.txt || fail "no warning from run's own packing"
# A converged packing gives no warning.
"$bin" pack "$config" -o good.h5 > /dev/null 2> gerr.txt
! grep -q "warning" gerr.txt || fail "a converged packing warned: $(cat gerr.txt)"
echo PASS
