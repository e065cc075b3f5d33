#!/usr/bin/python3
"""Validation plots for docs/validation/, made from seastrip's own output.

Runs `seastrip hydro2d` on the unit semicircle (examples/sections/semicircle.csv) and plots
added mass, damping, exciting forces and far-field wave ratios against Vugts (1968), using the
data in ../shared/validation/vugts1968 (see its README for provenance).

Usage: scripts/plot_validation.py [--seastrip build/release/apps/seastrip] [--shared ../shared]
"""
import argparse
import csv
import math
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read_curve(path):
    xs, ys = [], []
    with open(path) as handle:
        for line in handle:
            parts = line.replace(",", " ").split()
            if len(parts) >= 2:
                xs.append(float(parts[0]))
                ys.append(float(parts[1]))
    return xs, ys


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seastrip", default=os.path.join(ROOT, "build/release/apps/seastrip"))
    parser.add_argument("--shared", default=os.path.join(ROOT, "..", "shared"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs/validation/vugts1968_semicircle.png"))
    args = parser.parse_args()

    radius, rho, g = 1.0, 1025.0, 9.81
    mass = rho * math.pi * radius**2 / 2
    scale = math.sqrt(radius / g)
    omega_min, omega_max, count = 0.05 / scale, 2.0 / scale, 80
    with tempfile.TemporaryDirectory() as tmp:
        result = os.path.join(tmp, "semicircle.csv")
        subprocess.run([args.seastrip, "hydro2d", "--section", os.path.join(ROOT, "examples/sections/semicircle.csv"),
                        "--symmetric", "--omega", f"{omega_min}:{omega_max}:{count}", "--rho", str(rho), "--g", str(g),
                        "--quiet", "--out", result], check=True)
        with open(result) as handle:
            rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(handle)]

    omega_star = [r["omega"] * scale for r in rows]
    ours = {
        "axx": [r["a22"] / mass for r in rows],
        "bxx": [r["b22"] * scale / mass for r in rows],
        "azz": [r["a33"] / mass for r in rows],
        "bzz": [r["b33"] * scale / mass for r in rows],
        "fx": [r["absF2"] / (mass * g * r["wave_number"]) for r in rows],
        "fz": [r["absF3"] / (rho * g * 2 * radius) for r in rows],
        "wx": [r["Abar2_port"] for r in rows],
        "wz": [r["Abar3_port"] for r in rows],
    }
    titles = {
        "axx": "sway added mass $a_{22}/m$", "bxx": r"sway damping $b_{22}\sqrt{R/g}/m$",
        "azz": "heave added mass $a_{33}/m$", "bzz": r"heave damping $b_{33}\sqrt{R/g}/m$",
        "fx": r"sway force $|F_2|/(m g k)$", "fz": r"heave force $|F_3|/(2\rho g R)$",
        "wx": r"sway wave ratio $\bar A_2$", "wz": r"heave wave ratio $\bar A_3$",
    }
    figure, axes = plt.subplots(2, 4, figsize=(16, 7.5))
    for ax, key in zip(axes.flat, ours):
        base = os.path.join(args.shared, "validation/vugts1968", key)
        x, y = read_curve(base + "_analytical.csv")
        ax.plot(x, y, "k--", lw=1.2, label="Vugts (1968) theory")
        x, y = read_curve(base + "_experimental.csv")
        ax.plot(x, y, "o", mfc="none", color="0.45", ms=4, label="Vugts (1968) experiment")
        ax.plot(omega_star, ours[key], "-", color="tab:blue", lw=1.6, label="seastrip hydro2d")
        ax.set_title(titles[key], fontsize=10)
        ax.set_xlabel(r"$\omega\sqrt{R/g}$")
        ax.set_xlim(0, 2.0)
        ax.grid(alpha=0.3)
    axes.flat[0].set_ylim(0, 2.0)
    axes.flat[2].set_ylim(0, 3.0)
    axes.flat[0].legend(fontsize=8)
    figure.suptitle("Semicircle R = 1 m, deep water: seastrip (Frank close-fit, default panels, lid) vs Vugts (1968)")
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
