"""pvbatch under Xvfb: the remeshed kitten coloured by Quality, saved as a screenshot."""
import os
import sys

from paraview import simple

out = sys.argv[1]
os.makedirs(os.path.dirname(out), exist_ok=True)
if os.path.exists(out):
    os.remove(out)
simple.LoadPlugin(os.environ["SRMESH_PLUGIN"], remote=False)
reader = simple.PLYReader(FileNames=[os.path.join(os.environ["SRMESH_TESTING_DATA"], "kitten.ply")])
quality = simple.SRMeshQuality(Input=simple.SRRemesher(Input=reader, TargetVertices=1500))
view = simple.CreateView("RenderView")
view.ViewSize = [800, 600]
display = simple.Show(quality, view)
simple.ColorBy(display, ("CELLS", "Quality"))
display.SetRepresentationType("Surface With Edges")
display.SetScalarBarVisibility(view, True)
simple.ResetCamera(view)
simple.SaveScreenshot(out, view, ImageResolution=[800, 600])
simple.Delete(view)  # before exit: a live view crashes the Xvfb teardown
del view
assert os.path.getsize(out) > 10000, os.path.getsize(out)
print("screenshot:", out)
