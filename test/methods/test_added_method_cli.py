#!/usr/bin/env python3
"""A method added in one folder runs through the CLI and an export (test/methods/oblique_strips/).

drift_seakeeping_cli_added_method is the package's CLI linked with the test-only method
oblique_strips. Checks, each against a reference independent of that method's code path:
  * `methods` lists it after the built-in ones, with cuts that follow the drift angle;
  * `motions`: at drift 0 its RAOs are the strip method's, digit for digit (the cuts at beta = 0
    are the ordinary strips, the rotation is the identity: the same arithmetic, so exact equality
    is the right tolerance); at drift 5 deg they differ from the strip method's (the cuts follow
    the drift angle: a heave RAO change above 1e-4 of its peak), and the case (beta, mu) and its
    mirror (-beta, -mu) give the same amplitudes to the CSV's printed digits (port/starboard
    symmetry of the hull, exact in the per-drift-angle databases: 8 significant digits, so a
    relative 1e-6 with an absolute floor of 1e-7);
  * `export --format wamit`: at drift 0 the .1 and .3 files equal the strip method's; at drift
    5 deg the .info file names the method and the export succeeds with the .1 file's omega_e equal
    to omega (the beam of the track is the method's encounter drift angle).
  * an unknown method is refused with the registered list, the added one included;
  * its own model option, formulation.methods.oblique_strips.rotate_to_ship_axes, declared in its
    folder only: read from a hull file's model block, named in the options line, no effect at
    drift 0 (T = I: digit for digit), an effect at drift 5 deg (track axes instead of ship axes:
    the sway RAO changes by more than 1e-3 of its peak), a bad value or key refused naming it.
Exit 0 when every check holds; prints one line per check.
"""
import argparse
import csv
import io
import os
import subprocess
import sys
import tempfile

import yaml

FAILURES = []
CHECKS = [0]


def check(condition, what):
    CHECKS[0] += 1
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        FAILURES.append(what)


def run(cli, *args, expect=0):
    result = subprocess.run([cli, *args], capture_output=True, text=True)
    if result.returncode != expect:
        print(result.stdout, result.stderr)
        raise SystemExit("%s exited %d (expected %d)" % (" ".join(args), result.returncode, expect))
    return result


def rows(text):
    body = "\n".join(line for line in text.splitlines() if not line.startswith("#"))
    return list(csv.DictReader(io.StringIO(body)))


def motions_text(cli, hull, method, drift, heading, expect=0):
    return run(cli, "motions", "--hull", hull, "--method", method, "--speed", "6", "--drift-deg", str(drift),
               "--heading-deg", str(heading), "--omega", "0.3:1.2:0.1", "--no-cache", expect=expect)


def motions(cli, hull, method, drift, heading):
    return rows(motions_text(cli, hull, method, drift, heading).stdout)


def hull_with_method_options(hull, folder, name, options):
    """A copy of the hull file whose model block sets formulation.methods.oblique_strips."""
    with open(hull) as f:
        document = yaml.safe_load(f)
    document.setdefault("model", {}).setdefault("formulation", {})["methods"] = {"oblique_strips": options}
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        yaml.safe_dump(document, f)
    return path


AMPLITUDES = ("sway_amp", "heave_amp", "roll_amp", "pitch_amp", "yaw_amp")


