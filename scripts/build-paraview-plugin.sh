#!/usr/bin/env bash
# Builds the ParaView plugin (paraview/) against Debian 12's ParaView 5.11 in build-paraview/ and
# runs its tests (pvpython, pvbatch under Xvfb). Usage: scripts/build-paraview-plugin.sh
# Run after scripts/build.sh: the plugin links the core library of build/ (no VTK types in it)
# and its test compares SRRemesher with build/bin/srmesh. Without build/ the core is compiled
# from src/ and the comparison is skipped.
#
# python3-paraview conflicts with python3-vtk9, which libvtk9-dev needs: it is never installed.
# ParaView's CMake config wants its files (vtkmodules/vtkCommonCore.so) under its prefix, so the
# script makes a private root build-paraview/root: python3-paraview unpacked with dpkg-deb -x,
# ParaView's CMake folder copied (its paths are relative to where it lies), every other file of
# /usr linked. pvpython and pvbatch then run with PYTHONPATH=<root>/usr/lib/python3/dist-packages.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
out=$src/build-paraview
root=$out/root

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
source "$src/scripts/apt-packages.sh"
check_vtk() {
  for p in libvtk9-dev python3-vtk9; do
    installed "$p" || { echo "build-paraview-plugin: $p is not installed" >&2; exit 1; }
  done
}

# 1. Packages (libopenmpi-dev and libdouble-conversion-dev are not dependencies of paraview-dev,
#    but its CMake config fails without them). Refuse anything that would remove a package.
check_vtk
packages=(paraview paraview-dev libopenmpi-dev libdouble-conversion-dev python3-pil xvfb xauth)
install_missing build-paraview-plugin "${packages[@]}"
check_vtk

# 2. The private root, once per ParaView version.
version=$(dpkg-query -W -f='${Version}' paraview)
cmake_dir=usr/lib/x86_64-linux-gnu/cmake/paraview-5.11
if [[ ! -f "$root/.made-for-$version" ]]; then
  echo "build-paraview-plugin: making the private ParaView root $root"
  rm -rf "$root"
  mkdir -p "$root/deb"
  # (as root apt warns that the download is unsandboxed: harmless here)
  if ! (cd "$root/deb" && apt-get download -qq "python3-paraview=$version" 2>/dev/null); then
    $SUDO apt-get update -qq
    (cd "$root/deb" && apt-get download -qq "python3-paraview=$version" 2>/dev/null)
  fi
  dpkg-deb -x "$root"/deb/python3-paraview_*.deb "$root"
  mkdir -p "$root/$(dirname "$cmake_dir")"
  cp -r "/$cmake_dir" "$root/$cmake_dir"
  # Link every entry of /usr missing from the root, descending only into folders both have.
  # pvpython's prefix is the root, so its dist-packages must hold Debian's Python packages
  # (numpy, ...) too: those are linked one level deep only, so ParaView's vtkmodules stays
  # ParaView's (python3-vtk9's VTK 9.1 files never mix into it).
  /usr/bin/python3 - "$root" <<'PY'
import os, sys
root = sys.argv[1]
skip = {"/usr/local"}
flat = {"/usr/lib/python3/dist-packages"}
def merge(src, dst):
    for name in os.listdir(src):
        s, d = os.path.join(src, name), os.path.join(dst, name)
        if s in skip:
            continue
        if not os.path.lexists(d):
            os.symlink(s, d)
        elif src not in flat and os.path.isdir(d) and not os.path.islink(d) \
                and os.path.isdir(s) and not os.path.islink(s):
            merge(s, d)
merge("/usr", os.path.join(root, "usr"))
PY
  [[ -f "$root/usr/lib/python3/dist-packages/vtkmodules/vtkCommonCore.so" ]]
  touch "$root/.made-for-$version"
fi

# 3. Configure and build.
core=()
if [[ -f "$src/build/lib/libsrmesh_core.so" && -x "$src/build/bin/srmesh" ]]; then
  core=(-DSRMESH_BUILD_DIR="$src/build")
fi
cmake -S paraview -B "$out/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DParaView_DIR="$root/$cmake_dir" -DSRMESH_PV_ROOT="$root" "${core[@]}" >/dev/null
cmake --build "$out/build"

# 4. Test (Debian's ParaView renders through X only).
cd "$out/build"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --timeout 600
check_vtk
