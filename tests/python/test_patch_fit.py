"""vtkSRPatchBuilder and vtkSRSubdivisionFit from Python on a sphere labelled by nearest site."""
import math
import sys

import vtk
from vtk.util import numpy_support as ns
import numpy as np

from srmesh import vtkSRPatchBuilder, vtkSRSubdivisionFit


def main():
    sphere = vtk.vtkSphereSource()
    sphere.SetThetaResolution(80)
    sphere.SetPhiResolution(80)
    sphere.SetRadius(1.0)
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(sphere.GetOutputPort())
    clean.Update()
    mesh = clean.GetOutput()
    pts = ns.vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    # 30 sites by farthest-point sampling (Euclidean), then nearest-site labels.
    sites = [0]
    d = np.linalg.norm(pts - pts[0], axis=1)
    while len(sites) < 30:
        far = int(np.argmax(d))
        sites.append(far)
        d = np.minimum(d, np.linalg.norm(pts - pts[far], axis=1))
    dist = np.stack([np.linalg.norm(pts - pts[s], axis=1) for s in sites])
    label = np.argmin(dist, axis=0).astype(np.int32)
    seg_id = ns.numpy_to_vtk(label, deep=True)
    seg_id.SetName("SegmentId")
    mesh.GetPointData().AddArray(seg_id)
    site_ids = ns.numpy_to_vtk(np.array(sites, dtype=np.int32), deep=True)
    site_ids.SetName("SiteVertexId")
    mesh.GetFieldData().AddArray(site_ids)

    patches = vtkSRPatchBuilder()
    patches.SetInputData(mesh)
    patches.Update()
    layout = patches.GetOutput()
    seg = ns.vtk_to_numpy(layout.GetCellData().GetArray("SegmentId"))
    tri_seg = seg[seg >= 0]
    sides = np.bincount(tri_seg)
    assert len(sides) == 30, len(sides)
    assert sides.min() >= 3, sides
    print("corners per patch:", np.bincount(sides))

    fit = vtkSRSubdivisionFit()
    fit.SetInputConnection(0, patches.GetOutputPort())
    fit.SetInputData(1, mesh)
    fit.SetLevels(2)
    fit.Update()
    out = fit.GetOutput()
    cell_seg = ns.vtk_to_numpy(out.GetCellData().GetArray("SegmentId"))
    assert np.array_equal(np.bincount(cell_seg), sides * 16)
    err = ns.vtk_to_numpy(out.GetFieldData().GetArray("SegmentFitError"))
    off = ns.vtk_to_numpy(out.GetFieldData().GetArray("SegmentFitErrorOffsets"))
    assert len(off) == 31
    for s in range(30):
        e = err[off[s]:off[s + 1]]
        assert np.all(np.diff(e) <= 0), e
    whole = ns.vtk_to_numpy(out.GetFieldData().GetArray("FitError"))
    assert len(whole) == max(np.diff(off)), (len(whole), off)
    assert np.all(np.diff(whole) <= 0), whole
    assert whole[-1] < whole[0], whole
    r = np.linalg.norm(ns.vtk_to_numpy(out.GetPoints().GetData()), axis=1)
    rms = math.sqrt(np.mean((r - 1.0) ** 2))
    print("rms radius error", rms)
    assert rms < 2e-3, rms
    for name in ("CornerId", "ArcId", "ArcParam"):
        assert out.GetPointData().GetArray(name) is not None, name
    return 0


if __name__ == "__main__":
    sys.exit(main())
