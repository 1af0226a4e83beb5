"""Robustness harness (issue 7): about 50 generated bad or nasty inputs through `srmesh remesh`
(and `srmesh stats`), each within a 120 s timeout.

Every run must
- not be killed by a signal and end within the timeout;
- either exit 0 with an output file that is a valid mesh (every edge in at most 2 triangles, one
  fan per vertex, no triangle with 2*area <= 1e-12 * diag^2), checked here with numpy;
- or exit with a code in 1..127, stderr holding exactly one line starting `srmesh: error:` (the
  last line) and otherwise only the documented report lines (starting `clean: ` or `remesh: `),
  and leave no output file of its own (neither a partial one nor a temporary); a file that was
  at the output path before the run (the stale one) stays exactly as it was.

Cases marked "ok" must succeed (and some must keep the input's Euler characteristic and number of
boundary loops); "error" must fail cleanly with the given exit code; "any" may do either.

Environment: SRMESH_BINARY (the program; the sanitizer script points it at the ASan build),
SRMESH_TESTING_DATA, SRMESH_ROBUSTNESS_TABLE (optional: write the outcome table there, markdown),
SRMESH_ROBUSTNESS_FILTER (optional: run only cases whose name contains this substring),
SRMESH_ROBUSTNESS_JOBS (parallel runs, default 2), SRMESH_ROBUSTNESS_TIMEOUT (seconds per case,
default 120).
"""
import concurrent.futures
import json
import math
import hashlib
import os
import resource
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

DATA = os.environ["SRMESH_TESTING_DATA"]
BINARY = os.environ["SRMESH_BINARY"]
# Per-case limit (a hang is a failure). The sanitizer script raises it: AddressSanitizer makes
# the remesher 20-30 times slower, and a nasty CAD case (boeing) takes 4 s in a Release build.
TIMEOUT = int(os.environ.get("SRMESH_ROBUSTNESS_TIMEOUT", "120"))
ALLOWED_PREFIXES = ("clean: ", "remesh: ")
# Small targets keep every run to seconds.
FAST = ["--target-vertices", "150", "--lloyd-iterations", "5", "--relax-iterations", "2"]


# ---------------------------------------------------------------------------------------------
# Procedural meshes (numpy) and writers of our own, so the bytes are under our control.
def icosphere(subdivisions=2):
    t = (1.0 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
         (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    pts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    faces = list(f)
    for _ in range(subdivisions):
        cache = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = pts[a] + pts[b]
                pts.append(m / np.linalg.norm(m))
                cache[key] = len(pts) - 1
            return cache[key]

        nf = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = nf
    return np.array(pts), np.array(faces, dtype=np.int64)


def torus(n=24, m=12, R=1.0, r=0.35):
    pts, faces = [], []
    for i in range(n):
        for j in range(m):
            u, w = 2 * math.pi * i / n, 2 * math.pi * j / m
            pts.append(((R + r * math.cos(w)) * math.cos(u), (R + r * math.cos(w)) * math.sin(u),
                        r * math.sin(w)))
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            faces += [(a, b, c), (a, c, d)]
    return np.array(pts), np.array(faces, dtype=np.int64)


def write_obj(path, pts, polys, extra=""):
    with open(path, "w") as f:
        f.write(extra)
        for p in pts:
            f.write("v %r %r %r\n" % tuple(float(x) for x in p))
        for poly in polys:
            f.write("f " + " ".join(str(int(i) + 1) for i in poly) + "\n")


def write_off(path, pts, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(faces)))
        for p in pts:
            f.write("%r %r %r\n" % tuple(float(x) for x in p))
        for t in faces:
            f.write("%d %s\n" % (len(t), " ".join(str(int(i)) for i in t)))


def write_ply_ascii(path, pts, faces):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
                "end_header\n" % (len(pts), len(faces)))
        for p in pts:
            f.write("%r %r %r\n" % tuple(float(x) for x in p))
        for t in faces:
            f.write("%d %s\n" % (len(t), " ".join(str(int(i)) for i in t)))


