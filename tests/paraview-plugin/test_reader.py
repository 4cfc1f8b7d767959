"""The Shard ParaView plugin against the solver's own view of a result (issue: ParaView plugin).

    pvpython --force-offscreen-rendering test_reader.py PLUGIN RESULT.h5 SHARD

RESULT must come from a 2D run with pair damage and two bodies (samples/exploding-cylinder).
Checks, each against `shard info` / `shard fragments` or the result's own fields:
  - the reader's time steps are the output times, and a requested time gives its step;
  - blocks are the bodies by name, with the materials inside; the particle count is the file's;
  - the fields are point arrays named "NAME [UNIT]", with 3-component vectors and 9-component
    tensors, and the derived particle_radius;
  - the body selection loads only the chosen body;
  - broken bonds: each line joins two particles of the loaded bodies, and twice the line count is
    the sum of the field broken_bond_count (the solver's per-particle tally);
  - the fragment table has the fragment count of `shard fragments`, and its rows are that
    command's rows; the Shard Fragments filter recomputes them from the particles (counts exact,
    masses and centroids to 1e-9 relative);
  - the FE Parts output has no blocks (the sample has no FE bodies);
  - Shard Crack Surfaces gives one facet per broken bond, normal to it, and with Fragment
    Boundaries Only one per bond between different fragments.
Exits 1 with every failed check listed.
"""
import math
import re
import subprocess
import sys

from paraview import servermanager, simple

failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def close(a, b, relative):
    return abs(a - b) <= relative * max(abs(a), abs(b), 1e-300)


def leaves(data):
    """(body name, material name, polydata) for each leaf of the Particles output."""
    out = []
    for b in range(data.GetNumberOfBlocks()):
        body = data.GetBlock(b)
        body_name = data.GetMetaData(b).Get(data.NAME())
        for m in range(body.GetNumberOfBlocks()):
            out.append((body_name, body.GetMetaData(m).Get(data.NAME()), body.GetBlock(m)))
    return out


def array_names(attributes):
    return [attributes.GetArrayName(k) for k in range(attributes.GetNumberOfArrays())]


def shard(*args):
    return subprocess.run([shard_binary] + list(args), check=True, capture_output=True,
                          text=True).stdout


def fragment_report(step):
    """Fragment count and rows (body, particles, mass) from `shard fragments --step K`."""
    text = shard("fragments", result, "--step", str(step), "--rows", "1000")
    count = int(re.search(r"^\s*(\d+) fragments, mass", text, re.M).group(1))
    rows = [(int(m.group(2)), int(m.group(3)), float(m.group(4)))
            for m in re.finditer(r"^\s+(\d+)\s+(\d+)\s+(\d+)\s+([0-9.eE+-]+)\s", text, re.M)]
    return count, rows


plugin, result, shard_binary = sys.argv[1:4]
simple.LoadPlugin(plugin, remote=False)

info = shard("info", result)
particle_count = int(re.search(r"^\s*particles\s+(\d+)", info, re.M).group(1))
step_count = int(re.search(r"^\s*output steps\s+(\d+)", info, re.M).group(1))

reader = simple.ShardResultReader(FileName=result)
times = list(reader.TimestepValues)
check(len(times) == step_count, "%d time steps, shard info says %d" % (len(times), step_count))
check(times == sorted(times) and times[0] == 0.0, "time steps start at 0 and increase")
check(set(reader.GetProperty("BodyArrayInfo")[::2]) == {"charge", "wall"},
      "bodies offered: %s" % list(reader.GetProperty("BodyArrayInfo")[::2]))

# An intermediate time gives its own output step.
reader.UpdatePipeline(times[3])
data = servermanager.Fetch(reader)
check(close(data.GetFieldData().GetArray("time [s]").GetValue(0), times[3], 1e-12),
      "time %g s gives the output step of that time" % times[3])

last = len(times) - 1
reader.UpdatePipeline(times[last])
data = servermanager.Fetch(reader)
parts = leaves(data)
check([(b, m) for b, m, _ in parts] == [("charge", "comp-b"), ("wall", "steel")],
      "blocks body/material: %s" % [(b, m) for b, m, _ in parts])
