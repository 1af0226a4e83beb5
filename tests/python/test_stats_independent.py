"""`srmesh stats --json` against an independent numpy implementation of the same definitions.

The meshes are parsed here without VTK (OBJ text, binary little-endian PLY), the angles come
from the law of cosines, the areas from Kahan's stable Heron formula, valences and boundaries
from numpy edge tables, boundary loops from a union-find over the boundary edges.
"""
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

DATA = os.environ["SRMESH_TESTING_DATA"]
BINARY = os.environ["SRMESH_BINARY"]


def read_obj(path):
    verts, faces = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                verts.append([float(x) for x in w[1:4]])
            elif w[0] == "f":
                idx = [int(x.split("/")[0]) for x in w[1:]]
                idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
                for k in range(1, len(idx) - 1):  # fan, as the readers do
                    faces.append([idx[0], idx[k], idx[k + 1]])
    return np.array(verts, dtype=np.float64), np.array(faces, dtype=np.int64)


def read_binary_ply(path):
    """Binary little-endian PLY with float vertex properties (x, y, z first) and uchar/int face lists."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    assert header[1].startswith("format binary_little_endian")
    elements, current = [], None
    for line in header:
        w = line.split()
        if w[0] == "element":
            current = {"name": w[1], "count": int(w[2]), "props": []}
            elements.append(current)
        elif w[0] == "property":
            current["props"].append(w[1:])
    sizes = {"float": 4, "float32": 4, "double": 8, "uchar": 1, "uint8": 1, "int": 4, "int32": 4,
             "uint": 4, "short": 2, "ushort": 2, "char": 1}
    off = end
    verts = faces = None
    for el in elements:
        if el["name"] == "vertex":
            assert all(p[0] in ("float", "float32") for p in el["props"])
            n = len(el["props"])
            arr = np.frombuffer(data, dtype="<f4", count=el["count"] * n, offset=off)
            verts = arr.reshape(-1, n)[:, :3].astype(np.float64)
            off += el["count"] * n * 4
        elif el["name"] == "face":
            p = el["props"][0]
            assert p[0] == "list" and sizes[p[1]] == 1 and sizes[p[2]] == 4 and len(el["props"]) == 1
            # All triangles: records of 1 + 12 bytes.
            rec = np.dtype([("n", "u1"), ("v", "<i4", (3,))])
            arr = np.frombuffer(data, dtype=rec, count=el["count"], offset=off)
            assert np.all(arr["n"] == 3)
            faces = arr["v"].astype(np.int64)
            off += el["count"] * rec.itemsize
        else:
            raise AssertionError("unexpected element " + el["name"])
    return verts, faces


def read_mesh(name):
    path = os.path.join(DATA, name)
    return read_obj(path) if name.endswith(".obj") else read_binary_ply(path)


def stats_numpy(V, F):
    a = np.linalg.norm(V[F[:, 1]] - V[F[:, 2]], axis=1)  # opposite corner 0
    b = np.linalg.norm(V[F[:, 2]] - V[F[:, 0]], axis=1)
    c = np.linalg.norm(V[F[:, 0]] - V[F[:, 1]], axis=1)
    # Kahan's Heron: sort so that x >= y >= z.
    s = np.sort(np.stack([a, b, c], axis=1), axis=1)[:, ::-1]
    x, y, z = s[:, 0], s[:, 1], s[:, 2]
    prod = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z))
    area = 0.25 * np.sqrt(np.maximum(prod, 0.0))
    inradius = 2 * area / (a + b + c)
    Q = 6 / math.sqrt(3) * inradius / x

    def angle(opp, s1, s2):
        return np.degrees(np.arccos(np.clip((s1 ** 2 + s2 ** 2 - opp ** 2) / (2 * s1 * s2), -1, 1)))

    theta = np.minimum(np.minimum(angle(a, b, c), angle(b, c, a)), angle(c, a, b))

    e = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    edges, counts = np.unique(e, axis=0, return_counts=True)
    used = np.unique(F)
    valence = np.bincount(edges.ravel(), minlength=len(V))
    bedges = edges[counts == 1]
    on_boundary = np.zeros(len(V), bool)
    on_boundary[bedges.ravel()] = True
    regular = np.where(on_boundary, valence == 4, valence == 6)[used]

    parent = list(range(len(V)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    for u, v in bedges:
        parent[find(u)] = find(v)
    loops = len({find(int(v)) for v in np.unique(bedges)}) if len(bedges) else 0

    diag = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    cross = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    return {
        "vertices": len(used),
        "triangles": len(F),
        "Qmin": Q.min(),
        "Qavg": Q.mean(),
        "theta_min": theta.min(),
        "theta_min_avg": theta.mean(),
        "pct_theta_lt_30": 100.0 * np.mean(theta < 30),
        "regular_vertex_pct": 100.0 * regular.mean(),
        "irregular_vertices": int((~regular).sum()),
        "boundary_loops": loops,
        "nonmanifold_edges": int((counts > 2).sum()),
        "euler": len(used) - len(edges) + len(F),
        "degenerate_triangles": int((cross <= 1e-12 * diag * diag).sum()),
    }


def srmesh_stats(*args):
    out = subprocess.run([BINARY, "stats", *args, "--json"], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)


class StatsAgainstNumpy(unittest.TestCase):
    KEYS = ["vertices", "triangles", "Qmin", "Qavg", "theta_min", "theta_min_avg",
            "pct_theta_lt_30", "regular_vertex_pct", "irregular_vertices", "boundary_loops",
            "nonmanifold_edges", "euler", "degenerate_triangles"]

    def check(self, name):
        got = srmesh_stats(os.path.join(DATA, name))
        self.assertEqual(list(got.keys()), self.KEYS)
        want = stats_numpy(*read_mesh(name))
        for k in self.KEYS:
            if isinstance(got[k], int):
                self.assertEqual(got[k], want[k], f"{name}: {k}")
            else:
                self.assertLessEqual(abs(got[k] - want[k]), 1e-3,
                                     f"{name}: {k} srmesh {got[k]} numpy {want[k]}")
        return got

    def test_fandisk(self):
        got = self.check("fandisk.obj")
        self.assertEqual(got["euler"], 2)

    def test_rocker_arm(self):
        got = self.check("rocker_arm.obj")
        self.assertEqual(got["euler"], 0)  # genus 1

    def test_bunny_lowres(self):
        got = self.check("bunny_lowres.ply")
        self.assertEqual(got["boundary_loops"], 0)

    def test_with_boundaries(self):
        self.assertEqual(self.check("camelhead.ply")["boundary_loops"], 1)
        self.assertEqual(self.check("elephant_with_holes.ply")["boundary_loops"], 106)

    def test_degenerate(self):
        self.assertEqual(self.check("degtri_sliding.ply")["degenerate_triangles"], 4)

    def test_translated_copy_hausdorff(self):
        # For any surface and its translate by t, the Hausdorff distance is |t|: the vertex
        # extreme in the direction of t is |t| away from the original, and no point is farther.
        V, F = read_obj(os.path.join(DATA, "fandisk.obj"))
        diag = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
        t = np.array([0.3, -0.5, 0.8])
        t *= 0.005 * diag / np.linalg.norm(t)
        with tempfile.TemporaryDirectory() as d:
            moved = os.path.join(d, "moved.obj")
            with open(moved, "w") as f:
                for p in V + t:
                    f.write("v %.17g %.17g %.17g\n" % tuple(p))
                for tri in F:
                    f.write("f %d %d %d\n" % tuple(tri + 1))
            got = srmesh_stats(moved, "--ref", os.path.join(DATA, "fandisk.obj"))
        self.assertAlmostEqual(got["hausdorff_pct_diag"], 0.5, delta=1e-4)
        self.assertGreater(got["rms_pct_diag"], 0.0)
        self.assertLess(got["rms_pct_diag"], 0.5)


if __name__ == "__main__":
    unittest.main()
