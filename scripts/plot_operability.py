#!/usr/bin/python3
"""Polar diagram of an operability CSV (drift_seakeeping_cli operability, docs/reference/OPERABILITY.md).

    plot_operability.py polar.csv polar.png [--heading-deg MU] [--speed U] [--title TEXT]

Colour: the worst criterion ratio (value / limit) per heading x speed cell, on a polar plot with
the wave heading mu as the angle (180 deg = head seas at the top, waves travelling towards port on
the left as seen from above, counter-clockwise like mu) and the speed as the radius. The black line
is the limit contour (worst ratio = 1); the white cross marks the present heading and speed. Called
by the CLI's --png option; needs matplotlib and numpy.
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_polar(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    headings = sorted({float(r["heading_deg"]) for r in rows})
    speeds = sorted({float(r["speed"]) for r in rows})
    worst = np.full((len(speeds), len(headings)), np.nan)
    for r in rows:
        worst[speeds.index(float(r["speed"])), headings.index(float(r["heading_deg"]))] = float(r["worst_ratio"])
    return np.array(headings), np.array(speeds), worst


def closed(headings, values):
    """Repeats the first heading at +360 deg when the grid covers the full turn."""
    step = headings[1] - headings[0] if len(headings) > 1 else 360.0
    if len(headings) > 2 and abs(headings[-1] + step - 360.0 - headings[0]) < 1e-6:
        return np.append(headings, headings[0] + 360.0), np.concatenate([values, values[:, :1]], axis=1)
    return headings, values


def plot(csv_path, png_path, heading_deg=180.0, speed=None, title="operability"):
    """Writes the polar of one CSV to png_path."""
    headings, speeds, worst = read_polar(csv_path)
    h, w = closed(headings, worst)
    theta, radius = np.meshgrid(np.radians(h), speeds)
    fig, ax = plt.subplots(subplot_kw={"projection": "polar"}, figsize=(6.4, 6.0))
    ax.set_theta_zero_location("S")  # mu = 0 (following seas) at the bottom, 180 (head) at the top
    ax.set_theta_direction(1)       # counter-clockwise, like mu
    top = max(2.0, float(np.nanmax(w)))
    ax.grid(False)
    mesh = ax.pcolormesh(theta, radius, w, shading="gouraud", cmap="RdYlGn_r", vmin=0.0, vmax=top)
    if np.nanmin(w) < 1.0 < np.nanmax(w) and len(speeds) > 1:
        ax.contour(theta, radius, w, levels=[1.0], colors="black", linewidths=2.0)
    speed = speeds[-1] if speed is None else speed
    ax.plot([math.radians(heading_deg)], [speed], "wx", markersize=14, markeredgewidth=3)
    ax.plot([math.radians(heading_deg)], [speed], "kx", markersize=10, markeredgewidth=1.2)
    ax.grid(True, alpha=0.4)
    ax.set_rmax(speeds[-1] if speeds[-1] > 0 else 1.0)
    ax.set_title(title + "\nworst ratio (value / limit); black: limit; x: present mu, U", fontsize=10)
    ax.set_xlabel("wave heading mu [deg] (180 head seas), radius: speed [m/s]", fontsize=9)
    fig.colorbar(mesh, ax=ax, shrink=0.8, label="worst criterion ratio [-]")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv")
    parser.add_argument("png")
    parser.add_argument("--heading-deg", type=float, default=180.0)
    parser.add_argument("--speed", type=float, default=None)
    parser.add_argument("--title", default="operability")
    args = parser.parse_args()
    plot(args.csv, args.png, args.heading_deg, args.speed, args.title)


if __name__ == "__main__":
    main()
