#!/usr/bin/env bash
# workflow.small: the sweep workflow (runs/Snakefile) end to end at --config scale=small
# (every sweep of runs/sweeps/ on a ~700-grain cylinder, short runs, one seed) in a
# temporary folder: packings, runs, analyses, drag tables and every figure. Checks that
# each figure PNG and each drag table exists and is not empty. Exit 77 (skipped) only
# when snakemake is not installed. With a third argument, a snakemake profile (Slurm:
# tests/slurm_workflow.sh), the jobs go through it; SWEEPS (comma-separated names) limits it
# to those sweeps, whose drag tables and figures are then the ones checked.
#   [SWEEPS=fig2,fig4] workflow_small.sh GRANUDRAG_BINARY SOURCE_DIR [PROFILE]
set -euo pipefail
bin=$(realpath "$1") src=$(realpath "$2")
if ! command -v snakemake > /dev/null; then
  echo "snakemake is not installed (Debian: apt-get install snakemake): skipped"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
# A copy: the build folder's binary may be relinked while the workflow runs.
cp "$bin" "$work/granudrag"
bin="$work/granudrag"
t0=$(date +%s)
how=(--cores 2)
[ -n "${3:-}" ] && how=(--profile "$(realpath "$3")")
if ! snakemake -s "$src/runs/Snakefile" "${how[@]}" -q \
    --config scale=small sweep="${SWEEPS:-all}" granudrag="$bin" outdir="$work/out" > snakemake.log 2>&1; then
  echo "FAIL: snakemake exited with an error; its output:"
  tail -n 60 snakemake.log
  # The logs of the jobs that failed (snakemake names them in its error lines).
  grep -o "log: [^ ]*\.log" snakemake.log | sed 's/^log: //' | sort -u | while read -r log; do
    f="out/$log"; [ -f "$f" ] || f="$log"
    [ -f "$f" ] && { echo "--- $log"; tail -n 15 "$f"; }
  done
  exit 1
fi
echo "small workflow: $(( $(date +%s) - t0 )) s"
sed -n '/ESTIMATED/,/total/p' snakemake.log

status=0
check() {
  if [ -s "$1" ]; then
    echo "ok   $1 ($(stat -c %s "$1") bytes)"
  else
    echo "FAIL $1: missing or empty"
    status=1
  fi
}
if [ -z "${SWEEPS:-}" ]; then
  for fig in fig1_force_chains fig2_drag_law fig3_drag_law fig4_time_series fig5_displacement_pdf \
             fig6_moments fig7_zeta velocity_spectrum; do
    check "out/small/figures/$fig.png"
  done
  sweeps=(fig1 fig2 fig3 fig4 fig5_6 fig7)
else
  IFS=, read -r -a sweeps <<< "$SWEEPS"
  figs=(out/small/figures/*.png)
  [ -e "${figs[0]}" ] || { echo "FAIL: no figure"; status=1; }
  for fig in "${figs[@]}"; do [ -e "$fig" ] && check "$fig"; done
fi
for sweep in "${sweeps[@]}"; do
  check "out/small/$sweep/drag_table.csv"
  check "out/small/$sweep/drag_table.h5"
  [ "$(wc -l < "out/small/$sweep/drag_table.csv")" -ge 2 ] || { echo "FAIL $sweep: drag table without rows"; status=1; }
done
runs=$(find out/small -path '*/runs/*.h5' | wc -l)
analyses=$(find out/small -path '*/analysis/*.h5' | wc -l)
echo "$runs runs, $analyses analyses"
[ "$runs" -gt 0 ] && [ "$runs" -eq "$analyses" ] || { echo "FAIL: one analysis per run expected"; status=1; }
exit $status
