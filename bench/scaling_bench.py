#!/usr/bin/env python3
"""Scaling benchmark (issue 16): the closed bunny Loop-subdivided 0..4 times (35k to ~8.9M
vertices) remeshed to 10% of its vertices by srmesh, beside ACVD (Valette's CVT clustering, where
its binary is given) and QEM (a Python process: read, vtkQuadricDecimation, write), one process
after the other in the same run.

For every size: wall time and peak resident memory of each whole process (`/usr/bin/time -v`,
reading and writing included), srmesh's stage seconds and its peak memory after each stage (the
`remesh: seconds` and `remesh: peak MB after` lines), and the output's quality against the input
(`srmesh stats --ref`). At --threads-level srmesh also runs with one thread; both outputs must be
identical (cmp). Writes --out (generated; never edit by hand) and a PNG of time and memory
against size (--png).

Not part of the test suite. Needs /usr/bin/python3 (vtk, matplotlib) and /usr/bin/time.

usage: /usr/bin/python3 bench/scaling_bench.py [--srmesh build/bin/srmesh]
           [--acvd ../build-acvd/bin/ACVD] [--levels 0,1,2,3,4] [--dir /tmp/srmesh-scaling]
           [--threads 2] [--threads-level 2] [--timeout 1800] [--no-stats-above 3000000]
           [--out bench/results-scaling.md] [--png docs/images/scaling.png]
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from compare_bench import cpu_model, timed  # noqa: E402 (the bench folder's shared helpers)

QEM_SCRIPT = r"""
import sys, vtk
r = vtk.vtkPLYReader(); r.SetFileName(sys.argv[1]); r.Update()
q = vtk.vtkQuadricDecimation(); q.SetInputConnection(r.GetOutputPort())
q.SetTargetReduction(float(sys.argv[3])); q.Update()
w = vtk.vtkPLYWriter(); w.SetFileName(sys.argv[2]); w.SetInputData(q.GetOutput())
w.SetFileTypeToBinary(); w.Write()
print(q.GetOutput().GetNumberOfPoints())
"""

STAGES = ["clean", "curvature", "sampling", "segmentation", "patches", "fit", "stitch"]


def bunny(meshes, level, path):
    """The closed bunny, triangulated, cleaned and Loop-subdivided `level` times, as binary PLY
    (cached: an existing file is reused). Returns its vertex count."""
    import vtk
    if not os.path.exists(path):
        r = vtk.vtkPLYReader()
        r.SetFileName(os.path.join(meshes, "bunny_closed.ply"))
        t = vtk.vtkTriangleFilter()
        t.SetInputConnection(r.GetOutputPort())
        c = vtk.vtkCleanPolyData()
        c.SetInputConnection(t.GetOutputPort())
        last = c
        if level > 0:
            loop = vtk.vtkLoopSubdivisionFilter()
            loop.SetNumberOfSubdivisions(level)
            loop.SetInputConnection(c.GetOutputPort())
            last = loop
        w = vtk.vtkPLYWriter()
        w.SetFileName(path + ".part.ply")
        w.SetInputConnection(last.GetOutputPort())
        w.SetFileTypeToBinary()
        w.Write()
        os.replace(path + ".part.ply", path)
    r = vtk.vtkPLYReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput().GetNumberOfPoints()


def run_timed(cmd, timeout):
    """compare_bench.timed's run as (returncode, stdout, stderr, wall s, peak MB)."""
    proc, wall, mb = timed(cmd, timeout=timeout)
    if proc is None:
        return None, "", "timed out after %d s" % timeout, float("nan"), float("nan")
    return proc.returncode, proc.stdout, proc.stderr, wall, mb


def numbers_after(label, text):
    """{stage: value} from a line 'remesh: LABEL: clean 1.2, curvature 0.3 (...), ...'."""
    m = re.search(r"remesh: %s: (.*)" % re.escape(label), text)
    if not m:
        return {}
    return {k: float(v) for k, v in re.findall(r"([a-z]+) ([0-9.e+-]+)", m.group(1))}


def stats(srmesh, out, ref, timeout):
    try:
        p = subprocess.run([srmesh, "stats", out, "--ref", ref, "--json"], capture_output=True,
                           text=True, timeout=timeout)
        return json.loads(p.stdout) if p.returncode == 0 else None
    except (subprocess.TimeoutExpired, ValueError):
        return None


