#!/usr/bin/env bash
# The main job: installs what is needed, builds, and opens the viewer on the paper's silo. With no
# display (a server, CI) it runs a short headless batch with the paper's defaults instead and
# prints its summary.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/install-deps.sh
scripts/build.sh build
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/viewer/clogbox-viewer --shape square --aperture 3.5
fi
echo "No display: running a short batch with the paper's defaults (2000 grains, 20 x 180 d)."
exec build/headless/clogbox batch --shapes disk,square --apertures 3:4:0.5 --runs 2 --out out/quickstart