def write_ply_binary(path, pts, faces):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
                 "property float y\nproperty float z\nelement face %d\n"
                 "property list uchar int vertex_indices\nend_header\n"
                 % (len(pts), len(faces))).encode())
        f.write(np.asarray(pts, "<f4").tobytes())
        for t in faces:
            f.write(struct.pack("<B3i", 3, *[int(i) for i in t]))


def write_stl_ascii(path, pts, faces):
    """A triangle soup: every triangle carries its own three points."""
    with open(path, "w") as f:
        f.write("solid soup\n")
        for a, b, c in faces:
            n = np.cross(pts[b] - pts[a], pts[c] - pts[a])
            n = n / (np.linalg.norm(n) or 1.0)
            f.write("facet normal %r %r %r\n outer loop\n" % tuple(n))
            for i in (a, b, c):
                f.write("  vertex %r %r %r\n" % tuple(float(x) for x in pts[i]))
            f.write(" endloop\nendfacet\n")
        f.write("endsolid soup\n")


def write_stl_binary(path, pts, faces):
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(faces)))
        for a, b, c in faces:
            f.write(struct.pack("<12fH", 0, 0, 0, *pts[a], *pts[b], *pts[c], 0))


def write_vtp(path, pts, faces):
    points = vtk.vtkPoints()
    for p in pts:
        points.InsertNextPoint(*[float(x) for x in p])
    polys = vtk.vtkCellArray()
    for t in faces:
        polys.InsertNextCell(len(t), [int(i) for i in t])
    pd = vtk.vtkPolyData()
    pd.SetPoints(points)
    pd.SetPolys(polys)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.Write()


def truncate(src, dst, fraction):
    with open(src, "rb") as f:
        data = f.read()
    with open(dst, "wb") as f:
        f.write(data[: int(len(data) * fraction)])


def dodecahedron():
    """12 pentagons (polygons with 5 corners)."""
    phi = (1 + 5 ** 0.5) / 2
    pts = []
    for x in (-1, 1):
        for y in (-1, 1):
            for z in (-1, 1):
                pts.append((x, y, z))
    for a in (-1, 1):
        for b in (-1, 1):
            pts += [(0, a / phi, b * phi), (a / phi, b * phi, 0), (b * phi, 0, a / phi)]
    pts = np.array(pts, float)
    # Faces from the convex hull: group hull triangles by plane.
    hull_faces = []
    n = len(pts)
    centre = pts.mean(axis=0)
    planes = {}
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                nrm = np.cross(pts[j] - pts[i], pts[k] - pts[i])
                if np.linalg.norm(nrm) < 1e-9:
                    continue
                nrm /= np.linalg.norm(nrm)
                d = nrm @ pts[i]
                side = pts @ nrm - d
                if np.all(side <= 1e-9) or np.all(side >= -1e-9):
                    if nrm @ (pts[i] - centre) < 0:
                        nrm, d = -nrm, -d
                    key = tuple(np.round(np.append(nrm, d), 6))
                    planes.setdefault(key, set()).update((i, j, k))
    for key, ids in planes.items():
        nrm = np.array(key[:3])
        ids = list(ids)
        c = pts[ids].mean(axis=0)
        u = pts[ids[0]] - c
        u /= np.linalg.norm(u)
        w = np.cross(nrm, u)
        ids.sort(key=lambda i: math.atan2((pts[i] - c) @ w, (pts[i] - c) @ u))
        hull_faces.append(ids)
    return pts, hull_faces


