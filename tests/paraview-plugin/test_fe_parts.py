"""The plugin's FE Parts output against the result's XDMF sidecar (docs/results.md, "FE parts").

    pvpython --force-offscreen-rendering test_fe_parts.py PLUGIN RESULT.h5 RESULT.xdmf DAMAGED.h5

RESULT must come from tests/cli/fe_bar_case.toml (an FE bar of 459 nodes and 200 hexahedra,
stretched radially, beside an SPH block). Checks, at the first and the last output step:
  - output 3 ("FE Parts") holds one vtkUnstructuredGrid named "bar" of 459 points and 200
    VTK_HEXAHEDRON cells, with the field data dimension 3 and time [s] of the step;
  - the point array "displacement [m]" (3 components) and the cell arrays "von_mises_stress [Pa]"
    (1 component) and "stress [Pa]" (9) hold, value for value, what stock ParaView's XDMF reader
    reads from the sidecar at that time, and the points are its points;
  - the points less the displacement (the reference positions) are the same at both steps, while
    the displacement differs (zero at the first, about 1 m/s x 20 us at the last);
  - the particles (output 0) still hold the SPH block.
DAMAGED is the result with a node index of the bar's hexahedra out of range: loading it gives an
empty FE Parts output and an error on stderr (test_fe_parts.sh checks the message).
Exits 1 with every failed check listed.
"""
import sys

import vtk
from paraview import servermanager, simple

failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def values(array):
    return [array.GetComponent(i, c) for i in range(array.GetNumberOfTuples())
            for c in range(array.GetNumberOfComponents())]


def points(grid):
    return [grid.GetPoint(i)[c] for i in range(grid.GetNumberOfPoints()) for c in range(3)]


def xdmf_block(reader, time, name):
    """The leaf named `name` of the sidecar's multiblock at `time` (the Xdmf3 reader names a
    grid of the k-th step after the first NAME[k])."""
    reader.UpdatePipeline(time)
    data = servermanager.Fetch(reader)
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        leaf = it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())
        if leaf == name or (leaf.startswith(name + "[") and leaf.endswith("]")):
            return it.GetCurrentDataObject()
        it.GoToNextItem()
    return None


plugin, result, sidecar, damaged = sys.argv[1:5]
simple.LoadPlugin(plugin, remote=False)
reader = simple.ShardResultReader(FileName=result)
times = list(reader.TimestepValues)
check(len(times) == 3, "%d time steps (fe_bar_case: 0, 10 and 20 us)" % len(times))
stock = simple.XDMFReader(FileNames=[sidecar])
stock.UpdatePipelineInformation()

reference = {}
displacement = {}
for step in (0, len(times) - 1):
    time = times[step]
    reader.UpdatePipeline(time)
    parts = servermanager.Fetch(reader, idx=3)
    check(parts.IsA("vtkMultiBlockDataSet") and parts.GetNumberOfBlocks() == 1,
          "step %d: FE Parts is a multiblock of one part (%d blocks)" %
          (step, parts.GetNumberOfBlocks()))
    if parts.GetNumberOfBlocks() != 1:
        continue
    name = parts.GetMetaData(0).Get(parts.NAME())
    grid = parts.GetBlock(0)
    check(name == "bar", "step %d: the block is named after the part (%s)" % (step, name))
    check(grid.IsA("vtkUnstructuredGrid") and grid.GetNumberOfPoints() == 459
          and grid.GetNumberOfCells() == 200,
          "step %d: %s of %d points and %d cells (459, 200)" %
          (step, grid.GetClassName(), grid.GetNumberOfPoints(), grid.GetNumberOfCells()))
    types = set(grid.GetCellType(k) for k in range(grid.GetNumberOfCells()))
    check(types == {vtk.VTK_HEXAHEDRON}, "step %d: every cell a VTK_HEXAHEDRON (%s)" % (step, types))
    fields = grid.GetFieldData()
    check(fields.GetArray("dimension").GetValue(0) == 3
          and fields.GetArray("time [s]").GetValue(0) == time,
          "step %d: field data dimension 3 and time [s] %g" % (step, time))
    u = grid.GetPointData().GetArray("displacement [m]")
    vm = grid.GetCellData().GetArray("von_mises_stress [Pa]")
    stress = grid.GetCellData().GetArray("stress [Pa]")
    check(u is not None and u.GetNumberOfComponents() == 3,
          "step %d: point array displacement [m] with 3 components" % step)
    check(vm is not None and vm.GetNumberOfComponents() == 1,
          "step %d: cell array von_mises_stress [Pa] with 1 component" % step)
    check(stress is not None and stress.GetNumberOfComponents() == 9,
          "step %d: cell array stress [Pa] with 9 components" % step)
    check(grid.GetPointData().GetArray("position [m]") is None,
          "step %d: the position is the points, not an array" % step)
    if u is None or vm is None or stress is None:
        continue
    xdmf = xdmf_block(stock, time, "bar")
    check(xdmf is not None, "step %d: the sidecar has the block bar" % step)
    if xdmf is not None:
        check(points(grid) == points(xdmf), "step %d: the points are the sidecar's" % step)
        for data, other, array in ((grid.GetPointData(), xdmf.GetPointData(), "displacement [m]"),
                                   (grid.GetCellData(), xdmf.GetCellData(), "von_mises_stress [Pa]"),
                                   (grid.GetCellData(), xdmf.GetCellData(), "stress [Pa]")):
            theirs = other.GetArray(array)
            check(theirs is not None and values(data.GetArray(array)) == values(theirs),
                  "step %d: %s is the sidecar's, value for value" % (step, array))
    displacement[step] = values(u)
    reference[step] = [x - d for x, d in zip(points(grid), displacement[step])]
    particles = servermanager.Fetch(reader, idx=0)
    check(particles.GetNumberOfBlocks() == 1
          and particles.GetMetaData(0).Get(particles.NAME()) == "block",
          "step %d: the particles hold the SPH block" % step)

last = len(times) - 1
if 0 in displacement and last in displacement:
    check(max(abs(v) for v in displacement[0]) == 0.0, "the displacement is zero at the start")
    largest = max(abs(v) for v in displacement[last])
    check(1e-6 < largest < 1e-4, "the displacement at %g s: %g m (about 1 m/s x 20 us)" %
          (times[last], largest))
    check(max(abs(a - b) for a, b in zip(reference[0], reference[last])) < 1e-15,
          "points less displacement (the reference positions) are the same at both steps")

simple.Delete(reader)
broken = simple.ShardResultReader(FileName=damaged)
broken.UpdatePipeline()
parts = servermanager.Fetch(broken, idx=3)
check(parts.GetNumberOfBlocks() == 0, "the damaged result gives no FE blocks")

if failures:
    print("%d checks failed" % len(failures))
    sys.exit(1)
print("all checks passed")
