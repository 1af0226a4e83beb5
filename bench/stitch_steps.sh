#!/usr/bin/env bash
# Measured effect of each stitching step (README, "Stitching"): the same segmentation, layout
# and fit, stitched with more and more of the steps. Prints a Markdown table.
# usage: bench/stitch_steps.sh [meshes dir] (default ../shared/meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-../shared/meshes}
bin=build/bin/srmesh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| mesh | stitching | vertices | Qavg | theta_min | % < 30 | regular % | Hausdorff % |"
echo "|---|---|---|---|---|---|---|---|"
for m in kitten.ply bunny_closed.ply rocker_arm.obj fandisk.obj camelhead.ply; do
  n=$($bin stats "$dir/$m" --json | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['vertices'])")
  t=$(( n * 3 / 10 ))
  while IFS='|' read -r label args; do
    # shellcheck disable=SC2086
    $bin remesh "$dir/$m" -o "$tmp/o.vtp" --target-vertices $t --stats "$tmp/s.json" --quiet $args 2>/dev/null || { echo "| $m | $label | failed | | | | | |"; continue; }
    /usr/bin/python3 - "$tmp/s.json" "$m" "$label" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("| %s | %s | %d | %.3f | %.1f | %.2f | %.1f | %.2f |" % (sys.argv[2], sys.argv[3], s["vertices"], s["Qavg"], s["theta_min"], s["pct_theta_lt_30"], s["regular_vertex_pct"], s["hausdorff_pct_diag"]))
PY
  done <<'CASES'
1. merged on the mid-curve, projected|--relax-iterations 0 --normal-fit 0 --snap-threshold 0 --no-repair --no-features --pin-threshold 0
2. + relaxation (10 sweeps)|--normal-fit 0 --snap-threshold 0 --no-repair --no-features --pin-threshold 0
2b. + fit along the normals|--snap-threshold 0 --no-repair --no-features --pin-threshold 0
3. + snapping|--no-repair --no-features --pin-threshold 0
4. + flips and local repairs|--no-features --pin-threshold 0 --bad-regions 0
4b. + remeshing around the bad triangles|--no-features --pin-threshold 0
5. + creases (segmentation density; crease-preserving finish where it scores better)|--pin-threshold 0
6. + pinned second pass at missed tips (default)|
paper strips (Q/R rule + corner faces), all steps|--stitch paper
CASES
done
