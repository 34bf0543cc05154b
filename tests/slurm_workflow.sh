#!/usr/bin/env bash
# slurm.workflow: the sweep workflow on a real Slurm (Debian's slurm-wlm 22.05 with munge,
# started by tests/slurm_cluster.sh in a temporary folder and stopped at the end) through
# runs/profiles/slurm, from a working directory that is not the repository:
#   1. two sweeps of the small workflow (scale=small: fig2's drag law, fig4's time series;
#      22 jobs) to their figures and drag tables, every job by sbatch (workflow.small runs
#      every sweep locally: the profile is what this part tests);
#   2. a run held past its job's time limit (--time=1; frozen once it has written a
#      checkpoint): Slurm stops it, snakemake resubmits it, it resumes from its checkpoint;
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
# Processes the test stopped (part 2) are not left stopped behind a failure: at exit each one
# that is still a stopped granudrag is killed (a pid of a process that ended may be reused).
frozen=()
unfreeze() {
  local p
  for p in "${frozen[@]}"; do
    [ "$(cat "/proc/$p/comm" 2> /dev/null)" = granudrag ] &&
      [ "$(awk '{print $3}' "/proc/$p/stat" 2> /dev/null)" = T ] && kill -KILL "$p"
  done
  return 0
}
trap 'unfreeze; slurm_stop; rm -rf "$work"' EXIT
slurm_start "$work/cluster" || exit $?
cp "$bin" "$work/granudrag"
bin=$work/granudrag

# 1. The small workflow, every job through sbatch (SLURM_TEST_CASES=23 skips it).
if [ "${SLURM_TEST_CASES:-123}" != 23 ]; then
  echo "== 1. small workflow through the Slurm profile (at ${SECONDS} s)"
  SWEEPS=fig2,fig4 bash "$src/tests/workflow_small.sh" "$bin" "$src" "$src/runs/profiles/slurm" || fail "small workflow"
  n=$(squeue -h -t all -o %i | wc -l)
  echo "$n jobs went through Slurm"
  # Every packing and run of the two sweeps (3 + 7) is a job of its own.
  [ "$n" -ge 10 ] || fail "only $n jobs went through Slurm (10 packings and runs expected)"
fi

# 2 and 3. One run of ~20 s of work on one thread, in jobs of --time=1, sized by a probe of
# the same model (table case, cylinder, force, outputs). Slurm enforces a time limit only at
# its own polling (every 30 s), so a job of --time=1 lives 60-90 s, and a run sized by wall
# time to outlast it may finish inside its first job on a fast machine. Instead the test
# freezes (SIGSTOP) the run's process once its run file holds a checkpoint: the run then
# outlasts its limit on any machine, and Slurm's stop lands mid-run (for a time limit and
# for scancel alike, slurmd sends SIGCONT before SIGTERM, so a stopped job is woken to take
# its SIGTERM). The ~20 s only have to outlast the test's polling of the run file (well
# under a second). The counterforce keeps the packing's centre of mass at rest: with the
# plain drive the packing speeds up along the smooth wall, its lists are rebuilt ever more
# often, and the probe underestimates the run.
mkdir -p "$work/elsewhere" && cd "$work/elsewhere"
# The model, written once: the probe's --set options and the sweep's overrides.
force=0.5
model=(system.radius=4.0 system.length=12.0 drive.counterforce=true output.sample_every=100)
sets=() overrides=""
for kv in "${model[@]}"; do sets+=(--set "$kv"); overrides+="${kv%%=*}: ${kv#*=}, "; done
"$bin" pack "$src/runs/table/phi0.600_D3.toml" -o probe_pack.h5 "${sets[@]}" > /dev/null
"$bin" run "$src/runs/table/phi0.600_D3.toml" -o probe.h5 --set packing.from=probe_pack.h5 "${sets[@]}" \
  --set drive.force=$force --set run.threads=1 --set run.duration=100.0 > /dev/null