# ---------------------------------------------------------------------------------------------
# Validity of an output mesh.
def read_polydata(path):
    ext = os.path.splitext(path)[1].lower()
    reader = {".vtp": vtk.vtkXMLPolyDataReader, ".ply": vtk.vtkPLYReader,
              ".obj": vtk.vtkOBJReader, ".stl": vtk.vtkSTLReader,
              ".vtk": vtk.vtkPolyDataReader}[ext]()
    reader.SetFileName(path)
    reader.Update()
    pd = reader.GetOutput()
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(float) if pd.GetPoints() else np.zeros((0, 3))
    conn = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()) if pd.GetNumberOfPolys() else []
    off = vtk_to_numpy(pd.GetPolys().GetOffsetsArray()) if pd.GetNumberOfPolys() else []
    sizes = np.diff(off) if len(off) else np.zeros(0)
    if len(sizes) and not np.all(sizes == 3):
        raise AssertionError("output has non-triangle polygons")
    return pts, np.asarray(conn, np.int64).reshape(-1, 3)


def mesh_problems(pts, faces):
    """Returns (list of problems, euler characteristic, boundary loops)."""
    problems = []
    if len(faces) == 0:
        return ["no triangles"], 0, 0
    if not np.all(np.isfinite(pts)):
        problems.append("non-finite coordinates")
    if faces.min() < 0 or faces.max() >= len(pts):
        return problems + ["index out of range"], 0, 0
    used = np.unique(faces)
    lo, hi = pts[used].min(axis=0), pts[used].max(axis=0)
    diag2 = float(np.sum((hi - lo) ** 2))
    a, b, c = pts[faces[:, 0]], pts[faces[:, 1]], pts[faces[:, 2]]
    twice_area = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    degenerate = int(np.sum(twice_area <= 1e-12 * diag2))
    repeated = int(np.sum((faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2]) |
                          (faces[:, 0] == faces[:, 2])))
    if degenerate or repeated:
        problems.append("%d degenerate triangles (%d with a repeated corner)" % (degenerate, repeated))
    # Edges.
    he = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    und = np.sort(he, axis=1)
    keys, counts = np.unique(und, axis=0, return_counts=True)
    if np.any(counts > 2):
        problems.append("%d non-manifold edges" % int(np.sum(counts > 2)))
    # Same-direction half-edges twice: inconsistent orientation.
    _, dcounts = np.unique(he, axis=0, return_counts=True)
    if np.any(dcounts > 1):
        problems.append("%d inconsistently oriented edges" % int(np.sum(dcounts > 1)))
    # Single fan per vertex: the faces around each vertex, joined through shared edges, must be
    # one connected fan.
    incident = {}
    for fi, t in enumerate(faces.tolist()):
        for k in range(3):
            incident.setdefault(t[k], []).append((fi, t[(k + 1) % 3], t[(k + 2) % 3]))
    pinched = 0
    for v, fan in incident.items():
        parent = list(range(len(fan)))

        def find(x):
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        by_nb = {}
        for idx, (_, p, q) in enumerate(fan):
            for nb in (p, q):
                by_nb.setdefault(nb, []).append(idx)
        for lst in by_nb.values():
            for x in lst[1:]:
                parent[find(x)] = find(lst[0])
        if len({find(x) for x in range(len(fan))}) > 1:
            pinched += 1
    if pinched:
        problems.append("%d non-manifold (pinched) vertices" % pinched)
    euler = len(used) - len(keys) + len(faces)
    # Boundary loops: boundary edges form disjoint cycles in a manifold mesh.
    boundary = keys[counts == 1]
    loops = 0
    if len(boundary):
        parent = {}

        def find2(x):
            while parent.setdefault(x, x) != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        for p, q in boundary.tolist():
            parent[find2(p)] = find2(q)
        loops = len({find2(x) for x in parent})
    return problems, euler, loops


# ---------------------------------------------------------------------------------------------
STALE = "stale output of an earlier run\n"


class Case:
    def __init__(self, name, make, args=None, expect="any", code=None, topology=None,
                 output="out.vtp", stale=False, command="remesh", note="", fsize=None):
        self.name = name
        self.make = make          # make(dir) -> input path (or None)
        self.args = args if args is not None else FAST
        self.expect = expect      # "ok", "error" or "any"
        self.code = code          # expected exit code of an error
        self.topology = topology  # (euler, boundary loops) the output must have
        self.output = output      # output file name inside the case directory, or an absolute
                                  # path, or "INPUT" (the input file itself)
        self.stale = stale        # pre-create a stale output file
        self.command = command
        self.note = note
        self.fsize = fsize        # file size limit of the run in bytes (a full disk), or None


