"""Randomised full-pipeline test (issue 7): small meshes perturbed with faces deleted, vertices
duplicated (faces moved onto copies: unwelded seams and pinched vertices) and coordinates
jittered, seeded, through `srmesh remesh`. Every run must end without a signal within 120 s and
either exit 0 with a valid output mesh that has the Euler characteristic and the number of
boundary loops of the cleaned input (`srmesh clean`), or exit with a clean error (one
`srmesh: error:` line, no output file). The checks are those of test_robustness.py.

SRMESH_RANDOM_VARIANTS overrides the number of variants (default 24).
"""
import concurrent.futures
import os
import shutil
import sys
import tempfile
import time
import unittest

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_robustness as rb  # noqa: E402


def eight():
    r = vtk.vtkPLYReader()
    r.SetFileName(os.path.join(rb.DATA, "eight.ply"))
    r.Update()
    pd = r.GetOutput()
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
    faces = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    return pts, faces


def perturb(pts, faces, rng):
    pts = pts.copy()
    faces = faces.copy()
    edge = np.mean(np.linalg.norm(pts[faces[:, 0]] - pts[faces[:, 1]], axis=1))
    # Faces deleted: 0..15%, sometimes a whole cluster (a hole) around one face.
    keep = rng.random(len(faces)) >= rng.uniform(0.0, 0.15)
    if rng.random() < 0.4:
        centre = pts[faces[rng.integers(len(faces))]].mean(axis=0)
        radius = rng.uniform(1.0, 4.0) * edge
        keep &= np.linalg.norm(pts[faces].mean(axis=1) - centre, axis=1) > radius
    faces = faces[keep]
    # Vertices duplicated: some faces use an exact copy of one of their corners.
    n_dup = int(rng.integers(0, max(2, len(pts) // 10)))
    for _ in range(n_dup):
        f = int(rng.integers(len(faces)))
        k = int(rng.integers(3))
        pts = np.vstack([pts, pts[faces[f, k]]])
        faces[f, k] = len(pts) - 1
    # Coordinates jittered: up to 30% of the mean edge length, sometimes a few big spikes.
    pts += rng.normal(0.0, rng.uniform(0.0, 0.3) * edge, pts.shape)
    if rng.random() < 0.3:
        idx = rng.integers(0, len(pts), 3)
        pts[idx] += rng.normal(0.0, 3.0 * edge, (3, 3))
    # Shuffle the face order.
    faces = faces[rng.permutation(len(faces))]
    return pts, faces


def make_variants(n):
    bases = [("icosphere", rb.icosphere(2)), ("torus", rb.torus()), ("eight", eight())]
    writers = [(rb.write_obj, "obj"), (rb.write_ply_binary, "ply"), (rb.write_off, "off"),
               (rb.write_stl_binary, "stl")]
    cases = []
    for i in range(n):
        rng = np.random.default_rng(1000 + i)
        name, (pts, faces) = bases[i % len(bases)]
        writer, ext = writers[(i // len(bases)) % len(writers)]
        p, f = perturb(pts, faces, rng)
        target = int(rng.integers(60, 250))
        seed = int(rng.integers(1, 100))

        def make(d, p=p, f=f, writer=writer, ext=ext):
            path = os.path.join(d, "in." + ext)
            writer(path, p, f)
            return path

        cases.append(rb.Case("variant %d: %s, %d of %d faces, %d points (.%s)" % (
            i, name, len(f), len(faces), len(p), ext), make,
            args=["--target-vertices", str(target), "--seed", str(seed), "--lloyd-iterations", "5",
                  "--relax-iterations", "3"], stale=(i % 4 == 0),
            topology="input"))
    return cases


class RandomPipeline(unittest.TestCase):
    def test_perturbed_meshes(self):
        cases = make_variants(int(os.environ.get("SRMESH_RANDOM_VARIANTS", "24")))
        root = tempfile.mkdtemp(prefix="srmesh-random-")
        t0 = time.time()
        try:
            with concurrent.futures.ThreadPoolExecutor(2) as pool:
                results = list(pool.map(lambda c: rb.run_case(c, root), cases))
        finally:
            shutil.rmtree(root, ignore_errors=True)
        path = os.environ.get("SRMESH_RANDOM_TABLE")
        if path:
            with open(path, "w") as f:
                f.write(rb.markdown_table(results))
                f.write("\n%d variants, %.0f s wall\n" % (len(results), time.time() - t0))
        failures = [r for r in results if r["problems"]]
        for r in failures:
            sys.stderr.write("FAIL %s: %s\n  cmd: %s\n  stderr: %s\n" % (
                r["case"].name, "; ".join(r["problems"]), " ".join(r["cmd"]),
                r.get("stderr", "")[-600:]))
        ok = sum(1 for r in results if r.get("code") == 0)
        sys.stderr.write("%d variants (%d remeshed, %d clean errors) in %.0f s\n" % (
            len(results), ok, len(results) - ok - len(failures), time.time() - t0))
        self.assertEqual([r["case"].name for r in failures], [])


if __name__ == "__main__":
    unittest.main()
