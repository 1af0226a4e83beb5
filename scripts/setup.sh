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
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
# Never remove a package (libvtk9-dev and python3-vtk9 above all): refuse a plan that would.
plan=$(apt-get install -s -y --no-install-recommends "${missing[@]}")
if grep -q '^Remv' <<<"$plan"; then
  echo "setup: installing ${missing[*]} would remove packages:" >&2
  grep '^Remv' <<<"$plan" >&2
  exit 1
fi
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
