"""srmesh segment (CLI) and vtkSRSegmentation from Python: arrays, exit codes, messages."""
import os
import subprocess
import sys
import tempfile
import unittest

import vtk
from srmesh import vtkSRSegmentation

BINARY = os.environ["SRMESH_BINARY"]
DATA = os.environ["SRMESH_TESTING_DATA"]


def run(*args):
    return subprocess.run([BINARY, "segment", *args], capture_output=True, text=True)


class SegmentCommand(unittest.TestCase):
    def test_help(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("--sites M", r.stdout)
        self.assertIn("--density-floor", r.stdout)

    def test_segment_writes_arrays(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "kitten_seg.vtp")
            r = run(os.path.join(DATA, "kitten.ply"), "-o", out, "--sites", "80",
                    "--lloyd-iterations", "5", "--seed", "3")
            self.assertEqual(r.returncode, 0, r.stderr)
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(out)
            reader.Update()
            mesh = reader.GetOutput()
            pd = mesh.GetPointData()
            for name in ("SegmentId", "GeodesicDistance", "VertexType", "Curvature_Density"):
                self.assertIsNotNone(pd.GetArray(name), name)
            self.assertIsNotNone(mesh.GetCellData().GetArray("FaceType"))
            sites = mesh.GetFieldData().GetArray("SiteVertexId")
            self.assertEqual(sites.GetClassName(), "vtkIdTypeArray")
            self.assertGreaterEqual(sites.GetNumberOfTuples(), 80)
            seg = pd.GetArray("SegmentId")
            for i in range(sites.GetNumberOfTuples()):
                self.assertEqual(seg.GetValue(sites.GetValue(i)), i)
            self.assertEqual(mesh.GetFieldData().GetArray("LloydEnergy").GetNumberOfTuples(), 5)

    def test_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "x.vtp")
            r = run(os.path.join(DATA, "eight.ply"), "-o", out)
            self.assertEqual(r.returncode, 2)
            self.assertIn("--sites M is required", r.stderr)
            r = run(os.path.join(DATA, "eight.ply"), "-o", out, "--sites", "0")
            self.assertEqual(r.returncode, 2)
            # More sites than vertices is a bad parameter for this mesh: exit 2, as in remesh.
            r = run(os.path.join(DATA, "eight.ply"), "-o", out, "--sites", "1000")
            self.assertEqual(r.returncode, 2)
            self.assertEqual(r.stderr.strip().splitlines()[-1],
                             "srmesh: error: segmentation: 1000 sites requested but the mesh "
                             "has only 315 used vertices")
            self.assertFalse(os.path.exists(out))


class SegmentationFilter(unittest.TestCase):
    def test_parameters(self):
        f = vtkSRSegmentation()
        self.assertEqual(f.GetNumberOfSites(), 100)
        self.assertEqual(f.GetLloydIterations(), 15)
        self.assertEqual(f.GetDensityFloor(), 2.0)
        f.SetDensityModeToPaper()
        self.assertEqual(f.GetDensityMode(), vtkSRSegmentation.DENSITY_PAPER)
        f.SetNumberOfSites(0)
        self.assertEqual(f.GetNumberOfSites(), 1)

    def test_filter_on_sphere(self):
        src = vtk.vtkSphereSource()
        src.SetThetaResolution(40)
        src.SetPhiResolution(40)
        f = vtkSRSegmentation()
        f.SetInputConnection(src.GetOutputPort())
        f.SetNumberOfSites(30)
        f.Update()
        out = f.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), src.GetOutput().GetNumberOfPoints())
        types = out.GetCellData().GetArray("FaceType").GetRange()
        self.assertGreaterEqual(types[0], 1)
        self.assertLessEqual(types[1], 3)


if __name__ == "__main__":
    unittest.main()
