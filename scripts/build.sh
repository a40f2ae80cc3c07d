#!/usr/bin/env bash
# Configures and builds clogbox: scripts/build.sh [BUILD_DIR] [extra cmake arguments...]
# BUILD_TARGETS="clogbox clogbox-viewer" builds only those targets (default: everything, the
# tests and benchmarks included).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
shift || true
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
