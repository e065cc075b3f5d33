#!/usr/bin/env python3
"""Polar plot of a sweep's operability: percent operable against heading, one line per speed.

Usage: python3 scripts/plot_operability.py SWEEP_DIR [OUT.png]
Reads SWEEP_DIR/operability.csv (written by `seastrip sweep`, docs/sweep.md) and writes
SWEEP_DIR/operability_polar.png (or OUT.png). Headings are seastrip's: 180 deg = head seas, the
plot's 0 deg at the top; a symmetric ship's port side mirrors the starboard side shown.
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    table = {}
    for r in rows:
        table.setdefault(float(r["speed"]), []).append((float(r["heading_deg"]), float(r["operable_percent"])))
    return table


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    directory = Path(sys.argv[1])
    out = Path(sys.argv[2]) if len(sys.argv) > 2 else directory / "operability_polar.png"
    table = read(directory / "operability.csv")
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("N")  # head seas (180 deg) at the top
    ax.set_theta_direction(-1)
    for speed, points in sorted(table.items()):
        points.sort()
        headings = np.radians([180.0 - h for h, _ in points])  # angle from the bow
        ax.plot(headings, [p for _, p in points], marker="o", label=f"U = {speed:.2f} m/s")
    ax.set_rlim(0, 100)
    ax.set_thetamin(0)
    ax.set_thetamax(180)
    ax.set_title("operability [%] against the waves' angle off the bow (0 = head seas)")
    ax.legend(loc="lower left", fontsize=8)
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
