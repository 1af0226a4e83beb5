#!/usr/bin/env python3
"""Hard-corpus benchmark (issue 13): srmesh and CGAL isotropic remeshing on inputs whose
triangulation is bad (QEM-decimated, CAD slivers and fans, strongly graded density, holes) and on
the NASTY shared meshes, measured by `srmesh compare --json` (the code of `srmesh stats --ref`).

(a) generates the degraded copies deterministically into a cache directory (the recipes are the
    GENERATED list below; a file already there is reused unless --regenerate);
(b) runs `srmesh compare IN --target-vertices N --methods srmesh,cgal_isotropic --json` at 30%
    and 10% of the input's vertices (50% and 30% under 3000 vertices), each run under a timeout;
(c) writes bench/results-hard-corpus.md (generated; never edit by hand): every run's rows, the
    medians per method and the runs passing the thresholds of THRESHOLDS.

Not part of the test suite. Needs /usr/bin/python3 (vtk).

usage: /usr/bin/python3 bench/hard_corpus.py [--srmesh build/bin/srmesh] [--dir /tmp/srmesh-hard]
           [--meshes ../shared/meshes] [--timeout 300] [--only NAME,...] [--regenerate]
           [--generate-only] [--connectivity free|semi-regular]
           [--out bench/results-hard-corpus.md (semi-regular: results-hard-corpus-semi-regular.md)]
"""
import argparse
import collections
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import time

import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# name, source mesh, recipe, recipe parameter, class (organic or CAD).
Generated = collections.namedtuple("Generated", "name source recipe parameter kind")
GENERATED = [
    Generated("bunny_closed_qem5", "bunny_closed.ply", "qem", 0.05, "organic"),
    Generated("horse_qem10", "horse.ply", "qem", 0.10, "organic"),
    Generated("rocker_arm_qem10", "rocker_arm.obj", "qem", 0.10, "CAD"),
    Generated("fandisk_slivers", "fandisk.obj", "slivers", 1e-6, "CAD"),
    Generated("turbine_slivers", "turbine.ply", "slivers", 1e-6, "CAD"),
    Generated("bunny_lowres_graded", "bunny_lowres.ply", "graded", 2, "organic"),
    Generated("pinion_graded", "pinion.ply", "graded", 2, "CAD"),
    Generated("kitten_holes", "kitten.ply", "holes", 5, "organic"),
    Generated("rocker_arm_holes", "rocker_arm.obj", "holes", 5, "CAD"),
]
# The NASTY shared meshes, as they are.
SHARED = [
    ("dragon_vrip_res3.ply", "organic"),
    ("elephant_with_holes.ply", "organic"),
    ("max_planck_decimated.obj", "organic"),
    ("eight.ply", "organic"),
    ("mech_holes_shark.ply", "CAD"),
    ("boeing.ply", "CAD"),
    ("truck.obj", "CAD"),
]

# Pass thresholds per class. hausdorff_coarse applies to the coarse target of an input (10%, or
# 30% under 3000 vertices). Both classes: vertex count within 15% of the target, <= 20 s.
THRESHOLDS = {
    "organic": dict(Qavg=0.88, theta_min=15, pct_theta_lt_30=1.0, regular=85.0,
                    hausdorff=1.5, hausdorff_coarse=2.5, folded=0.0),
    "CAD": dict(Qavg=0.85, theta_min=10, pct_theta_lt_30=3.0, regular=None,
                hausdorff=2.5, hausdorff_coarse=2.5, folded=0.5),
}
VERTEX_TOLERANCE = 0.15
MAX_SECONDS = 20.0
SMALL = 3000  # inputs under this many vertices get the 50% and 30% targets
METHODS = ["srmesh", "cgal_isotropic"]


# --- reading, writing ------------------------------------------------------------------------

