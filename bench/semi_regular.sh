#!/usr/bin/env bash
# Free against semi-regular connectivity (issue 15) on the acceptance meshes at 30% of their
# vertices: the default finish (which edits connectivity), and the semi-regular output at 1 and
# 2 Loop levels, with the hierarchy checked by `srmesh stats --hierarchy`. Prints a Markdown
# table (bench/results-semi-regular.md).
# usage: bench/semi_regular.sh [meshes dir] (default ../shared/meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-../shared/meshes}
bin=build/bin/srmesh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| mesh | connectivity | levels | vertices | Qavg | theta_min | % < 30 | regular % | Hausdorff % | folded % | hierarchy | s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for m in bunny_closed.ply horse.ply kitten.ply armadillo.ply face.obj camelhead.ply igea.vtp \
  fandisk.obj rocker_arm.obj turbine.ply blade.ply; do
  n=$($bin stats "$dir/$m" --json | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['vertices'])")
  t=$(( n * 3 / 10 ))
  for run in "free 1" "semi-regular 1" "semi-regular 2"; do
    read -r mode levels <<<"$run"
    rm -rf "$tmp/h" "$tmp/o.vtp"
    extra=""
    if [[ $mode == semi-regular ]]; then extra="--hierarchy $tmp/h"; fi
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    if ! $bin remesh "$dir/$m" -o "$tmp/o.vtp" --target-vertices $t --levels "$levels" \
      --connectivity "$mode" $extra --quiet 2>"$tmp/err"; then
      echo "| $m | $mode | $levels | failed: $(tail -1 "$tmp/err") | | | | | | | | |"
      continue
    fi
    end=$(date +%s.%N)
    hier=""
    if [[ $mode == semi-regular ]]; then hier="--hierarchy $tmp/h"; fi
    # shellcheck disable=SC2086
    $bin stats "$tmp/o.vtp" --ref "$dir/$m" --json $hier >"$tmp/s.json" 2>/dev/null
    /usr/bin/python3 - "$tmp/s.json" "$m" "$mode" "$levels" "$start" "$end" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
h = {True: "intact", False: "BROKEN"}.get(s.get("subdivision_connectivity"), "-")
print("| %s | %s | %s | %d | %.3f | %.1f | %.2f | %.1f | %.2f | %.2f | %s | %.0f |" % (
    sys.argv[2], sys.argv[3], sys.argv[4], s["vertices"], s["Qavg"], s["theta_min"],
    s["pct_theta_lt_30"], s["regular_vertex_pct"], s["hausdorff_pct_diag"],
    s["folded_triangles_pct"], h, float(sys.argv[6]) - float(sys.argv[5])))
PY
  done
done
