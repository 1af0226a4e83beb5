"""The plugin in pvpython: it loads, every filter is in paraview.simple, SRRemesher on kitten.ply
gives the points and triangles of `srmesh remesh` with the same settings, the stage chain runs
with its extra inputs and the optional reference, and a bad parameter is a ParaView error
message (in a child pvpython), not a crash."""
import os
import subprocess
import sys
import tempfile

import numpy as np
from paraview import servermanager
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

PLUGIN = os.environ["SRMESH_PLUGIN"]
DATA = os.environ["SRMESH_TESTING_DATA"]
BINARY = os.environ.get("SRMESH_BINARY", "")  # empty: no srmesh build, no comparison
KITTEN = os.path.join(DATA, "kitten.ply")

simple.LoadPlugin(PLUGIN, remote=False)  # adds the filters to paraview.simple
names = ["SRRemesher", "SRClean", "SRCurvature", "SRSegmentation", "SRPatchBuilder",
         "SRSubdivisionFit", "SRStitcher", "SRMeshQuality"]
for name in names:
    assert hasattr(simple, name), "paraview.simple has no " + name
print("plugin loaded:", ", ".join(names))


def arrays(polydata):
    points = vtk_to_numpy(polydata.GetPoints().GetData()).astype(np.float64)
    polys = polydata.GetPolys()
    assert polys.IsHomogeneous() == 3, "not a triangle mesh"
    return points, vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)


# The whole method against the program.
reader = simple.PLYReader(FileNames=[KITTEN])
remesher = simple.SRRemesher(Input=reader, TargetVertices=1500)
points, tris = arrays(servermanager.Fetch(remesher))
assert len(points) > 1000 and len(tris) > 2000, (len(points), len(tris))
if BINARY and os.path.exists(BINARY):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "kitten.vtp")
        subprocess.run([BINARY, "remesh", KITTEN, "-o", out, "--target-vertices", "1500",
                        "--quiet"], check=True)
        r = vtkXMLPolyDataReader()
        r.SetFileName(out)
        r.Update()
        ref_points, ref_tris = arrays(r.GetOutput())
    assert points.shape == ref_points.shape, (points.shape, ref_points.shape)
    assert np.array_equal(tris, ref_tris), "triangles differ from srmesh remesh"
    assert np.array_equal(points, ref_points), "points differ from srmesh remesh"
    print("SRRemesher = srmesh remesh: %d points, %d triangles" % (len(points), len(tris)))
else:
    print("no srmesh build: SRRemesher gave %d points, %d triangles (not compared)"
          % (len(points), len(tris)))

# The stage chain: the extra inputs of the fit and the stitcher, the optional reference.
clean = simple.SRClean(Input=reader)
curv = simple.SRCurvature(Input=clean)
seg = simple.SRSegmentation(Input=curv, NumberOfSites=125)
patches = simple.SRPatchBuilder(Input=seg)
fit = simple.SRSubdivisionFit(Patches=patches, Surface=seg, Levels=1)
stitch = simple.SRStitcher(Submeshes=fit, Patches=patches, Surface=seg)
quality = simple.SRMeshQuality(Input=stitch, Reference=reader)
q = servermanager.Fetch(quality)
fd = q.GetFieldData()
qavg = fd.GetArray("Qavg").GetValue(0)
assert 0.7 < qavg <= 1.0, qavg
assert fd.GetArray("hausdorff_pct_diag") is not None, "the reference input was not used"
assert q.GetCellData().GetArray("Quality") is not None
alone = servermanager.Fetch(simple.SRMeshQuality(Input=stitch))
assert alone.GetFieldData().GetArray("hausdorff_pct_diag") is None
print("stage chain: %d points, Qavg %.3f, Hausdorff %.2f%%"
      % (q.GetNumberOfPoints(), qavg, fd.GetArray("hausdorff_pct_diag").GetValue(0)))

# A bad parameter: a vertex target far above what one level gives. The child must end normally
# with the filter's message on stderr and an empty output.
child = """
from paraview import simple, servermanager
simple.LoadPlugin(%r, remote=False)
r = simple.SRRemesher(Input=simple.PLYReader(FileNames=[%r]), TargetVertices=10000000)
print('points', servermanager.Fetch(r).GetNumberOfPoints())
""" % (PLUGIN, KITTEN)
run = subprocess.run([os.environ["SRMESH_PVPYTHON"], "-c", child],
                     capture_output=True, text=True)
assert run.returncode == 0, (run.returncode, run.stderr[-2000:])
assert "vtkSRRemesher" in run.stderr and "far above" in run.stderr, run.stderr[-2000:]
assert "points 0" in run.stdout, run.stdout
print("bad parameter: the filter's message, exit 0, empty output")
print("ok")
