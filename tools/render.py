"""Render one output step of a Shard result to a PNG with ParaView.

Run with pvpython (or pvbatch) under xvfb-run where there is no display:

    xvfb-run -a pvpython --force-offscreen-rendering tools/render.py RESULT.h5 \
        --field equivalent_plastic_strain \
        --step last --output picture.png [--size 600 400] [--view +y] [--range 0 3]

RESULT.h5 is read with the Shard ParaView plugin (paraview-plugin/; --plugin, or the environment
variable SHARD_PARAVIEW_PLUGIN, names ShardPlugin.so), which draws each particle as a sphere of
its own size (particle_radius), and can show the fragments (--fragments N: the N heaviest in
colours, the rest grey) and the cracks (--cracks: the Shard Crack Surfaces of the broken bonds).
RESULT.xdmf (the sidecar) is read by stock ParaView, without the plugin; particles are then
spheres of the mean spacing. The colour bar names the field and its unit as the result stores
them.
"""
import argparse
import colorsys
import os
import sys

from paraview import simple


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("result", help="the result's .xdmf file")
    parser.add_argument("--field", default="von_mises_stress", help="point array to colour by")
    parser.add_argument("--component", default="Magnitude",
                        help="for a vector field: Magnitude, X, Y or Z")
    parser.add_argument("--step", default="last", help="output step index, or 'last'")
    parser.add_argument("--output", required=True, help="PNG to write")
    parser.add_argument("--size", type=int, nargs=2, default=[600, 400], metavar=("W", "H"))
    parser.add_argument("--view", default="-z",
                        help="direction the camera looks along: +x, -x, +y, -y, +z or -z")
    parser.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                        help="colour range (default: the step's data range)")
    parser.add_argument("--radius", type=float,
                        help="sphere radius, m (default: half the mean particle spacing)")
    parser.add_argument("--title", default="", help="text written above the picture")
    parser.add_argument("--window", type=float, nargs=3, metavar=("U", "V", "HALF_HEIGHT"),
                        help="fix the view on a centre (U, V in the picture plane's axes, m) "
                             "and half-height (m), so that pictures of different runs compare "
                             "(default: fit the data)")
    parser.add_argument("--points", type=float, metavar="PIXELS",
                        help="draw particles as points of this size instead of spheres")
    parser.add_argument("--cut", action="store_true",
                        help="show only the particles behind the mid-plane normal to the view "
                             "(a section through the middle)")
    parser.add_argument("--plugin", default=os.environ.get("SHARD_PARAVIEW_PLUGIN"),
                        help="ShardPlugin.so, to read RESULT.h5 (default: $SHARD_PARAVIEW_PLUGIN)")
    parser.add_argument("--where", nargs=3, metavar=("FIELD", "MIN", "MAX"),
                        help="show only the particles whose FIELD lies in [MIN, MAX] (e.g. "
                             "'--where stress_point 1 1': the stress particles of a stress-point "
                             "run, which carry its stress)")
    parser.add_argument("--bodies", nargs="+", metavar="BODY",
                        help="with the plugin: load only these bodies (by name)")
    parser.add_argument("--fragments", type=int, metavar="N",
                        help="with the plugin: colour the N heaviest fragments, the rest grey "
                             "(overrides --field)")
    parser.add_argument("--cracks", nargs="?", const="all", choices=["all", "boundaries"],
                        help="with the plugin: draw the crack surfaces through the broken bonds "
                             "(all, the default, or only the boundaries between fragments)")
    return parser.parse_args(argv)


def behind_mid_plane(proxy, centre, normal):
    """The whole cells of `proxy` behind the plane through `centre` with `normal` (--cut)."""
    clip = simple.Clip(Input=proxy, ClipType="Plane")
    clip.ClipType.Origin = centre
    clip.ClipType.Normal = normal
    clip.Invert = 0
    clip.Crinkleclip = 1
    return clip


