#!/usr/bin/env bash
# Coverage-guided fuzzing of srmesh's mesh readers: one libFuzzer harness per input format
# (bench/fuzz/fuzz_reader.cxx, built once per extension; ply, obj, stl and vtk parse the bytes
# in memory with srmesh's own parsers, off and vtp read them from a file) plus one that also
# remeshes what it read. Usage: bench/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]   (default 600 s; targets ply obj
# stl off vtk vtp remesh). Not part of the test suite.
#
# The harnesses are built with clang (-fsanitize=fuzzer,address,undefined) in build-fuzz/, the
# reading code (apps/cli.cxx, src/io/) compiled into them with instrumentation; the rest of
# srmesh comes from the Release build's libraries (SRMESH_BUILD, default build/, which must be
# built first) and VTK from Debian, both uninstrumented (libFuzzer still catches their crashes,
# it just does not steer by their coverage). Seeds: the meshes of testing_data/ of that format,
# small meshes written in every format (ASCII and binary) by VTK's writers, and the regression
# inputs of tests/fuzz_regressions/<format>/. Crashers go to build-fuzz/artifacts/<target>/;
# keep each as tests/fuzz_regressions/<format>/ after fixing it (the ctest
# fuzz_regressions replays them all through `srmesh stats`, expecting exit 3).
# Two targets run at a time (the machine has 2 cores).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(ply obj stl off vtk vtp remesh)
release=${SRMESH_BUILD:-$root/build}
out=${SRMESH_FUZZ_BUILD:-$root/build-fuzz}
cxx=${CXX_FUZZ:-clang++-14}
[ -f "$release/lib/libsrmesh_core.so" ] || { echo "fuzz.sh: build $release first" >&2; exit 2; }
mkdir -p "$out"

flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -I"$root/apps" -I"$root/src" -I"$root/filters"
  -I"$release/filters" -I/usr/include/vtk-9.1 -I/usr/include/eigen3)
vtk_libs=()
for l in IOPLY IOGeometry IOXML IOXMLParser IOLegacy IOCore FiltersCore FiltersGeneral \
  CommonExecutionModel CommonDataModel CommonCore CommonMisc CommonTransforms CommonMath \
  CommonSystem sys; do
  vtk_libs+=(-lvtk$l-9.1)
done
libs=(-L"$release/lib" -Wl,-rpath,"$release/lib" -lSRMeshFilters -lsrmesh_core "${vtk_libs[@]}"
  -lpthread)
sources=("$root/apps/cli.cxx" "$root/apps/output_files.cxx" "$root"/src/io/*.cpp "$root/src/mesh/tri_mesh.cpp")

echo "fuzz.sh: compiling the instrumented reading code"
objects=()
for s in "${sources[@]}"; do
  o="$out/$(basename "$s").o"
  if [ ! -f "$o" ] || [ "$s" -nt "$o" ]; then
    "$cxx" "${flags[@]}" -fsanitize=fuzzer-no-link -c "$s" -o "$o"
  fi
  objects+=("$o")
done
for t in "${targets[@]}"; do
  ext=$t; extra=()
  [ "$t" = remesh ] && { ext=off; extra=(-DSRMESH_FUZZ_REMESH); }
  relink=0
  for o in "$root/bench/fuzz/fuzz_reader.cxx" "${objects[@]}"; do
    [ "$o" -nt "$out/fuzz_$t" ] && relink=1
  done
  if [ ! -x "$out/fuzz_$t" ] || [ $relink = 1 ]; then
    echo "fuzz.sh: linking fuzz_$t"
    "$cxx" "${flags[@]}" -DSRMESH_FUZZ_EXT="\"$ext\"" "${extra[@]}" \
      "$root/bench/fuzz/fuzz_reader.cxx" "${objects[@]}" "${libs[@]}" -o "$out/fuzz_$t"
  fi
done

# Seeds: small meshes in every format (once).
seeds=$out/seeds
if [ ! -d "$seeds" ]; then
  mkdir -p "$seeds"/{ply,obj,stl,off,vtk,vtp}
  for f in "$root"/testing_data/*.ply "$root"/testing_data/*.obj; do
    [ "$(stat -c %s "$f")" -le 200000 ] && cp "$f" "$seeds/${f##*.}/"
  done
  /usr/bin/python3 - "$root" "$seeds" <<'PY'
import sys, vtk
root, seeds = sys.argv[1], sys.argv[2]
meshes = {}
r = vtk.vtkOBJReader(); r.SetFileName(root + "/testing_data/cubes_complex_edge.obj"); r.Update()
meshes["cubes"] = r.GetOutput()
s = vtk.vtkSphereSource(); s.SetThetaResolution(6); s.SetPhiResolution(4); s.Update()
meshes["sphere"] = s.GetOutput()
strip = vtk.vtkStripper(); strip.SetInputData(s.GetOutput()); strip.Update()
meshes["strips"] = strip.GetOutput()
for name, pd in meshes.items():
    for binary in (0, 1):
        kind = "bin" if binary else "ascii"
        w = vtk.vtkPolyDataWriter(); w.SetInputData(pd); w.SetFileName(f"{seeds}/vtk/{name}_{kind}.vtk")
        w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII(); w.Write()
        if name != "strips":
            w = vtk.vtkSTLWriter(); w.SetInputData(pd); w.SetFileName(f"{seeds}/stl/{name}_{kind}.stl")
            w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII(); w.Write()
            w = vtk.vtkPLYWriter(); w.SetInputData(pd); w.SetFileName(f"{seeds}/ply/{name}_{kind}.ply")
            w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII(); w.Write()
        w = vtk.vtkXMLPolyDataWriter(); w.SetInputData(pd); w.SetFileName(f"{seeds}/vtp/{name}_{kind}.vtp")
        w.SetDataModeToBinary() if binary else w.SetDataModeToAscii(); w.Write()
    if name != "strips":
        with open(f"{seeds}/off/{name}.off", "w") as f:
            f.write("OFF\n%d %d 0\n" % (pd.GetNumberOfPoints(), pd.GetNumberOfPolys()))
            for i in range(pd.GetNumberOfPoints()):
                f.write("%g %g %g\n" % pd.GetPoint(i))
            ids = vtk.vtkIdList(); polys = pd.GetPolys(); polys.InitTraversal()
            while polys.GetNextCell(ids):
                f.write(" ".join([str(ids.GetNumberOfIds())] + [str(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]) + "\n")
PY
fi

run_one() {
  local t=$1 ext=$1
  [ "$t" = remesh ] && ext=off
  local corpus=$out/corpus/$t artifacts=$out/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  local dirs=("$corpus" "$seeds/$ext")
  [ -d "$root/tests/fuzz_regressions/$ext" ] && dirs+=("$root/tests/fuzz_regressions/$ext")
  local start=$SECONDS
  TMPDIR=$out "$out/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=20 \
    -rss_limit_mb=3000 -print_final_stats=1 -artifact_prefix="$artifacts/" "${dirs[@]}" \
    > "$out/fuzz_$t.log" 2>&1 || true
  local found
  found=$(find "$artifacts" -type f | wc -l)
  echo "fuzz.sh: $t: $((SECONDS - start)) s, $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/fuzz_$t.log" | grep -o '[0-9]*$' || echo ?) runs, corpus $(ls "$corpus" | wc -l), $found artifact(s) in $artifacts (log $out/fuzz_$t.log)"
}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
i=0
for t in "${targets[@]}"; do
  run_one "$t" &
  i=$((i + 1))
  if [ $((i % 2)) -eq 0 ]; then wait; fi
done
wait
