#!/usr/bin/python3
"""Draws the 2D zero-energy (checkerboard) mode's kinetic energy against time: collocated
standard SPH, stress-point without and with its zero-energy-mode viscosity.

The disabled measurement test writes the data to zero-energy-mode.csv in its working directory:
    build/release/tests/verification/test_stress_point_bar \
        --gtest_filter='*PeriodicCheckerboardMeasurement*' --gtest_also_run_disabled_tests
    samples/stress-point/plot_zero_energy_mode.py zero-energy-mode.csv \
        samples/stress-point/zero-energy-mode.png
Needs matplotlib (ParaView's pvpython has it).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    ("standard", "0"): "collocated standard SPH",
    ("stress-point", "0"): "stress-point, hourglass_viscosity = 0",
}


def main(csv_path, png):
    runs = {}
    with open(csv_path) as f:
        for row in csv.DictReader(f):
            key = (row["formulation"], row["hourglass_viscosity"])
            t, e = runs.setdefault(key, ([], []))
            t.append(float(row["time_c_L_over_dx"]))
            # The damped mode falls to round-off; the plot shows it down to 1e-8.
            e.append(max(float(row["mode_kinetic_energy_ratio"]), 1e-8))
    fig, ax = plt.subplots(figsize=(6.0, 3.2), dpi=90)
    for key, (t, e) in runs.items():
        label = LABELS.get(key, f"stress-point, hourglass_viscosity = {key[1]} (default)")
        ax.semilogy(t, e, lw=1.0, label=label)
    ax.axhline(1e-2, color="k", lw=0.6, ls="--")
    ax.text(5, 1.3e-2, "1 % of the start", fontsize=7)
    ax.set_ylim(1e-8, 3.0)
    ax.set_xlabel("time, dx / c_L")
    ax.set_ylabel("mode kinetic energy / start")
    ax.set_title("2D checkerboard v_x = 0.1 (-1)^(i+j) m/s, steel, periodic 16 x 16 cells",
                 fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