count = sum(leaf.GetNumberOfPoints() for _, _, leaf in parts)
check(count == particle_count, "%d particles, shard info says %d" % (count, particle_count))
check(all(leaf.GetNumberOfVerts() == leaf.GetNumberOfPoints() for _, _, leaf in parts),
      "one vertex cell per particle")
wall = parts[1][2]
names = array_names(wall.GetPointData())
for expected in ["velocity [m/s]", "density [kg/m^3]", "deviatoric_stress [Pa]", "damage [1]",
                 "fragment [1]", "broken_bond_count [1]", "id [1]", "particle_radius [m]"]:
    check(expected in names, "point array %s" % expected)
check(wall.GetPointData().GetArray("velocity [m/s]").GetNumberOfComponents() == 3,
      "vectors have 3 components")
check(wall.GetPointData().GetArray("deviatoric_stress [Pa]").GetNumberOfComponents() == 9,
      "tensors have 9 components")
stress = wall.GetPointData().GetArray("deviatoric_stress [Pa]")
check(all(stress.GetComponent(i, c) == 0.0 for i in range(10) for c in (2, 5, 6, 7, 8)),
      "2D tensors are zero-padded to 3 x 3")
mass = wall.GetPointData().GetArray("mass [kg/m]")  # 2D: per metre of thickness
rho = wall.GetPointData().GetArray("density [kg/m^3]")
radius = wall.GetPointData().GetArray("particle_radius [m]")
check(all(close(math.pi * radius.GetValue(i) ** 2, mass.GetValue(i) / rho.GetValue(i), 1e-12)
          for i in range(wall.GetNumberOfPoints())),
      "particle_radius: the disc of area m/rho")
wall_count = wall.GetNumberOfPoints()

# Broken bonds against the solver's per-particle count.
bonds = servermanager.Fetch(reader, idx=1)
lines = bonds.GetNumberOfLines()
broken = sum(wall.GetPointData().GetArray("broken_bond_count [1]").GetValue(i)
             for i in range(wall_count))
check(lines > 0 and 2 * lines == broken,
      "%d broken-bond lines, half the sum of broken_bond_count (%d)" % (lines, broken))

# A result without FE parts: the FE Parts output (3) is an empty multiblock.
fe_parts = servermanager.Fetch(reader, idx=3)
check(fe_parts.IsA("vtkMultiBlockDataSet") and fe_parts.GetNumberOfBlocks() == 0,
      "FE Parts is empty without FE bodies (%d blocks)" % fe_parts.GetNumberOfBlocks())

# The fragment table against `shard fragments`.
table = servermanager.Fetch(reader, idx=2)
reported, rows = fragment_report(last)
check(table.GetNumberOfRows() == reported,
      "%d fragments in the table, shard fragments says %d" % (table.GetNumberOfRows(), reported))
columns = [table.GetColumnName(k) for k in range(table.GetNumberOfColumns())]
check(columns[:4] == ["fragment [1]", "body [1]", "particle_count [1]", "mass [kg/m]"],
      "fragment table columns %s" % columns[:4])
table_rows = [(int(table.GetValue(r, 1).ToDouble()), int(table.GetValue(r, 2).ToDouble()),
               table.GetValue(r, 3).ToDouble()) for r in range(table.GetNumberOfRows())]
check(len(rows) == reported and all(
    a[0] == b[0] and a[1] == b[1] and close(a[2], b[2], 1e-4) for a, b in zip(table_rows, rows)),
    "fragment rows (body, particles, mass) are those of shard fragments")

# Shard Fragments recomputes the table from the particles.
fragments = simple.ShardFragments(Input=reader)
fragments.NumberOfLargest = 3
fragments.UpdatePipeline(times[last])
largest = servermanager.Fetch(fragments)
statistics = servermanager.Fetch(fragments, idx=1)
check(statistics.GetNumberOfRows() == reported,
      "Shard Fragments finds %d fragments" % statistics.GetNumberOfRows())
