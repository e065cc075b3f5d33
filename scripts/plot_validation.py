#!/usr/bin/python3
"""Validation plots for docs/validation/, made from seastrip's own output.

1. docs/validation/vugts1968_semicircle.png: `seastrip hydro2d` on the unit semicircle
   (examples/sections/semicircle.csv) against Vugts (1968) (tests/data/vugts1968).
2. docs/validation/ikeda1978_eddy.png: Ikeda's eddy damping formula against his 2D-cylinder
   measurements (tests/data/ikeda1978), from the table the validation test
   writes (tests/validation/roll_ikeda1978_test.cpp, SEASTRIP_VALIDATION_OUTPUT).
3. docs/validation/motions2d_rao.png: `seastrip motions2d` RAOs of the thesis' triangle and of
   Ikeda's box, with wave damping only and with the Ikeda viscous components.
4. docs/validation/memory_kernels.png: retardation functions and their Kramers-Kronig
   reconstruction (from tests/validation/memory_kramers_kronig_test.cpp).
5. docs/validation/timedomain_vs_fd.png: `seastrip simulate2d` (linear) against the
   `seastrip motions2d` harmonic solution for the thesis triangle.
6. docs/validation/triangle_transfer_functions.png (+ .csv): positive and negative heave and roll
   amplitudes of the triangle per wave amplitude, linear and non-linear, at 1, 2 and 3 cm (the
   thesis' figures 6.x), from `seastrip simulate2d` runs.
7. docs/validation/wigley_journee1992.png: strip-theory heave and pitch of the Wigley hulls in
   head waves and the Fn 0.3 coefficients and wave loads against Journee (1992)
   (tests/data/journee1992-wigley), from tests/validation/strip_wigley_journee1992_test.cpp.
8. docs/validation/s175_rao.png: `seastrip rao examples/s175/s175.toml` (Fn 0.2, five headings),
   and the beam-sea roll RAO with wave damping only and with the Ikeda ship components.
10. docs/validation/s175_mean_loads_pressures.png: `seastrip rao examples/s175/s175.toml` in head
   seas (Fn 0 and 0.2: sigma_aw and its reflection part; the three hull points' pressure
   amplitudes) and in beam seas at Fn 0 (the sway drift force with the motions and by the
   short-wave reflection formula).
9. docs/validation/finite_depth_rectangle.png: `seastrip hydro2d --water-depth` on the box B/T = 2
   at h/T = 1.25, 1.5, 3, 5 and in deep water, against the matched eigenfunction expansion the
   validation test evaluates (tests/validation/bem2d_finite_depth_test.cpp, SEASTRIP_VALIDATION_OUTPUT).
11. docs/validation/bem2d_drift.png: the mean drift force in beam seas of a held semicircle and box
   B/T = 2 by near-field pressure integration and by Maruo's far field (`seastrip hydro2d`), and of
   the box floating freely without viscous damping (`seastrip motions2d`), with the energy balance
   |R|^2 + |T|^2.

Usage: scripts/plot_validation.py [--build build/release] [--only NAME ...]
(NAME: vugts ikeda motions memory timedomain transfer wigley s175 depth loads)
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



def data_lines(handle):
    """The lines of a seastrip CSV output without its provenance comment ("# seastrip ...")."""
    return (line for line in handle if not line.startswith("#"))

def read_curve(path):
    xs, ys = [], []
    with open(path) as handle:
        for line in handle:
            if line.startswith("#"):  # citation lines
                continue
            parts = line.replace(",", " ").split()
            if len(parts) >= 2:
                xs.append(float(parts[0]))
                ys.append(float(parts[1]))
    return xs, ys


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--build", default=os.path.join(ROOT, "build/release"))
    parser.add_argument("--only", nargs="*", default=None, help="make only these plots")
    args = parser.parse_args()
    args.seastrip = os.path.join(args.build, "apps/seastrip")
    plots = [("vugts", plot_vugts, "vugts1968_semicircle.png"), ("ikeda", plot_ikeda, "ikeda1978_eddy.png"),
             ("motions", plot_motions, "motions2d_rao.png"), ("memory", plot_memory, "memory_kernels.png"),
             ("timedomain", plot_time_vs_frequency, "timedomain_vs_fd.png"),
             ("transfer", plot_transfer_functions, "triangle_transfer_functions.png"),
             ("wigley", plot_wigley, "wigley_journee1992.png"), ("s175", plot_s175, "s175_rao.png"),
             ("depth", plot_finite_depth, "finite_depth_rectangle.png"),
             ("loads", plot_s175_mean_loads, "s175_mean_loads_pressures.png"),
             ("drift", plot_drift, "bem2d_drift.png")]
    for name, function, png in plots:
        if args.only is None or name in args.only:
            function(args, os.path.join(ROOT, "docs/validation", png))


def plot_vugts(args, out):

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
            rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(data_lines(handle))]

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
        base = os.path.join(ROOT, "tests/data/vugts1968", key)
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
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


def plot_finite_depth(args, out):
    rho, g, beam, draught = 1025.0, 9.81, 2.0, 1.0
    depths = [1.25, 1.5, 3.0, 5.0]
    curves = {}
    with tempfile.TemporaryDirectory() as tmp:
        section = write_box_half_section(tmp)
        for depth in depths + [None]:
            result = os.path.join(tmp, f"box_{depth}.csv")
            command = [args.seastrip, "hydro2d", "--section", section, "--symmetric", "--omega", "0.3:3.2:59",
                       "--rho", str(rho), "--g", str(g), "--quiet", "--out", result]
            if depth is not None:
                command += ["--water-depth", str(depth * draught)]
            subprocess.run(command, check=True)
            curves[depth] = read_rows(result)
        env = dict(os.environ, SEASTRIP_VALIDATION_OUTPUT=tmp)
        subprocess.run([os.path.join(args.build, "tests/validation_bem2d"), "--gtest_filter=Bem2dFiniteDepth.HeavingRectangle*"],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        reference = read_rows(os.path.join(tmp, "finite_depth_rectangle.csv"))
    scale_a = rho * beam * draught
    scale_b = scale_a * math.sqrt(g / draught)
    figure, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    colours = dict(zip(depths, ["tab:red", "tab:orange", "tab:green", "tab:blue"]))
    for depth, rows in curves.items():
        kt = [float(r["omega"]) ** 2 * draught / g for r in rows]
        style = dict(color=colours[depth], lw=1.5, label=f"h/T = {depth:g}") if depth else dict(color="k", ls="--", lw=1.2, label="deep water")
        left.plot(kt, [float(r["a33"]) / scale_a for r in rows], **style)
        right.plot(kt, [float(r["b33"]) / scale_b for r in rows], **style)
    for i, depth in enumerate(depths):
        rows = [r for r in reference if abs(float(r["depth_over_draught"]) - depth) < 1e-9]
        kt = [float(r["omega"]) ** 2 * draught / g for r in rows]
        label = "eigenfunction expansion" if i == 0 else None
        left.plot(kt, [float(r["a33_eigenfunction"]) / scale_a for r in rows], "o", mfc="none", color=colours[depth], label=label)
        right.plot(kt, [float(r["b33_eigenfunction"]) / scale_b for r in rows], "o", mfc="none", color=colours[depth], label=label)
    left.set_title(r"heave added mass $a_{33}/(\rho B T)$")
    right.set_title(r"heave damping $b_{33}/(\rho B T \sqrt{g/T})$")
    for ax in (left, right):
        ax.set_xlabel("$K T$")
        ax.grid(alpha=0.3)
    left.legend(fontsize=8, loc="center right")
    figure.suptitle("Box B/T = 2 heaving in finite depth: seastrip hydro2d --water-depth (lines) against the matched "
                    "eigenfunction expansion (circles)")
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


def plot_drift(args, out):
    """2D mean drift force in beam seas: near field against far field, fixed and floating."""
    rho, g = 1025.0, 9.81
    half_wall = 0.5 * rho * g  # the standing wave at a wall, per unit length and zeta^2
    with tempfile.TemporaryDirectory() as tmp:
        sections = {
            "semicircle R = 1 m (60 panels)": (os.path.join(ROOT, "examples/sections/semicircle.csv"), 60, 1.0),
            "box B/T = 2 (120 panels)": (write_box_half_section(tmp), 120, 1.0),
        }
        fixed = {}
        for label, (path, panels, draught) in sections.items():
            result = os.path.join(tmp, f"fixed_{panels}.csv")
            subprocess.run([args.seastrip, "hydro2d", "--section", path, "--symmetric", "--panels", str(panels),
                            "--omega", "0.4:5.0:47", "--rho", str(rho), "--g", str(g), "--quiet", "--out", result], check=True)
            fixed[label] = (read_rows(result), draught)
        case = os.path.join(tmp, "floating_box.toml")
        with open(case, "w") as handle:
            handle.write("[section]\npoints = [[1.0, 0.0], [1.0, -1.0], [0.0, -1.0]]\nsymmetric = true\n"
                         "[body]\nlength = 1.0\nz_g = -0.2\nroll_radius_of_gyration = 0.7\n"
                         "[waves]\namplitude = [0.01]\n[frequencies]\nomega = \"0.4:5.0:47\"\n"
                         "[roll_damping]\nmodel = \"none\"\n[environment]\nrho = 1025.0\ng = 9.81\n")
        floating_path = os.path.join(tmp, "floating.csv")
        subprocess.run([args.seastrip, "motions2d", case, "--quiet", "--out", floating_path], check=True)
        floating = read_rows(floating_path)
    figure, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    colours = ["tab:blue", "tab:red"]
    for colour, (label, (rows, draught)) in zip(colours, fixed.items()):
        kt = [float(r["omega"]) ** 2 * draught / g for r in rows]
        left.plot(kt, [float(r["drift_near_field"]) / half_wall for r in rows], color=colour, lw=1.5,
                  label=f"{label}, held: near field")
        left.plot(kt, [float(r["drift_far_field"]) / half_wall for r in rows], "o", ms=3.5, mfc="none", color=colour,
                  label="  far field (Maruo)")
        right.plot(kt, [float(r["reflection"]) ** 2 + float(r["transmission"]) ** 2 for r in rows], color=colour, lw=1.5,
                   label=f"{label}, held")
    kt = [float(r["omega"]) ** 2 * 1.0 / g for r in floating]
    left.plot(kt, [float(r["drift_force"]) / half_wall for r in floating], "k--", lw=1.3,
              label="box B/T = 2 floating freely (far field, no viscous damping)")
    right.plot(kt, [float(r["reflection"]) ** 2 + float(r["transmission"]) ** 2 for r in floating], "k--", lw=1.3,
               label="box B/T = 2 floating freely")
    left.axhline(1.0, color="0.5", lw=0.8, ls=":")
    left.set_title(r"mean drift force $F_y / (\frac{1}{2}\rho g \zeta_a^2)$ per unit length (1: full reflection)")
    right.set_title(r"energy: $|R|^2 + |T|^2$ (1 without viscous damping)")
    right.set_ylim(0.98, 1.02)
    for ax in (left, right):
        ax.set_xlabel("$K T$")
        ax.grid(alpha=0.3)
    left.legend(fontsize=8, loc="lower right")
    right.legend(fontsize=8, loc="lower right")
    figure.suptitle("2D sections in beam seas: seastrip hydro2d (held) and motions2d (floating), deep water")
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


def write_box_half_section(directory):
    """The box B = 2 m, T = 1 m as a half-section file (waterline -> bilge -> keel); its path."""
    path = os.path.join(directory, "box.csv")
    with open(path, "w") as handle:
        handle.write("y,z\n1.0,0.0\n1.0,-1.0\n0.0,-1.0\n")
    return path


def read_rows(path):
    with open(path) as handle:
        return list(csv.DictReader(data_lines(handle)))


def plot_ikeda(args, out):
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, SEASTRIP_VALIDATION_OUTPUT=tmp)
        subprocess.run([os.path.join(args.build, "tests/validation_motions2d"), "--gtest_filter=Ikeda1978.*"],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        rows = read_rows(os.path.join(tmp, "ikeda1978_eddy.csv"))
    figure, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    labels = [f"{r['model']}{r['row']}" for r in rows]
    measured = [float(r["measured_B_E_hat"]) for r in rows]
    predicted = [float(r["predicted_B_E_hat"]) for r in rows]
    reliable = [float(r["eddy_fraction"]) >= 0.5 for r in rows]
    left.loglog(measured, predicted, "o", color="0.6", mfc="none", label="eddy part < 50 % of total")
    left.loglog([m for m, ok in zip(measured, reliable) if ok], [p for p, ok in zip(predicted, reliable) if ok], "o",
                color="tab:blue", label="eddy part >= 50 % of total (tested, 25 %)")
    for label, m, p in zip(labels, measured, predicted):
        left.annotate(label, (m, p), textcoords="offset points", xytext=(4, -3), fontsize=7)
    span = [min(measured + predicted) * 0.7, max(measured + predicted) * 1.4]
    left.plot(span, span, "k-", lw=0.8)
    left.plot(span, [v * 1.25 for v in span], "k:", lw=0.8)
    left.plot(span, [v * 0.75 for v in span], "k:", lw=0.8, label="+-25 %")
    left.set_xlabel(r"measured $\hat B_E$ (Ikeda 1978)")
    left.set_ylabel(r"predicted $\hat B_E$ (seastrip)")
    left.set_title("Eddy damping of 2D cylinders A-L", fontsize=10)
    left.legend(fontsize=8)
    left.grid(alpha=0.3, which="both")
    gammas = [float(r["gamma"]) for r in rows]
    curve_x = [0.05 * i for i in range(1, 401)]
    right.plot(curve_x, [0.5 * (0.87 * math.exp(-x) - 4 * math.exp(-0.187 * x) + 3) for x in curve_x], "k-",
               label="Ikeda's fitted $C_P(\\gamma)$")
    right.plot([g for g, ok in zip(gammas, reliable) if ok and g < 20],
               [float(r["measured_C_P"]) for r, ok, g in zip(rows, reliable, gammas) if ok and g < 20], "o",
               color="tab:blue", label="implied by the measurements")
    right.plot([g for g, ok in zip(gammas, reliable) if not ok and g < 20],
               [float(r["measured_C_P"]) for r, ok, g in zip(rows, reliable, gammas) if not ok and g < 20], "o",
               color="0.6", mfc="none")
    right.set_xlabel(r"velocity ratio $\gamma = V_{max}/V_{mean}$")
    right.set_ylabel("$C_P$")
    right.set_xlim(0, 20)
    right.set_title("Pressure coefficient against velocity ratio (model L, gamma = 218, off scale)", fontsize=10)
    right.legend(fontsize=8)
    right.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


def run_motions(seastrip, case_path, model, tmp):
    with open(case_path) as handle:
        text = handle.read()
    text = text.replace('model = "ikeda"', f'model = "{model}"')
    case = os.path.join(tmp, f"{model}_{os.path.basename(case_path)}")
    with open(case, "w") as handle:
        handle.write(text)
    result = os.path.join(tmp, f"{model}_{os.path.basename(case_path)}.csv")
    subprocess.run([seastrip, "motions2d", case, "--quiet", "--out", result], check=True, stderr=subprocess.DEVNULL)
    rows = read_rows(result)
    by_amplitude = {}
    for r in rows:
        by_amplitude.setdefault(float(r["wave_amplitude"]), []).append(r)
    return by_amplitude


def plot_motions(args, out):
    figure, axes = plt.subplots(2, 2, figsize=(13, 8.5))
    cases = [("examples/triangle-cylinder/triangle.toml", "Thesis triangle (45-deg V, B 0.293 m)"),
             ("examples/ikeda-box/box.toml", "Ikeda's box A (B 0.28 m, d 0.112 m, sharp bilges)")]
    with tempfile.TemporaryDirectory() as tmp:
        for column, (case, title) in enumerate(cases):
            wave_only = run_motions(args.seastrip, os.path.join(ROOT, case), "none", tmp)
            viscous = run_motions(args.seastrip, os.path.join(ROOT, case), "ikeda", tmp)
            first = next(iter(wave_only.values()))
            omega = [float(r["omega"]) for r in first]
            roll_ax, heave_ax = axes[0, column], axes[1, column]
            roll_ax.plot(omega, [float(r["roll_per_wave_slope"]) for r in first], "k--", lw=1.2,
                         label="wave damping only (any amplitude)")
            heave_ax.plot(omega, [float(r["heave_amp"]) for r in first], "k--", lw=1.2, label="wave damping only")
            for amplitude, rows in viscous.items():
                roll_ax.plot(omega, [float(r["roll_per_wave_slope"]) for r in rows], "-", lw=1.4,
                             label=f"+ Ikeda viscous, zeta_a = {amplitude * 100:g} cm")
                heave_ax.plot(omega, [float(r["heave_amp"]) for r in rows], "-", lw=1.0)
            roll_ax.set_yscale("log")
            roll_ax.set_title(title + ": roll", fontsize=10)
            roll_ax.set_ylabel(r"roll / $(k\zeta_a)$")
            heave_ax.set_title(title + ": heave of G", fontsize=10)
            heave_ax.set_ylabel(r"heave / $\zeta_a$")
            for ax in (roll_ax, heave_ax):
                ax.set_xlabel(r"$\omega$ [rad/s]")
                ax.grid(alpha=0.3, which="both")
            roll_ax.legend(fontsize=8)
    figure.suptitle("seastrip motions2d in beam waves: RAOs with and without Ikeda's viscous roll damping")
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


def plot_memory(args, out):
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, SEASTRIP_VALIDATION_OUTPUT=tmp)
        subprocess.run([os.path.join(args.build, "tests/validation_memory"), "--gtest_filter=KramersKronig.*"],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        data = {name: (read_rows(os.path.join(tmp, f"{name}_kernels.csv")),
                       read_rows(os.path.join(tmp, f"{name}_kramers_kronig.csv"))) for name in ("semicircle", "rectangle")}
    figure, axes = plt.subplots(2, 3, figsize=(15, 8))
    for row, (name, (kernels, kk)) in enumerate(data.items()):
        t = [float(r["t"]) for r in kernels]
        for key in ("K22", "K33", "K44"):
            axes[row, 0].plot(t, [float(r[key]) for r in kernels], label=key)
        axes[row, 0].set_xlim(0, 12)
        axes[row, 0].set_title(f"{name}: retardation functions", fontsize=10)
        axes[row, 0].set_xlabel("t [s]")
        axes[row, 0].legend(fontsize=8)
        omega = [float(r["omega"]) for r in kk]
        for col, (key, label) in enumerate((("a33", "heave added mass"), ("b33", "heave damping")), start=1):
            axes[row, col].plot(omega, [float(r[key]) for r in kk], "k-", lw=2, label="BEM")
            axes[row, col].plot(omega, [float(r[key + "_rebuilt"]) for r in kk], "--", color="tab:orange",
                                label="rebuilt from K(t)")
            axes[row, col].set_title(f"{name}: {label}", fontsize=10)
            axes[row, col].set_xlabel(r"$\omega$ [rad/s]")
            axes[row, col].legend(fontsize=8)
        for ax in axes[row]:
            ax.grid(alpha=0.3)
    figure.suptitle("Radiation memory: K(t) from the BEM damping and the Kramers-Kronig reconstruction (R = 1 m, B = 2 m)")
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


TRIANGLE_SIM = """[section]
points = [[0.1465, 0.0], [0.0, -0.1465]]
symmetric = true
[body]
length = 1.5
z_g = -0.040
roll_inertia = 0.79
[waves]
amplitude = {amplitude}
omega = {omega}
[roll_damping]
model = "{damping}"
[mooring]
sway_stiffness = 60.0
[simulation]
restoring = "{restoring}"
froude_krylov = "{restoring}"
duration = {duration}
summary_periods = 10
[environment]
rho = 1000.0
"""


def simulate(seastrip, tmp, amplitude, omega, restoring, damping="ikeda", duration=None):
    duration = duration or 50 * 2 * math.pi / omega
    case = os.path.join(tmp, f"sim_{amplitude}_{omega}_{restoring}.toml")
    with open(case, "w") as handle:
        handle.write(TRIANGLE_SIM.format(amplitude=amplitude, omega=omega, restoring=restoring, damping=damping,
                                         duration=duration))
    result = os.path.join(tmp, f"sim_{amplitude}_{omega}_{restoring}.csv")
    subprocess.run([seastrip, "simulate2d", case, "--quiet", "--out", result], check=True, stderr=subprocess.DEVNULL)
    summary = {r["quantity"]: r for r in read_rows(result.replace(".csv", "_summary.csv"))}
    return read_rows(result), summary


def plot_time_vs_frequency(args, out):
    omega, amplitude = 4.8, 0.01
    with tempfile.TemporaryDirectory() as tmp:
        series, _ = simulate(args.seastrip, tmp, amplitude, omega, "linear", damping="none")
        case = os.path.join(tmp, "fd.toml")
        with open(os.path.join(ROOT, "examples/triangle-cylinder/triangle.toml")) as handle:
            text = handle.read()
        text = text.replace('omega = "3.0:10.0:71"', f"values = [{omega}]").replace(
            "amplitude = [0.01, 0.02, 0.03]", f"amplitude = {amplitude}").replace('model = "ikeda"', 'model = "none"')
        text += "\n[mooring]\nsway_stiffness = 60.0\n"
        with open(case, "w") as handle:
            handle.write(text)
        fd_out = os.path.join(tmp, "fd.csv")
        subprocess.run([args.seastrip, "motions2d", case, "--quiet", "--out", fd_out], check=True,
                       stderr=subprocess.DEVNULL)
        fd = read_rows(fd_out)[0]
    t = [float(r["t"]) for r in series]
    figure, axes = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    for ax, mode in zip(axes, ("sway", "heave", "roll")):
        ax.plot(t, [float(r[mode]) for r in series], "-", color="tab:blue", lw=1.4, label="time domain (Cummins)")
        amp, phase = float(fd[f"{mode}_amp"]) * amplitude, math.radians(float(fd[f"{mode}_phase_deg"]))
        ax.plot(t, [amp * math.cos(omega * x + phase) for x in t], "k--", lw=1.0, label="frequency domain")
        ax.set_ylabel(mode + (" [rad]" if mode == "roll" else " [m]"))
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    figure.suptitle(f"Thesis triangle, linear, regular beam waves omega = {omega} rad/s, zeta_a = {amplitude} m "
                    "(start from rest, 4-period ramp)")
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")


def plot_transfer_functions(args, out):
    omegas = [3.77, 4.6, 5.1, 5.6, 6.3, 7.5, 8.8]  # the thesis' 3.77-8.80 rad/s
    amplitudes = [0.01, 0.02, 0.03]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for omega in omegas:
            k = omega * omega / 9.81
            _, linear = simulate(args.seastrip, tmp, 0.01, omega, "linear")
            rows.append(dict(model="linear", amplitude=0.01, omega=omega,
                             heave_pos=float(linear["heave"]["positive_amplitude"]) / 0.01,
                             heave_neg=float(linear["heave"]["negative_amplitude"]) / 0.01,
                             roll_pos=float(linear["roll"]["positive_amplitude"]) / (k * 0.01),
                             roll_neg=float(linear["roll"]["negative_amplitude"]) / (k * 0.01)))
            for amplitude in amplitudes:
                _, s = simulate(args.seastrip, tmp, amplitude, omega, "nonlinear")
                rows.append(dict(model="nonlinear", amplitude=amplitude, omega=omega,
                                 heave_pos=float(s["heave"]["positive_amplitude"]) / amplitude,
                                 heave_neg=float(s["heave"]["negative_amplitude"]) / amplitude,
                                 roll_pos=float(s["roll"]["positive_amplitude"]) / (k * amplitude),
                                 roll_neg=float(s["roll"]["negative_amplitude"]) / (k * amplitude)))
    with open(out.replace(".png", ".csv"), "w") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    figure, axes = plt.subplots(2, 2, figsize=(13, 8.5))
    for col, sign in enumerate(("pos", "neg")):
        for row, (mode, label) in enumerate((("heave", r"heave / $\zeta_a$"), ("roll", r"roll / $(k\zeta_a)$"))):
            ax = axes[row, col]
            linear = [r for r in rows if r["model"] == "linear"]
            ax.plot([r["omega"] for r in linear], [r[f"{mode}_{sign}"] for r in linear], "k--o", ms=4, label="linear")
            for amplitude in amplitudes:
                sel = [r for r in rows if r["model"] == "nonlinear" and r["amplitude"] == amplitude]
                ax.plot([r["omega"] for r in sel], [r[f"{mode}_{sign}"] for r in sel], "-o", ms=4,
                        label=f"non-linear, zeta_a = {amplitude * 100:g} cm")
            ax.set_title(f"{'positive' if sign == 'pos' else 'negative'} {mode} amplitudes", fontsize=10)
            ax.set_ylabel(label)
            ax.set_xlabel(r"$\omega$ [rad/s]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    figure.suptitle("Thesis triangle in regular beam waves, time domain: positive and negative amplitudes "
                    "(Ikeda friction damping, soft moorings)")
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"wrote {out}")



def plot_wigley(args, out):
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, SEASTRIP_VALIDATION_OUTPUT=tmp)
        subprocess.run([os.path.join(args.build, "tests/validation_strip"), "--gtest_filter=WigleyJournee1992.*"],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        points = read_rows(os.path.join(tmp, "wigley_head_waves.csv"))
        curves = read_rows(os.path.join(tmp, "wigley_rao_curves.csv"))
        heave_coefficients = read_rows(os.path.join(tmp, "wigley_forced_heave.csv"))
        loads = read_rows(os.path.join(tmp, "wigley_wave_loads.csv"))
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    styles = {"0.0": "C0", "0.2": "C1", "0.3": "C2"}
    for model, column in (("III", 0), ("IV", 1)):
        for quantity, row, label in (("heave", 0, "heave / zeta_a"), ("pitch", 1, "pitch / (2 pi zeta_a / L)")):
            ax = axes[row][column]
            for fn, colour in styles.items():
                xs = [float(c["lambda_over_L"]) for c in curves if c["model"] == model and float(c["Fn"]) == float(fn)]
                key = "heave" if quantity == "heave" else "pitch_2pi_over_L"
                ys = [float(c[key]) for c in curves if c["model"] == model and float(c["Fn"]) == float(fn)]
                if not xs:
                    continue
                ax.plot(xs, ys, colour, label=f"seastrip Fn {fn}")
                measured = [(float(p["lambda_over_L"]), float(p[f"measured_{quantity}"])) for p in points
                            if p["model"] == model and float(p["Fn"]) == float(fn) and p[f"measured_{quantity}"]]
                if measured:
                    ax.plot(*zip(*measured), "o", color=colour, mfc="none", label=f"Journee (1992) Fn {fn}")
            ax.set_title(f"Wigley {model}, head waves: {quantity}")
            ax.set_xlabel("lambda / L")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
    ax = axes[0][2]
    w = [float(r["w_nd"]) for r in heave_coefficients]
    ax.plot(w, [float(r["computed_A33"]) for r in heave_coefficients], "C0-", label="A33 seastrip")
    ax.plot(w, [float(r["measured_A33"]) for r in heave_coefficients], "C0o", mfc="none", label="A33 Journee")
    ax.plot(w, [float(r["computed_B33"]) for r in heave_coefficients], "C3-", label="B33 seastrip")
    ax.plot(w, [float(r["measured_B33"]) for r in heave_coefficients], "C3s", mfc="none", label="B33 Journee")
    ax.set_title("Wigley III, Fn 0.3: forced heave")
    ax.set_xlabel("omega_e sqrt(L/g)")
    ax.set_ylabel("A33/(rho V), B33/(rho V) sqrt(L/g)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax = axes[1][2]
    lam = [float(r["lambda_over_L"]) for r in loads]
    ax.plot(lam, [float(r["computed_X3"]) for r in loads], "C0-", label="X3 seastrip (Haskind)")
    ax.plot(lam, [float(r["computed_X3_direct"]) for r in loads], "C0--", label="X3 seastrip (direct)")
    ax.plot(lam, [float(r["measured_X3"]) for r in loads], "C0o", mfc="none", label="X3 Journee")
    ax.plot(lam, [float(r["computed_X5"]) for r in loads], "C3-", label="X5 seastrip")
    ax.plot(lam, [float(r["measured_X5"]) for r in loads], "C3s", mfc="none", label="X5 Journee")
    ax.set_title("Wigley III, Fn 0.3: wave loads (restrained)")
    ax.set_xlabel("lambda / L")
    ax.set_ylabel("|X3|/(C33 zeta), |X5|/(k C55 zeta)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def run_rao(seastrip, case_path, tmp, name, replace=None):
    text = open(case_path).read()
    for old, new in (replace or {}).items():
        text = text.replace(old, new)
    case = os.path.join(tmp, name + ".toml")
    with open(case, "w") as handle:
        handle.write(text.replace('file = "s175.seaway"', 'file = "%s"' % os.path.join(ROOT, "examples/s175/s175.seaway")))
    result = os.path.join(tmp, name + ".csv")
    subprocess.run([seastrip, "rao", case, "--quiet", "--out", result], check=True, stderr=subprocess.DEVNULL)
    return read_rows(result)


def plot_s175(args, out):
    case = os.path.join(ROOT, "examples/s175/s175.toml")
    with tempfile.TemporaryDirectory() as tmp:
        rows = run_rao(args.seastrip, case, tmp, "ikeda")
        beam = {"headings_deg = [180.0, 135.0, 90.0, 45.0, 0.0]": "headings_deg = [90.0]",
                'omega = "0.20:1.30:45"': 'omega = "0.20:0.60:161"'}
        beam_ikeda = run_rao(args.seastrip, case, tmp, "beam_ikeda", beam)
        beam_none = run_rao(args.seastrip, case, tmp, "beam_none", dict(beam, **{'model = "ikeda"': 'model = "none"'}))
        beam_zero = run_rao(args.seastrip, case, tmp, "beam_zero", dict(beam, **{"froude_numbers = [0.2]": "froude_numbers = [0.0]"}))
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for heading in sorted({float(r["heading_deg"]) for r in rows}, reverse=True):
        sel = [r for r in rows if float(r["heading_deg"]) == heading]
        lam = [float(r["wave_length_ratio"]) for r in sel]
        axes[0].plot(lam, [float(r["heave_amp"]) for r in sel], label=f"{heading:g} deg")
        axes[1].plot(lam, [float(r["pitch_amp"]) for r in sel], label=f"{heading:g} deg")
    for ax, name in ((axes[0], "heave / zeta_a"), (axes[1], "pitch / (k zeta_a)")):
        ax.set_xlabel("lambda / Lpp")
        ax.set_ylabel(name)
        ax.set_xlim(0, 3)
        ax.set_title(f"S-175, Fn 0.2: {name.split()[0]}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[2]
    for data, label in ((beam_none, "Fn 0.2, wave damping only"), (beam_ikeda, "Fn 0.2, + Ikeda (1 m waves)"),
                        (beam_zero, "Fn 0, + Ikeda (1 m waves)")):
        ax.plot([float(r["omega"]) for r in data], [float(r["roll_amp"]) for r in data], label=label)
    ax.set_yscale("log")
    ax.set_xlabel("omega [rad/s]")
    ax.set_ylabel("roll / (k zeta_a)")
    ax.set_title("S-175 beam seas: roll")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def finish_wave_length_axes(ax, ylabel, title):
    """Labels, range, grid and legend of a panel over lambda / Lpp from 0.2 to 2."""
    ax.set_xlabel("lambda / Lpp")
    ax.set_ylabel(ylabel)
    ax.set_xlim(0.2, 2.0)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def plot_s175_mean_loads(args, out):
    case = os.path.join(ROOT, "examples/s175/s175.toml")
    headings = "headings_deg = [180.0, 135.0, 90.0, 45.0, 0.0]"
    omegas = 'omega = "0.20:1.30:45"'
    with tempfile.TemporaryDirectory() as tmp:
        head = {}
        for froude in ("0.0", "0.2"):
            head[froude] = run_rao(args.seastrip, case, tmp, f"head_{froude}",
                                   {headings: "headings_deg = [180.0]", omegas: 'omega = "0.25:1.40:70"',
                                    "froude_numbers = [0.2]": f"froude_numbers = [{froude}]"})
        beam = run_rao(args.seastrip, case, tmp, "beam_zero",
                       {headings: "headings_deg = [90.0]", omegas: 'omega = "0.25:1.40:70"', "froude_numbers = [0.2]": "froude_numbers = [0.0]"})
    rho, g, length = 1025.0, 9.81, 175.0
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    ax = axes[0]
    for froude, colour in (("0.0", "tab:blue"), ("0.2", "tab:red")):
        rows = head[froude]
        lam = [float(r["wave_length_ratio"]) for r in rows]
        # sigma_aw = R_aw / (rho g B^2 / L); the reflection part in the same units
        scale = [float(r["sigma_aw"]) / float(r["added_resistance"]) if float(r["added_resistance"]) != 0.0 else 0.0 for r in rows]
        ax.plot(lam, [float(r["sigma_aw"]) for r in rows], color=colour, label=f"Fn {froude}: R_aw")
        ax.plot(lam, [float(r["added_resistance_reflection"]) * sc for r, sc in zip(rows, scale)], "--", color=colour,
                label=f"Fn {froude}: its short-wave reflection part")
    finish_wave_length_axes(ax, r"$\sigma_{aw} = R_{aw} / (\rho g B^2 / L)$", "S-175 head seas: added resistance")
    ax = axes[1]
    lam = [float(r["wave_length_ratio"]) for r in beam]
    wall = 0.5 * rho * g * length  # full reflection along the length
    ax.plot(lam, [float(r["drift_force_y_beam_sea"]) / wall for r in beam], label="with the motions (sections' far field)")
    ax.plot(lam, [float(r["drift_force_y_reflection"]) / wall for r in beam], "--", label="short-wave reflection formula")
    finish_wave_length_axes(ax, r"$F_y / (\rho g L / 2)$ per unit squared amplitude", "S-175 beam seas, Fn 0: mean sway drift")
    ax = axes[2]
    rows = head["0.2"]
    lam = [float(r["wave_length_ratio"]) for r in rows]
    for name in ("keel_midship", "bilge_port", "bow_starboard"):
        ax.plot(lam, [float(r[name + "_pressure_amp"]) / (rho * g) for r in rows], label=name)
    finish_wave_length_axes(ax, r"$|p| / (\rho g \zeta_a)$", "S-175 head seas, Fn 0.2: hull pressures")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
