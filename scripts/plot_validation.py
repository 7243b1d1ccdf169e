#!/usr/bin/python3
"""Validation and drift-effect plots for docs/validation/VALIDATION.md, made from the CLI's output.

Runs `drift_seakeeping_cli motions` (and `coefficients`) on config/s175.yaml, reads the VERES
tables in test/data, and writes PNG figures to docs/figures (or --out).

    /usr/bin/python3 scripts/plot_validation.py --cli build/devel/lib/drift_seakeeping/drift_seakeeping_cli
"""
import argparse
import csv
import io
import math
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KNOT = 0.514444
G = 9.81
MODES = ["sway", "heave", "roll", "pitch", "yaw"]
ROTATIONS = {"roll", "pitch", "yaw"}


def run_cli(cli, command, **options):
    # --resolved-only: at speed in head seas the short waves meet the ship above the encounter
    # frequency the sections resolve; those frequencies are left out of the curves
    args = [cli, command, "--hull", os.path.join(ROOT, "config", "s175.yaml"), "--resolved-only"]
    for key, value in options.items():
        args += ["--" + key.replace("_", "-"), str(value)]
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    # the CSV follows '#' lines (method, model options)
    return list(csv.DictReader(line for line in io.StringIO(text) if not line.startswith("#")))


def veres_raos(speed_kn, veres_heading):
    rows = []
    with open(os.path.join(ROOT, "test", "data", "s175_veres_motion_rao.csv")) as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            if float(row["speed_kn"]) == speed_kn and float(row["heading_veres_deg"]) == veres_heading:
                rows.append(row)
    return rows


def nondimensional(mode, amplitude, omega):
    """translations per zeta, rotations per k zeta"""
    return amplitude / (omega * omega / G) if mode in ROTATIONS else amplitude