def data(name):
    return lambda d: os.path.join(DATA, name)


def gen(fn):
    return fn


def make_cases():
    cases = []
    sphere = icosphere(2)

    def mk(writer, name, pts_faces=None, **kw):
        def f(d):
            p = os.path.join(d, name)
            pts, faces = pts_faces if pts_faces is not None else sphere
            writer(p, pts, faces, **kw)
            return p
        return f

    def truncated(writer, name, fraction, base=None):
        def f(d):
            full = os.path.join(d, "full_" + name)
            pts, faces = base if base is not None else sphere
            writer(full, pts, faces)
            p = os.path.join(d, name)
            truncate(full, p, fraction)
            os.remove(full)
            return p
        return f

    def raw(name, content):
        def f(d):
            p = os.path.join(d, name)
            with open(p, "wb") as f:
                f.write(content)
            return p
        return f

    rng = np.random.default_rng(7)
    garbage = rng.integers(0, 256, 4096, dtype=np.uint8).tobytes()

    # Truncated files.
    for frac in (0.01, 0.3, 0.7, 0.97):
        cases.append(Case("truncated binary PLY at %d%%" % (frac * 100),
                          truncated(write_ply_binary, "t.ply", frac), stale=True))
    for frac in (0.3, 0.8):
        cases.append(Case("truncated ASCII PLY at %d%%" % (frac * 100),
                          truncated(write_ply_ascii, "t.ply", frac)))
    for frac in (0.5, 0.9):
        cases.append(Case("truncated OBJ at %d%%" % (frac * 100), truncated(write_obj, "t.obj", frac)))
    for frac in (0.02, 0.5):
        cases.append(Case("truncated binary STL at %d%%" % (frac * 100),
                          truncated(write_stl_binary, "t.stl", frac), stale=True))
    for frac in (0.1, 0.6):
        cases.append(Case("truncated VTP at %d%%" % (frac * 100), truncated(write_vtp, "t.vtp", frac),
                          stale=True))
    cases.append(Case("truncated OFF at 50%", truncated(write_off, "t.off", 0.5)))
    # Garbage and empty files.
    for ext in ("ply", "obj", "stl", "vtp", "off", "vtk"):
        cases.append(Case("garbage bytes ." + ext, raw("g." + ext, garbage), expect="error", code=3,
                          stale=(ext == "ply")))
    for ext in ("ply", "obj", "stl"):
        cases.append(Case("empty ." + ext, raw("e." + ext, b""), expect="error", code=3))
    cases.append(Case("missing input file", lambda d: os.path.join(d, "nope.ply"), expect="error",
                      code=3))
    cases.append(Case("input is a directory", lambda d: d + "/", expect="error", code=3))
    cases.append(Case("unknown input extension", raw("m.xyz", b"0 0 0\n"), expect="error", code=3))
    # Non-finite coordinates.
    bad = sphere[0].copy()
    bad[5] = (float("nan"), 0, 0)
    cases.append(Case("NaN coordinate (OBJ)", mk(write_obj, "nan.obj", (bad, sphere[1])),
                      expect="error", code=3))
    cases.append(Case("NaN coordinate (ASCII PLY)", mk(write_ply_ascii, "nan.ply", (bad, sphere[1])),
                      expect="error", code=3))
    bad2 = sphere[0].copy()
    bad2[7] = (0, float("inf"), 0)
    cases.append(Case("Inf coordinate (OFF)", mk(write_off, "inf.off", (bad2, sphere[1])),
                      expect="error", code=3))
    cases.append(Case("Inf coordinate (binary PLY)", mk(write_ply_binary, "inf.ply", (bad2, sphere[1])),
                      expect="error", code=3))
    # Tiny meshes.
    tri = (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float), np.array([[0, 1, 2]]))
    two = (np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float),
           np.array([[0, 1, 2], [0, 2, 3]]))
    tet = (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float),
           np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]))
    grid_pts = np.array([[i, j, 0] for j in range(5) for i in range(5)], float)
    grid_faces = []
    for j in range(4):
        for i in range(4):
            a = j * 5 + i
            grid_faces += [(a, a + 1, a + 6), (a, a + 6, a + 5)]
    cases.append(Case("single triangle", mk(write_obj, "tri.obj", tri), args=[]))
    cases.append(Case("two triangles", mk(write_obj, "two.obj", two), args=[]))
    cases.append(Case("tetrahedron", mk(write_obj, "tet.obj", tet), args=[]))
    cases.append(Case("flat square 5x5 grid", mk(write_obj, "sq.obj", (grid_pts, np.array(grid_faces)))))
    cases.append(Case("isolated points only (PLY)", mk(write_ply_ascii, "pts.ply",
                                                       (sphere[0], np.zeros((0, 3), np.int64))),
                      expect="error", code=3))
    cases.append(Case("isolated points only (OBJ)", mk(write_obj, "pts.obj", (sphere[0], [])),
                      expect="error", code=3))
    cases.append(Case("all triangles degenerate", mk(write_obj, "deg.obj",
                                                     (np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0],
                                                                [3, 0, 0]], float),
                                                      np.array([[0, 1, 2], [1, 2, 3]]))),
                      expect="error", code=3))
    cases.append(Case("face index out of range (OBJ)",
                      mk(write_obj, "idx.obj", (tri[0], np.array([[0, 1, 7]]))), expect="any"))
    # Procedural dirty meshes that must remesh.
    soup_pts = sphere[0][sphere[1].reshape(-1)]
    soup_faces = np.arange(len(soup_pts)).reshape(-1, 3)
    cases.append(Case("duplicated vertices (unwelded OBJ)", mk(write_obj, "dup.obj",
                                                               (soup_pts, soup_faces)),
                      expect="ok", topology=(2, 0)))
    cases.append(Case("STL soup (ASCII, written from a torus)", mk(write_stl_ascii, "soup.stl", torus()),
                      expect="ok", topology=(0, 0)))
    cases.append(Case("STL soup (binary, icosphere)", mk(write_stl_binary, "soupb.stl"), expect="ok",
                      topology=(2, 0), output="out.ply"))
    cases.append(Case("pentagons (dodecahedron OBJ)", mk(write_obj, "dodeca.obj", dodecahedron())))
    cases.append(Case("huge scale 1e8", mk(write_ply_binary, "big.ply", (sphere[0] * 1e8, sphere[1])),
                      expect="ok", topology=(2, 0)))
    cases.append(Case("tiny scale 1e-8", mk(write_obj, "small.obj", (sphere[0] * 1e-8, sphere[1])),
                      expect="ok", topology=(2, 0), output="out.obj"))
    cases.append(Case("offset far from origin (1e7 + unit sphere)",
                      mk(write_obj, "far.obj", (sphere[0] + 1e7, sphere[1]))))
    # Real dirty meshes (testing_data).
    for name in ("cubes_complex_edge.obj", "cubes_complex_vertex.obj", "truck.obj", "cow.obj",
                 "boeing.ply", "spot_uv.obj"):
        cases.append(Case("real: " + name, data(name)))
    cases.append(Case("real: degtri_sliding.ply (default target)", data("degtri_sliding.ply"), args=[]))
    cases.append(Case("real: truck.obj (default target)", data("truck.obj"), args=["--lloyd-iterations", "5"]))
    # Must succeed, with the input's topology (after cleaning: the elephant's 65 welded crack
    # points are split again, so its 106 holes stay 106 holes).
    cases.append(Case("must: elephant_with_holes.ply (106 holes)", data("elephant_with_holes.ply"),
                      args=["--target-vertices", "800", "--lloyd-iterations", "5"], expect="ok",
                      topology="input"))
    cases.append(Case("must: eight.ply (genus 2)", data("eight.ply"), args=[], expect="ok",
                      topology=(-2, 0)))
    cases.append(Case("must: couplingdown.ply (genus 9, thin CAD)", data("couplingdown.ply"),
                      args=["--target-vertices", "600", "--lloyd-iterations", "5"], expect="ok",
                      topology=(-16, 0)))
    # Parameter abuse.
    small = mk(write_obj, "s.obj")
    for args, code in ((["--target-vertices", "0"], 2), (["--target-vertices", "-5"], 2),
                       (["--target-vertices", "1000000000000"], 2), (["--sites", "0"], 2),
                       (["--levels", "-1"], 2), (["--levels", "7"], 2), (["--levels", "100"], 2),
                       (["--lloyd-iterations", "-1"], 2), (["--seed", "abc"], 2),
                       (["--frobnicate"], 2), (["--target-vertices"], 2),
                       (["--sites", "10", "--target-vertices", "100"], 2),
                       (["--stitch", "zigzag"], 2), (["--relax-iterations", "1e9"], 2),
                       (["--density-exponent", "nan"], 2), (["--target-vertices", "500000"], 2)):
        cases.append(Case("param: " + " ".join(args), small, args=args, expect="error", code=code,
                          stale=True))
    cases.append(Case("param: --levels 5 --target-vertices 11000000 (memory guard)",
                      data("elephant_with_holes.ply"),
                      args=["--levels", "5", "--target-vertices", "11000000"], expect="error", code=2))
    cases.append(Case("param: --levels 5 --sites 100000 (memory guard)", data("elephant_with_holes.ply"),
                      args=["--levels", "5", "--sites", "100000"], expect="error", code=2))
    cases.append(Case("param: missing -o", small, args=FAST, expect="error", code=2, output=None))
    cases.append(Case("param: two inputs", small, args=FAST + ["extra.obj"], expect="error", code=2))
    cases.append(Case("param: --sites 1 (one patch for a sphere)", small,
                      args=["--sites", "1", "--lloyd-iterations", "3"]))
    cases.append(Case("param: --levels 0", small, args=FAST + ["--levels", "0"], expect="ok"))
    cases.append(Case("param: --levels 3 --sites 12", small,
                      args=["--sites", "12", "--levels", "3", "--lloyd-iterations", "3"], expect="ok"))
    # Output paths.
    cases.append(Case("output in a missing directory", small, output="/nonexistent/dir/out.vtp",
                      expect="error", code=2))
    cases.append(Case("output is a directory", small, output="DIR", expect="error", code=2))
    cases.append(Case("output with an unknown extension", small, output="out.xyz", expect="error",
                      code=2, stale=True))
    cases.append(Case("output without an extension", small, output="out", expect="error", code=2))
    cases.append(Case("--stats into a missing directory", small,
                      args=FAST + ["--stats", "/nonexistent/dir/s.json"], expect="error", code=2))
    # Outputs that are the input, a full disk (a file size limit: every write must be checked,
    # the stale output kept, no temporary left).
    cases.append(Case("output is the input (-o IN)", small, output="INPUT", expect="error", code=2))
    cases.append(Case("output is the input (--output=IN)", small, output=None,
                      args=FAST + ["--output={input}"], expect="error", code=2))
    for ext in ("vtp", "ply", "obj", "stl", "vtk"):
        cases.append(Case("full disk (file size limit 2 KB) writing .%s" % ext, small,
                          output="out." + ext, stale=True, fsize=2048, expect="error", code=4))
    cases.append(Case("full disk (file size limit 0) writing --stats", small, stale=True,
                      args=FAST + ["--stats", "{dir}/s.json"], fsize=0, expect="error", code=4))
    # stats on bad files.
    for label, maker in (("truncated binary PLY", truncated(write_ply_binary, "t.ply", 0.5)),
                         ("garbage .stl", raw("g.stl", garbage)),
                         ("NaN OBJ", mk(write_obj, "nan.obj", (bad, sphere[1]))),
                         ("soup STL", mk(write_stl_binary, "soupb.stl"))):
        cases.append(Case("stats: " + label, maker, args=["--json"], command="stats", output=None))
    return cases


