#!/usr/bin/python3
"""Draws frames of a clogbox state dump (clogbox run/batch --dump DIR) with VTK, off screen.

  xvfb-run -a scripts/render_dump.py DIR OUT.png [--frames 0,mid,last] [--panel WxH] [--top Y]

Needs Debian's python3-vtk9 (scripts/install-deps.sh) and, because Debian's VTK renders through
X, a display: xvfb-run gives it one. Each frame listed (an index into DIR/states.pvd, or first,
mid, last) becomes one panel, side by side: the grains' outlines filled by speed |velocity| (d/s,
one colour scale for every panel), the arch's grains red, passed grains grey, the walls black,
and a caption with the time and the grains passed. ParaView opens the same files (states.pvd and
walls.vtp); this script is for machines without it.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkLookupTable, vtkUnsignedCharArray
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkTextActor, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (registers the OpenGL render window)
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK cannot read it")
    return r.GetOutput()


def speeds(poly):
    v = poly.GetCellData().GetArray("velocity")
    return [sum(c * c for c in v.GetTuple3(i)) ** 0.5 for i in range(v.GetNumberOfTuples())]


def silo_speeds(poly):
    """The speeds of the grains still in the silo (those that passed are in free fall)."""
    passed = poly.GetCellData().GetArray("passed")
    return [s for i, s in enumerate(speeds(poly)) if not passed.GetTuple1(i)]


def colour_cells(poly, lut):
    """RGB per grain: red in the arch, grey once passed, else the speed's colour."""
    cd = poly.GetCellData()
    arch, passed = cd.GetArray("in_arch"), cd.GetArray("passed")
    rgb = vtkUnsignedCharArray()
    rgb.SetName("colour")
    rgb.SetNumberOfComponents(3)
    for i, s in enumerate(speeds(poly)):
        if arch.GetTuple1(i):
            c = (0.85, 0.1, 0.1)
        elif passed.GetTuple1(i):
            c = (0.6, 0.6, 0.6)
        else:
            c = [0.0, 0.0, 0.0]
            lut.GetColor(s, c)
        rgb.InsertNextTuple3(*(round(255 * x) for x in c))
    cd.SetScalars(rgb)


def panel(window, poly, walls, lut, viewport, view, caption):
    ren = vtkRenderer()
    ren.SetViewport(*viewport)
    ren.SetBackground(1, 1, 1)
    grains = vtkPolyDataMapper()
    grains.SetInputData(poly)
    grains.SetScalarModeToUseCellData()
    grains.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(grains)
    ren.AddActor(actor)
    actor.GetProperty().EdgeVisibilityOn()  # each outline as a thin dark edge
    actor.GetProperty().SetEdgeColor(0.2, 0.2, 0.25)
    actor.GetProperty().SetLineWidth(1)
    wall_mapper = vtkPolyDataMapper()
    wall_mapper.SetInputData(walls)
    wall_mapper.ScalarVisibilityOff()
    wall_actor = vtkActor()
    wall_actor.SetMapper(wall_mapper)
    wall_actor.GetProperty().SetColor(0, 0, 0)
    wall_actor.GetProperty().SetLineWidth(4)
    wall_actor.GetProperty().SetPointSize(9)
    ren.AddActor(wall_actor)
    text = vtkTextActor()
    text.SetInput(caption)
    text.GetTextProperty().SetFontSize(18)
    text.GetTextProperty().SetColor(0, 0, 0)
    text.SetPosition(10, 10)
    ren.AddActor2D(text)
    x0, x1, y0, y1 = view
    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()
    cam.SetFocalPoint((x0 + x1) / 2, (y0 + y1) / 2, 0)
    cam.SetPosition((x0 + x1) / 2, (y0 + y1) / 2, 100)
    cam.SetViewUp(0, 1, 0)
    cam.SetParallelScale((y1 - y0) / 2)
    window.AddRenderer(ren)
    return ren


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("out")
    ap.add_argument("--frames", default="first,mid,last",
                    help="indices into states.pvd, or first, mid, last [first,mid,last]")
    ap.add_argument("--panel", default="400x640", help="size of one panel in pixels [400x640]")
    ap.add_argument("--top", type=float, default=0,
                    help="top of the view in d [0: 2 d above the first frame's highest grain]")
    a = ap.parse_args()
    series = [(float(d.get("timestep")), d.get("file"))
              for d in ET.parse(os.path.join(a.dir, "states.pvd")).getroot().iter("DataSet")]
    if not series:
        sys.exit(f"{a.dir}/states.pvd lists no frames")
    named = {"first": 0, "mid": len(series) // 2, "last": len(series) - 1}
    picks = [named[f] if f in named else int(f) for f in a.frames.split(",")]
    frames = [(series[k][0], read(os.path.join(a.dir, series[k][1]))) for k in picks]
    walls = read(os.path.join(a.dir, "walls.vtp"))
    width = frames[0][1].GetFieldData().GetArray("width").GetTuple1(0)
    top = a.top or frames[0][1].GetBounds()[3] + 2
    bottom = -4  # below the base: the grains that have just passed
    pw, ph = (int(x) for x in a.panel.split("x"))
    # The view's height fits the panel; its width follows from the panel's aspect.
    half_w = (top - bottom) * pw / ph / 2
    view = (width / 2 - half_w, width / 2 + half_w, bottom, top)
    vmax = max(max(silo_speeds(p), default=0) for _, p in frames) or 1
    lut = vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)  # blue (at rest) to red (fastest)
    lut.SetSaturationRange(0.5, 0.5)
    lut.SetTableRange(0, vmax)
    lut.Build()
    bar_w = 110  # a strip on the right for the colour scale
    total = pw * len(frames) + bar_w
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(total, ph)
    for i, (t, poly) in enumerate(frames):
        colour_cells(poly, lut)
        passed = int(poly.GetFieldData().GetArray("grains_passed").GetTuple1(0))
        caption = f"t = {t:.2f} s\n{passed} passed"
        if poly.GetFieldData().GetArray("clogged").GetTuple1(0):
            caption += ", clogged"
        panel(window, poly, walls, lut, (i * pw / total, 0, (i + 1) * pw / total, 1), view,
              caption)
    strip = vtkRenderer()
    strip.SetViewport(pw * len(frames) / total, 0, 1, 1)
    strip.SetBackground(1, 1, 1)
    bar = vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("speed\nd/s")
    bar.SetNumberOfLabels(4)
    bar.SetPosition(0.1, 0.3)
    bar.SetWidth(0.8)
    bar.SetHeight(0.5)
    bar.UnconstrainedFontSizeOn()
    for p in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        p.SetColor(0, 0, 0)
        p.SetFontSize(16)
        p.ItalicOff()
        p.ShadowOff()
    strip.AddActor2D(bar)
    window.AddRenderer(strip)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    png = vtkPNGWriter()
    png.SetCompressionLevel(9)
    png.SetFileName(a.out)
    png.SetInputConnection(grab.GetOutputPort())
    png.Write()
    print(f"{a.out}: {len(frames)} panel(s) of {a.dir}, t = "
          + ", ".join(f"{t:.3f}" for t, _ in frames) + " s")


if __name__ == "__main__":
    main()
