#!/bin/bash
# Merges the shards written by batch_sweep.slurm into one batch directory (MERGED, default
# $OUT/merged): runs.csv sorted by (shape, D, run), summary.csv, distribution.csv, metadata.json,
# batch.json. `clogbox stats` refuses shards of different configurations and reports missing runs.
# Of a --precision sweep's pilots, batch.json also gets the final size of every point whose pilot
# is complete ("targets"), which batch_sweep.slurm with TARGETS=MERGED finishes.
#SBATCH --job-name=clogbox-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=clogbox-merge-%j.log

set -euo pipefail
CLOGBOX=${CLOGBOX:-clogbox}
OUT=${OUT:-$PWD/paper-sweep}
MERGED=${MERGED:-$OUT/merged}

rm -rf "$MERGED"
"$CLOGBOX" stats "$OUT"/shard-* --N 15,50 --out "$MERGED"
