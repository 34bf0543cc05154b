#!/usr/bin/env bash
# slurm.workflow: the sweep workflow on a real Slurm (Debian's slurm-wlm 22.05 with munge,
# started by tests/slurm_cluster.sh in a temporary folder and stopped at the end) through
# runs/profiles/slurm, from a working directory that is not the repository:
#   1. the small workflow (scale=small) to its figures and drag tables, every job by sbatch;
#   2. a run longer than its job's time limit (--time=1): Slurm stops it, snakemake
#      resubmits it, it resumes from its checkpoint;
#   3. the resubmitted job cancelled with scancel mid-run, snakemake started again: the run
#      resumes and finishes with every sample once, and `granudrag verify` finds the final
#      state hash equal to the same run made in one go.
# Skipped (77) without snakemake, slurm-wlm or munge, or where the cluster cannot start.
#   slurm_workflow.sh GRANUDRAG_BINARY SOURCE_DIR
set -uo pipefail
bin=$(realpath "$1") src=$(realpath "$2")
command -v snakemake > /dev/null || { echo "SKIP: snakemake is not installed"; exit 77; }
work=$(mktemp -d)
source "$src/tests/slurm_cluster.sh"
source "$src/tests/cli_lib.sh"  # fail, field, steps_of
trap 'slurm_stop; rm -rf "$work"' EXIT
slurm_start "$work/cluster" || exit $?
cp "$bin" "$work/granudrag"
bin=$work/granudrag

# 1. The small workflow, every job through sbatch (SLURM_TEST_CASES=23 skips it).
if [ "${SLURM_TEST_CASES:-123}" != 23 ]; then
  echo "== 1. small workflow through the Slurm profile (at ${SECONDS} s)"
  bash "$src/tests/workflow_small.sh" "$bin" "$src" "$src/runs/profiles/slurm" || fail "small workflow"
  n=$(squeue -h -t all -o %i | wc -l)
  echo "$n jobs went through Slurm"
  [ "$n" -gt 10 ] || fail "only $n jobs went through Slurm"
fi

# 2 and 3. One run of about 120 s on one thread, jobs of 1 minute, sized by a probe of the
# same model (table case, cylinder, force, outputs). The counterforce keeps the packing's
# centre of mass at rest: with the plain drive the whole packing speeds up along the
# smooth wall over the run's ~10,000 t.u., its lists are rebuilt ever more often, and the
# run took 1.8x the probe's estimate.
mkdir -p "$work/elsewhere" && cd "$work/elsewhere"
# The model, written once: the probe's --set options and the sweep's overrides.
force=0.5
model=(system.radius=4.0 system.length=12.0 drive.counterforce=true output.sample_every=100
       output.checkpoint_every=10000)
sets=() overrides=""
for kv in "${model[@]}"; do sets+=(--set "$kv"); overrides+="${kv%%=*}: ${kv#*=}, "; done
"$bin" pack "$src/runs/table/phi0.600_D3.toml" -o probe_pack.h5 "${sets[@]}" > /dev/null
"$bin" run "$src/runs/table/phi0.600_D3.toml" -o probe.h5 --set packing.from=probe_pack.h5 "${sets[@]}" \
  --set drive.force=$force --set run.threads=1 --set run.duration=100.0 > /dev/null
sps=$(field probe.h5 steps_per_second)
steps=$(awk -v s="$sps" 'BEGIN { n = int(120 * s / 1000) * 1000; print (n < 20000 ? 20000 : n) }')
echo "== 2. a run of $steps steps ($sps steps/s on one thread: ~120 s) in jobs of --time=1 (at ${SECONDS} s)"
cat > "$work/long.yaml" << EOF
description: "Slurm test: one run longer than its job's time limit"
cases: [[0.600, 3]]
F_ex: [$force]
seeds: [1]
threads: 1
overrides: {${overrides}run.duration: $((steps / 1000)).0}
analysis: {pdf: false, spectrum: false}
figures: []
EOF
sm=(snakemake -s "$src/runs/Snakefile" --profile "$src/runs/profiles/slurm" -q
    --config sweep="$work/long.yaml" granudrag="$bin" outdir="$work/out_long" max_runtime=1)
"${sm[@]}" --restart-times 1 > long1.log 2>&1 &
smpid=$!
jobs_of_run() { squeue -h -t all -n gd-run-long -o "%i %T"; }
# Wait for the first job to end by its time limit.
timed_out=""
for _ in $(seq 1 400); do
  timed_out=$(jobs_of_run | awk '$2 == "TIMEOUT" {print $1}' | head -1)
  [ -n "$timed_out" ] && break
  kill -0 "$smpid" 2> /dev/null || fail "snakemake ended before a job timed out: $(tail -5 long1.log)"
  sleep 1
done
[ -n "$timed_out" ] || fail "no job ended by its time limit"
f=$(ls "$work"/out_long/full/long/work/*.h5 | head -1)
at=$(steps_of "$f")
echo "job $timed_out stopped by its time limit; the run file holds step $at of $steps"
[ "${at:-0}" -gt 0 ] && [ "$at" -lt "$steps" ] || fail "no checkpoint from the stopped job"

# 3. The resubmitted job, cancelled once it has written a checkpoint of its own.
echo "== 3. the resubmitted job cancelled mid-run (at ${SECONDS} s)"
job="" now=0
for _ in $(seq 1 600); do
  job=$(jobs_of_run | awk '$2 == "RUNNING" {print $1}' | head -1)
  now=$(steps_of "$f")
  [ -n "$job" ] && [ "${now:-0}" -gt "$at" ] && break
  kill -0 "$smpid" 2> /dev/null || fail "snakemake ended before the resubmitted job ran: $(tail -5 long1.log)"
  sleep 0.5
done
[ -n "$job" ] || fail "the run was not resubmitted"
scancel "$job"
echo "cancelled job $job with the run file at step $now"
wait "$smpid" && fail "snakemake succeeded although its run's job was cancelled"
"${sm[@]}" > long2.log 2>&1 || fail "the second snakemake failed: $(tail -20 long2.log)"
out=$(ls "$work"/out_long/full/long/runs/*.h5)
echo "finished: $(field "$out" steps) steps, $(field "$out" samples) samples, record_ok $(field "$out" record_ok)"
echo "jobs of the run: $(jobs_of_run | tr '\n' ' ')"
[ "$(field "$out" complete)" = true ] || fail "the run is not complete"
[ "$(field "$out" record_ok)" = true ] || fail "samples missing or repeated"
[ "$(field "$out" samples)" = $((steps / 100 + 1)) ] || fail "$(field "$out" samples) samples, $((steps / 100 + 1)) expected"
jobs_of_run | grep -q CANCELLED || fail "no cancelled job recorded"
# The same run made in one go: verify reruns it from its packing to the last checkpoint, on
# the one thread of its jobs (on two, a system of ~700 grains runs 1.4x slower: the threads
# synchronise more than they compute).
"$bin" verify "$out" --to-checkpoint last --threads 1 > verify.txt || { cat verify.txt; fail "verify"; }
tail -1 verify.txt
echo "done at ${SECONDS} s"
echo PASS
