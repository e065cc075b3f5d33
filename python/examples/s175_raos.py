#!/usr/bin/env python3
"""RAOs of the S-175 container ship at Fn 0.2 over five wave directions, from its case file.

Loads examples/s175/s175.toml as a dict, changes the conditions, computes the strip-theory RAOs
and plots heave, roll and pitch. Writes s175_raos.png.
Run: PYTHONPATH=build/release/python python3 python/examples/s175_raos.py
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import seastrip  # noqa: E402

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
case = seastrip.load_case(os.path.join(root, "examples", "s175", "s175.toml"))
case["conditions"] = {"froude_numbers": [0.2], "headings_deg": [180, 135, 90, 45, 0],
                      "omega": np.linspace(0.2, 1.3, 45)}
ds = seastrip.raos(case)
rao = ds.RAO.isel(forward_speed=0)
k = ds.omega**2 / ds.g  # deep-water wave number: rotations per wave slope

figure, axes = plt.subplots(1, 3, figsize=(14, 4), sharex=True)
for direction in ds.wave_direction.values:
    label = f"{seastrip.degrees(direction):.0f} deg"
    at = rao.sel(wave_direction=direction)
    axes[0].plot(ds.omega, np.abs(at.sel(radiating_dof="Heave")), label=label)
    axes[1].plot(ds.omega, np.abs(at.sel(radiating_dof="Roll")) / k, label=label)
    axes[2].plot(ds.omega, np.abs(at.sel(radiating_dof="Pitch")) / k, label=label)
for ax, title in zip(axes, ["heave / wave amplitude", "roll / wave slope", "pitch / wave slope"]):
    ax.set_title(title)
    ax.set_xlabel("wave frequency omega [rad/s]")
    ax.grid(alpha=0.3)
axes[0].legend(title="wave direction")
figure.suptitle("S-175, Fn 0.2, Ikeda roll damping (seastrip strip theory)", fontsize=10)
figure.tight_layout()
figure.savefig("s175_raos.png", dpi=110)
beam = rao.sel(wave_direction=np.pi / 2, radiating_dof="Roll")
peak = np.abs(beam / k).idxmax("omega").item()
print(f"wrote s175_raos.png; beam-sea roll peaks at omega = {peak:.3f} rad/s")
