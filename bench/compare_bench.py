#!/usr/bin/env python3
"""Benchmark of `srmesh compare` (issue 6): the paper's Table 2 / Figure 10 on the shared meshes,
and the scale run (closed bunny Loop-subdivided twice, ~557k vertices, 10% target).

Writes bench/results.md (generated; never edit by hand) and bench/histograms/<mesh>_<pct>.png.
Not part of the test suite. Needs /usr/bin/python3 (vtk), /usr/bin/time and xvfb-run.

usage: /usr/bin/python3 bench/compare_bench.py [--srmesh build/bin/srmesh] [--meshes DIR]
                                               [--quick] [--no-table] [--no-scale]
"""
import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MESHES = ["bunny_closed.ply", "fandisk.obj", "rocker_arm.obj", "horse.ply", "kitten.ply",
          "armadillo.ply", "face.obj", "camelhead.ply", "dino.ply", "turbine.ply"]
FRACTIONS = [0.10, 0.30]
KEYS = ["vertices", "Qmin", "Qavg", "theta_min", "theta_min_avg", "pct_theta_lt_30",
        "regular_vertex_pct", "hausdorff_pct_diag", "rms_pct_diag", "seconds"]
HEAD = ["method", "V", "Qmin", "Qavg", "θmin", "θmin avg", "% <30°", "regular %",
        "Hausdorff %", "RMS %", "s"]


def cleaned_vertices(srmesh, path):
    out = subprocess.run([srmesh, "stats", path, "--json"], capture_output=True, text=True,
                         check=True)
    return json.loads(out.stdout)["vertices"]


def fmt_row(r):
    return "| " + " | ".join([r["method"], str(r["vertices"]), "%.3f" % r["Qmin"],
                              "%.3f" % r["Qavg"], "%.2f" % r["theta_min"],
                              "%.2f" % r["theta_min_avg"], "%.2f" % r["pct_theta_lt_30"],
                              "%.1f" % r["regular_vertex_pct"], "%.3f" % r["hausdorff_pct_diag"],
                              "%.3f" % r["rms_pct_diag"], "%.2f" % r["seconds"]]) + " |"


def cpu_model():
    """The CPU's model name from /proc/cpuinfo ("?" when it does not say)."""
    try:
        with open("/proc/cpuinfo") as f:
            return re.search(r"model name\s*: (.*)", f.read()).group(1)
    except (OSError, AttributeError):
        return "?"


def timed(cmd, env=None, timeout=None):
    """Runs cmd under /usr/bin/time -v; returns (proc, wall seconds, peak RSS MB), or
    (None, None, None) when it ran past `timeout` seconds."""
    try:
        proc = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True,
                              env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, None, None
    wall = rss = None
    for line in proc.stderr.splitlines():
        m = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", line)
        if m:
            wall = int(m.group(1) or 0) * 3600 + int(m.group(2)) * 60 + float(m.group(3))
        m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", line)
        if m:
            rss = int(m.group(1)) / 1024.0
    return proc, wall, rss


QEM_SCRIPT = r"""
import sys, time, vtk
t0 = time.time()
r = vtk.vtkPLYReader(); r.SetFileName(sys.argv[1]); r.Update()
q = vtk.vtkQuadricDecimation(); q.SetInputConnection(r.GetOutputPort())
q.SetTargetReduction(float(sys.argv[3])); q.Update()
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName(sys.argv[2]); w.SetInputData(q.GetOutput()); w.Write()
print(q.GetOutput().GetNumberOfPoints(), time.time() - t0)
"""


