#!/usr/bin/python3
"""Draws the shock-tube profiles (density, velocity, pressure) against the exact solution.

The verification test writes the profiles when SHARD_PROFILE_DIR is set:
    mkdir -p profiles
    SHARD_PROFILE_DIR=profiles build/release/tests/verification/test_shock_tubes
    samples/shock-tube/plot_profiles.py profiles samples/shock-tube
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f)]
    rows = [r for r in rows if 0.0 <= float(r["x"]) <= 1.0]
    rows.sort(key=lambda r: float(r["x"]))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def plot(profile_csv, png, title):
    d = read(profile_csv)
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.0), dpi=90)
    for ax, key, label in zip(axes, ("rho", "u", "p"),
                              ("density", "velocity", "pressure")):
        ax.plot(d["x"], d[key + "_exact"], "k-", lw=1.0, label="exact")
        ax.plot(d["x"], d[key], "o", ms=1.6, color="tab:red", label="Shard, standard SPH")
        ax.set_xlabel("x")
        ax.set_title(label, fontsize=10)
    axes[0].legend(fontsize=7, loc="lower left")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png)


def plot_formulations(runs, png, title):
    """One figure, several formulations on the same tube: runs = [(csv, label, colour), ...]."""
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.0), dpi=90)
    exact = read(runs[0][0])
    for ax, key, label in zip(axes, ("rho", "u", "p"), ("density", "velocity", "pressure")):
        ax.plot(exact["x"], exact[key + "_exact"], "k-", lw=1.0, label="exact")
        for path, run_label, colour in runs:
            d = read(path)
            ax.plot(d["x"], d[key], "o", ms=1.3, color=colour, label=run_label)
        ax.set_xlabel("x")
        ax.set_title(label, fontsize=10)
    axes[0].legend(fontsize=6, loc="best")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    source, target = Path(sys.argv[1]), Path(sys.argv[2])
    plot(source / "sod-monaghan.csv", target / "sod.png", "Sod (B1), t = 0.2, dx = 0.0025")
    plot(source / "mild-monaghan.csv", target / "mild.png",
         "Presentation tube (B2), t = 0.2, dx = 0.0025")
    plot_formulations(
        [(source / "mild-monaghan.csv", "standard (summation density)", "tab:red"),
         (source / "mild-moving-referential-monaghan.csv", "moving-referential, variable h",
          "tab:blue"),
         (source / "mild-moving-referential-monaghan-fixed-h.csv",
          "moving-referential, constant h", "tab:green")],
        target / "mild-formulations.png",
        "Presentation tube (B2), t = 0.2, dx = 0.0025: standard and moving-referential SPH")
    plot_formulations(
        [(source / "sod-monaghan.csv", "standard (summation density), dx = 0.0025", "tab:red"),
         (source / "sod-moving-referential-monaghan.csv",
          "moving-referential (volume-weighted continuity), dx = 0.00125", "tab:blue")],
        target / "sod-formulations.png",
        "Sod (B1), t = 0.2: standard and moving-referential SPH")
