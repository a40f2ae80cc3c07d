#!/bin/bash
# The paper's whole study as a Slurm job array: task i of n runs shard i/n of the sweep (units of
# the canonical order k with k mod n = i), each into its own directory. --resume makes a requeued
# or restarted task continue from its journal instead of starting again.
#
#   sbatch --array=0-63 assets/cluster/reproduce_paper.slurm            # 64 shards
#   # when every task has finished (or as a dependent job, see README.md):
#   clogbox plot "$OUT"/shard-* --out "$OUT"/merged
#
# PRESET (default paper) is a preset name or a preset file, as for `clogbox reproduce --preset`.
#
#SBATCH --job-name=clogbox-paper
#SBATCH --cpus-per-task=8
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --output=clogbox-paper-%A_%a.log

set -euo pipefail
OUT=${OUT:-$PWD/clogbox-paper}
CLOGBOX=${CLOGBOX:-clogbox}
PRESET=${PRESET:-paper}

# This task's shard (array_shard.sh). Slurm runs a copy of this script from its spool directory,
# so the helper is found from where the job was submitted (the repository's top), or CLUSTER_DIR.
# shellcheck source=SCRIPTDIR/array_shard.sh
. "${CLUSTER_DIR:-${SLURM_SUBMIT_DIR:-$PWD}/assets/cluster}/array_shard.sh"
array_shard reproduce_paper.slurm

mkdir -p "$OUT"
srun "$CLOGBOX" reproduce --preset "$PRESET" --shard "$SHARD" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/shard-${index}" --resume