def scale_run(srmesh, meshes, tmp, lines):
    import vtk  # noqa: only the scale run needs it
    src = os.path.join(meshes, "bunny_closed.ply")
    big = os.path.join(tmp, "bunny_loop2.ply")
    r = vtk.vtkPLYReader()
    r.SetFileName(src)
    t = vtk.vtkTriangleFilter()
    t.SetInputConnection(r.GetOutputPort())
    c = vtk.vtkCleanPolyData()
    c.SetInputConnection(t.GetOutputPort())
    loop = vtk.vtkLoopSubdivisionFilter()
    loop.SetNumberOfSubdivisions(2)
    loop.SetInputConnection(c.GetOutputPort())
    w = vtk.vtkPLYWriter()
    w.SetFileName(big)
    w.SetInputConnection(loop.GetOutputPort())
    w.SetFileTypeToBinary()
    w.Write()
    nv = loop.GetOutput().GetNumberOfPoints()
    target = int(round(0.1 * nv))
    lines += ["", "## Scale run", "",
              "Closed bunny (%s) Loop-subdivided twice with vtkLoopSubdivisionFilter: %d vertices, "
              "%d triangles; target %d vertices (10%%). Each method runs as its own process under "
              "`/usr/bin/time -v` (wall time and peak resident memory of the whole process, "
              "reading and writing included), one after the other in this run." %
              (os.path.basename(src), nv, loop.GetOutput().GetNumberOfPolys(), target), ""]
    # srmesh: the whole pipeline as users run it.
    proc, sr_wall, sr_rss = timed([srmesh, "remesh", big, "-o", os.path.join(tmp, "sr.vtp"),
                                   "--target-vertices", str(target), "--quiet"])
    if proc.returncode != 0:
        lines.append("srmesh remesh failed: `%s`" % proc.stderr.strip()[-300:])
        return
    m = re.search(r"remesh: (\d+) vertices", proc.stderr)
    sr_v = int(m.group(1)) if m else -1
    # Stage times: srmesh compare --methods srmesh --no-stats prints them.
    pst = subprocess.run([srmesh, "compare", big, "--target-vertices", str(target), "--methods",
                          "srmesh", "--no-stats"], capture_output=True, text=True)
    stages = re.search(r"srmesh stages \(s\): (.*)", pst.stderr)
    # QEM: calibrate the reduction once inside srmesh compare (to srmesh's vertex count), then
    # time one plain vtkQuadricDecimation run in a Python process (read, decimate, write), as
    # the issue measured it, and the same inside srmesh's process (compare --methods qem).
    pq = subprocess.run([srmesh, "compare", big, "--target-vertices", str(sr_v), "--methods",
                         "qem", "--no-stats"], capture_output=True, text=True)
    red = re.search(r"target reduction ([\d.]+)", pq.stdout)
    reduction = red.group(1) if red else str(1.0 - sr_v / nv)
    qem_row = re.search(r"^qem\s+(\d+).*?([\d.]+)\s*$", pq.stdout, re.M)
    qscript = os.path.join(tmp, "qem.py")
    with open(qscript, "w") as f:
        f.write(QEM_SCRIPT)
    proc, q_wall, q_rss = timed(["/usr/bin/python3", qscript, big, os.path.join(tmp, "q.vtp"),
                                 reduction])
    q_v = proc.stdout.split()[0] if proc.returncode == 0 else "failed"
    proc2, qc_wall, qc_rss = timed([srmesh, "compare", big, "--target-vertices", str(sr_v),
                                    "--methods", "qem", "--no-stats"])
    lines += ["| process | vertices | wall s | peak MB |", "|---|---|---|---|",
              "| `srmesh remesh` (whole pipeline, I/O included) | %d | %.1f | %.0f |" %
              (sr_v, sr_wall, sr_rss),
              "| Python: read + vtkQuadricDecimation (reduction %s) + write | %s | %.1f | %.0f |" %
              (reduction, q_v, q_wall, q_rss),
              "| `srmesh compare --methods qem --no-stats` (read, clean, calibrated QEM, no write) "
              "| %s | %.1f | %.0f |" % (qem_row.group(1) if qem_row else "?", qc_wall, qc_rss), "",
              "QEM's own run inside compare (PeerInfo::last_run_seconds): %s s." %
              (qem_row.group(2) if qem_row else "?"),
              "",
              "Ratio srmesh / QEM (Python process wall): **%.2f** (target <= 1.5); srmesh peak "
              "memory **%.0f MB** (bound 2048 MB)." % (sr_wall / q_wall, sr_rss), "",
              "srmesh stage times (RemeshPipeline::stage_seconds, from `compare --methods srmesh`): "
              + (stages.group(1) if stages else "not available"), ""]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--srmesh", default=os.path.join(ROOT, "build", "bin", "srmesh"))
    ap.add_argument("--meshes", default="/work/shared/meshes")
    ap.add_argument("--out", default=os.path.join(HERE, "results.md"))
    ap.add_argument("--histograms", default=os.path.join(HERE, "histograms"))
    ap.add_argument("--quick", action="store_true", help="fandisk and kitten only")
    ap.add_argument("--no-table", action="store_true")
    ap.add_argument("--no-scale", action="store_true")
    ap.add_argument("--append", action="store_true", help="append to --out (no header)")
    args = ap.parse_args()
    os.makedirs(args.histograms, exist_ok=True)
    cpu = cpu_model()
    head = ["# srmesh compare: benchmark results", "",
             "Generated by `bench/compare_bench.py` on %s UTC; machine: %s, %d cores (%s, "
             "shared with other jobs), %s." % (
                 datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), platform.node(),
                 os.cpu_count(), cpu, platform.platform()), "",
             "Every table is `srmesh compare MESH --target-vertices N --json` (statistics by the "
             "code of `srmesh stats OUT --ref MESH`); N is the fraction of the cleaned input's "
             "vertices; the peers get srmesh's actual vertex count. Seconds: each method's own run "
             "(QEM and CGAL: the run that produced the mesh, calibration runs excluded)."]
    lines = [] if args.append else head
    meshes = ["fandisk.obj", "kitten.ply"] if args.quick else MESHES
    with tempfile.TemporaryDirectory() as tmp:
        if not args.no_table:
            for name in meshes:
                path = os.path.join(args.meshes, name)
                nv = cleaned_vertices(args.srmesh, path)
                for frac in FRACTIONS:
                    target = max(4, int(round(frac * nv)))
                    png = os.path.join(args.histograms, "%s_%d.png" % (
                        os.path.splitext(name)[0], int(frac * 100)))
                    cmd = ["xvfb-run", "-a", args.srmesh, "compare", path, "--target-vertices",
                           str(target), "--json", "--histogram", png]
                    proc = subprocess.run(cmd, capture_output=True, text=True)
                    lines += ["", "## %s, %d%% (%d of %d vertices)" % (name, int(frac * 100),
                                                                        target, nv), ""]
                    try:
                        rows = json.loads(proc.stdout)
                    except ValueError:
                        lines.append("compare failed (exit %d): `%s`" % (
                            proc.returncode, proc.stderr.strip().splitlines()[-1:]))
                        print("\n".join(lines[-3:]), flush=True)
                        continue
                    lines += ["| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
                    lines += [fmt_row(r) for r in rows]
                    ran = {r["method"] for r in rows}
                    for m in ["srmesh", "qem", "cgal_isotropic", "cvt_clustering"]:
                        if m not in ran:
                            lines.append("| %s | absent |" % m)
                    notes = [l for l in proc.stderr.splitlines() if "absent" in l or "note:" in l or "failed" in l]
                    lines += [""] + ["`%s`" % n for n in notes] if notes else []
                    lines.append("")
                    lines.append("Histogram: `histograms/%s`" % os.path.basename(png))
                    print("\n".join(lines[-12:]), flush=True)
        if not args.no_scale:
            scale_run(args.srmesh, args.meshes, tmp, lines)
            print("\n".join(lines[-14:]), flush=True)
    with open(args.out, "a" if args.append else "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", args.out)


if __name__ == "__main__":
    sys.exit(main())