def distinct_colour(k):
    """The k-th of a sequence of well-separated colours: hues a golden-ratio turn apart."""
    hue = (0.61803398875 * k) % 1.0
    value = 0.95 if k % 2 == 0 else 0.7
    return list(colorsys.hsv_to_rgb(hue, 0.85, value))


def open_result(args):
    """The reader of the result: the Shard plugin's for .h5, stock ParaView's for .xdmf."""
    if not args.result.endswith(".h5"):
        if args.fragments is not None or args.cracks or args.bodies:
            sys.exit("render.py: --fragments, --cracks and --bodies need the result's .h5 and "
                     "the plugin")
        reader = simple.OpenDataFile(args.result)
        if reader is None:
            sys.exit("render.py: ParaView cannot open " + args.result)
        return reader, False
    if not args.plugin:
        sys.exit("render.py: reading %s needs the Shard ParaView plugin: pass --plugin "
                 "PATH/ShardPlugin.so or set SHARD_PARAVIEW_PLUGIN (or open the .xdmf sidecar "
                 "instead)" % args.result)
    if not os.path.isfile(args.plugin):
        sys.exit("render.py: no plugin at " + args.plugin)
    simple.LoadPlugin(args.plugin, remote=False)  # adds ShardResultReader, ShardFragments, ... to simple
    reader = simple.ShardResultReader(FileName=args.result)
    if args.bodies:
        known = list(reader.GetProperty("BodyArrayInfo")[::2])
        unknown = [b for b in args.bodies if b not in known]
        if unknown:
            sys.exit("render.py: no body %s in %s; it has: %s"
                     % (", ".join(unknown), args.result, ", ".join(known)))
        reader.Bodies = args.bodies
    return reader, True


