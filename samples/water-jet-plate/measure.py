#!/usr/bin/env python3
"""The water jet's figures from a result of rigid-plate.toml or aluminium-plate.toml (README.md).

    python3 samples/water-jet-plate/measure.py RESULT.h5

At every output step: the pressure on the plate under the jet's centre (the SPH-FE contact's
force on the plate's top nodes within 1 mm of the axis over their tributary area), the total force of the jet on the plate, and the plate's deflection under the centre;
then the peak pressure against Wilbeck's Hugoniot pressure rho0 (c0 + s u0) u0 and the late mean
pressure and force against the stagnation pressure rho0 u0^2 / 2 and the momentum flux
rho0 u0^2 A (a quarter of the jet). The output steps are 2 or 5 us apart: the peak between them is
missed (tests/verification/test_water_jet_plate.cpp reads every step).
"""
import math
import sys

import h5py
import numpy as np

RHO, SPEED, RADIUS, C0, S = 1000.0, 100.0, 0.005, 1650.0, 1.92  # the cases' jet and water


def main(path):
    result = h5py.File(path, "r")
    X = result["fe_parts/plate/reference_position"][:]
    edge = np.diff(np.unique(np.round(X[:, 0], 12))).min()  # the elements' edge along x
    far = X[:, 0].max()
    side = lambda c: np.where(np.isclose(c, 0.0) | np.isclose(c, far), edge / 2, edge)
    area = side(X[:, 0]) * side(X[:, 1])
    top = np.isclose(X[:, 2], X[:, 2].max())
    gauge = top & (np.hypot(X[:, 0], X[:, 1]) <= 1e-3 + 1e-9)
    centre = int(np.flatnonzero(top & np.isclose(X[:, 0], 0) & np.isclose(X[:, 1], 0))[0])
    rows = []
    print("  time [us]  centre pressure [MPa]  force on the plate [N]  deflection [mm]")
    for name in sorted(result["steps"].keys()):
        step = result["steps"][name]
        nodes = step["fe/plate/nodes"]
        force = -nodes["contact_force"][:, 2]
        rows.append((step.attrs["time"], force[gauge].sum() / area[gauge].sum(), force[top].sum(),
                     nodes["displacement"][centre, 2]))
        t, p, f, w = rows[-1]
        print("  %9.1f  %21.2f  %22.1f  %15.3f" % (1e6 * t, p / 1e6, f, 1e3 * w))
    rows = np.array(rows)
    hugoniot = RHO * (C0 + S * SPEED) * SPEED
    flux = RHO * SPEED ** 2 * math.pi * RADIUS ** 2 / 4
    late = rows[:, 0] >= 0.5 * rows[-1, 0]
    print("peak centre pressure %.1f MPa against the Hugoniot pressure %.1f MPa (%+.1f %%)"
          % (rows[:, 1].max() / 1e6, hugoniot / 1e6, 100 * (rows[:, 1].max() / hugoniot - 1)))
    print("mean over the second half: centre %.2f MPa against the stagnation pressure %.2f MPa; "
          "force %.1f N against the momentum flux %.1f N (%+.1f %%)"
          % (rows[late, 1].mean() / 1e6, 0.5 * RHO * SPEED ** 2 / 1e6, rows[late, 2].mean(), flux,
             100 * (rows[late, 2].mean() / flux - 1)))
    print("peak deflection under the centre %.3f mm" % (1e3 * rows[:, 3].min()))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
