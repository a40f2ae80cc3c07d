#!/usr/bin/env bash
# Installs every Debian 12 package clogbox needs to build, test and run (as root, or via sudo).
# Nothing else is downloaded at build or run time.
set -euo pipefail
packages=(
  cmake g++ make pkg-config clang-format
  libbox2d-dev                       # the physics (Box2D 2.4.1)
  libgtest-dev libbenchmark-dev      # tests and benchmarks
  nlohmann-json3-dev libcli11-dev    # config files / JSON output, argument parsing
  libegl-dev libegl-mesa0            # off-screen GL through EGL (Mesa's surfaceless platform)
  libosmesa6-dev libstb-dev          # off-screen GL through OSMesa, PNG encode/decode, font rasteriser
  fonts-dejavu-core                  # the font used for labels in figures
  libxml2-dev                        # the SVG tests parse the files back with a real XML parser
  ffmpeg                             # clogbox movie encodes through the ffmpeg program; its tests use ffprobe
  python3-vtk9                       # the --dump tests read the VTK files back with VTK; scripts/render_dump.py
  libimgui-dev libglfw3-dev libgl-dev  # the viewer
  xvfb xauth                         # the viewer's screenshot test in CI
  slurmctld slurmd slurm-client munge  # scripts/test-cluster.sh: a single-node Slurm in CI
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
