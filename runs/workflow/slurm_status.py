#!/usr/bin/env python3
"""Snakemake --cluster-status for Slurm: prints running, success or failed for a job id
(sbatch --parsable's output: 'ID' or 'ID;CLUSTER'). sacct first (it knows finished
jobs), scontrol when accounting is not available. A job that hit its time limit, ran
out of memory, was preempted or lost its node is 'failed': snakemake then resubmits it
(restart-times) and the run resumes from its checkpoint."""
import subprocess
import sys

RUNNING = {"PENDING", "CONFIGURING", "COMPLETING", "RUNNING", "SUSPENDED", "REQUEUED", "RESIZING",
           "SIGNALING", "STAGE_OUT", "STOPPED", "REQUEUE_HOLD", "REQUEUE_FED", "SPECIAL_EXIT"}
SUCCESS = {"COMPLETED"}


def state(jobid: str) -> str:
    try:
        out = subprocess.run(["sacct", "-j", jobid, "-X", "-n", "-P", "-o", "State"], capture_output=True,
                             text=True, timeout=60).stdout.split()
        if out:
            return out[0].split()[0].rstrip("+")
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        p = subprocess.run(["scontrol", "-o", "show", "job", jobid], capture_output=True, text=True, timeout=60)
        for field in p.stdout.split():
            if field.startswith("JobState="):
                return field.split("=", 1)[1]
        if "Invalid job id" in p.stderr:
            # Purged from slurmctld and no accounting: the outcome is unknown. 'failed' makes
            # snakemake resubmit it, which is harmless: a finished run resumes to
            # "nothing to do" at once.
            return "PURGED"
    except (OSError, subprocess.SubprocessError):
        pass
    return "UNKNOWN"


def main() -> None:
    jobid = sys.argv[1].split(";")[0]
    s = state(jobid)
    if s in SUCCESS:
        print("success")
    elif s in RUNNING or s == "UNKNOWN":  # UNKNOWN: not yet in sacct, or slurmctld busy
        print("running")
    else:  # FAILED, TIMEOUT, CANCELLED, OUT_OF_MEMORY, NODE_FAIL, PREEMPTED, BOOT_FAIL, DEADLINE
        print("failed")


if __name__ == "__main__":
    main()