def file_hash(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run_case(case, root):
    d = tempfile.mkdtemp(prefix="case-", dir=root)
    inp = case.make(d)
    before = set(os.listdir(d))
    # {input} and {dir} in the arguments: the input's path, the case directory.
    cmd = [BINARY, case.command, inp] + [a.replace("{input}", inp).replace("{dir}", d)
                                         for a in case.args]
    out = None
    if case.output == "INPUT":
        out = inp
    elif case.output == "DIR":
        out = os.path.join(d, "outdir.vtp")
        os.mkdir(out)
    elif case.output is not None:
        out = case.output if os.path.isabs(case.output) else os.path.join(d, case.output)
    if out is not None:
        cmd += ["-o", out]
        if case.stale and not os.path.isdir(out) and os.path.isdir(os.path.dirname(out)):
            with open(out, "w") as f:
                f.write(STALE)
    before = set(os.listdir(d))
    # The input is never changed, whatever the arguments (an output path naming it included).
    input_hash = file_hash(inp) if inp and os.path.isfile(inp) else None
    limit = None
    if case.fsize is not None:
        limit = lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (case.fsize, case.fsize))
    t0 = time.time()
    res = {"case": case, "dir": d, "out": out, "problems": [], "cmd": cmd}
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=TIMEOUT,
                           env=dict(os.environ, DISPLAY=""), preexec_fn=limit)
    except subprocess.TimeoutExpired:
        res.update(code=None, seconds=TIMEOUT, stderr="", outcome="TIMEOUT")
        res["problems"].append("did not end within %d s" % TIMEOUT)
        return res
    res["seconds"] = time.time() - t0
    if input_hash is not None and file_hash(inp) != input_hash:
        res["problems"].append("the input file was changed")
    res["code"] = p.returncode
    res["stderr"] = p.stderr
    res["stdout"] = p.stdout
    problems = res["problems"]
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    other = [l for l in lines if not l.startswith("srmesh: error:") and not l.startswith(ALLOWED_PREFIXES)]
    if other:
        problems.append("unexpected stderr lines: %r" % other[:3])
    errors = [l for l in lines if l.startswith("srmesh: error:")]
    if p.returncode < 0:
        problems.append("killed by signal %d" % -p.returncode)
    elif p.returncode == 0:
        if errors:
            problems.append("exit 0 with an error line")
        if case.expect == "error":
            problems.append("expected an error, got success")
        if case.command == "stats":
            try:
                s = json.loads(p.stdout)
                res["outcome"] = "ok: %s vertices, %s triangles" % (s["vertices"], s["triangles"])
            except Exception as e:  # noqa: BLE001
                problems.append("stats output is not JSON: %s" % e)
                res["outcome"] = "ok?"
        else:
            if out is None or not os.path.isfile(out):
                problems.append("exit 0 but no output file")
                res["outcome"] = "ok?"
            else:
                pts, faces = read_polydata(out)
                bad, euler, loops = mesh_problems(pts, faces)
                problems += ["output: " + b for b in bad]
                res["outcome"] = "ok: %d vertices, %d triangles, chi %d, %d boundary loops" % (
                    len(np.unique(faces)) if len(faces) else 0, len(faces), euler, loops)
                res["topology"] = (euler, loops)
                want = case.topology
                if want == "input":
                    want = input_topology(inp, d)
                if want is not None and (euler, loops) != tuple(want):
                    problems.append("topology (chi, loops) = %s, input has %s" % ((euler, loops), want))
    else:
        if not 1 <= p.returncode <= 127:
            problems.append("exit code %d outside 1..127" % p.returncode)
        if len(errors) != 1:
            problems.append("%d 'srmesh: error:' lines" % len(errors))
        elif lines[-1] != errors[0]:
            problems.append("the error line is not the last stderr line")
        if case.expect == "ok":
            problems.append("expected success")
        if case.code is not None and p.returncode != case.code:
            problems.append("exit code %d, expected %d" % (p.returncode, case.code))
        res["outcome"] = "exit %d: %s" % (p.returncode, errors[0][len("srmesh: error: "):] if errors else "?")
        # No output of its own and no temporary left behind; a file that was at the output path
        # before the run (the stale one) is the user's and stays as it was.
        if case.output == "INPUT":
            pass  # the input is checked above
        elif out is not None and os.path.isfile(out):
            if not case.stale:
                problems.append("a failed run left a file at the output path")
            else:
                with open(out) as f:
                    if f.read() != STALE:
                        problems.append("a failed run changed the file at the output path")
        elif out is not None and case.stale and not os.path.isdir(out) and \
                os.path.isdir(os.path.dirname(out)):
            problems.append("a failed run removed the file that was at the output path")
        leftover = set(os.listdir(d)) - before
        if leftover:
            problems.append("a failed run left files: %s" % sorted(leftover))
        if case.output == "DIR" and not os.path.isdir(out):
            problems.append("the output directory was removed")
    return res


