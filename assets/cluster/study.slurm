#!/bin/bash
# A study file (`clogbox study`) as a Slurm job array: task i of n runs shard i/n of every arm's
# batch over every sweep, into $OUT/shard-<i>, resumable (a requeued or re-submitted task finishes
# its shard). Merge the shards into one study directory afterwards; it resumes like any study.
#
#   sbatch --array=0-15 assets/cluster/study.slurm        # from the repository's top
#   sbatch --dependency=afterok:<jobid> --wrap \
#     'clogbox study assets/studies/fidelity-confirm.json --merge fidelity-confirm/shard-* --out fidelity-confirm/merged'
#
# STUDY (default the fidelity confirmation, assets/studies/fidelity-confirm.json) is the study
# file; RUNS, if set, overrides its runs per point (--runs; give every task the same, and a larger
# one to extend a finished array); ARMS and SWEEPS, if set, run only those (--arms, --sweeps).
#SBATCH --job-name=clogbox-study
#SBATCH --cpus-per-task=8
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --signal=B:TERM@300
#SBATCH --output=clogbox-study-%A_%a.log

set -euo pipefail
CLOGBOX=${CLOGBOX:-clogbox}
STUDY=${STUDY:-${SLURM_SUBMIT_DIR:-$PWD}/assets/studies/fidelity-confirm.json}
OUT=${OUT:-$PWD/$(basename "$STUDY" .json)}
options=()
if [ -n "${RUNS:-}" ]; then options+=(--runs "$RUNS"); fi
if [ -n "${ARMS:-}" ]; then options+=(--arms "$ARMS"); fi
if [ -n "${SWEEPS:-}" ]; then options+=(--sweeps "$SWEEPS"); fi

# This task's shard (array_shard.sh). Slurm runs a copy of this script from its spool directory,
# so the helper is found from where the job was submitted (the repository's top), or CLUSTER_DIR.
# shellcheck source=SCRIPTDIR/array_shard.sh
. "${CLUSTER_DIR:-${SLURM_SUBMIT_DIR:-$PWD}/assets/cluster}/array_shard.sh"
array_shard study.slurm

mkdir -p "$OUT"
# --resume starts the shard if its directory is new and finishes it otherwise; the shard's table
# is printed to the log, its figure left to the merge. exec, so a SIGTERM reaches the study.
exec "$CLOGBOX" study "$STUDY" --shard "$SHARD" --out "$OUT/shard-${index}" --resume \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --no-figure --quiet "${options[@]}"
