#!/usr/bin/env bash
# The install test (issue 14): cmake --install into a temporary prefix, then from outside the
# build tree build and run a consumer project against find_package(SRMesh), import the Python
# package from the prefix, and run the installed srmesh (its RPATH, not the build tree).
# Usage: test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
prefix=$(mktemp -d /tmp/srmesh-install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null

for f in bin/srmesh include/srmesh/vtkSRRemesher.h lib/cmake/SRMesh/SRMeshConfig.cmake \
  lib/python3/dist-packages/srmesh/__init__.py; do
  [[ -e "$prefix/$f" ]] || { echo "missing in the prefix: $f"; exit 1; }
done

cmake -S "$src/tests/install/consumer" -B "$prefix/consumer-build" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/consumer-build" >/dev/null
"$prefix/consumer-build/consumer"

# Nothing installed may load a library from the build tree.
for f in "$prefix/bin/srmesh" "$prefix"/lib/python3/dist-packages/srmesh/*.so "$prefix"/lib/lib*.so; do
  if readelf -d "$f" | grep -E 'R(UN)?PATH' | grep -qF "$build"; then
    echo "$f: RPATH names the build tree"; exit 1
  fi
done
ldd "$prefix/bin/srmesh" | grep -F "$prefix/" | grep -q libSRMeshFilters \
  || { echo "installed srmesh does not load the installed libSRMeshFilters"; ldd "$prefix/bin/srmesh"; exit 1; }

cd /
"$prefix/bin/srmesh" stats "$src/testing_data/kitten.ply" --json >/dev/null
PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import srmesh
from srmesh import vtkSRRemesher
assert srmesh.__file__.startswith('$prefix/'), srmesh.__file__
vtkSRRemesher()
print('python: srmesh imported from', srmesh.__file__)"
echo "install test: ok"
