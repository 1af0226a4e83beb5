"""`srmesh compare` (issue 6): rows, keys, vertex counts, the ordering the paper reports (srmesh's
Qavg above QEM's, srmesh's regular-vertex share above every peer's), the histogram PNG and the
exit codes of bad usage. One compare run on kitten at 500 vertices (a few seconds)."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

DATA = os.environ["SRMESH_TESTING_DATA"]
BINARY = os.environ["SRMESH_BINARY"]
KEYS = {"method", "vertices", "Qmin", "Qavg", "theta_min", "theta_min_avg", "pct_theta_lt_30",
        "regular_vertex_pct", "hausdorff_pct_diag", "rms_pct_diag", "folded_triangles_pct",
        "seconds"}
TARGET = 500


def cgal_built():
    cache = os.path.join(os.environ.get("SRMESH_BUILD_DIR", ""), "CMakeCache.txt")
    try:
        with open(cache) as f:
            return any(l.startswith("CGAL_DIR:") and "NOTFOUND" not in l for l in f)
    except OSError:
        return None


class CompareTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.png = os.path.join(cls.tmp, "hist.png")
        cls.out_dir = os.path.join(cls.tmp, "meshes")
        cls.proc = subprocess.run(
            [BINARY, "compare", os.path.join(DATA, "kitten.ply"), "--target-vertices",
             str(TARGET), "--json", "--histogram", cls.png, "--out-dir", cls.out_dir],
            capture_output=True, text=True, timeout=120)
        cls.rows = json.loads(cls.proc.stdout) if cls.proc.returncode == 0 else []
        cls.by = {r["method"]: r for r in cls.rows}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_exit_and_rows(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        expected = ["srmesh", "qem", "cvt_clustering"]
        if cgal_built() is not False:
            expected.insert(2, "cgal_isotropic")
        self.assertEqual([r["method"] for r in self.rows], expected)

    def test_exact_keys(self):
        for r in self.rows:
            self.assertEqual(set(r), KEYS, r["method"])
            for k in KEYS - {"method"}:
                self.assertIsInstance(r[k], (int, float), (r["method"], k))
            self.assertGreater(r["seconds"], 0.0)
            self.assertTrue(0.0 <= r["Qmin"] <= r["Qavg"] <= 1.0, r)
            self.assertTrue(0.0 < r["theta_min"] <= r["theta_min_avg"] <= 60.0 + 1e-9, r)

    def test_vertex_counts_near_target(self):
        srm = self.by["srmesh"]["vertices"]
        self.assertLess(abs(srm - TARGET), 0.1 * TARGET)
        for r in self.rows:  # the peers are calibrated to srmesh's count
            self.assertLess(abs(r["vertices"] - srm), 0.03 * srm, r["method"])

    def test_paper_ordering(self):
        self.assertGreater(self.by["srmesh"]["Qavg"], self.by["qem"]["Qavg"])
        for r in self.rows:
            if r["method"] != "srmesh":
                self.assertGreater(self.by["srmesh"]["regular_vertex_pct"],
                                   r["regular_vertex_pct"], r["method"])

    def test_same_numbers_as_stats(self):
        # The qem row's statistics equal `srmesh stats OUT --ref IN` of the kept mesh.
        out = subprocess.run([BINARY, "stats", os.path.join(self.out_dir, "qem.vtp"), "--ref",
                              os.path.join(DATA, "kitten.ply"), "--json"],
                             capture_output=True, text=True, check=True)
        stats = json.loads(out.stdout)
        for k in KEYS - {"method", "seconds"}:
            self.assertAlmostEqual(stats[k], self.by["qem"][k], places=6, msg=k)

    def test_out_dir_meshes(self):
        for r in self.rows:
            path = os.path.join(self.out_dir, r["method"] + ".vtp")
            self.assertTrue(os.path.isfile(path), path)

    def test_histogram_not_blank(self):
        reader = vtk.vtkPNGReader()
        reader.SetFileName(self.png)
        reader.Update()
        img = reader.GetOutput()
        w, h, _ = img.GetDimensions()
        self.assertGreaterEqual((w, h), (400, 300))
        px = vtk_to_numpy(img.GetPointData().GetScalars()).astype(float)
        self.assertGreater(px.var(), 100.0)
        # Coloured line pixels (the series), not only the grey axes and text.
        rgb = px[:, :3]
        self.assertGreater(int(((rgb.max(axis=1) - rgb.min(axis=1)) > 80).sum()), 500)


class CompareUsageTest(unittest.TestCase):
    def run_cli(self, *args):
        return subprocess.run([BINARY, "compare"] + list(args), capture_output=True, text=True,
                              timeout=60)

    def test_help(self):
        p = self.run_cli("--help")
        self.assertEqual(p.returncode, 0)
        self.assertIn("not the calibration runs", p.stdout)
        self.assertIn("--target-vertices", p.stdout)

    def test_bad_usage(self):
        kitten = os.path.join(DATA, "kitten.ply")
        self.assertEqual(self.run_cli().returncode, 2)
        self.assertEqual(self.run_cli(kitten, "--target-vertices", "2").returncode, 2)
        self.assertEqual(self.run_cli(kitten, "--methods", "acvd").returncode, 2)
        p = self.run_cli(kitten, "--bogus")
        self.assertEqual(p.returncode, 2)
        self.assertTrue(p.stderr.startswith("srmesh: error:"), p.stderr)

    def test_missing_input(self):
        self.assertEqual(self.run_cli(os.path.join(DATA, "no_such_mesh.ply")).returncode, 3)

    def test_methods_subset_json(self):
        p = self.run_cli(os.path.join(DATA, "kitten.ply"), "--methods", "qem", "--target-vertices",
                         "800", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = json.loads(p.stdout)
        self.assertEqual([r["method"] for r in rows], ["qem"])
        self.assertEqual(set(rows[0]), KEYS)
        self.assertLessEqual(abs(rows[0]["vertices"] - 800), 8)


if __name__ == "__main__":
    unittest.main()
