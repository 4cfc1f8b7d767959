#!/usr/bin/python3
"""Draws the oscillating plate's tip displacement against time (README.md, tip.png).

The verification test writes each run's tip history when SHARD_PLATE_DIR is set:
    mkdir -p plate
    SHARD_PLATE_DIR=plate build/tests/verification/test_oscillating_plate \\
        --gtest_also_run_disabled_tests
    samples/oscillating-plate/plot_tip.py plate samples/oscillating-plate/tip.png
Each FORMULATION.csv in the directory (columns t, tip_y) becomes one line.
"""
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# docs/validation.md, case C2: T = 2 pi / omega, omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), kL = 1.875104.
E, NU, RHO, H, L, KL = 2.0e6, 0.3975, 1000.0, 0.02, 0.2, 1.8751040687119611
PERIOD = 2 * math.pi / math.sqrt(E * H * H * (KL / L) ** 4 / (12 * RHO * (1 - NU * NU)))


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [float(r["t"]) for r in rows], [1e3 * float(r["tip_y"]) for r in rows]


def main(directory, png):
    fig, ax = plt.subplots(figsize=(6.0, 3.0), dpi=80)
    for path in sorted(Path(directory).glob("*.csv")):
        t, y = read(path)
        step = max(1, len(t) // 800)
        ax.plot(t[::step], y[::step], lw=1.0, label=path.stem)
    for k in range(1, 3):
        ax.axvline(k * PERIOD, color="0.6", lw=0.6, ls="--")
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel("t [s]  (dashed: multiples of T = %.4f s)" % PERIOD)
    ax.set_ylabel("tip displacement y [mm]")
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