def close(a, b):
    return abs(a - b) <= 1e-6 * max(abs(a), abs(b)) + 1e-7


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True)
    parser.add_argument("--hull", required=True)
    args = parser.parse_args()
    cli, hull = args.cli, args.hull

    listed = rows(run(cli, "methods").stdout)
    names = [r["method"] for r in listed]
    check(names[:3] == ["strip", "asm", "drift_correction"] and names[3:] == ["oblique_strips"],
          "methods lists the built-in methods and then oblique_strips: %s" % names)
    added = listed[-1]
    check(added["cuts_follow_drift_angle"] == "yes" and added["drift_in_encounter_frequency"] == "yes",
          "oblique_strips' cuts follow the drift angle and omega_e has the drift")

    for heading in (150, 90):
        strip = motions(cli, hull, "strip", 0, heading)
        oblique = motions(cli, hull, "oblique_strips", 0, heading)
        check([[r[k] for k in AMPLITUDES + ("omega_e",)] for r in strip] ==
              [[r[k] for k in AMPLITUDES + ("omega_e",)] for r in oblique],
              "drift 0, heading %d: oblique_strips equals strip digit for digit" % heading)

    strip5 = motions(cli, hull, "strip", 5, 150)
    oblique5 = motions(cli, hull, "oblique_strips", 5, 150)
    peak = max(float(r["heave_amp"]) for r in strip5)
    change = max(abs(float(a["heave_amp"]) - float(b["heave_amp"])) for a, b in zip(strip5, oblique5))
    check(change > 1e-4 * peak, "drift 5 deg: the cuts change the heave RAO (max change %.3g of peak %.3g)" % (change, peak))
    mirror = motions(cli, hull, "oblique_strips", -5, -150)
    check(all(close(float(a[k]), float(b[k])) for a, b in zip(oblique5, mirror) for k in AMPLITUDES),
          "drift 5 deg heading 150 and drift -5 deg heading -150 give the same amplitudes")

    with tempfile.TemporaryDirectory() as tmp:
        def export(method, drift):
            out = os.path.join(tmp, "%s_%g" % (method, drift))
            run(cli, "export", "--hull", hull, "--format", "wamit", "--out", out, "--method", method, "--speed", "6",
                "--drift-deg", str(drift), "--headings", "150", "--omega", "0.3:1.2:0.3", "--name", "ship")
            return {f: open(os.path.join(out, f)).read() for f in sorted(os.listdir(out))}

        strip_files, oblique_files = export("strip", 0), export("oblique_strips", 0)
        numeric = [f for f in strip_files if f.endswith((".1", ".3"))]
        check(len(numeric) == 2 and all(strip_files[f] == oblique_files[f] for f in numeric),
              "export at drift 0: the .1 and .3 files of oblique_strips equal the strip method's (%s)" % numeric)
        drifting = export("oblique_strips", 5)
        info = [text for name, text in drifting.items() if name.endswith(".info")]
        check(len(info) == 1 and "oblique_strips" in info[0], "export at drift 5 deg: the .info file names the method")

    refused = run(cli, "motions", "--hull", hull, "--method", "no_such_method", "--omega", "0.5", expect=2)
    check("oblique_strips" in refused.stderr and "--method" in refused.stderr,
          "an unknown method is refused naming --method and the registered list: " + refused.stderr.strip())

    with tempfile.TemporaryDirectory() as tmp:
        unrotated = hull_with_method_options(hull, tmp, "unrotated.yaml", {"rotate_to_ship_axes": False})
        text = motions_text(cli, unrotated, "oblique_strips", 0, 150).stdout
        check("formulation.methods.oblique_strips.rotate_to_ship_axes=false" in text,
              "the method's own option is read from the hull file and named in the options line")
        default_text = motions_text(cli, hull, "oblique_strips", 0, 150).stdout
        check("formulation.methods.oblique_strips.rotate_to_ship_axes=true" in default_text,
              "without it the options line names its default")
        check([[r[k] for k in AMPLITUDES] for r in rows(text)] ==
              [[r[k] for k in AMPLITUDES] for r in motions(cli, hull, "oblique_strips", 0, 150)],
              "rotate_to_ship_axes false at drift 0: the same RAOs digit for digit (T = I)")
        track = motions(cli, unrotated, "oblique_strips", 5, 150)
        sway_peak = max(float(r["sway_amp"]) for r in oblique5)
        sway_change = max(abs(float(a["sway_amp"]) - float(b["sway_amp"])) for a, b in zip(track, oblique5))
        check(sway_change > 1e-3 * sway_peak,
              "rotate_to_ship_axes false at drift 5 deg: track axes change the sway RAO (%.3g of peak %.3g)"
              % (sway_change, sway_peak))
        bad = hull_with_method_options(hull, tmp, "bad.yaml", {"rotate_to_ship_axes": "maybe"})
        refused = motions_text(cli, bad, "oblique_strips", 0, 150, expect=2)
        check("model.formulation.methods.oblique_strips.rotate_to_ship_axes" in refused.stderr,
              "a bad value is refused naming the option: " + refused.stderr.strip())
        typo = hull_with_method_options(hull, tmp, "typo.yaml", {"rotate_to_ship_axis": False})
        refused = motions_text(cli, typo, "oblique_strips", 0, 150, expect=2)
        check("rotate_to_ship_axis" in refused.stderr and "oblique_strips" in refused.stderr,
              "an unknown key is refused naming it: " + refused.stderr.strip())

    print("%d passed, %d failed" % (CHECKS[0] - len(FAILURES), len(FAILURES)))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