def fmt(x, spec):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_t, ax_m) = plt.subplots(1, 2, figsize=(11, 4.2))
    for method, style in [("srmesh", "o-"), ("ACVD", "s-"), ("QEM", "^-")]:
        pts = [(r["input"], r["wall"], r["mb"]) for r in rows
               if r["method"] == method and r["rc"] == 0]
        if not pts:
            continue
        n, t, m = zip(*pts)
        ax_t.loglog(n, t, style, label=method)
        ax_m.loglog(n, m, style, label=method)
    for ax, what in [(ax_t, "wall time (s)"), (ax_m, "peak resident memory (MB)")]:
        ax.set_xlabel("input vertices")
        ax.set_ylabel(what)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("Closed bunny Loop-subdivided 0-4 times, remeshed to 10% (one run, 2 cores)")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(png)), exist_ok=True)
    fig.savefig(png, dpi=90)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--srmesh", default=os.path.join(ROOT, "build", "bin", "srmesh"))
    ap.add_argument("--acvd", default=os.path.join(os.path.dirname(ROOT), "build-acvd", "bin",
                                                   "ACVD"))
    ap.add_argument("--meshes", default=os.path.join(os.path.dirname(ROOT), "shared", "meshes"))
    ap.add_argument("--levels", default="0,1,2,3,4")
    ap.add_argument("--dir", default="/tmp/srmesh-scaling")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--threads-level", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=1800)
    ap.add_argument("--no-stats-above", type=int, default=3000000,
                    help="skip the quality statistics of inputs with more vertices")
    ap.add_argument("--out", default=os.path.join(HERE, "results-scaling.md"))
    ap.add_argument("--png", default=os.path.join(ROOT, "docs", "images", "scaling.png"))
    args = ap.parse_args()
    os.makedirs(args.dir, exist_ok=True)
    levels = [int(x) for x in args.levels.split(",")]
    have_acvd = os.access(args.acvd, os.X_OK)
    qem_script = os.path.join(args.dir, "qem.py")
    with open(qem_script, "w") as f:
        f.write(QEM_SCRIPT)

    rows, stage_rows, thread_lines = [], [], []
    for level in levels:
        src = os.path.join(args.dir, "bunny_loop%d.ply" % level)
        nv = bunny(args.meshes, level, src)
        target = int(round(0.1 * nv))
        print("level %d: %d vertices, target %d" % (level, nv, target), flush=True)
        out = os.path.join(args.dir, "srmesh_%d.ply" % level)
        rc, _, err, wall, mb = run_timed([args.srmesh, "remesh", src, "-o", out,
                                          "--target-vertices", str(target), "--threads",
                                          str(args.threads)], args.timeout)
        made = re.search(r"remesh: (\d+) vertices", err)
        row = {"level": level, "input": nv, "method": "srmesh", "rc": rc, "wall": wall, "mb": mb,
               "vertices": int(made.group(1)) if made else None, "out": out}
        rows.append(row)
        stage_rows.append((level, nv, numbers_after("seconds", err),
                           numbers_after("peak MB after", err)))
        if rc != 0:
            row["error"] = err.strip().splitlines()[-1:] if err.strip() else ["exit %s" % rc]
        if level == args.threads_level and rc == 0:
            out1 = os.path.join(args.dir, "srmesh_%d_t1.ply" % level)
            rc1, _, _, wall1, mb1 = run_timed([args.srmesh, "remesh", src, "-o", out1,
                                           "--target-vertices", str(target), "--threads", "1"],
                                          args.timeout)
            same = rc1 == 0 and open(out, "rb").read() == open(out1, "rb").read()
            thread_lines.append(
                "At level %d (%d vertices): 1 thread %.1f s, %d threads %.1f s: **%.2fx**; "
                "outputs %s." % (level, nv, wall1, args.threads, wall, wall1 / wall,
                                 "identical (byte for byte)" if same else "**different**"))
        if have_acvd:
            adir = os.path.join(args.dir, "acvd_%d" % level) + os.sep
            os.makedirs(adir, exist_ok=True)
            rc, _, err, wall, mb = run_timed(
                [args.acvd, src, str(target), "0", "-d", "0", "-o", adir], args.timeout)
            rows.append({"level": level, "input": nv, "method": "ACVD", "rc": rc, "wall": wall,
                         "mb": mb, "vertices": None,
                         "out": os.path.join(adir, "simplification.ply")})
        qout = os.path.join(args.dir, "qem_%d.ply" % level)
        rc, so, err, wall, mb = run_timed(["/usr/bin/python3", qem_script, src, qout, "0.9"],
                                      args.timeout)
        rows.append({"level": level, "input": nv, "method": "QEM", "rc": rc, "wall": wall,
                     "mb": mb, "vertices": int(so.split()[0]) if rc == 0 and so.split() else None,
                     "out": qout})
        for r in rows:
            if r["level"] == level and r["rc"] == 0:
                r["stats"] = stats(args.srmesh, r["out"], src, args.timeout) \
                    if nv <= args.no_stats_above else None
                if r["stats"]:
                    r["vertices"] = r["stats"]["vertices"]
            if r["level"] == level:
                print("  %-6s rc %s  %.1f s  %.0f MB" % (r["method"], r["rc"], r["wall"],
                                                          r["mb"]), flush=True)

    cpu = cpu_model()
    try:
        commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True).stdout.strip() or "?"
    except OSError:
        commit = "?"
    lines = ["# Scaling: the bunny at 0-4 Loop levels to 10% (issue 16)", "",
             "Generated by `bench/scaling_bench.py` at srmesh %s on %s UTC; %d cores (%s), %s, "
             "shared with "
             "other jobs. Each method runs as its own process under `/usr/bin/time -v` (wall "
             "time and peak resident memory of the whole process, reading and writing "
             "included), one after the other. srmesh runs with `--threads %d`; ACVD (%s) with "
             "gradation 0 (`ACVD IN N 0 -d 0`, one thread); QEM is a Python process: read, "
             "vtkQuadricDecimation (reduction 0.9), write." % (
                 commit, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), os.cpu_count(), cpu,
                 platform.platform(), args.threads,
                 "present" if have_acvd else "absent: no binary at %s" % args.acvd), "",
             "| level | input vertices | method | exit | wall s | peak MB | output vertices | "
             "Qavg | min angle | % < 30 deg | regular % | Hausdorff % |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        s = r.get("stats") or {}
        lines.append("| %d | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["level"], r["input"], r["method"], r["rc"], fmt(r["wall"], ".1f"),
            fmt(r["mb"], ".0f"), r["vertices"] if r["vertices"] is not None else "-",
            fmt(s.get("Qavg"), ".3f"), fmt(s.get("theta_min"), ".1f"),
            fmt(s.get("pct_theta_lt_30"), ".2f"), fmt(s.get("regular_vertex_pct"), ".1f"),
            fmt(s.get("hausdorff_pct_diag"), ".2f")))
    for r in rows:
        if r.get("error"):
            lines.append("")
            lines.append("%s at level %d: `%s`" % (r["method"], r["level"], r["error"][0]))
    lines += ["", "srmesh's stage seconds, and its peak resident memory (MB) when each stage "
              "ended (`remesh: seconds` and `remesh: peak MB after`):", "",
              "| level | input vertices | " + " | ".join(STAGES) + " |",
              "|---|---|" + "---|" * len(STAGES)]
    for level, nv, sec, peak in stage_rows:
        lines.append("| %d | %d | " % (level, nv) + " | ".join(
            "%s / %s" % (fmt(sec.get(st), ".2f"), fmt(peak.get(st), ".0f")) for st in STAGES)
            + " |")
    lines += [""] + thread_lines
    sr = {r["input"]: r["wall"] for r in rows if r["method"] == "srmesh" and r["rc"] == 0}
    ac = {r["input"]: r["wall"] for r in rows if r["method"] == "ACVD" and r["rc"] == 0}
    ratios = ["%d: %.2f" % (n, sr[n] / ac[n]) for n in sorted(sr) if n in ac]
    if ratios:
        lines += ["", "srmesh / ACVD wall time by input size: " + ", ".join(ratios) + "."]
    sizes = sorted(sr)
    if len(sizes) >= 2:
        a, b = sizes[-2], sizes[-1]
        lines += ["", "Time growth from %d to %d vertices: time x%.2f for size x%.2f "
                  "(exponent %.2f; 1 is linear)." % (a, b, sr[b] / sr[a], b / a,
                                                     math.log(sr[b] / sr[a]) / math.log(b / a))]
    lines += ["", "Plot: `docs/images/%s`." % os.path.basename(args.png)]
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    plot(rows, args.png)
    print("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
