"""vtkSRClean from Python and `srmesh clean` on the command line."""
import os
import subprocess
import sys
import tempfile
import unittest

import vtk
from srmesh import vtkSRClean

DATA = os.environ["SRMESH_TESTING_DATA"]
BINARY = os.environ["SRMESH_BINARY"]


class CleanFilter(unittest.TestCase):
    def test_cubes_sharing_a_vertex(self):
        r = vtk.vtkOBJReader()
        r.SetFileName(os.path.join(DATA, "cubes_complex_vertex.obj"))
        c = vtkSRClean()
        c.SetInputConnection(r.GetOutputPort())
        self.assertEqual(c.GetMinimumComponentFaces(), 10)
        self.assertTrue(c.GetOrient())
        c.SetWeldTolerance(0.0)
        c.OrientOn()
        c.Update()
        self.assertEqual(c.GetNumberOfNonManifoldVertices(), 1)
        self.assertEqual(c.GetNumberOfSplitVertices(), 1)
        self.assertEqual(c.GetNumberOfComponents(), 2)
        self.assertEqual(c.GetOutput().GetNumberOfPoints(), 16)
        self.assertEqual(c.GetOutput().GetNumberOfPolys(), 24)


class CleanCommand(unittest.TestCase):
    def test_truck(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "truck.vtp")
            p = subprocess.run([BINARY, "clean", os.path.join(DATA, "truck.obj"), "-o", out],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            lines = p.stderr.splitlines()
            self.assertIn("clean: split 54 non-manifold edges and 119 non-manifold vertices "
                          "(93 vertex copies added)", lines)
            self.assertIn("clean: warning: dropped 20 components with fewer than 10 triangles "
                          "(87 triangles)", lines)
            self.assertEqual(lines[-1], "clean: 2956 points, 4770 triangles in; "
                                        "2944 points, 4683 triangles out")
            r = vtk.vtkXMLPolyDataReader()
            r.SetFileName(out)
            r.Update()
            self.assertEqual(r.GetOutput().GetNumberOfPolys(), 4683)

    def test_clean_input_has_nothing_to_fix(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "cow.ply")
            p = subprocess.run([BINARY, "clean", os.path.join(DATA, "elephant_with_holes.ply"),
                                "-o", out, "--min-component-faces", "1"],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("clean: welded 65 vertices", p.stderr)

    def test_bad_option(self):
        p = subprocess.run([BINARY, "clean", os.path.join(DATA, "cow.obj"), "-o", "/tmp/x.ply",
                            "--weld-tolerance", "2"], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stderr.strip(),
                         "srmesh: error: --weld-tolerance must be in [0.000000, 0.100000], got 2")


if __name__ == "__main__":
    unittest.main()
