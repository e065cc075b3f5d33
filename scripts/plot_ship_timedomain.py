#!/usr/bin/python3
"""Ship time-domain studies of the S-175 for docs/validation/ship_timedomain.md, from seastrip's own runs.

Every run is `seastrip simulate examples/s175/regular_head.toml` (or parametric_roll.toml) with the
[simulation] values changed, plus `seastrip rao` on the same ship for the frequency-domain lines:

1. s175_td_wavelength.png/.csv: the thesis' study, regular head waves of steepness H/lambda = 1/40
   over lambda/L = 0.5 ... 2 at Fn 0 and 0.2: heave, pitch and midship bending moment, positive and
   negative amplitudes, non-linear (hydrostatics + Froude-Krylov over the exact wetted hull) and
   linear time domain against the strip-theory RAOs.
2. s175_td_steepness.png/.csv: the same at lambda/L = 1, Fn 0.2 over H/lambda = 1/120 ... 1/20:
   how crest/trough and hogging/sagging amplitudes part as the waves steepen.
3. s175_sag_hog.png: midship bending moment over three encounter periods, linear and non-linear,
   at H/lambda = 1/40 and 1/20.
4. s175_parametric_roll.png: roll of examples/s175/parametric_roll.toml (Fn 0, omega_e = 2.0
   omega_roll) non-linear and linear, and non-linear with the encounter frequency moved to 1.3.

Usage: scripts/plot_ship_timedomain.py [--build build/release] [--jobs 2] [--only NAME ...]
(NAME: wavelength steepness saghog parametric). Takes a few minutes (one run ~5-10 s).
"""
import argparse
import concurrent.futures
import csv
import math
import os
import re
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(ROOT, "examples/s175")
OUT = os.path.join(ROOT, "docs/validation")
LENGTH, BEAM, RHO, G = 175.0, 25.4, 1025.0, 9.81



def data_lines(handle):
    """The lines of a seastrip CSV output without its provenance comment ("# seastrip ...")."""
    return (line for line in handle if not line.startswith("#"))

def case_with(base_file, simulation=None, extra=""):
    """The text of `base_file` with [simulation] keys replaced (or added), hull file made absolute."""
    with open(base_file) as handle:
        text = handle.read()
    text = text.replace('file = "s175.seaway"', f'file = "{os.path.join(EXAMPLES, "s175.seaway")}"')
    head, _, tail = text.partition("[simulation]")
    body, bracket, rest = tail.partition("\n[")
    for key, value in (simulation or {}).items():
        rendered = f'"{value}"' if isinstance(value, str) else repr(value)
        pattern = re.compile(rf"^{key}\s*=.*$", re.M)
        if pattern.search(body):
            body = pattern.sub(f"{key} = {rendered}", body)
        else:
            body = f"\n{key} = {rendered}" + body
    return head + "[simulation]" + body + bracket + rest + extra


def simulate(args, text, name):
    path = os.path.join(args.tmp, name + ".toml")
    with open(path, "w") as handle:
        handle.write(text)
    out = os.path.join(args.tmp, name + ".csv")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    subprocess.run([args.seastrip, "simulate", path, "--quiet", "--out", out], check=True, env=env)
    with open(out[:-4] + "_summary.csv") as handle:
        summary = {row["quantity"]: row for row in csv.DictReader(data_lines(handle))}
    with open(out) as handle:
        series = {key: [] for key in next(csv.reader(data_lines(handle)))}
    with open(out) as handle:
        for row in csv.DictReader(data_lines(handle)):
            for key, value in row.items():
                series[key].append(float(value))
    return summary, series


def rao(args, fn, name):
    # A point at the origin O: the time domain reports the motions of O, the RAO table those of G.
    extra = (f"\n[conditions]\nfroude_numbers = [{fn}]\nheadings_deg = [180.0]\nwave_length_ratio = \"0.4:2.2:73\"\n"
             "\n[[points]]\nname = \"O\"\nx = 0.0\n")
    path = os.path.join(args.tmp, name + ".toml")
    with open(path, "w") as handle:
        handle.write(case_with(os.path.join(EXAMPLES, "regular_head.toml"), extra=extra))
    out = os.path.join(args.tmp, name + ".csv")
    subprocess.run([args.seastrip, "rao", path, "--quiet", "--out", out], check=True)
    with open(out) as handle:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(data_lines(handle))]


def amplitude(summary, quantity, side):
    return float(summary[quantity][f"{side}_mean"])


def regular_runs(args, cases):
    """cases: list of (key, simulation dict); returns {key: (summary, series)} run in parallel."""
    base = os.path.join(EXAMPLES, "regular_head.toml")
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(simulate, args, case_with(base, sim), f"run{i}"): key for i, (key, sim) in enumerate(cases)}
        for future in concurrent.futures.as_completed(futures):
            results[futures[future]] = future.result()
    return results