def main(argv):
    args = parse_arguments(argv)
    reader, with_plugin = open_result(args)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    index = len(times) - 1 if args.step == "last" else int(args.step)
    if not 0 <= index < len(times):
        sys.exit("render.py: step %s out of range (the result has %d)" % (args.step, len(times)))
    time = times[index]
    reader.UpdatePipeline(time)
    arrays = reader.PointData.keys()
    # The result names its arrays "name [unit]"; the field may be given with or without the unit.
    matches = [a for a in arrays if a == args.field or a.startswith(args.field + " [")]
    if not matches:
        sys.exit("render.py: no point array '%s'; the result has: %s" % (args.field, ", ".join(arrays)))
    field = matches[0]

    view = simple.CreateView("RenderView")
    view.ViewSize = args.size
    view.ViewTime = time
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    bounds = reader.GetDataInformation().GetBounds()
    axis = {"x": 0, "y": 1, "z": 2}[args.view[1]]
    sign = 1.0 if args.view[0] == "+" else -1.0
    centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
    source = reader
    if args.cut:
        normal = [0.0, 0.0, 0.0]
        normal[axis] = sign
        source = behind_mid_plane(reader, centre, normal)
    if args.where:
        name, low, high = args.where
        found = [a for a in arrays if a == name or a.startswith(name + " [")]
        if not found:
            sys.exit("render.py: no point array '%s' for --where; the result has: %s"
                     % (name, ", ".join(arrays)))
        # Every particle is a cell of its own (a vertex), so the cells kept are the particles.
        source = simple.Threshold(Input=source, Scalars=["POINTS", found[0]],
                                  LowerThreshold=float(low), UpperThreshold=float(high),
                                  ThresholdMethod="Between")
    count = max(1, reader.GetDataInformation().GetNumberOfPoints())
    extents = [bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]]
    used = [e for e in extents if e > 0.0]
    volume = 1.0
    for e in used:
        volume *= e
    spacing = (volume / count) ** (1.0 / max(1, len(used)))
    radius_array = [a for a in arrays if a.startswith("particle_radius [")]

    def show_particles(proxy):
        """Spheres of each particle's own size (the plugin's particle_radius), or of the spacing."""
        shown = simple.Show(proxy, view)
        shown.SetRepresentationType("Points" if args.points else "Point Gaussian")
        if args.points:
            shown.PointSize = args.points
            return shown
        shown.ShaderPreset = "Sphere"
        if radius_array and not args.radius:
            shown.GaussianRadius = 1.0
            shown.ScaleByArray = 1
            shown.SetScaleArray = ["POINTS", radius_array[0]]
            shown.UseScaleFunction = 0
        else:
            shown.GaussianRadius = args.radius if args.radius else 0.5 * spacing
        return shown

    if args.fragments is not None:
        if not any(a.startswith("fragment [") for a in arrays):
            sys.exit("render.py: %s has no fragment field (a run without pair damage)"
                     % args.result)
        # The N heaviest fragments in distinct colours, the others grey (categories without an
        # annotation take the NaN colour), in one display so that nothing hides the fragments.
        fragments = simple.ShardFragments(Input=source)
        fragments.NumberOfLargest = 0
        fragments.UpdatePipeline(time)
        field = "fragment_rank [1]"
        display = show_particles(fragments)
        simple.ColorBy(display, ("POINTS", field))
        lut = simple.GetColorTransferFunction(field)
        lut.InterpretValuesAsCategories = 1
        lut.Annotations = [v for r in range(args.fragments) for v in (str(r), str(r))]
        lut.IndexedColors = [c for r in range(args.fragments) for c in distinct_colour(r)]
        lut.NanColor = [0.8, 0.8, 0.8]
    else:
        display = show_particles(source)
        simple.ColorBy(display, ("POINTS", field, args.component))
        lut = simple.GetColorTransferFunction(field)
        lut.ApplyPreset("Viridis (matplotlib)", True)
        if args.range:
            lut.RescaleTransferFunction(args.range[0], args.range[1])
        else:
            display.RescaleTransferFunctionToDataRange(False, True)
    if args.cracks:
        cracks = simple.ShardCrackSurfaces(Input=simple.OutputPort(reader, 1))
        cracks.FragmentBoundariesOnly = 1 if args.cracks == "boundaries" else 0
        if args.cut:
            cracks = behind_mid_plane(cracks, centre, normal)
        crack_display = simple.Show(cracks, view)
        crack_display.ColorArrayName = ["CELLS", ""]
        crack_display.AmbientColor = crack_display.DiffuseColor = [0.0, 0.0, 0.0]
        crack_display.LineWidth = 1.5
    display.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(lut, view)
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    bar.ComponentTitle = ""
    bar.Orientation = "Horizontal"  # below the bodies, whatever their shape
    bar.WindowLocation = "Any Location"
    bar.Position = [0.3, 0.02]
    bar.ScalarBarLength = 0.4
    bar.TitleFontSize = 10
    bar.LabelFontSize = 9
    bar.RangeLabelFormat = "%.2g"
    if args.title:
        text = simple.Text(Text="%s   t = %.3g s" % (args.title, time))
        text_display = simple.Show(text, view)
        text_display.Color = [0, 0, 0]
        text_display.FontSize = 14
        text_display.WindowLocation = "Upper Center"

    position = list(centre)
    position[axis] -= sign * 10.0 * max(extents)
    view.CameraPosition = position
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0, 0, 1] if axis != 2 else [0, 1, 0]
    view.CameraParallelProjection = 1
    view.ResetCamera(False)
    if args.window:
        # The picture plane's axes: those other than the viewing axis, in x, y, z order.
        u_axis, v_axis = [a for a in range(3) if a != axis]
        focal = list(centre)
        focal[u_axis], focal[v_axis] = args.window[0], args.window[1]
        position = list(focal)
        position[axis] -= sign * 10.0 * max(extents + [args.window[2]])
        view.CameraFocalPoint = focal
        view.CameraPosition = position
        view.CameraParallelScale = args.window[2]
    simple.SaveScreenshot(args.output, view, ImageResolution=args.size, CompressionLevel="9")
    print("wrote %s (step %d, t = %g s, %s)" % (args.output, index, time, field))


if __name__ == "__main__":
    main(sys.argv[1:])
