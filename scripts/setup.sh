#!/usr/bin/env bash
# Installs the Debian 12 packages srmesh needs, when they are missing (idempotent; needs root or
# sudo). Usage: scripts/setup.sh
# The ParaView plugin's packages are installed by scripts/build-paraview-plugin.sh.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libvtk9-dev python3-vtk9 python3-numpy
  libeigen3-dev libosd-dev libgtest-dev
  libcgal-dev
  xvfb xauth
  time
)
source "$(dirname "$0")/apt-packages.sh"
install_missing setup "${packages[@]}"