sps=$(field probe.h5 steps_per_second)
# ~20 s of work in whole thousands of steps (at least 100,000), a checkpoint every ~1% of it.
steps=$(awk -v s="$sps" 'BEGIN { n = int(20 * s / 1000) * 1000; print (n < 100000 ? 100000 : n) }')
every=$((steps / 10000 * 100))
echo "== 2. a run of $steps steps ($sps steps/s on one thread: ~20 s), a checkpoint every" \
     "$every steps, in jobs of --time=1 (at ${SECONDS} s)"
cat > "$work/long.yaml" << EOF
description: "Slurm test: one run longer than its job's time limit"
cases: [[0.600, 3]]
F_ex: [$force]
seeds: [1]
threads: 1
overrides: {${overrides}output.checkpoint_every: $every, run.duration: $((steps / 1000)).0}
analysis: {pdf: false, spectrum: false}
figures: []
EOF
sm=(snakemake -s "$src/runs/Snakefile" --profile "$src/runs/profiles/slurm" -q
    --config sweep="$work/long.yaml" granudrag="$bin" outdir="$work/out_long" max_runtime=1)
"${sm[@]}" --restart-times 1 > long1.log 2>&1 &
smpid=$!
jobs_of_run() { squeue -h -t all -n gd-run-long -o "%i %T"; }
run_file() { ls "$work"/out_long/full/long/work/*.h5 2> /dev/null | head -1; }
# The run's process: the granudrag run writing into the sweep's work folder.
run_pid() {
  local p
  for p in $(pgrep -x granudrag); do
    tr '\0' ' ' < "/proc/$p/cmdline" 2> /dev/null | grep -q " run .* -o full/long/work/" && echo "$p"
  done
}
# freeze_run STEP: waits until the run file holds a checkpoint beyond STEP (wait_progress,
# while snakemake lives), stops the run's process (SIGSTOP) and sets frozen_at to the step
# the file holds then.
freeze_run() {
  local f="" now p
  for _ in $(seq 1 1200); do  # the run file appears when its first job starts
    f=$(run_file)
    [ -n "$f" ] && break
    kill -0 "$smpid" 2> /dev/null || fail "snakemake ended before the run started: $(tail -5 long1.log)"
    sleep 0.1
  done
  [ -n "$f" ] || fail "no run file within 120 s"
  wait_progress "$f" "$1" "$smpid" ||
    fail "the run file did not pass step $1 (snakemake ended or 120 s passed): $(tail -5 long1.log)"
  p=$(run_pid)
  [ -n "$p" ] || fail "the run file is past step $1 but the run's process is gone"
  kill -STOP $p
  frozen+=($p)
  now=$(steps_of "$f")
  [ "$now" -lt "$steps" ] || fail "the run finished (step $now) before it could be frozen"
  frozen_at=$now
}
freeze_run 0
at=$frozen_at f=$(run_file)
echo "the run's process frozen at step $at; waiting for the job's time limit (at ${SECONDS} s)"
timed_out=""
for _ in $(seq 1 300); do
  timed_out=$(jobs_of_run | awk '$2 == "TIMEOUT" {print $1}' | head -1)
  [ -n "$timed_out" ] && break
  kill -0 "$smpid" 2> /dev/null || fail "snakemake ended before a job timed out: $(tail -5 long1.log)"
  sleep 1
done
[ -n "$timed_out" ] || fail "no job ended by its time limit"
at=$(steps_of "$f")
echo "job $timed_out stopped by its time limit; the run file holds step $at of $steps (at ${SECONDS} s)"
[ "${at:-0}" -gt 0 ] && [ "$at" -lt "$steps" ] || fail "no checkpoint from the stopped job"

# 3. The resubmitted job, cancelled once it has written a checkpoint of its own (frozen
# first, so the cancel lands mid-run however fast the machine).
echo "== 3. the resubmitted job cancelled mid-run (at ${SECONDS} s)"
freeze_run "$at"
now=$frozen_at
job=$(jobs_of_run | awk '$2 == "RUNNING" {print $1}' | head -1)
[ -n "$job" ] || fail "the run was resubmitted, but no job of it is running"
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
