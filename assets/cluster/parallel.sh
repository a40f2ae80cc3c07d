#!/bin/sh
# One machine, many shards with GNU parallel: n single-threaded shards at once, one per core. Each
# shard has its own directory and journal, so killing the whole thing and running the same line
# again resumes every shard; the figures of the merged sweep come from `clogbox plot`.
#   PRESET=quick N=2 OUT=out sh assets/cluster/parallel.sh
set -eu
PRESET=${PRESET:-paper}
N=${N:-$(nproc)}
OUT=${OUT:-clogbox-$PRESET}
CLOGBOX=${CLOGBOX:-clogbox}
seq 0 $((N - 1)) | parallel -j "$N" --line-buffer \
  "$CLOGBOX" reproduce --preset "$PRESET" --threads 1 --quiet --resume \
  --shard {}/"$N" --out "$OUT"/shard-{}
"$CLOGBOX" plot "$OUT"/shard-* --out "$OUT"/merged
