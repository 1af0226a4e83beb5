"""vtkSRRemesher from Python: the whole method in one filter, the same mesh as `srmesh remesh`."""
import os
import subprocess
import tempfile
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from srmesh import vtkSRRemesher

DATA = os.environ.get("SRMESH_TESTING_DATA", os.path.join(os.path.dirname(__file__), "..", "..",
                                                            "testing_data"))
BINARY = os.environ.get("SRMESH_BINARY", "srmesh")


def points_and_triangles(mesh):
    pts = vtk_to_numpy(mesh.GetPoints().GetData())
    tris = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return pts, tris


def sphere_remesher():
    """A UV sphere of 40 x 40 and a remesher with 30 sites after it."""
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(40)
    sphere.SetPhiResolution(40)
    remesher = vtkSRRemesher()
    remesher.SetInputConnection(sphere.GetOutputPort())
    remesher.SetNumberOfSites(30)
    return sphere, remesher


class Remesher(unittest.TestCase):
    def test_same_mesh_as_the_command_line(self):
        path = os.path.join(DATA, "kitten.ply")
        reader = vtkPLYReader()
        reader.SetFileName(path)
        remesher = vtkSRRemesher()
        remesher.SetInputConnection(reader.GetOutputPort())
        remesher.SetTargetVertices(1500)
        remesher.Update()
        out = remesher.GetOutput()
        self.assertLess(abs(out.GetNumberOfPoints() - 1500), 0.15 * 1500)
        self.assertIsNotNone(out.GetCellData().GetArray("SegmentId"))
        self.assertGreaterEqual(remesher.GetNumberOfFullRuns(), 1)
        self.assertLessEqual(remesher.GetNumberOfFullRuns(), 3)

        with tempfile.TemporaryDirectory() as tmp:
            cli_out = os.path.join(tmp, "kitten.vtp")
            subprocess.run([BINARY, "remesh", path, "--target-vertices", "1500", "-o", cli_out,
                            "--quiet"], check=True, capture_output=True)
            r = vtkXMLPolyDataReader()
            r.SetFileName(cli_out)
            r.Update()
            p_cli, t_cli = points_and_triangles(r.GetOutput())
        p_f, t_f = points_and_triangles(out)
        self.assertEqual(p_f.shape, p_cli.shape)
        self.assertTrue(np.array_equal(t_f, t_cli), "same triangles")
        self.assertTrue(np.array_equal(p_f, p_cli), "same points, bit for bit")

    def test_semi_regular_output_and_base_mesh(self):
        """Connectivity semi-regular: port 1 is the base mesh, port 0 its 1-to-4 split with
        ParentEdge, and the same mesh as `srmesh remesh --connectivity semi-regular`."""
        path = os.path.join(DATA, "eight.ply")
        reader = vtkPLYReader()
        reader.SetFileName(path)
        remesher = vtkSRRemesher()
        remesher.SetInputConnection(reader.GetOutputPort())
        remesher.SetTargetVertices(300)
        remesher.SetConnectivityToSemiRegular()
        remesher.Update()
        out, base = remesher.GetOutput(), remesher.GetBaseMesh()
        self.assertGreater(base.GetNumberOfPolys(), 0)
        self.assertEqual(out.GetNumberOfPolys(), 4 * base.GetNumberOfPolys())
        p_out, t_out = points_and_triangles(out)
        p_base, t_base = points_and_triangles(base)
        nb = base.GetNumberOfPoints()
        self.assertTrue(np.array_equal(p_out[:nb], p_base), "the base points come first")
        parent = vtk_to_numpy(out.GetPointData().GetArray("ParentEdge"))
        self.assertTrue((parent[:nb] == -1).all())
        edges = {tuple(sorted(e)) for t in t_base for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))}
        self.assertEqual({tuple(sorted(p)) for p in parent[nb:]}, edges,
                         "one new point on every base edge")
        with tempfile.TemporaryDirectory() as tmp:
            cli_out = os.path.join(tmp, "cli.vtp")
            subprocess.run([BINARY, "remesh", path, "--target-vertices", "300", "-o", cli_out,
                            "--connectivity", "semi-regular", "--quiet"], check=True,
                           capture_output=True)
            r = vtkXMLPolyDataReader()
            r.SetFileName(cli_out)
            r.Update()
            p_cli, t_cli = points_and_triangles(r.GetOutput())
        self.assertTrue(np.array_equal(t_out, t_cli), "same triangles")
        self.assertTrue(np.array_equal(p_out, p_cli), "same points, bit for bit")

    def test_defaults_are_the_cores(self):
        r = vtkSRRemesher()
        self.assertEqual(r.GetTargetVertices(), 0)
        self.assertEqual(r.GetNumberOfSites(), 0)
        self.assertEqual(r.GetLevels(), 1)
        self.assertEqual(r.GetLloydIterations(), 15)
        self.assertEqual(r.GetSeed(), 1)
        self.assertAlmostEqual(r.GetSnapThreshold(), 0.008)
        self.assertAlmostEqual(r.GetPinThreshold(), 0.009)
        self.assertAlmostEqual(r.GetFeatureAngle(), 45.0)
        self.assertEqual(r.GetPreserveFeatures(), 1)
        self.assertEqual(r.GetNumberOfThreads(), 0)

    def test_every_thread_count_gives_the_same_mesh(self):
        meshes = []
        for threads in (1, 2):
            _, remesher = sphere_remesher()
            remesher.SetNumberOfThreads(threads)
            remesher.Update()
            out = remesher.GetOutput()
            points = [out.GetPoint(i) for i in range(out.GetNumberOfPoints())]
            cells = out.GetPolys().GetConnectivityArray()
            meshes.append((points, [cells.GetValue(i) for i in range(cells.GetNumberOfValues())]))
        self.assertGreater(len(meshes[0][0]), 0)
        self.assertEqual(meshes[0], meshes[1])

    def test_chains_after_a_source_with_progress_and_stages(self):
        sphere, remesher = sphere_remesher()
        remesher.KeepStagesOn()
        seen = []
        remesher.AddObserver(vtkCommand.ProgressEvent,
                             lambda o, e: seen.append((o.GetProgressText(), o.GetProgress())))
        remesher.Update()
        out = remesher.GetOutput()
        self.assertGreater(out.GetNumberOfPolys(), 0)
        stages = {s for s, _ in seen}
        for stage in ("clean", "curvature", "segmentation", "patches", "fitting", "stitching"):
            self.assertIn(stage, stages)
        fractions = [f for _, f in seen]
        self.assertEqual(fractions, sorted(fractions), "progress never goes back")
        for name in ("clean", "curvature", "segments", "patches", "submeshes"):
            self.assertIsNotNone(remesher.GetStageOutput(name), name)
        self.assertIsNone(remesher.GetStageOutput("nothing"))
        seg = remesher.GetStageOutput("segments")
        self.assertIsNotNone(seg.GetPointData().GetArray("SegmentId"))
        self.assertGreaterEqual(remesher.GetNumberOfSegments(), 30)

    def test_abort_stops_the_run(self):
        sphere, remesher = sphere_remesher()

        def stop(o, e):
            if o.GetProgressText() == "segmentation":
                o.SetAbortExecute(1)
        remesher.AddObserver(vtkCommand.ProgressEvent, stop)
        errors = []
        remesher.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
        remesher.Update()
        self.assertEqual(remesher.GetOutput().GetNumberOfPoints(), 0)
        self.assertTrue(errors, "an aborted run reports an error")


if __name__ == "__main__":
    unittest.main()
