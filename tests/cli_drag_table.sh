#!/usr/bin/env bash
# `granudrag drag-table` end to end: three tiny runs (two seeds at one force, one at
# another), a table with the expected header and rows, the HDF5 form, and bad input
# ending with exit code 2 and one message. Usage: cli_drag_table.sh BIN CONFIG
set -u
bin=$(realpath "$1") config=$(realpath "$2") failed=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
run() { "$bin" run "$config" -o "$1" --set run.steps=2000 --set run.threads=1 --set drive.force="$2" --set run.seed="$3" \
          > /dev/null 2>&1 || { echo "cannot make run $1"; exit 1; }; }
run a1.h5 0.2 1
run a2.h5 0.2 2
run b1.h5 0.4 1

"$bin" drag-table a1.h5 b1.h5 a2.h5 -o table.csv --h5 table.h5 > out 2> err || fail "drag-table: exit $?: $(cat err)"
header="phi,D,F_ex,n_seeds,V,V_err,F_c,F_c_err,drag_normalised,collision_model_F,linear_law_F,restitution,zeta,k,V_lab,V_lab_err,restitution_intruder,collision_model_F_intruder_e,linear_law_F_intruder_e,V_run,V_run_err,V_lab_run,V_lab_run_err,friction,gravity,dt,counterforce,wall,wall_contact,protocol,variant"
[ "$(head -n 1 table.csv)" = "$header" ] || fail "header: $(head -n 1 table.csv)"
[ "$(wc -l < table.csv)" -eq 3 ] || fail "expected 2 rows: $(cat table.csv)"
sed -n 2p table.csv | grep -q '^0\.6,2,0\.2,2,' || fail "row 1: $(sed -n 2p table.csv)"
sed -n 3p table.csv | grep -q '^0\.6,2,0\.4,1,' || fail "row 2: $(sed -n 3p table.csv)"
# V > 0 and the model's columns are the config's: zeta, k, mu, |g|, dt, counterforce, wall,
# its contact, the packing protocol; the variant is empty (one model).
awk -F, 'NR > 1 { if (NF != 31 || $5 <= 0 || $6 <= 0 || $13 != 0.1 || $14 != 1 || $24 != 0 || $25 != 0 ||
                     $26 != 0.001 || $27 != 0 || $28 != "smooth" || $29 != "surface" || $30 != "quench" ||
                     $31 != "") exit 1 }' table.csv \
  || fail "row values: $(cat table.csv)"
# Two models with --allow-mixed: the rows tell them apart by their columns, not only the variant.
"$bin" run "$config" -o c1.h5 --set run.steps=2000 --set run.threads=1 --set drive.force=0.2 --set run.seed=1 \
  --set contact.friction=0.3 --set 'drive.gravity=[0.0, 0.0, -0.003]' > /dev/null 2>&1 || fail "cannot make run c1.h5"
"$bin" drag-table a1.h5 c1.h5 -o mixed.csv --allow-mixed > /dev/null 2>&1 || fail "drag-table --allow-mixed"
awk -F, 'NR == 2 && !($24 == 0 && $25 == 0) { exit 1 } NR == 3 && !($24 == 0.3 && $25 == 0.003) { exit 1 }
         NR == 3 && $31 !~ /contact.friction=0.3/ { exit 1 } END { if (NR != 3) exit 1 }' mixed.csv \
  || fail "mixed rows: $(cat mixed.csv)"
grep -q "curve phi0.6_D2" out || fail "no fits printed: $(cat out)"
grep -q "F = V^2 / (1/B + V/A)" out || fail "no crossover fit printed"
[ "$(head -c 4 table.h5 | od -An -c | tr -d ' ')" = "211HDF" ] || fail "table.h5 is not HDF5"

expect2() {  # expect2 WORD-IN-MESSAGE command...
  local word=$1; shift
  "$@" > out 2> err; local rc=$?
  if [ "$rc" -ne 2 ] || ! grep -q -- "$word" err || [ "$(wc -l < err)" -ne 1 ]; then
    fail "($*): exit $rc, stderr: $(cat err)"
  fi
}
before=$(sha256sum table.csv)
expect2 "table.csv" "$bin" drag-table a1.h5 -o table.csv                     # exists, no --force
expect2 "missing.h5" "$bin" drag-table a1.h5 missing.h5 -o t2.csv
expect2 "log-window" "$bin" drag-table a1.h5 -o t2.csv --log-window 0.1,0.01
expect2 "log-c" "$bin" drag-table a1.h5 -o t2.csv --log-c -1
expect2 "a1.h5" "$bin" drag-table a1.h5 a2.h5 -o a1.h5 --force               # an input as the output
[ "$(sha256sum table.csv)" = "$before" ] || fail "table.csv changed"
[ -e t2.csv ] && fail "t2.csv written after an error"
"$bin" drag-table a1.h5 -o table.csv --force > /dev/null 2>&1 || fail "--force did not replace"
[ "$(wc -l < table.csv)" -eq 2 ] || fail "replaced table: $(cat table.csv)"
ls ./*.tmp* > /dev/null 2>&1 && fail "temporary files left"
[ "$failed" -eq 0 ] && echo "drag-table: all checks passed"
[ "$failed" -eq 0 ]
