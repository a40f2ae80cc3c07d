#!/usr/bin/env bash
# The main job: installs what is needed, builds the one program it runs, and opens the viewer on
# the paper's silo. With no display (a server, CI) it runs a short headless batch with the paper's
# defaults instead and prints its summary. The tests and benchmarks are scripts/test.sh's work.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/install-deps.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  BUILD_TARGETS=clogbox-viewer scripts/build.sh build
  exec build/viewer/clogbox-viewer --shape square --aperture 3.5
fi
BUILD_TARGETS=clogbox scripts/build.sh build
out=out/quickstart
resume=()
if [ -e "$out/batch.json" ]; then
  # Run again: the same batch, resumed. A finished one is summarised again as it stands, a killed
  # one is finished; its runs are kept (remove the directory to start afresh).
  echo "$out holds the batch of an earlier quick start: resuming it (rm -r $out for a fresh one)."
  resume=(--resume)
else
  echo "No display: running a short batch with the paper's defaults (2000 grains, 20 x 180 d)."
fi
exec build/headless/clogbox batch --shapes disk,square --apertures 3:4:0.5 --runs 2 --out "$out" \
  "${resume[@]}"