_topology_cache = {}


def input_topology(inp, d):
    """(chi, boundary loops) of the input after `srmesh clean` (welded, split into manifold)."""
    if inp not in _topology_cache:
        out = os.path.join(d, "clean_ref.vtp")
        p = subprocess.run([BINARY, "clean", inp, "-o", out], capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        pts, faces = read_polydata(out)
        os.remove(out)
        _, euler, loops = mesh_problems(pts, faces)
        _topology_cache[inp] = (euler, loops)
    return _topology_cache[inp]


def markdown_table(results):
    rows = ["| # | input / arguments | expected | outcome | exit | seconds | verdict |",
            "|---:|---|---|---|---:|---:|---|"]
    for i, r in enumerate(results, 1):
        c = r["case"]
        outcome = r.get("outcome", "?").replace(r["dir"] + "/", "").replace("|", "\\|")
        if len(outcome) > 140:
            outcome = outcome[:137] + "..."
        verdict = "pass" if not r["problems"] else "FAIL: " + "; ".join(r["problems"]).replace("|", "\\|")
        exp = c.expect + (" (exit %d)" % c.code if c.code else "")
        rows.append("| %d | %s%s | %s | %s | %s | %.1f | %s |" % (
            i, c.name, " (stats)" if c.command == "stats" else "", exp, outcome,
            r.get("code"), r.get("seconds", 0), verdict))
    return "\n".join(rows) + "\n"


class Robustness(unittest.TestCase):
    def test_bad_inputs(self):
        cases = make_cases()
        only = os.environ.get("SRMESH_ROBUSTNESS_FILTER")
        if only:
            cases = [c for c in cases if only in c.name]
        jobs = int(os.environ.get("SRMESH_ROBUSTNESS_JOBS", "2"))
        root = tempfile.mkdtemp(prefix="srmesh-robustness-")
        t0 = time.time()
        try:
            with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
                results = list(pool.map(lambda c: run_case(c, root), cases))
        finally:
            shutil.rmtree(root, ignore_errors=True)
        total = time.time() - t0
        table = markdown_table(results)
        path = os.environ.get("SRMESH_ROBUSTNESS_TABLE")
        if path:
            with open(path, "w") as f:
                f.write(table)
                f.write("\n%d cases, %.0f s wall with %d parallel runs\n" % (len(results), total, jobs))
        failures = [r for r in results if r["problems"]]
        for r in failures:
            sys.stderr.write("FAIL %s: %s\n  cmd: %s\n  stderr: %s\n" % (
                r["case"].name, "; ".join(r["problems"]), " ".join(r["cmd"]),
                r.get("stderr", "")[-600:]))
        sys.stderr.write("%d cases in %.0f s\n" % (len(results), total))
        self.assertEqual([r["case"].name for r in failures], [])


if __name__ == "__main__":
    unittest.main()
