#!/usr/bin/env bash
# Snakemake's --cluster-status hook: the state of Slurm job $1 as running, success or failed.
# sacct knows finished jobs; squeue answers while it is still pending (sacct may lag behind).
set -uo pipefail
id=$1
state=$(sacct -j "$id" --format=State --noheader --parsable2 2>/dev/null | head -1 | tr -d ' ')
[ -n "$state" ] || state=$(squeue -h -j "$id" -o %T 2>/dev/null | head -1)
case "$state" in
  COMPLETED) echo success ;;
  PENDING|RUNNING|REQUEUED|RESIZING|SUSPENDED|CONFIGURING|COMPLETING|"") echo running ;;
  *) echo failed ;;   # FAILED, TIMEOUT (a resubmission resumes from its checkpoint), CANCELLED, OUT_OF_MEMORY, ...
esac
