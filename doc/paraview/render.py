"""Render a dcmpm run's last snapshot with ParaView (pvbatch).

    xvfb-run -a pvbatch doc/paraview/render.py RESULTS FIELD OUTPUT.png [TITLE]

Opens RESULTS/particles.pvd and RESULTS/grid.pvd as a user would in the
ParaView GUI: the mesh as a wireframe, the particles of the last snapshot
as "Point Gaussian" splats coloured by the particle field FIELD (its
magnitude for a vector or tensor), a colour bar, the view from +z (2D runs)
or an oblique one (3D), and saves OUTPUT.png (1200 x 900). ParaView 5.11's
pvbatch (Debian's paraview and python3-paraview packages; the latter
conflicts with python3-vtk9, which the tests use) needs an X display:
xvfb-run gives it one. doc/paraview/render_examples.sh runs it for the
examples.
"""
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene,
                             GetColorTransferFunction, GetDisplayProperties,
                             GetScalarBar,
                             PVDReader, ResetCamera, SaveScreenshot, Show,
                             Text, UpdatePipeline)

results, field, output = sys.argv[1:4]
title = sys.argv[4] if len(sys.argv) > 4 else os.path.basename(os.path.normpath(results))

particles = PVDReader(FileName=os.path.join(results, "particles.pvd"))
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = particles.TimestepValues[-1] if particles.TimestepValues else 0
UpdatePipeline(scene.AnimationTime, particles)
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 900]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0

grid_file = os.path.join(results, "grid.pvd")
if os.path.exists(grid_file):
    grid = PVDReader(FileName=grid_file)
    grid_display = Show(grid, view)
    grid_display.SetRepresentationType("Wireframe")
    grid_display.AmbientColor = grid_display.DiffuseColor = [0.75, 0.75, 0.75]

display = Show(particles, view)
display.SetRepresentationType("Point Gaussian")
bounds = particles.GetDataInformation().GetBounds()
extent = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
n = max(particles.GetDataInformation().GetNumberOfPoints(), 1)
display.GaussianRadius = 0.5 * extent / n ** (1 / 2 if bounds[5] == bounds[4] else 1 / 3)
ColorBy(display, ("POINTS", field, "Magnitude"))
display.RescaleTransferFunctionToDataRange(True, False)
display.SetScalarBarVisibility(view, True)
colours = GetColorTransferFunction(field)
colours.ApplyPreset("Viridis (matplotlib)", True)
bar = GetScalarBar(colours, view)
bar.TitleColor = bar.LabelColor = [0, 0, 0]

label = Text(Text="%s, t = %.4g" % (title, scene.AnimationTime))
label_display = GetDisplayProperties(label, view)
Show(label, view)
label_display.Color = [0, 0, 0]
label_display.WindowLocation = "Upper Center"

if bounds[5] == bounds[4]:  # a 2D run: look along -z
    view.CameraPosition = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 10]
    view.CameraFocalPoint = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
else:
    view.CameraPosition = [1, -1.5, 1]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
SaveScreenshot(output, view, ImageResolution=[1200, 900])
print(output)