def read_mesh(path):
    ext = os.path.splitext(path)[1].lower()
    reader = {".ply": vtk.vtkPLYReader, ".obj": vtk.vtkOBJReader, ".stl": vtk.vtkSTLReader,
              ".vtp": vtk.vtkXMLPolyDataReader}[ext]()
    reader.SetFileName(path)
    reader.Update()
    tri = vtk.vtkTriangleFilter()
    tri.SetInputData(reader.GetOutput())
    tri.PassVertsOff()
    tri.PassLinesOff()
    tri.Update()
    return tri.GetOutput()


def arrays(pd):
    """Points (list of tuples) and triangles (list of [a, b, c]) of a triangle mesh."""
    points = [pd.GetPoint(i) for i in range(pd.GetNumberOfPoints())]
    faces = []
    ids = vtk.vtkIdList()
    polys = pd.GetPolys()
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        faces.append([ids.GetId(0), ids.GetId(1), ids.GetId(2)])
    return points, faces


def polydata(points, faces):
    """The used points of `faces` (in first-use order), as vtkPolyData with double points."""
    remap = {}
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    cells = vtk.vtkCellArray()
    for f in faces:
        ids = []
        for v in f:
            if v not in remap:
                remap[v] = pts.InsertNextPoint(points[v])
            ids.append(remap[v])
        cells.InsertNextCell(3, ids)
    pd = vtk.vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    return pd


def write_vtp(pd, path):
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path + ".tmp")
    w.SetInputData(pd)
    w.SetDataModeToBinary()
    if not w.Write():
        raise RuntimeError("cannot write " + path)
    os.replace(path + ".tmp", path)


# --- the recipes -----------------------------------------------------------------------------

def recipe_qem(pd, keep):
    """vtkQuadricDecimation to `keep` of the triangles (the usual decimated-scan input: QEM's
    needles and fans)."""
    q = vtk.vtkQuadricDecimation()
    q.SetInputData(pd)
    q.SetTargetReduction(1.0 - keep)
    q.VolumePreservationOn()
    q.Update()
    return q.GetOutput()


def recipe_slivers(pd, max_error):
    """CAD-style long thin triangles and fans: vtkDecimatePro removes every vertex whose removal
    moves the surface by at most max_error x the bounding-box diagonal (the vertices inside the
    flat and cylindrical faces) and re-triangulates the holes, which leaves fans of slivers; the
    surface is the same to max_error. Topology kept, no splitting at features."""
    d = vtk.vtkDecimatePro()
    d.SetInputData(pd)
    d.SetTargetReduction(0.99)
    d.PreserveTopologyOn()
    d.SplittingOff()
    d.BoundaryVertexDeletionOff()
    d.SetFeatureAngle(1.0)
    d.SetMaximumError(max_error)
    d.AccumulateErrorOn()
    d.Update()
    return d.GetOutput()