def save_rao_figure(fig, axes, modes, xlabel, title, out, name):
    """Labels a row of RAO panels (rotations over k zeta), writes the PNG and returns its path."""
    for ax, mode in zip(axes, modes):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(mode + (" / (k zeta)" if mode in ROTATIONS else " / zeta"))
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    path = os.path.join(out, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_veres(cli, out, speed_kn, veres_heading, modes, name, title):
    ours = run_cli(cli, "motions", speed=speed_kn * KNOT, heading_deg=180 - veres_heading, method="strip",
                   omega="0.15:1.6:0.01")
    veres = veres_raos(speed_kn, veres_heading)
    fig, axes = plt.subplots(1, len(modes), figsize=(4.2 * len(modes), 3.4))
    for ax, mode in zip(axes, modes):
        x = [float(r["wavelength_over_lpp"]) for r in ours]
        y = [nondimensional(mode, float(r[mode + "_amp"]), float(r["omega"])) for r in ours]
        ax.plot(x, y, "b-", label="drift_seakeeping (strip)")
        xv = [float(r["lambda_over_Lpp"]) for r in veres]
        yv = [nondimensional(mode, float(r[mode + "_amp"]), float(r["omega_rad_s"])) for r in veres]
        ax.plot(xv, yv, "ko", ms=3.5, label="VERES 4.02")
        ax.set_xlim(0, 3.5)
    return save_rao_figure(fig, axes, modes, "lambda / Lpp", title, out, name)


def plot_rao_family(cli, out, curves, title, name):
    """RAOs of the five modes for several runs of `motions`: curves = [(label, style, options)]."""
    fig, axes = plt.subplots(1, 5, figsize=(20, 3.4))
    for label, style, options in curves:
        rows = run_cli(cli, "motions", omega="0.15:1.6:0.01", **options)
        for ax, mode in zip(axes, MODES):
            x = [float(r["omega"]) for r in rows]
            y = [nondimensional(mode, float(r[mode + "_amp"]), float(r["omega"])) for r in rows]
            ax.plot(x, y, style, label=label)
    return save_rao_figure(fig, axes, MODES, "omega [rad/s]", title, out, name)


STYLES = ("k-", "b--", "r-.")


def plot_drift_effect(cli, out, method, heading_deg, speed, name):
    curves = [("drift %d deg" % drift, style, dict(speed=speed, heading_deg=heading_deg, drift_deg=drift, method=method))
              for drift, style in zip((0, 5, 10), STYLES)]
    title = "S-175, %s, U = %.1f m/s, wave heading %g deg: effect of the drift angle" % (method, speed, heading_deg)
    return plot_rao_family(cli, out, curves, title, name)


def registered_methods(cli):
    """The method names of `drift_seakeeping_cli methods` (the core's registry), in its order."""
    rows = subprocess.run([cli, "methods"], check=True, capture_output=True, text=True).stdout.splitlines()
    return [row.split(",")[0] for row in rows[1:] if row]


def plot_methods_side_by_side(cli, out, drift, heading_deg, speed, name):
    styles = STYLES + ("g:", "m-", "c--")
    curves = [(method, style, dict(speed=speed, heading_deg=heading_deg, drift_deg=drift, method=method))
              for method, style in zip(registered_methods(cli), styles)]
    title = "S-175, drift %g deg, U = %.1f m/s, wave heading %g deg: the methods" % (drift, speed, heading_deg)
    return plot_rao_family(cli, out, curves, title, name)


def plot_spread(cli, out, drift, heading_deg, speed, name):
    """The default method with the model's uncertainty band (motions --spread) and the published
    variants (seed ASM, perturbation drift correction) for comparison."""
    common = dict(speed=speed, heading_deg=heading_deg, drift_deg=drift)
    args = [cli, "motions", "--hull", os.path.join(ROOT, "config", "s175.yaml"), "--resolved-only", "--spread",
            "--omega", "0.15:1.6:0.01"]
    for key, value in common.items():
        args += ["--" + key.replace("_", "-"), str(value)]
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    band = list(csv.DictReader(line for line in io.StringIO(text) if not line.startswith("#")))
    fig, axes = plt.subplots(1, 5, figsize=(20, 3.4))
    x = [float(r["omega"]) for r in band]
    for ax, mode in zip(axes, MODES):
        low = [nondimensional(mode, float(r[mode + "_min"]), float(r["omega"])) for r in band]
        high = [nondimensional(mode, float(r[mode + "_max"]), float(r["omega"])) for r in band]
        ax.fill_between(x, low, high, color="0.8", label="band (--spread)")
        ax.plot(x, [nondimensional(mode, float(r[mode + "_amp"]), float(r["omega"])) for r in band], "k-",
                label="asm (default: consistent)")
    for label, style, options in (("asm seed", "b--", dict(method="asm", asm_variant="seed")),
                                  ("drift_correction perturbation", "r-.",
                                   dict(method="drift_correction", drift_correction_solution="perturbation"))):
        rows = run_cli(cli, "motions", omega="0.15:1.6:0.01", **common, **options)
        for ax, mode in zip(axes, MODES):
            ax.plot([float(r["omega"]) for r in rows],
                    [nondimensional(mode, float(r[mode + "_amp"]), float(r["omega"])) for r in rows], style, label=label)
    title = "S-175, drift %g deg, U = %.1f m/s, wave heading %g deg: default, band and published variants" % (
        drift, speed, heading_deg)
    return save_rao_figure(fig, axes, MODES, "omega [rad/s]", title, out, name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=os.path.join(ROOT, "build", "devel", "lib", "drift_seakeeping",
                                                       "drift_seakeeping_cli"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "figures"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    written = [
        plot_veres(args.cli, args.out, 0.0, 0.0, ["heave", "pitch"], "s175_head_seas_0kn.png",
                   "S-175 head seas, 0 kn: strip method vs VERES"),
        plot_veres(args.cli, args.out, 20.0, 0.0, ["heave", "pitch"], "s175_head_seas_20kn.png",
                   "S-175 head seas, 20 kn: strip method vs VERES"),
        plot_veres(args.cli, args.out, 0.0, 90.0, ["sway", "heave", "roll"], "s175_beam_seas_0kn.png",
                   "S-175 beam seas, 0 kn (VERES roll includes two anti-roll tanks)"),
        plot_veres(args.cli, args.out, 15.0, 30.0, ["sway", "heave", "roll", "pitch", "yaw"], "s175_bow_quartering_15kn.png",
                   "S-175 bow-quartering seas (150 deg), 15 kn (VERES roll includes anti-roll tanks)"),
    ]
    for method in registered_methods(args.cli):
        written.append(plot_drift_effect(args.cli, args.out, method, 150, 15 * KNOT, "drift_effect_%s.png" % method))
    written.append(plot_methods_side_by_side(args.cli, args.out, 5, 150, 15 * KNOT, "methods_drift5.png"))
    written.append(plot_methods_side_by_side(args.cli, args.out, 10, 120, 15 * KNOT, "methods_drift10_beam_bow.png"))
    written.append(plot_spread(args.cli, args.out, 10, 150, 15 * KNOT, "spread_drift10.png"))
    for path in written:
        print("wrote", os.path.relpath(path, ROOT))


if __name__ == "__main__":
    main()
