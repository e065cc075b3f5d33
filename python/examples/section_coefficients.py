#!/usr/bin/env python3
"""Added mass, damping and exciting force of a ship's midship section against frequency.

The section (20 m beam, 8 m draught, 2.5 m bilge radius) is given as arrays; the result is an
xarray.Dataset in Capytaine's layout. Writes section_coefficients.png.
Run: PYTHONPATH=build/release/python python3 python/examples/section_coefficients.py
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import seastrip  # noqa: E402

# Half-section from the waterline down the side, round the bilge, to the keel on the centreline.
bilge = np.linspace(0.0, np.pi / 2, 10)[1:]  # the side ends where the bilge starts
points = np.vstack([[[10.0, 0.0], [10.0, -5.5]],
                    np.column_stack([7.5 + 2.5 * np.cos(bilge), -5.5 - 2.5 * np.sin(bilge)]),
                    [[0.0, -8.0]]])
ds = seastrip.hydrodynamics(section=points, symmetric=True, omega=np.linspace(0.2, 2.0, 46),
                            numerics={"panels": 60})

heave = dict(radiating_dof="Heave", influenced_dof="Heave")
figure, axes = plt.subplots(1, 3, figsize=(13, 3.8))
ds.added_mass.sel(**heave).plot(ax=axes[0])
axes[0].axhline(ds.infinite_frequency_added_mass.sel(**heave), ls="--", color="0.5", label="A33(inf)")
axes[0].legend()
ds.radiation_damping.sel(**heave).plot(ax=axes[1])
np.abs(ds.excitation_force.sel(influenced_dof="Heave").isel(wave_direction=0)).plot(ax=axes[2])
axes[2].set_ylabel("|F3| per unit wave amplitude [N/m/m]")
for ax in axes:
    ax.set_title("")
    ax.grid(alpha=0.3)
figure.suptitle(f"midship section in beam seas ({ds.attrs['source']})", fontsize=10)
figure.tight_layout()
figure.savefig("section_coefficients.png", dpi=110)
print("wrote section_coefficients.png; heave added mass at 1 rad/s:",
      f"{ds.added_mass.sel(**heave).interp(omega=1.0).item():.4g} kg/m")
