#!/usr/bin/env python3
"""The S-175 in irregular head seas, non-linear, in the time domain: the peak distribution of the
midship bending moment (sagging against hogging) against the Rayleigh distribution of a linear
response. Runs the built-in main example's case (examples/s175/simulate_irregular.toml) for
600 s. Writes irregular_simulation.png.
Run: PYTHONPATH=build/release/python python3 python/examples/irregular_simulation.py
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import seastrip  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
case = seastrip.load_case(os.path.join(root, "examples", "s175", "simulate_irregular.toml"))
case["simulation"]["duration"] = 600.0
ts = seastrip.simulate(case)

moment = ts.midship_moment.where(ts.time > ts.attrs["statistics_from"], drop=True).values
moment = moment - moment.mean()
# Peaks between successive zero up-crossings: hogging (positive) and sagging (negative) maxima.
crossings = np.flatnonzero((moment[:-1] < 0) & (moment[1:] >= 0))
hogging = np.array([moment[a:b].max() for a, b in zip(crossings[:-1], crossings[1:])])
sagging = np.array([-moment[a:b].min() for a, b in zip(crossings[:-1], crossings[1:])])
sigma = moment.std()

figure, ax = plt.subplots(figsize=(7, 4.5))
for peaks, label in ((hogging, "hogging"), (sagging, "sagging")):
    x = np.sort(peaks)
    exceedance = 1.0 - np.arange(1, len(x) + 1) / (len(x) + 1)
    ax.semilogy(x / sigma, exceedance, "o", ms=4, label=f"{label} ({len(x)} peaks)")
r = np.linspace(0, 4, 100)
ax.semilogy(r, np.exp(-r**2 / 2), "k--", label="Rayleigh (linear, narrow-band)")
ax.set_xlabel("peak / standard deviation of the moment")
ax.set_ylabel("probability of exceedance")
ax.set_ylim(1e-3, 1.2)
ax.grid(alpha=0.3, which="both")
ax.legend()
ax.set_title("S-175, Fn 0.2, JONSWAP Hs 4 m Tp 10 s: midship vertical bending moment", fontsize=10)
figure.tight_layout()
figure.savefig("irregular_simulation.png", dpi=110)
print(f"wrote irregular_simulation.png; mean of the highest third: hogging {np.sort(hogging)[-len(hogging) // 3:].mean():.3g}"
      f" N m, sagging {np.sort(sagging)[-len(sagging) // 3:].mean():.3g} N m")
