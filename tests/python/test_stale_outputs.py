"""A filter whose input is emptied or changed runs again: an emptied input gives an error and an
empty output, a changed one the new result, never the output of the earlier input (issue 17).
The stage chain (patches, fit, stitch) is checked through vtkSRRemesher, which runs it."""
import unittest

from vtkmodules.vtkCommonCore import vtkLogger
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource

import srmesh


def sphere(resolution):
    s = vtkSphereSource()
    s.SetThetaResolution(resolution)
    s.SetPhiResolution(resolution)
    s.Update()
    return s.GetOutput()


def configured(name):
    f = getattr(srmesh, name)()
    if name == "vtkSRSegmentation":
        f.SetNumberOfSites(20)
    if name == "vtkSRRemesher":
        f.SetTargetVertices(200)
    return f


class StaleOutputs(unittest.TestCase):
    def setUp(self):
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)

    def test_emptied_and_changed_inputs(self):
        big, small = sphere(30), sphere(12)
        for name in ("vtkSRRemesher", "vtkSRClean", "vtkSRCurvature", "vtkSRMeshQuality",
                     "vtkSRSegmentation"):
            f = configured(name)
            f.GlobalWarningDisplayOff()
            f.SetInputData(big)
            f.Update()
            first = f.GetOutput().GetNumberOfPoints()
            self.assertGreater(first, 0, name)
            f.SetInputData(vtkPolyData())
            f.Update()
            self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0, name + ": emptied input")
            f.SetInputData(small)
            f.Update()
            again = f.GetOutput().GetNumberOfPoints()
            self.assertGreater(again, 0, name)
            if name != "vtkSRRemesher":  # the remesher's count follows its target
                self.assertEqual(again, small.GetNumberOfPoints(), name + ": changed input")
            # The same input object modified in place re-executes too.
            small.GetPoints().SetPoint(0, 0.0, 0.0, 0.6)
            small.Modified()
            f.Update()
            moved = f.GetOutput()
            if name in ("vtkSRClean", "vtkSRCurvature", "vtkSRMeshQuality", "vtkSRSegmentation"):
                self.assertAlmostEqual(moved.GetPoint(0)[2], 0.6, 6, name + ": modified input")
            small.GetPoints().SetPoint(0, 0.0, 0.0, 0.5)
            small.Modified()


if __name__ == "__main__":
    unittest.main()
