#!/usr/bin/env bash
# One task of a sweep as a Slurm job array: the task runs its share of
# OUTDIR/variants.jsonl (what `scripts/sweep SWEEP.json OUTDIR --expand-only`
# wrote) with `liondance batch ... --shard auto`, which reads
# SLURM_ARRAY_TASK_ID, _MIN and _COUNT (the array must be a plain range, no
# step: "--array=0-7", or "0-7%2" to run two at a time). The tasks together run
# every variant exactly once (round robin); renders inside a task draw their
# frames themselves, they are not split again.
#
#   scripts/sweep SWEEP.json OUTDIR --expand-only
#   sbatch --array=0-$((N-1)) --output=OUTDIR/slurm/%A_%a.out scripts/slurm/sweep.sbatch OUTDIR
#   scripts/sweep --summarize OUTDIR        # when the array has finished
#
# or all three at once: scripts/slurm/submit SWEEP.json OUTDIR [--tasks N] [--wait].
# OUTDIR must be on a file system every node sees at the same path; liondance
# is $LIONDANCE (sbatch passes the submitting shell's environment on), else
# the one on PATH.
#SBATCH --job-name=liondance-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
out=${1:?usage: sbatch --array=0-N-1 sweep.sbatch OUTDIR}
exec "${LIONDANCE:-liondance}" batch "$out/variants.jsonl" "$out" --shard auto
