"""vtkSRCurvature and vtkSRMeshQuality chained after VTK sources, from Python."""
import math
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkIOPLY import vtkPLYReader

from srmesh import vtkSRCurvature, vtkSRMeshQuality

DATA = os.environ.get("SRMESH_TESTING_DATA", os.path.join(os.path.dirname(__file__), "..", "..",
                                                            "testing_data"))


def sphere(radius=2.0, res=96):
    s = vtkSphereSource()
    s.SetRadius(radius)
    s.SetThetaResolution(res)
    s.SetPhiResolution(res)
    return s


class ErrorCatcher:
    """Collects the messages of the ErrorEvents an algorithm fires."""

    def __init__(self, algorithm):
        self.messages = []

        def on_error(caller, event, calldata):
            self.messages.append(calldata)
        on_error.CallDataType = VTK_STRING
        self._callback = on_error
        algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)


class CurvaturePipeline(unittest.TestCase):
    def test_sphere_source_curvature(self):
        src = sphere(2.0)
        curv = vtkSRCurvature()
        curv.SetInputConnection(src.GetOutputPort())
        curv.Update()
        out = curv.GetOutput()
        pd = out.GetPointData()
        for name in ("Gauss_Curvature", "Mean_Curvature", "Curvature_Density", "Vertex_Area"):
            self.assertIsNotNone(pd.GetArray(name), name)
        self.assertEqual(pd.GetScalars().GetName(), "Curvature_Density")
        K = vtk_to_numpy(pd.GetArray("Gauss_Curvature"))
        H = vtk_to_numpy(pd.GetArray("Mean_Curvature"))
        D = vtk_to_numpy(pd.GetArray("Curvature_Density"))
        A = vtk_to_numpy(pd.GetArray("Vertex_Area"))
        self.assertEqual(len(K), out.GetNumberOfPoints())
        # Radius 2: K = 1/4, H = 1/2 (outward faces: positive H).
        self.assertLess(abs(np.median(K) - 0.25) / 0.25, 0.03)
        self.assertLess(abs(np.median(H) - 0.5) / 0.5, 0.03)
        np.testing.assert_allclose(D, np.abs(K) + np.abs(H), rtol=1e-12, atol=1e-12)
        # The mixed areas tile the surface: their sum is the mesh area (close to 4 pi r^2).
        self.assertLess(abs(A.sum() - 4 * math.pi * 4) / (4 * math.pi * 4), 0.01)

    def test_chain_curvature_then_quality(self):
        src = sphere(1.0, 48)
        curv = vtkSRCurvature()
        curv.SetInputConnection(src.GetOutputPort())
        qual = vtkSRMeshQuality()
        qual.SetInputConnection(curv.GetOutputPort())
        qual.Update()
        out = qual.GetOutput()
        # The point arrays of the curvature stage flow through.
        self.assertIsNotNone(out.GetPointData().GetArray("Curvature_Density"))
        q = vtk_to_numpy(out.GetCellData().GetArray("Quality"))
        a = vtk_to_numpy(out.GetCellData().GetArray("MinAngle"))
        self.assertEqual(len(q), out.GetNumberOfCells())
        self.assertTrue(np.all((q > 0) & (q <= 1 + 1e-12)))
        self.assertTrue(np.all((a > 0) & (a <= 60 + 1e-9)))
        self.assertAlmostEqual(qual.GetQmin(), float(q.min()), places=12)
        self.assertAlmostEqual(qual.GetQavg(), float(q.mean()), places=12)
        self.assertAlmostEqual(qual.GetThetaMin(), float(a.min()), places=10)
        self.assertAlmostEqual(qual.GetPctThetaLt30(), 100.0 * float((a < 30).mean()), places=10)
        self.assertEqual(qual.GetEuler(), 2)
        self.assertEqual(qual.GetBoundaryLoops(), 0)
        fd = out.GetFieldData()
        self.assertAlmostEqual(fd.GetArray("Qavg").GetValue(0), qual.GetQavg(), places=14)
        self.assertEqual(fd.GetArray("euler").GetValue(0), 2)

    def test_reader_and_reference_port(self):
        reader = vtkPLYReader()
        reader.SetFileName(os.path.join(DATA, "bunny_lowres.ply"))
        t = vtkTransform()
        t.Translate(0.0, 0.0, 0.0)
        same = vtkTransformPolyDataFilter()
        same.SetTransform(t)
        same.SetInputConnection(reader.GetOutputPort())
        qual = vtkSRMeshQuality()
        qual.SetInputConnection(same.GetOutputPort())
        qual.SetReferenceConnection(reader.GetOutputPort())
        qual.Update()
        self.assertTrue(qual.GetHasDistance())
        self.assertLess(qual.GetHausdorffPctDiag(), 1e-9)
        self.assertEqual(qual.GetNumberOfTriangles(), 3674)
        # Moved along +z by 1% of the diagonal.
        diag = qual.GetReferenceDiagonal()
        t.Translate(0.0, 0.0, 0.01 * diag)
        same.Modified()
        qual.Update()
        self.assertAlmostEqual(qual.GetHausdorffPctDiag(), 1.0, delta=0.02)
        self.assertLess(qual.GetRmsPctDiag(), 1.0)
        self.assertGreater(qual.GetRmsPctDiag(), 0.1)

    def test_empty_input_reports_error(self):
        for cls in (vtkSRCurvature, vtkSRMeshQuality):
            f = cls()
            errors = ErrorCatcher(f)
            f.SetInputData(vtkPolyData())
            f.Update()
            self.assertEqual(len(errors.messages), 1, cls.__name__)
            self.assertIn("the mesh is empty (0 points, 0 triangles)", errors.messages[0])
            self.assertEqual(f.GetOutput().GetNumberOfCells(), 0)

    def test_parameters(self):
        q = vtkSRMeshQuality()
        self.assertEqual(q.GetDegenerateTolerance(), 1e-12)
        self.assertEqual(q.GetNumberOfSamples(), 0)
        q.SetNumberOfSamples(-5)  # clamped
        self.assertEqual(q.GetNumberOfSamples(), 0)
        q.SetNumberOfThreads(2)
        self.assertEqual(q.GetNumberOfThreads(), 2)


if __name__ == "__main__":
    unittest.main()
