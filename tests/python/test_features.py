"""Feature preservation (sharp creases) from Python and on the command line (issue #5)."""
import json
import os
import subprocess
import tempfile
import unittest

from srmesh import vtkSRStitcher

DATA = os.environ["SRMESH_TESTING_DATA"]
BINARY = os.environ["SRMESH_BINARY"]


class StitcherOptions(unittest.TestCase):
    def test_defaults_and_print(self):
        s = vtkSRStitcher()
        self.assertTrue(s.GetPreserveFeatures())
        self.assertEqual(s.GetFeatureAngle(), 45.0)
        s.PreserveFeaturesOff()
        s.SetFeatureAngle(500.0)  # clamped
        self.assertFalse(s.GetPreserveFeatures())
        self.assertEqual(s.GetFeatureAngle(), 179.0)
        text = str(s)
        self.assertIn("PreserveFeatures: Off", text)
        self.assertIn("FeatureAngle: 179", text)


class RemeshFandisk(unittest.TestCase):
    def remesh(self, d, name, *extra):
        out = os.path.join(d, name + ".vtp")
        stats = os.path.join(d, name + ".json")
        p = subprocess.run([BINARY, "remesh", os.path.join(DATA, "fandisk.obj"), "-o", out,
                            "--target-vertices", "1942", "--stats", stats, "--quiet", *extra],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(stats) as f:
            return json.load(f)

    def test_creases_are_kept(self):
        with tempfile.TemporaryDirectory() as d:
            on = self.remesh(d, "on")
            off = self.remesh(d, "off", "--no-features")
        # Measured 0.832 / 20.4 / 1.6 % / 84 % / 0.84 % with features, 0.805 / 13.4 / 9.8 % /
        # 91 % / 1.21 % without (docs/features.md); margins for the other stages' changes.
        self.assertGreaterEqual(on["theta_min"], 10.0)
        self.assertLessEqual(on["pct_theta_lt_30"], 2.5)
        self.assertLessEqual(on["hausdorff_pct_diag"], 1.2)
        self.assertGreaterEqual(on["Qavg"], 0.82)
        self.assertGreaterEqual(on["regular_vertex_pct"], 75.0)
        self.assertEqual(on["nonmanifold_edges"], 0)
        self.assertEqual(on["euler"], 2)
        self.assertLess(on["pct_theta_lt_30"], off["pct_theta_lt_30"])
        self.assertLess(on["hausdorff_pct_diag"], off["hausdorff_pct_diag"])

    def test_bad_angle(self):
        p = subprocess.run([BINARY, "remesh", os.path.join(DATA, "fandisk.obj"), "-o",
                            "/tmp/never-written.vtp", "--feature-angle", "0.5"],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--feature-angle must be in [1", p.stderr)


if __name__ == "__main__":
    unittest.main()
