"""Opens Shard result sidecars (STEM.xdmf) in stock ParaView and checks them as time series.

Run with pvpython (see run_pvpython.sh):  pvpython --force-offscreen-rendering check_xdmf.py A.xdmf ...

For every file: ParaView's XDMFReader (Xdmf2, the one that reads time series) must report the sidecar's times; at each time the
output must have one point and one vertex cell per particle, `density [kg/m^3]` as a point array
with the values stored in the HDF5 file (when h5py is available), vectors with 3 components and
the stress tensor with 9 (3D), 4 (2D) or 1 (1D) components. The Xdmf3 reader (which shows 0 cells
for a Polyvertex topology without an explicit connectivity) must see the same points and cells.
Exit status 0 when all hold, 1 otherwise.
"""

import os
import sys
import xml.etree.ElementTree as ElementTree

from paraview import servermanager
from paraview.simple import Xdmf3ReaderS, XDMFReader
from vtkmodules.util.numpy_support import vtk_to_numpy

try:
    import h5py
except ImportError:  # the HDF5 value comparison is skipped, the structure is still checked
    h5py = None

failures = []


def expect(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def sidecar_steps(path):
    """(time, point count, density dataset path) per grid, read from the XML itself."""
    root = ElementTree.parse(path).getroot()
    steps = []
    for grid in root.iter("Grid"):
        if grid.get("GridType") != "Uniform":
            continue
        time = float(grid.find("Time").get("Value"))
        points = int(grid.find("Topology").get("NumberOfElements"))
        density = None
        for attribute in grid.findall("Attribute"):
            if attribute.get("Name") == "density [kg/m^3]":
                density = attribute.find("DataItem").text.strip().split(":", 1)[1]
        steps.append((time, points, density))
    return steps


def check(path):
    print("checking", path)
    steps = sidecar_steps(path)
    expect(len(steps) >= 2, f"{path}: expected at least 2 output steps, found {len(steps)}")
    # Without h5py the dimension comes from the sidecar's stress attribute type.
    stress_type = next(a.get("AttributeType") for a in ElementTree.parse(path).getroot().iter(
        "Attribute") if a.get("Name") == "deviatoric_stress [Pa]")
    dimension = {"Scalar": 1, "Matrix": 2, "Tensor": 3}[stress_type]
    h5 = None
    if h5py is not None:
        h5 = h5py.File(os.path.splitext(path)[0] + ".h5", "r")
        expect(h5.attrs["format"] in ("shard-result", b"shard-result"), f"{path}: format attribute")
        dimension = int(h5.attrs["dimension"])
        expect(len(h5["steps"]) == len(steps), f"{path}: {len(h5['steps'])} steps in HDF5, "
               f"{len(steps)} in the sidecar")

    reader = XDMFReader(FileNames=[path])
    times = list(reader.TimestepValues)
    expected_times = [t for t, _, _ in steps]
    expect(len(times) == len(expected_times) and
           all(abs(a - b) <= 1e-12 * max(1.0, abs(b)) for a, b in zip(times, expected_times)),
           f"{path}: ParaView times {times} != sidecar times {expected_times}")
    expect("density [kg/m^3]" in list(reader.PointArrayStatus),
           f"{path}: density [kg/m^3] not among the point arrays {list(reader.PointArrayStatus)}")

    tensor_components = {1: 1, 2: 4, 3: 9}[dimension]
    for k, (time, points, density_path) in enumerate(steps):
        reader.UpdatePipeline(time)
        data = servermanager.Fetch(reader)
        expect(data.GetNumberOfPoints() == points,
               f"{path} t={time}: {data.GetNumberOfPoints()} points, expected {points}")
        expect(data.GetNumberOfCells() == points,
               f"{path} t={time}: {data.GetNumberOfCells()} cells, expected {points} vertices")
        point_data = data.GetPointData()
        density = point_data.GetArray("density [kg/m^3]")
        expect(density is not None, f"{path} t={time}: no point array density [kg/m^3]")
        for name, components in (("velocity [m/s]", 3), ("position [m]", 3),
                                 ("deviatoric_stress [Pa]", tensor_components),
                                 ("id [1]", 1)):
            array = point_data.GetArray(name)
            expect(array is not None and array.GetNumberOfComponents() == components,
                   f"{path} t={time}: {name} should have {components} components")
        if density is not None and h5 is not None:
            stored = h5[density_path][()]
            shown = vtk_to_numpy(density)
            expect(len(shown) == len(stored) and (shown == stored).all(),
                   f"{path} t={time}: density in ParaView differs from the HDF5 file")
        if h5 is not None:
            group = h5[f"steps/{k:06d}"]
            expect(abs(float(group.attrs["time"]) - time) <= 1e-12 * max(1.0, abs(time)),
                   f"{path}: step {k} time attribute differs from the sidecar")
        if k == len(steps) - 1:
            print(f"  {len(times)} time steps, {points} points, {dimension}D, arrays:",
                  [point_data.GetArrayName(i) for i in range(point_data.GetNumberOfArrays())])

    # ParaView's Xdmf3 reader: the explicit connectivity must give one vertex per particle.
    reader3 = Xdmf3ReaderS(FileName=[path])
    expect(len(reader3.TimestepValues) == len(steps),
           f"{path}: Xdmf3 reader sees {len(reader3.TimestepValues)} times, expected {len(steps)}")
    for time, points, _ in steps:
        reader3.UpdatePipeline(time)
        data = servermanager.Fetch(reader3)
        expect(data.GetNumberOfPoints() == points and data.GetNumberOfCells() == points,
               f"{path} t={time}: Xdmf3 reader shows {data.GetNumberOfPoints()} points and "
               f"{data.GetNumberOfCells()} cells, expected {points} of each")
        expect(data.GetPointData().GetArray("density [kg/m^3]") is not None,
               f"{path} t={time}: Xdmf3 reader has no density [kg/m^3]")


if len(sys.argv) < 2:
    print("usage: check_xdmf.py FILE.xdmf ...")
    sys.exit(2)
for xdmf in sys.argv[1:]:
    check(xdmf)
print("FAILED" if failures else "OK", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
