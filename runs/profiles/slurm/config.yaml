# Snakemake 7 profile for Slurm (Debian 12's snakemake 7.21): one sbatch job per packing
# and per run, with the rule's OpenMP threads as --cpus-per-task and its estimated
# runtime (minutes) and memory as --time and --mem. The analyses, drag tables and
# figures are local rules: they run where snakemake runs (seconds each).
#
#   snakemake -s runs/Snakefile --profile runs/profiles/slurm --config sweep=fig2
#
# Run it on a login node, from any folder (inside tmux/screen: snakemake
# submits and watches the jobs; nothing is lost if it dies, start it again). Put
# account/partition into SBATCH_ACCOUNT / SBATCH_PARTITION (sbatch reads them), or add
# --account=... --partition=... to `cluster:` below. --time comes from
# python/granudrag_tools/sweeps.py: grains x steps x the measured cost per particle-step per core
# at the run's thread count (the median of the finished runs under the output folder at
# that count) / threads x 2 + 10 min, or with none measured 40 ns / (0.5 x threads) + 10
# min; capped at --config max_runtime=MINUTES (default 2880 = 2 days; set it to your
# partition's limit). Tested on a real single-node Slurm 22.05 without accounting
# (tests/slurm_workflow.sh).
#
# Runs longer than one job: a job that hits its time limit is stopped with SIGTERM;
# granudrag writes a checkpoint and exits (143), and even a SIGKILL loses only the time
# since the last periodic checkpoint (output.checkpoint_every). The status script
# (runs/workflow/slurm_status.py) reports the job as failed, and snakemake resubmits it
# (restart-times below); the new job finds
# OUTDIR/SCALE/SWEEP/work/RUN.TAG.h5 and resumes it with --resume. So a run of any length
# finishes after ceil(length / time limit) jobs. The same happens after a node failure
# or a preemption; raise restart-times for very long runs or rerun snakemake.
# (snakemake 7.21 also has a --slurm executor, with resources slurm_account and
# slurm_partition; this profile uses --cluster with sbatch, which works with every 7.x.)
cluster: >-
  mkdir -p slurm-logs/{rule} &&
  sbatch --parsable
  --job-name=gd-{rule}-{wildcards.sweep}
  --nodes=1 --ntasks=1
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=slurm-logs/{rule}/%j.out
  --export=ALL,OMP_PROC_BIND=close,OMP_PLACES=cores
cluster-status: slurm_status.py  # runs/workflow/, put on PATH by the Snakefile
cluster-cancel: scancel
jobs: 200
restart-times: 5
max-jobs-per-second: 5
max-status-checks-per-second: 1
latency-wait: 120
local-cores: 2
keep-going: true
rerun-incomplete: true
printshellcmds: true
default-resources:
  - mem_mb=2048
  - runtime=60