def recipe_graded(pd, levels):
    """Strongly graded density: `levels` rounds of conforming 1-to-4 splits (edge midpoints) of
    the triangles whose centroid has x below the median of the input's centroids; a neighbour
    with one or two split edges is split into two or three triangles so that the mesh stays
    conforming. The surface does not change (midpoints of flat triangles)."""
    points, faces = arrays(pd)
    xs = sorted(sum(points[v][0] for v in f) / 3.0 for f in faces)
    median = xs[len(xs) // 2]
    for _ in range(levels):
        mids = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in mids:
                pa, pb = points[a], points[b]
                points.append(tuple(0.5 * (pa[i] + pb[i]) for i in range(3)))
                mids[key] = len(points) - 1
            return mids[key]

        marked = [sum(points[v][0] for v in f) / 3.0 < median for f in faces]
        split = set()
        for f, m in zip(faces, marked):
            if m:
                for i in range(3):
                    a, b = f[i], f[(i + 1) % 3]
                    split.add((min(a, b), max(a, b)))
        out = []
        for f in faces:
            cut = [(min(f[i], f[(i + 1) % 3]), max(f[i], f[(i + 1) % 3])) in split
                   for i in range(3)]
            n = sum(cut)
            if n == 0:
                out.append(f)
                continue
            # Rotate so that edge 0 (f[0], f[1]) is cut (and, with two cuts, edge 1 too when
            # possible).
            r = next(i for i in range(3) if cut[i] and (n != 2 or cut[(i + 1) % 3]))
            a, b, c = f[r], f[(r + 1) % 3], f[(r + 2) % 3]
            cut = cut[r:] + cut[:r]
            ab = mid(a, b)
            if n == 1:
                out += [[a, ab, c], [ab, b, c]]
            elif n == 2:
                bc = mid(b, c)
                out += [[a, ab, c], [ab, bc, c], [ab, b, bc]]
            else:
                bc, ca = mid(b, c), mid(c, a)
                out += [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]
        faces = out
    return polydata(points, faces)


def recipe_holes(pd, count):
    """`count` holes: the faces within 3 edge-rings of `count` seed faces spread evenly over the
    face order are deleted (a hole touching another or the border merges with it)."""
    points, faces = arrays(pd)
    by_vertex = collections.defaultdict(list)
    for i, f in enumerate(faces):
        for v in f:
            by_vertex[v].append(i)
    removed = set()
    for k in range(1, count + 1):
        ring = {faces[len(faces) * k // (count + 1)][0]}
        for _ in range(3):
            ring |= {v for u in ring for fi in by_vertex[u] for v in faces[fi]}
        removed |= {fi for u in ring for fi in by_vertex[u]}
    return polydata(points, [f for i, f in enumerate(faces) if i not in removed])


RECIPES = {"qem": recipe_qem, "slivers": recipe_slivers, "graded": recipe_graded,
           "holes": recipe_holes}


def generate(g, meshes, cache, regenerate):
    path = os.path.join(cache, g.name + ".vtp")
    if regenerate or not os.path.exists(path):
        pd = RECIPES[g.recipe](read_mesh(os.path.join(meshes, g.source)), g.parameter)
        write_vtp(pd, path)
    return path


# --- running ---------------------------------------------------------------------------------

def used_vertices(srmesh, path):
    out = subprocess.run([srmesh, "stats", path, "--json"], capture_output=True, text=True,
                         check=True)
    return json.loads(out.stdout)["vertices"]


def run_compare(srmesh, path, target, timeout, connectivity):
    """The compare rows by method, and an error string ('' when every method ran)."""
    cmd = [srmesh, "compare", path, "--target-vertices", str(target), "--methods",
           ",".join(METHODS), "--connectivity", connectivity, "--json"]
    t0 = time.time()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {}, "timeout after %d s" % timeout
    wall = time.time() - t0
    try:
        rows = {r["method"]: r for r in json.loads(proc.stdout)} if proc.stdout.strip() else {}
    except ValueError:
        rows = {}
    err = ""
    if proc.returncode != 0:
        # "compare: <method> absent: <reason>" names the method that failed and why.
        why = [l[len("compare: "):] for l in proc.stderr.splitlines() if " absent: " in l]
        last = [l for l in proc.stderr.splitlines() if "error" in l]
        err = "exit %d: %s" % (proc.returncode, "; ".join(why) if why else (last[-1] if last
                                                                               else ""))
        err = err.replace("|", "/")[:240]
    for r in rows.values():
        r["wall"] = wall
    return rows, err


def failures(row, kind, target, coarse):
    """The thresholds `row` misses (empty when it passes)."""
    t = THRESHOLDS[kind]
    miss = []
    if row["Qavg"] < t["Qavg"]:
        miss.append("Qavg")
    if row["theta_min"] < t["theta_min"]:
        miss.append("min angle")
    if row["pct_theta_lt_30"] > t["pct_theta_lt_30"]:
        miss.append("% <30")
    if t["regular"] is not None and row["regular_vertex_pct"] < t["regular"]:
        miss.append("regular")
    if row["hausdorff_pct_diag"] > (t["hausdorff_coarse"] if coarse else t["hausdorff"]):
        miss.append("Hausdorff")
    if row["folded_triangles_pct"] > t["folded"]:
        miss.append("folded")
    if abs(row["vertices"] - target) > VERTEX_TOLERANCE * target:
        miss.append("vertices")
    if row["seconds"] > MAX_SECONDS:
        miss.append("time")
    return miss


# --- the report ------------------------------------------------------------------------------

def median(values):
    return statistics.median(values) if values else float("nan")


def report(runs, srmesh, elapsed, connectivity):
    lines = [
        "# Hard corpus: srmesh%s and CGAL isotropic remeshing (generated by bench/hard_corpus.py)"
        % ("" if connectivity == "free" else " --connectivity " + connectivity),
        "",
        "Generated %s on %s (%s), binary `%s`, %.0f s in all. Inputs and recipes: "
        "`docs/hard-corpus.md`. Every number is `srmesh compare --json` (measured by the code "
        "of `srmesh stats OUT --ref IN`); CGAL is calibrated to srmesh's vertex count; seconds "
        "are each method's own run (CGAL: its last calibration run)." % (
            datetime.date.today().isoformat(), platform.node(), platform.machine(),
            os.path.relpath(srmesh, ROOT) if srmesh.startswith(ROOT) else srmesh, elapsed),
        "",
        "## Runs",
        "",
        "| input | class | input V | target | method | vertices | Qavg | θmin | % <30° | "
        "regular % | Hausdorff % | folded % | s | misses |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for run in runs:
        for method in METHODS:
            r = run["rows"].get(method)
            head = "| %s | %s | %d | %d (%d%%) | %s |" % (run["name"], run["kind"], run["input_v"],
                                                        run["target"], run["pct"], method)
            if r is None:
                lines.append(head + " failed | | | | | | | | | %s |" % (run["error"] or "absent"))
                continue
            miss = failures(r, run["kind"], run["target"], run["coarse"])
            lines.append(head + " %d | %.3f | %.1f | %.2f | %.1f | %.2f | %.2f | %.1f | %s |" % (
                r["vertices"], r["Qavg"], r["theta_min"], r["pct_theta_lt_30"],
                r["regular_vertex_pct"], r["hausdorff_pct_diag"], r["folded_triangles_pct"],
                r["seconds"], ", ".join(miss) if miss else "pass"))
    lines += ["", "## Medians over all runs", "",
              "| method | Qavg | min angle | % under 30 deg | regular % | Hausdorff % | "
              "folded triangles % |",
              "|---|---|---|---|---|---|---|"]
    for method in METHODS:
        rows = [run["rows"][method] for run in runs if method in run["rows"]]
        lines.append("| %s | %.3f | %.1f | %.2f | %.1f | %.2f | %.2f |" % (
            method, median([r["Qavg"] for r in rows]), median([r["theta_min"] for r in rows]),
            median([r["pct_theta_lt_30"] for r in rows]),
            median([r["regular_vertex_pct"] for r in rows]),
            median([r["hausdorff_pct_diag"] for r in rows]),
            median([r["folded_triangles_pct"] for r in rows])))
    lines += ["", "Medians over the runs in which the method produced a mesh (a failed or timed "
              "out run has no row).", "", "## Runs passing the thresholds", "",
              "organic: Qavg ≥ 0.88, min angle ≥ 15°, ≤ 1% under 30°, ≥ 85% regular, "
              "Hausdorff ≤ 1.5% (2.5% at the coarse target), 0 folded; CAD: Qavg ≥ 0.85, min "
              "angle ≥ 10°, ≤ 3% under 30°, Hausdorff ≤ 2.5%, folded ≤ 0.5%; both: vertex count "
              "within 15% of the target, ≤ 20 s. A failed run counts as not passing.", "",
              "| method | organic | CAD | all | failed runs |", "|---|---|---|---|---|"]
    for method in METHODS:
        cells = []
        total_pass = total = 0
        for kind in ("organic", "CAD"):
            mine = [run for run in runs if run["kind"] == kind]
            ok = sum(1 for run in mine if method in run["rows"] and not failures(
                run["rows"][method], kind, run["target"], run["coarse"]))
            cells.append("%d / %d" % (ok, len(mine)))
            total_pass += ok
            total += len(mine)
        failed = sum(1 for run in runs if method not in run["rows"])
        lines.append("| %s | %s | %s | %d / %d | %d |" % (method, cells[0], cells[1], total_pass,
                                                        total, failed))
    miss_counts = collections.Counter()
    for run in runs:
        r = run["rows"].get("srmesh")
        if r:
            miss_counts.update(failures(r, run["kind"], run["target"], run["coarse"]))
    lines += ["", "srmesh's missed thresholds, by how many runs miss each: " + (
        ", ".join("%s %d" % kv for kv in miss_counts.most_common()) or "none") + "."]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--srmesh", default=os.path.join(ROOT, "build", "bin", "srmesh"))
    ap.add_argument("--dir", default="/tmp/srmesh-hard", help="cache of the generated inputs")
    ap.add_argument("--meshes", default=os.path.join(os.path.dirname(ROOT), "shared", "meshes"))
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--only", default="", help="comma-separated input names (no extension)")
    ap.add_argument("--regenerate", action="store_true")
    ap.add_argument("--generate-only", action="store_true")
    ap.add_argument("--connectivity", default="free", choices=("free", "semi-regular"),
                    help="srmesh's output connectivity (srmesh compare --connectivity)")
    ap.add_argument("--out", default=None,
                    help="default bench/results-hard-corpus.md (free) or "
                    "bench/results-hard-corpus-semi-regular.md")
    a = ap.parse_args()
    if a.out is None:
        a.out = os.path.join(HERE, "results-hard-corpus%s.md" % (
            "" if a.connectivity == "free" else "-" + a.connectivity))
    if not os.path.isdir(a.meshes):
        a.meshes = "/work/shared/meshes"
    srmesh = os.path.abspath(a.srmesh)
    os.makedirs(a.dir, exist_ok=True)
    only = set(filter(None, a.only.split(",")))

    inputs = []
    for g in GENERATED:
        if not only or g.name in only:
            inputs.append((g.name, generate(g, a.meshes, a.dir, a.regenerate), g.kind))
    for f, kind in SHARED:
        name = os.path.splitext(f)[0]
        if not only or name in only:
            inputs.append((name, os.path.join(a.meshes, f), kind))
    if a.generate_only:
        for name, path, kind in inputs:
            print("%-26s %-8s %6d vertices  %s" % (name, kind, used_vertices(srmesh, path), path))
        return 0

    t0 = time.time()
    runs = []
    for name, path, kind in inputs:
        n = used_vertices(srmesh, path)
        pcts = (50, 30) if n < SMALL else (30, 10)
        for pct in pcts:
            target = max(4, round(n * pct / 100.0))
            rows, err = run_compare(srmesh, path, target, a.timeout, a.connectivity)
            runs.append(dict(name=name, kind=kind, input_v=n, pct=pct, target=target,
                             coarse=pct == pcts[1], rows=rows, error=err))
            s = rows.get("srmesh")
            print("%-26s %3d%% target %6d: %s" % (
                name, pct, target, ("srmesh %d V, Qavg %.3f, folded %.2f%%, %.1f s" % (
                    s["vertices"], s["Qavg"], s["folded_triangles_pct"], s["seconds"]))
                if s else "srmesh failed") + (" [%s]" % err if err else ""), flush=True)
    with open(a.out, "w") as f:
        f.write(report(runs, srmesh, time.time() - t0, a.connectivity))
    print("wrote " + a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
