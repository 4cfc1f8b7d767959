"""Render one output step of a Shard result with SPH particles and FE parts to a PNG.

Run with pvpython under xvfb-run where there is no display:

    xvfb-run -a pvpython --force-offscreen-rendering tools/render_fe_impact.py RESULT.xdmf \
        --time 4e-5 --output picture.png [--size 700 450] [--particle-field pressure] \
        [--mesh-field displacement --mesh-component Z] [--mirror | --section]

Stock ParaView reads the sidecar RESULT.xdmf: each step is a collection of the particles (a
polyvertex grid) and, for each FE part, its hexahedra. The particles are drawn as spheres of half
the mean spacing, coloured by --particle-field; the FE parts as surfaces with their element edges,
coloured by --mesh-field. --mirror reflects a quarter model in x = 0 and y = 0 (its symmetry
planes) so that the whole is seen; --section reflects it in x = 0 only and looks at its section
y = 0. Both colour bars name the field and its unit.
"""
import argparse
import sys

from paraview import servermanager, simple


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("result", help="the result's .xdmf sidecar")
    parser.add_argument("--time", type=float, default=None, help="s; default: the last step")
    parser.add_argument("--output", required=True, help="PNG to write")
    parser.add_argument("--size", type=int, nargs=2, default=[700, 450], metavar=("W", "H"))
    parser.add_argument("--particle-field", default="pressure")
    parser.add_argument("--particle-range", type=float, nargs=2, metavar=("MIN", "MAX"))
    parser.add_argument("--mesh-field", default="displacement")
    parser.add_argument("--mesh-component", default="Z", help="Magnitude, X, Y or Z (vectors)")
    parser.add_argument("--mirror", action="store_true", help="reflect in x = 0 and y = 0")
    parser.add_argument("--section", action="store_true",
                        help="reflect in x = 0 only and look at the section y = 0 from -y")
    parser.add_argument("--radius", type=float, default=None, help="sphere radius, m")
    parser.add_argument("--title", default="", help="text written above the picture")
    return parser.parse_args(argv)


def array_named(arrays, name):
    """The array "name [unit]" (or "name") of a block, or exit naming the ones there are."""
    found = [a for a in arrays if a == name or a.startswith(name + " [")]
    if not found:
        sys.exit("render_fe_impact.py: no array '%s'; there are: %s" % (name, ", ".join(arrays)))
    return found[0]


def mirrored(proxy, planes):
    """The quarter reflected in each of `planes` ("X", "Y": x = 0, y = 0), as one data set."""
    for plane in planes:
        proxy = simple.Reflect(Input=proxy, Plane=plane, Center=0.0, CopyInput=1)
    return proxy


def colour_bar(lut, view, position, title):
    bar = simple.GetScalarBar(lut, view)
    bar.Title = title
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.ComponentTitle = ""
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Any Location"
    bar.Position = position
    bar.ScalarBarLength = 0.35
    bar.TitleFontSize = 10
    bar.LabelFontSize = 9
    bar.RangeLabelFormat = "%.2g"
    bar.Visibility = 1


def main(argv):
    args = parse_arguments(argv)
    # The XDMF3 reader that keeps the collection's grids as named blocks (the particles, then one
    # block per FE part).
    reader = simple.Xdmf3ReaderT(FileName=[args.result])
    times = list(reader.TimestepValues) or [0.0]
    time = times[-1] if args.time is None else min(times, key=lambda t: abs(t - args.time))
    reader.UpdatePipeline(time)
    data = servermanager.Fetch(reader)
    names = [data.GetMetaData(k).Get(data.NAME()) for k in range(data.GetNumberOfBlocks())]
    # Blocks are selected by position (XPath, from 1): their names carry the step ("plate[7]").
    particle_blocks = ["*[%d]" % (k + 1) for k, n in enumerate(names) if n.startswith("particles")]
    mesh_blocks = ["*[%d]" % (k + 1) for k, n in enumerate(names) if not n.startswith("particles")]
    if not particle_blocks or not mesh_blocks:
        sys.exit("render_fe_impact.py: %s has blocks %s; it needs the particles and an FE part"
                 % (args.result, ", ".join(names)))
    particles = simple.MergeBlocks(Input=simple.ExtractBlock(
        Input=reader, Selectors=["/Root/" + n for n in particle_blocks]))
    mesh = simple.ExtractSurface(Input=simple.MergeBlocks(Input=simple.ExtractBlock(
        Input=reader, Selectors=["/Root/" + n for n in mesh_blocks])))
    planes = ["X"] if args.section else ["X", "Y"] if args.mirror else []
    particles, mesh = mirrored(particles, planes), mirrored(mesh, planes)
    for proxy in (particles, mesh):
        proxy.UpdatePipeline(time)

    view = simple.CreateView("RenderView")
    view.ViewSize = args.size
    view.ViewTime = time
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    field = array_named(particles.PointData.keys(), args.particle_field)
    shown = simple.Show(particles, view)
    shown.SetRepresentationType("Point Gaussian")
    shown.ShaderPreset = "Sphere"
    bounds = particles.GetDataInformation().GetBounds()
    count = max(1, particles.GetDataInformation().GetNumberOfPoints())
    volume = max(1e-30, (bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) * (bounds[5] - bounds[4]))
    shown.GaussianRadius = args.radius if args.radius else 0.5 * (volume / count) ** (1.0 / 3.0)
    simple.ColorBy(shown, ("POINTS", field))
    lut = simple.GetColorTransferFunction(field)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    if args.particle_range:
        lut.RescaleTransferFunction(*args.particle_range)
    else:
        shown.RescaleTransferFunctionToDataRange(False, True)
    colour_bar(lut, view, [0.05, 0.02], field)

    mesh_field = array_named(mesh.PointData.keys() + mesh.CellData.keys(), args.mesh_field)
    association = "POINTS" if mesh_field in mesh.PointData.keys() else "CELLS"
    surface = simple.Show(mesh, view)
    surface.SetRepresentationType("Surface With Edges")
    surface.EdgeColor = [0.3, 0.3, 0.3]
    simple.ColorBy(surface, (association, mesh_field, args.mesh_component))
    mesh_lut = simple.GetColorTransferFunction(mesh_field)
    mesh_lut.ApplyPreset("Cool to Warm", True)
    surface.RescaleTransferFunctionToDataRange(False, True)
    colour_bar(mesh_lut, view, [0.6, 0.02],
               mesh_field + ("" if args.mesh_component == "Magnitude" else
                             " " + args.mesh_component.lower()))

    view.CameraPosition = [0.0, -0.1, 0.004] if args.section else [0.06, -0.09, 0.05]
    view.CameraFocalPoint = [0.0, 0.0, 0.004]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.ResetCamera(view)
    view.CameraParallelScale *= 0.8
    view.CameraParallelProjection = 0
    if args.title:
        text = simple.Text(Text="%s   t = %.3g s" % (args.title, time))
        text_display = simple.Show(text, view)
        text_display.Color = [0, 0, 0]
        text_display.FontSize = 11
        text_display.WindowLocation = "Upper Center"
    simple.SaveScreenshot(args.output, view, ImageResolution=args.size)


if __name__ == "__main__":
    main(sys.argv[1:])
