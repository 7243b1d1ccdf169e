#!/usr/bin/env python3
"""`simulate-motions --point NAME` writes the heave and sway of the hull file's point NAME.

Reference: the rigid-body kinematics of the record at G from the same seed (the same wave
components): heave_p = heave + y roll - x pitch and sway_p = sway + x yaw - z roll, with (x, y, z)
the point's offset from G (x - LCG, y, z - KG, offsetFromCentreOfGravity), sample by sample; the
rotations are the same columns. The CSV prints 9 significant digits, so the identity holds to
1e-7 m (the rounding of a 1 m heave, plus 100 m times the rounding of a 0.01 rad angle).
Also: --point and --imu together are refused. Exit 0 when every check holds.
"""
import argparse
import csv
import io
import subprocess
import sys

import yaml


def record(cli, *args):
    out = subprocess.run([cli, "simulate-motions", *args], check=True, capture_output=True, text=True).stdout
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(io.StringIO(out))]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True)
    parser.add_argument("--hull", required=True)
    parser.add_argument("--sea", required=True)
    args = parser.parse_args()
    with open(args.hull) as f:
        hull = yaml.safe_load(f)
    bow = next(p for p in hull["points"] if p["name"] == "bow")
    x, y, z = bow["x"] - hull["mass"]["lcg"], bow["y"], bow["z"] - hull["mass"]["kg"]
    # the strip method and coarse bins: the identity is kinematics, the same for any RAOs
    common = ["--hull", args.hull, "--method", "strip", "--speed", "8", "--sea", args.sea, "--seed", "7",
              "--duration", "300", "--rate", "2", "--frequencies", "100", "--directions", "12"]
    at_g, at_bow = record(args.cli, *common), record(args.cli, *common, "--point", "bow")
    failures = 0
    worst_heave = max(abs(b["heave"] - (g["heave"] + y * g["roll"] - x * g["pitch"])) for g, b in zip(at_g, at_bow))
    worst_sway = max(abs(b["sway"] - (g["sway"] + x * g["yaw"] - z * g["roll"])) for g, b in zip(at_g, at_bow))
    same_rotations = all(g[k] == b[k] for g, b in zip(at_g, at_bow) for k in ("time", "roll", "pitch", "yaw"))
    moved = max(abs(b["heave"] - g["heave"]) for g, b in zip(at_g, at_bow))
    for ok, what in [(len(at_g) == len(at_bow) == 601, "601 samples each (0 to 300 s at 2 Hz)"),
                     (same_rotations, "the rotations are the record at G's"),
                     (worst_heave <= 1e-7, "heave of the bow = heave + y roll - x pitch (worst %.2g m)" % worst_heave),
                     (worst_sway <= 1e-7, "sway of the bow = sway + x yaw - z roll (worst %.2g m)" % worst_sway),
                     (moved > 0.1, "the bow's heave differs from G's (by up to %.3g m)" % moved)]:
        print(("ok   " if ok else "FAIL ") + what)
        failures += not ok
    both = subprocess.run([args.cli, "simulate-motions", *common, "--point", "bow", "--imu", "bow"],
                          capture_output=True, text=True)
    ok = both.returncode == 2 and "--imu and --point" in both.stderr
    print(("ok   " if ok else "FAIL ") + "--point with --imu is refused: " + both.stderr.strip())
    failures += not ok
    print("%d passed, %d failed" % (6 - failures, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
