"""Measures a rings run at its last output step, as tests/verification/test_rubber_rings.cpp does.

Run with ParaView's batch interpreter (it reads the XDMF sidecar):

    pvbatch samples/rings/measure.py RUN/rings-standard.xdmf 0.001

The second argument is the particle spacing (m) of the run. Prints, per ring (body 0 and 1): the
bridge (the longest edge of the minimum spanning tree of its particles, over the spacing: the
smallest link length at which the ring is one piece; intact: <= 1.5), the count of particles with
no particle of their own ring within 1.5 spacings, and the centre-of-mass position and velocity;
and the gap between the closest particles of the two rings, over the spacing. In a stress-point
run the velocity particles are measured. Momentum and energy
are in the run's summary (and its diagnostics table).
"""

import sys

import numpy as np
from paraview import servermanager
from paraview.simple import XDMFReader
from vtkmodules.util.numpy_support import vtk_to_numpy


def longest_spanning_edge(x):
    """Prim's algorithm on the complete graph of the points x (n x 2)."""
    n = len(x)
    best = np.full(n, np.inf)
    in_tree = np.zeros(n, dtype=bool)
    best[0] = 0.0
    longest = 0.0
    for _ in range(n):
        candidates = np.where(in_tree, np.inf, best)
        k = int(np.argmin(candidates))
        in_tree[k] = True
        longest = max(longest, best[k])
        best = np.minimum(best, np.linalg.norm(x - x[k], axis=1))
    return longest


if len(sys.argv) < 3:
    sys.exit(__doc__)
reader = XDMFReader(FileNames=[sys.argv[1]])
spacing = float(sys.argv[2])
time = reader.TimestepValues[-1]
reader.UpdatePipeline(time)
data = servermanager.Fetch(reader)
points = data.GetPointData()


def field(prefix):
    for i in range(points.GetNumberOfArrays()):
        if points.GetArrayName(i).startswith(prefix + " ["):
            return vtk_to_numpy(points.GetArray(i))
    raise KeyError(prefix)


x = vtk_to_numpy(data.GetPoints().GetData())[:, :2]
v = field("velocity")[:, :2]
m = field("mass")
body = field("body")
print("t = %g s, %d particles" % (time, len(x)))
# Stress-point runs: the velocity particles (the lattice's nodes) are the rings; the stress
# particles inside them carry no momentum and are left out.
try:
    nodes = field("stress_point") == 0
except KeyError:
    nodes = np.ones(len(x), dtype=bool)
rings = [np.where((body == b) & nodes)[0] for b in (0, 1)]
for b, idx in enumerate(rings):
    xr = x[idx]
    d = np.linalg.norm(xr[:, None, :] - xr[None, :, :], axis=2)
    np.fill_diagonal(d, np.inf)
    isolated = int(np.sum(d.min(axis=1) > 1.5 * spacing))
    mass = m[idx].sum()
    print(
        "body %d: bridge %.2f dx, %d isolated, x_cm %.4f m, v_cm %.3f m/s"
        % (
            b,
            longest_spanning_edge(xr) / spacing,
            isolated,
            (m[idx] * xr[:, 0]).sum() / mass,
            (m[idx] * v[idx, 0]).sum() / mass,
        )
    )
a, b = x[rings[0]], x[rings[1]]
gap = min(np.linalg.norm(b - p, axis=1).min() for p in a)
print("gap %.2f dx" % (gap / spacing))
