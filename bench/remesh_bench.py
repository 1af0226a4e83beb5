#!/usr/bin/env python3
"""Benchmark of `srmesh remesh` on the shared meshes (issue 5's acceptance set).

Runs the remesher at the given targets, reads the statistics it writes (`--stats`, the same code
as `srmesh stats --ref IN`), checks them against the acceptance thresholds and prints a Markdown
table (also written to bench/results-remesh.md). Not part of the test suite.

usage: /usr/bin/python3 bench/remesh_bench.py [--srmesh build/bin/srmesh] [--meshes DIR] [--quick | --all]

--all runs every mesh of the shared directory (ply, obj, stl, vtp) at 30% instead, acceptance set or
not, and writes bench/results-remesh-all.md: the same thresholds, as a view of how the remesher
does on meshes it was not tuned on (CAD parts, NASTY inputs; a clean refusal is reported as such).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# (file, fraction of input vertices, levels)
CASES = [
    ("bunny_closed.ply", 0.30, 1), ("fandisk.obj", 0.30, 1), ("rocker_arm.obj", 0.30, 1),
    ("horse.ply", 0.30, 1), ("kitten.ply", 0.30, 1), ("armadillo.ply", 0.30, 1),
    ("face.obj", 0.30, 1), ("camelhead.ply", 0.30, 1),
    ("fandisk.obj", 0.10, 1), ("bunny_closed.ply", 0.10, 1), ("kitten.ply", 0.30, 2),
]

LIMITS = {  # key: (comparison, bound)
    "Qavg": (">=", 0.85), "theta_min": (">=", 10.0), "pct_theta_lt_30": ("<=", 2.0),
    "regular_vertex_pct": (">=", 70.0), "hausdorff_pct_diag": ("<=", 1.5),
}


def input_vertices(srmesh, path):
    out = subprocess.run([srmesh, "stats", path, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--srmesh", default=os.path.join(ROOT, "build", "bin", "srmesh"))
    ap.add_argument("--meshes", default=os.path.join(ROOT, "..", "shared", "meshes"))
    ap.add_argument("--out", default=os.path.join(HERE, "results-remesh.md"))
    ap.add_argument("--quick", action="store_true", help="only the first three cases")
    ap.add_argument("--all", action="store_true", help="every shared mesh at 30%%")
    args = ap.parse_args()
    cases = CASES[:3] if args.quick else CASES
    if args.all:
        names = sorted(n for n in os.listdir(args.meshes) if n.rsplit(".", 1)[-1] in ("ply", "obj", "stl", "vtp"))
        cases = [(n, 0.30, 1) for n in names]
        if args.out == os.path.join(HERE, "results-remesh.md"):
            args.out = os.path.join(HERE, "results-remesh-all.md")
    rows = []
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, frac, levels in cases:
            path = os.path.join(args.meshes, name)
            try:
                ref = input_vertices(args.srmesh, path)
            except subprocess.CalledProcessError as e:
                rows.append((name, frac, levels, 0, None, 0.0, "stats: " + " ".join(e.stderr.split())[:240]))
                failures += 1
                continue
            target = int(round(frac * ref["vertices"]))
            out = os.path.join(tmp, "out.vtp")
            stats = os.path.join(tmp, "stats.json")
            t0 = time.time()
            proc = subprocess.run([args.srmesh, "remesh", path, "-o", out, "--target-vertices",
                                   str(target), "--levels", str(levels), "--stats", stats, "--quiet"],
                                  capture_output=True, text=True)
            seconds = time.time() - t0
            if proc.returncode != 0:
                rows.append((name, frac, levels, target, None, seconds, " ".join(([l for l in proc.stderr.splitlines() if "error" in l] or proc.stderr.splitlines() or [""])[-1].split())[:240]))
                failures += 1
                continue
            with open(stats) as f:
                s = json.load(f)
            problems = []
            for key, (op, bound) in LIMITS.items():
                ok = s[key] >= bound if op == ">=" else s[key] <= bound
                if not ok:
                    problems.append(f"{key} {s[key]:.3g}")
            if abs(s["vertices"] - target) > 0.15 * target:
                problems.append(f"vertices {s['vertices']} vs {target}")
            if s["nonmanifold_edges"] or s["degenerate_triangles"]:
                problems.append("invalid")
            if s["euler"] != ref["euler"] or s["boundary_loops"] != ref["boundary_loops"]:
                problems.append(f"topology chi {s['euler']}/{ref['euler']}")
            if seconds > 10 and ref["vertices"] < 60000:
                problems.append(f"time {seconds:.1f}s")
            failures += bool(problems)
            rows.append((name, frac, levels, target, s, seconds, ", ".join(problems) or "ok"))
    lines = ["| mesh | target | L | vertices | Qmin | Qavg | theta_min | theta_avg | % < 30 | regular % | Hausdorff % | RMS % | s | verdict |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, frac, levels, target, s, seconds, verdict in rows:
        if s is None:
            lines.append(f"| {name} | {int(frac*100)}% ({target}) | {levels} | - | - | - | - | - | - | - | - | - | {seconds:.1f} | FAILED: {verdict} |")
            continue
        lines.append(f"| {name} | {int(frac*100)}% ({target}) | {levels} | {s['vertices']} | {s['Qmin']:.3f} | {s['Qavg']:.3f} | "
                     f"{s['theta_min']:.1f} | {s['theta_min_avg']:.1f} | {s['pct_theta_lt_30']:.2f} | {s['regular_vertex_pct']:.1f} | "
                     f"{s['hausdorff_pct_diag']:.2f} | {s['rms_pct_diag']:.3f} | {seconds:.1f} | {verdict} |")
    text = "\n".join(lines)
    print(text)
    with open(args.out, "w") as f:
        note = ""
        if args.all:
            note = ("Every shared mesh at 30% of its vertices, 1 level, default settings; the acceptance "
                    "thresholds of issue 5 are applied to all. Topology is compared with the file as read: "
                    "NASTY inputs are cleaned first (non-manifold vertices split, tiny components dropped), "
                    "so their Euler characteristic changes by design. A vertex count far above the target "
                    "means the disk-segment rule needed more segments (components, handles, holes, thin parts; "
                    "`srmesh remesh` warns).\n\n")
        f.write("<!-- generated by bench/remesh_bench.py; do not edit -->\n" + note + text + "\n")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
