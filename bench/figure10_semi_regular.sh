#!/usr/bin/env bash
# The paper's Figure 10 claim (issue 15) for the semi-regular output: on its Figure 10 models
# (turbine, rocker arm, dino, igea) at 10%, 30% and 50% of their vertices, srmesh with
# --connectivity semi-regular against CVT clustering and QEM in `srmesh compare` (same cleaned
# input, same vertex count). Prints a Markdown table (bench/results-figure10-semi-regular.md).
# usage: bench/figure10_semi_regular.sh [meshes dir] (default ../shared/meshes)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-../shared/meshes}
bin=build/bin/srmesh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| mesh | target | method | vertices | Qmin | Qavg | % < 30 | regular % | Hausdorff % | srmesh better in Qmin, Qavg, % < 30 |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for m in turbine.ply rocker_arm.obj dino.ply igea.vtp; do
  n=$($bin stats "$dir/$m" --json | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['vertices'])")
  for pct in 10 30 50; do
    t=$(( n * pct / 100 ))
    if ! $bin compare "$dir/$m" --target-vertices "$t" --connectivity semi-regular \
      --methods srmesh,qem,cvt_clustering --json >"$tmp/c.json" 2>"$tmp/err"; then
      echo "| $m | $pct% | failed: $(tail -1 "$tmp/err") | | | | | | | |"
      continue
    fi
    /usr/bin/python3 - "$tmp/c.json" "$m" "$pct" <<'PY'
import json, sys
rows = {r["method"]: r for r in json.load(open(sys.argv[1]))}
s = rows.get("srmesh")
for name in ("srmesh", "qem", "cvt_clustering"):
    r = rows.get(name)
    if r is None:
        print("| %s | %s%% | %s | absent | | | | | | |" % (sys.argv[2], sys.argv[3], name))
        continue
    better = ""
    if name != "srmesh" and s is not None:
        better = ", ".join("yes" if ok else "no" for ok in (
            s["Qmin"] > r["Qmin"], s["Qavg"] > r["Qavg"], s["pct_theta_lt_30"] < r["pct_theta_lt_30"]))
    print("| %s | %s%% | %s | %d | %.3f | %.3f | %.2f | %.1f | %.2f | %s |" % (
        sys.argv[2], sys.argv[3], name, r["vertices"], r["Qmin"], r["Qavg"],
        r["pct_theta_lt_30"], r["regular_vertex_pct"], r["hausdorff_pct_diag"], better))
PY
  done
done