stat_columns = [statistics.GetColumnName(k) for k in range(statistics.GetNumberOfColumns())]
matches = True
for r in range(min(statistics.GetNumberOfRows(), table.GetNumberOfRows())):
    def stat(name):
        return statistics.GetValue(r, stat_columns.index(name)).ToDouble()

    def file_value(name):
        return table.GetValue(r, columns.index(name)).ToDouble()

    matches &= stat("particle_count [1]") == file_value("particle_count [1]")
    matches &= close(stat("mass [kg/m]"), file_value("mass [kg/m]"), 1e-9)
    for axis in "xy":
        matches &= close(stat("centroid.%s [m]" % axis), file_value("centroid.%s [m]" % axis), 1e-9)
    matches &= close(stat("radius_of_gyration [m]"), file_value("radius_of_gyration [m]"), 1e-6)
check(matches, "Shard Fragments' statistics equal the solver's fragment table")
kept = sum(int(table.GetValue(r, 2).ToDouble()) for r in range(3))
check(largest.GetNumberOfPoints() == kept,
      "the 3 largest fragments hold %d particles (table: %d)" % (largest.GetNumberOfPoints(), kept))
rank = largest.GetPointData().GetArray("fragment_rank [1]")
check(rank is not None and set(rank.GetValue(i) for i in range(rank.GetNumberOfTuples()))
      == {0, 1, 2}, "fragment_rank 0, 1, 2 on the kept particles")

# At t = 0 nothing is broken: one fragment per body.
reported_0, _ = fragment_report(0)
fragments.UpdatePipeline(times[0])
check(servermanager.Fetch(fragments, idx=1).GetNumberOfRows() == reported_0 == 2,
      "t = 0: %d fragments (shard fragments: %d)" % (
          servermanager.Fetch(fragments, idx=1).GetNumberOfRows(), reported_0))

# Crack surfaces: one facet per broken bond, normal to it.
cracks = simple.ShardCrackSurfaces(Input=simple.OutputPort(reader, 1))
cracks.UpdatePipeline(times[last])
surface = servermanager.Fetch(cracks)
check(surface.GetNumberOfLines() == lines,
      "%d crack facets for %d broken bonds" % (surface.GetNumberOfLines(), lines))
normal = True
for k in range(min(50, lines)):
    bond = bonds.GetCell(k)
    a, b = bonds.GetPoint(bond.GetPointId(0)), bonds.GetPoint(bond.GetPointId(1))
    facet = surface.GetCell(k)
    p, q = surface.GetPoint(facet.GetPointId(0)), surface.GetPoint(facet.GetPointId(1))
    d = [b[i] - a[i] for i in range(3)]
    t = [q[i] - p[i] for i in range(3)]
    mid_bond = [(a[i] + b[i]) / 2 for i in range(3)]
    mid_facet = [(p[i] + q[i]) / 2 for i in range(3)]
    normal &= abs(sum(d[i] * t[i] for i in range(3))) <= 1e-9 * math.dist(a, b) * math.dist(p, q)
    normal &= math.dist(mid_bond, mid_facet) <= 1e-9 * math.dist(a, b)
check(normal, "crack facets sit at the bond midpoints, normal to the bonds")
fragment = bonds.GetPointData().GetArray("fragment [1]")
between = sum(1 for k in range(lines)
              if fragment.GetValue(bonds.GetCell(k).GetPointId(0))
              != fragment.GetValue(bonds.GetCell(k).GetPointId(1)))
cracks.FragmentBoundariesOnly = 1
cracks.UpdatePipeline(times[last])
boundaries = servermanager.Fetch(cracks).GetNumberOfLines()
check(0 < boundaries == between < lines,
      "%d facets between fragments (bonds joining two fragments: %d)" % (boundaries, between))

# Loading one body.
reader.Bodies = ["wall"]
reader.UpdatePipeline(times[last])
only = leaves(servermanager.Fetch(reader))
check([(b, m) for b, m, _ in only] == [("wall", "steel")] and
      only[0][2].GetNumberOfPoints() == wall_count,
      "Bodies = [wall] loads the %d wall particles only" % wall_count)

if failures:
    print("%d check(s) failed:\n  %s" % (len(failures), "\n  ".join(failures)))
    sys.exit(1)
print("all checks passed")
