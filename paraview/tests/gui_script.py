"""Run by the ParaView GUI (paraview --script, test_gui.sh): the plugin must be auto-loaded from
PV_PLUGIN_PATH; remesh the kitten, show it coloured by Quality, then write the marker file."""
import os

from paraview import simple

marker = os.environ["SRMESH_GUI_MARKER"]
if not hasattr(simple, "SRRemesher"):
    with open(marker, "w") as f:
        f.write("SRRemesher is not in paraview.simple: the plugin was not auto-loaded\n")
else:
    kitten = os.path.join(os.environ["SRMESH_TESTING_DATA"], "kitten.ply")
    reader = simple.PLYReader(registrationName="kitten.ply", FileNames=[kitten])
    remeshed = simple.SRRemesher(registrationName="SRRemesher1", Input=reader,
                                 TargetVertices=1500)
    quality = simple.SRMeshQuality(registrationName="SRMeshQuality1", Input=remeshed)
    view = simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(quality, view)
    simple.Hide(reader, view)
    simple.Hide(remeshed, view)
    display.SetRepresentationType("Surface With Edges")
    simple.ColorBy(display, ("CELLS", "Quality"))
    display.SetScalarBarVisibility(view, True)
    simple.SetActiveSource(quality)
    simple.ResetCamera(view)
    simple.Render(view)
    points = quality.GetDataInformation().GetNumberOfPoints()
    with open(marker, "w") as f:
        f.write("ok %d\n" % points)