def normalised(summary, wave_amplitude, wave_number):
    """Heave / a, pitch / (k a), midship moment / (rho g a B L^2), both sides."""
    out = {}
    for side in ("positive", "negative"):
        out[f"heave_{side}"] = amplitude(summary, "heave", side) / wave_amplitude
        out[f"pitch_{side}"] = amplitude(summary, "pitch", side) / (wave_number * wave_amplitude)
        out[f"moment_{side}"] = amplitude(summary, "midship_moment", side) / (RHO * G * wave_amplitude * BEAM * LENGTH**2)
    return out


def write_csv(path, rows):
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {path}")


def fd_curves(rows):
    lam = [r["wave_length_ratio"] for r in rows]
    k = [2 * math.pi / (x * LENGTH) for x in lam]
    return lam, {
        "heave": [r["O_vertical_amp"] for r in rows],
        "pitch": [r["pitch_amp"] for r in rows],  # already per wave slope
        "moment": [r["midship_moment_amp"] / (RHO * G * BEAM * LENGTH**2) for r in rows],
    }, k


def plot_wavelength(args):
    ratios = [0.5, 0.625, 0.75, 0.875, 1.0, 1.125, 1.25, 1.5, 1.75, 2.0]
    models = ["linear", "nonlinear-hydrostatics+fk"]
    cases = []
    for fn in (0.0, 0.2):
        for ratio in ratios:
            for model in models:
                a = ratio * LENGTH / 80.0
                cases.append(((fn, ratio, model), {"froude_number": fn, "wave_length_ratio": ratio, "wave_amplitude": a,
                                                   "force_model": model, "duration": 300.0}))
    results = regular_runs(args, cases)
    rows = []
    for (fn, ratio, model), (summary, _) in sorted(results.items()):
        a = ratio * LENGTH / 80.0
        k = 2 * math.pi / (ratio * LENGTH)
        rows.append(dict(froude=fn, wave_length_ratio=ratio, model=model, wave_amplitude=a, **normalised(summary, a, k)))
    write_csv(os.path.join(OUT, "s175_td_wavelength.csv"), rows)
    fig, axes = plt.subplots(2, 3, figsize=(14, 7.5), sharex=True)
    labels = {"heave": r"heave / $\zeta_a$", "pitch": r"pitch / $k\zeta_a$", "moment": r"midship VBM / $\rho g \zeta_a B L^2$"}
    for row_index, fn in enumerate((0.0, 0.2)):
        lam_fd, fd, _ = fd_curves(rao(args, fn, f"rao{row_index}"))
        for col, quantity in enumerate(("heave", "pitch", "moment")):
            ax = axes[row_index, col]
            ax.plot(lam_fd, fd[quantity], "k-", lw=1.2, label="strip theory (FD)")
            for model, style in (("linear", "s"), ("nonlinear-hydrostatics+fk", "o")):
                sel = [r for r in rows if r["froude"] == fn and r["model"] == model]
                lam = [r["wave_length_ratio"] for r in sel]
                if model == "linear":
                    ax.plot(lam, [r[f"{quantity}_positive"] for r in sel], style, mfc="none", color="tab:blue", label="TD linear")
                else:
                    pos, neg = ("hogging", "sagging") if quantity == "moment" else ("crest side (+)", "trough side (-)")
                    ax.plot(lam, [r[f"{quantity}_positive"] for r in sel], "^-", color="tab:red", ms=5, label=f"TD non-linear, {pos}")
                    ax.plot(lam, [r[f"{quantity}_negative"] for r in sel], "v--", color="tab:green", ms=5, label=f"TD non-linear, {neg}")
            ax.set_title(f"Fn {fn}: {labels[quantity]}", fontsize=10)
            ax.grid(alpha=0.3)
            if row_index == 1:
                ax.set_xlabel(r"$\lambda / L_{pp}$")
            ax.legend(fontsize=7)
    fig.suptitle("S-175 in regular head waves, H/$\\lambda$ = 1/40: time domain (positive and negative amplitudes) vs strip theory")
    fig.tight_layout()
    path = os.path.join(OUT, "s175_td_wavelength.png")
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def plot_steepness(args):
    steepness = [120, 80, 60, 40, 30, 25, 20]
    ratio = 1.0
    cases = [((s, "nonlinear-hydrostatics+fk"), {"wave_length_ratio": ratio, "wave_amplitude": ratio * LENGTH / (2 * s),
                                                  "force_model": "nonlinear-hydrostatics+fk", "duration": 300.0})
             for s in steepness]
    cases.append(((40, "linear"), {"wave_length_ratio": ratio, "wave_amplitude": ratio * LENGTH / 80.0, "force_model": "linear",
                                   "duration": 300.0}))
    results = regular_runs(args, cases)
    k = 2 * math.pi / (ratio * LENGTH)
    rows = []
    for (s, model), (summary, _) in sorted(results.items(), key=lambda item: (item[0][1], -item[0][0])):
        a = ratio * LENGTH / (2 * s)
        rows.append(dict(wave_steepness=1.0 / s, model=model, wave_amplitude=a, **normalised(summary, a, k)))
    write_csv(os.path.join(OUT, "s175_td_steepness.csv"), rows)
    nonlinear = [r for r in rows if r["model"] != "linear"]
    linear = [r for r in rows if r["model"] == "linear"][0]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    names = {"heave": r"heave / $\zeta_a$", "pitch": r"pitch / $k\zeta_a$", "moment": r"midship VBM / $\rho g \zeta_a B L^2$"}
    for ax, quantity in zip(axes, ("heave", "pitch", "moment")):
        x = [r["wave_steepness"] for r in nonlinear]
        pos, neg = ("hogging", "sagging") if quantity == "moment" else ("positive", "negative")
        ax.plot(x, [r[f"{quantity}_positive"] for r in nonlinear], "^-", color="tab:red", label=f"non-linear, {pos}")
        ax.plot(x, [r[f"{quantity}_negative"] for r in nonlinear], "v--", color="tab:green", label=f"non-linear, {neg}")
        ax.axhline(linear[f"{quantity}_positive"], color="tab:blue", lw=1.0, label="linear (any steepness)")
        ax.set_xlabel(r"wave steepness H/$\lambda$")
        ax.set_title(names[quantity], fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(r"S-175, Fn 0.2, regular head waves $\lambda = L_{pp}$: amplitudes per wave amplitude vs steepness")
    fig.tight_layout()
    path = os.path.join(OUT, "s175_td_steepness.png")
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def plot_sag_hog(args):
    cases = []
    for s in (40, 20):
        for model in ("linear", "nonlinear-hydrostatics+fk"):
            cases.append(((s, model), {"wave_length_ratio": 1.0, "wave_amplitude": LENGTH / (2 * s), "force_model": model,
                                       "duration": 200.0}))
    results = regular_runs(args, cases)
    omega = math.sqrt(G * 2 * math.pi / LENGTH)
    speed = 0.2 * math.sqrt(G * LENGTH)
    period = 2 * math.pi / (omega + omega**2 / G * speed)
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.2))
    for ax, s in zip(axes, (40, 20)):
        for model, style in (("linear", "-"), ("nonlinear-hydrostatics+fk", "-")):
            _, series = results[(s, model)]
            t = series["t"]
            start = t[-1] - 3 * period
            sel = [i for i, value in enumerate(t) if value >= start]
            ax.plot([t[i] - start for i in sel], [series["midship_moment"][i] / 1e6 for i in sel], style,
                    label="linear" if model == "linear" else "non-linear")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_title(f"H/$\\lambda$ = 1/{s}: wave-induced midship bending moment (+ hogging)", fontsize=10)
        ax.set_xlabel("t [s] (last three encounter periods)")
        ax.set_ylabel("M [MN m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(r"S-175, Fn 0.2, regular head waves $\lambda = L_{pp}$: sagging exceeds hogging once the waves are steep")
    fig.tight_layout()
    path = os.path.join(OUT, "s175_sag_hog.png")
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def plot_parametric(args):
    base = os.path.join(EXAMPLES, "parametric_roll.toml")
    cases = {"non-linear, $\\omega_e = 2.0\\,\\omega_{roll}$": {},
             "linear, $\\omega_e = 2.0\\,\\omega_{roll}$": {"force_model": "linear"},
             "non-linear, $\\omega_e = 1.3\\,\\omega_{roll}$": {"wave_omega": 1.3 * 0.3066,
                                                                "wave_amplitude": math.pi * G / (1.3 * 0.3066) ** 2 / 40}}
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(simulate, args, case_with(base, sim), f"roll{i}"): key for i, (key, sim) in enumerate(cases.items())}
        for future in concurrent.futures.as_completed(futures):
            results[futures[future]] = future.result()
    fig, ax = plt.subplots(figsize=(10, 4))
    for label in cases:
        _, series = results[label]
        ax.plot(series["t"], [math.degrees(r) for r in series["roll"]], lw=1.0, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("roll [deg]")
    ax.set_title("S-175, Fn 0, head waves H/$\\lambda$ = 1/40, GM 1 m, 2 deg initial heel: parametric roll", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(OUT, "s175_parametric_roll.png")
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build/release"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", nargs="*", default=None)
    args = parser.parse_args()
    args.seastrip = os.path.join(args.build, "apps/seastrip")
    plots = [("wavelength", plot_wavelength), ("steepness", plot_steepness), ("saghog", plot_sag_hog),
             ("parametric", plot_parametric)]
    with tempfile.TemporaryDirectory() as tmp:
        args.tmp = tmp
        for name, function in plots:
            if args.only is None or name in args.only:
                function(args)


if __name__ == "__main__":
    main()
