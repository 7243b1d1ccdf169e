#!/usr/bin/python3
"""Demo of drift_seakeeping_node on the default S-175 hull.

Starts its own roscore and the node (launch/drift_seakeeping.launch), then
  1. calls ~compute_motions once and prints a short RAO table,
  2. sets the ship heading so the waves meet it at --wave-heading-deg, publishes a sweep of drift
     angles 0 ... 10 deg on drift_angle and prints what the node predicts for each (peak RAOs of
     heave, pitch and roll and the significant amplitudes in the node's sea state),
  3. starts a second node from launch/navigation_example.launch (namespace demo_nav, heading, speed
     and drift angle from nav_msgs/Odometry on /odometry/filtered), publishes one Odometry message
     with known yaw, surge u and sway v, and prints the prediction next to the expected
     U = sqrt(u^2 + v^2), beta = atan2(v, u) and mu (checked to 1e-9),
  4. writes PNG plots (RAOs of every mode for each drift angle, significant amplitudes against the
     drift angle) and the sweep as CSV into --out (default out/demo),
  5. calls ~compute_operability with drift 0 and --polar-drift-deg (10 deg) in a sea state where
     the drift angle visibly changes the operable heading sectors at the node's speed: the first
     of the node's own sea state (JONSWAP Hs 3 m, Tp 10 s, where every heading is operable at both
     drift angles) and SEA_STATE_CANDIDATES (Hs 4 m, Tp 8 s for the S-175 at 5 m/s) in which they
     differ; it says which one it chose and why, prints the sectors and writes
     operability_drift<N>.png and .csv (NORDFORSK 1987 criteria; scripts/plot_operability.py,
     docs/reference/OPERABILITY.md),
and stops every process it started (by pid). Exits non-zero on any failure.

Run after `source <build>/devel/setup.bash` with `export PATH=/usr/bin:/bin:$PATH`:
  scripts/demo.py [--out out/demo] [--wave-heading-deg 150] [--method asm]
"""
import argparse
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import rospy  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

from drift_seakeeping.msg import SeaState  # noqa: E402
from drift_seakeeping.srv import ComputeMotions, ComputeMotionsRequest  # noqa: E402
from drift_seakeeping.srv import ComputeOperability, ComputeOperabilityRequest  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from latency_benchmark import NODE, PredictionInbox, RosSession, stop_process, wait_for_subscriber  # noqa: E402

NAV_NS = "demo_nav"  # namespace of the Odometry-driven node
import plot_operability  # noqa: E402

MODES = ("sway", "heave", "roll", "pitch", "yaw")
ROTATIONS = ("roll", "pitch", "yaw")


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def display(mode, value):
    """Translations in m (per m), rotations in deg (per m) for reading."""
    return math.degrees(value) if mode in ROTATIONS else value


def unit(mode, per_metre=True):
    base = "deg" if mode in ROTATIONS else "m"
    return f"{base}/m" if per_metre else base


def print_service_table(mu, speed):
    call = rospy.ServiceProxy(NODE + "/compute_motions", ComputeMotions)
    omegas = [0.3 + 0.1 * i for i in range(10)]
    response = call(ComputeMotionsRequest(speed=speed, drift_angle=0.0, wave_heading=mu, wave_frequencies=omegas,
                                          method=""))
    if not response.success:
        raise RuntimeError(f"compute_motions failed: {response.message}")
    print(f"~compute_motions ({response.method}, U = {speed} m/s, drift 0, mu = {math.degrees(mu):.0f} deg):")
    print(f"{'omega':>7s} {'omega_e':>8s} {'heave m/m':>10s} {'pitch deg/m':>12s} {'roll deg/m':>11s}")
    for i, w in enumerate(response.wave_frequencies):
        print(f"{w:7.2f} {response.encounter_frequencies[i]:8.3f} {response.heave_amplitude[i]:10.3f} "
              f"{math.degrees(response.pitch_amplitude[i]):12.3f} {math.degrees(response.roll_amplitude[i]):11.3f}")


def sweep(drift_degrees, mu, mean_direction):
    """The complete prediction for each drift angle at relative wave heading mu."""
    inbox = PredictionInbox()
    drift = rospy.Publisher("drift_angle", Float64, queue_size=10, tcp_nodelay=True)
    heading = rospy.Publisher("heading", Float64, queue_size=10, tcp_nodelay=True)
    wait_for_subscriber(drift)
    wait_for_subscriber(heading)
    psi = wrap(mean_direction - mu)  # ship heading that gives mu
    mark = inbox.mark()
    heading.publish(Float64(psi))
    out = []
    for degrees in drift_degrees:
        beta = math.radians(degrees)
        if beta != 0.0:  # 0 is the node's start-up drift angle: nothing to send
            mark = inbox.mark()
            drift.publish(Float64(beta))
        found = inbox.wait_for(lambda m, b=beta: m.has_significant and m.drift_angle == b and
                               abs(wrap(m.heading - psi)) < 1e-9, mark, 10.0)
        if found is None:
            raise RuntimeError(f"no prediction for drift angle {degrees} deg")
        out.append((degrees, found[1]))
    return out


def odometry_message(yaw, surge, sway):
    """A robot_localization-style Odometry: pose in odom (ENU), twist of base_link in base_link."""
    msg = Odometry()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = "odom"
    msg.child_frame_id = "base_link"
    msg.pose.pose.orientation.z = math.sin(yaw / 2.0)
    msg.pose.pose.orientation.w = math.cos(yaw / 2.0)
    msg.twist.twist.linear.x = surge
    msg.twist.twist.linear.y = sway
    return msg


def odometry_prediction(log_dir, yaw=0.7, surge=6.0, sway=0.8):
    """Starts launch/navigation_example.launch in NAV_NS, publishes one Odometry message and returns
    (message, complete prediction); stops that launch by pid."""
    log = open(os.path.join(log_dir, "navigation_node.log"), "w")
    launch = subprocess.Popen(["roslaunch", "drift_seakeeping", "navigation_example.launch", f"ns:={NAV_NS}",
                               "output:=log"], stdout=log, stderr=subprocess.STDOUT)
    try:
        rospy.wait_for_service(f"/{NAV_NS}{NODE}/compute_motions", timeout=60.0)
        inbox = PredictionInbox(f"/{NAV_NS}/motion_amplitudes")
        odometry = rospy.Publisher("/odometry/filtered", Odometry, queue_size=1, tcp_nodelay=True)
        wait_for_subscriber(odometry)
        msg = odometry_message(yaw, surge, sway)
        mark = inbox.mark()
        odometry.publish(msg)
        found = inbox.wait_for(lambda m: m.has_significant and m.velocity_source == "odometry", mark, 10.0)
        if found is None:
            raise RuntimeError(f"no prediction for the Odometry message (see {log.name})")
        return msg, found[1]
    finally:
        stop_process(launch, "roslaunch navigation_example.launch")


def check_odometry_prediction(odometry, prediction, mean_direction):
    """Prints the prediction against U, beta, heading and mu from the definitions; raises on a miss."""
    u, v = odometry.twist.twist.linear.x, odometry.twist.twist.linear.y
    q = odometry.pose.pose.orientation
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    expected = {"speed": math.hypot(u, v), "drift_angle": math.atan2(v, u), "heading": yaw,
                "wave_heading": wrap(mean_direction - yaw)}
    print(f"\nOdometry-driven prediction (launch/navigation_example.launch, /odometry/filtered in "
          f"{odometry.header.frame_id}, child {odometry.child_frame_id}; no current: over ground):")
    print(f"  sent: yaw {yaw:.4f} rad, u {u:.3f} m/s, v {v:.3f} m/s")
    for name, value in expected.items():
        got = getattr(prediction, name)
        print(f"  {name:12s} expected {value:10.6f}  node {got:10.6f}  {'(rad)' if name != 'speed' else '(m/s)'}")
        if abs(wrap(got - value) if name != "speed" else got - value) > 1e-9:
            raise RuntimeError(f"Odometry prediction: {name} {got} differs from {value}")
    stamps = (prediction.header.stamp, prediction.velocity_stamp, prediction.heading_stamp)
    if any(stamp != odometry.header.stamp for stamp in stamps):
        raise RuntimeError("Odometry prediction: the stamps are not the Odometry stamp")
    print(f"  header.stamp = velocity_stamp = heading_stamp = the Odometry stamp; current_applied "
          f"{prediction.current_applied}, low_speed {prediction.low_speed}")
    print(f"  significant heave {prediction.significant_heave:.3f} m, pitch "
          f"{math.degrees(prediction.significant_pitch):.3f} deg, roll {math.degrees(prediction.significant_roll):.3f} "
          f"deg (Hs {prediction.sea_state.significant_wave_height} m, Tp {prediction.sea_state.peak_period} s)")


def peak(msg, mode):
    amplitudes = getattr(msg, mode + "_amplitude")
    i = max(range(len(amplitudes)), key=lambda k: amplitudes[k])
    return amplitudes[i], msg.wave_frequencies[i]


def print_sweep(results):
    msg0 = results[0][1]
    print(f"\nPredictions on motion_amplitudes ({msg0.method}, U = {msg0.speed} m/s, "
          f"mu = {math.degrees(msg0.wave_heading):.0f} deg; sea state Hs {msg0.sea_state.significant_wave_height} m, "
          f"Tp {msg0.sea_state.peak_period} s):")
    print(f"{'drift':>6s} | {'peak heave':>16s} {'peak pitch':>18s} {'peak roll':>18s} | "
          f"{'sig heave':>9s} {'sig pitch':>9s} {'sig roll':>9s}")
    print(f"{'deg':>6s} | {'m/m @ rad/s':>16s} {'deg/m @ rad/s':>18s} {'deg/m @ rad/s':>18s} | "
          f"{'m':>9s} {'deg':>9s} {'deg':>9s}")
    for degrees, msg in results:
        cells = []
        for mode in ("heave", "pitch", "roll"):
            value, omega = peak(msg, mode)
            cells.append(f"{display(mode, value):9.3f} @ {omega:5.2f}")
        print(f"{degrees:6.1f} | {cells[0]:>16s} {cells[1]:>18s} {cells[2]:>18s} | {msg.significant_heave:9.3f} "
              f"{math.degrees(msg.significant_pitch):9.3f} {math.degrees(msg.significant_roll):9.3f}")


def write_csv(results, path):
    with open(path, "w") as f:
        f.write("drift_deg,omega,omega_e," + ",".join(f"{m}_amplitude,{m}_phase" for m in MODES) + ","
                + ",".join(f"significant_{m}" for m in MODES) + "\n")
        for degrees, msg in results:
            for i, w in enumerate(msg.wave_frequencies):
                row = [degrees, w, msg.encounter_frequencies[i]]
                for m in MODES:
                    row += [getattr(msg, m + "_amplitude")[i], getattr(msg, m + "_phase")[i]]
                row += [getattr(msg, "significant_" + m) for m in MODES]
                f.write(",".join(f"{v:.8g}" for v in row) + "\n")


def plot(results, folder):
    colours = plt.cm.viridis([i / max(1, len(results) - 1) for i in range(len(results))])
    mu = math.degrees(results[0][1].wave_heading)
    files = []
    for mode in MODES:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for (degrees, msg), colour in zip(results, colours):
            ax.plot(msg.wave_frequencies, [display(mode, a) for a in getattr(msg, mode + "_amplitude")],
                    color=colour, label=f"{degrees:g} deg")
        ax.set_xlabel("wave frequency omega [rad/s]")
        ax.set_ylabel(f"{mode} RAO [{unit(mode)}]")
        ax.set_title(f"S-175 {mode} RAO against drift angle ({results[0][1].method}, mu = {mu:.0f} deg)")
        ax.grid(True, alpha=0.3)
        ax.legend(title="drift angle", fontsize=7, ncol=2)
        files.append(os.path.join(folder, f"rao_{mode}.png"))
        fig.tight_layout()
        fig.savefig(files[-1], dpi=110)
        plt.close(fig)
    fig, axes = plt.subplots(1, len(MODES), figsize=(15, 3.5))
    drifts = [d for d, _ in results]
    for ax, mode in zip(axes, MODES):
        ax.plot(drifts, [display(mode, getattr(m, "significant_" + mode)) for _, m in results], "o-")
        ax.set_xlabel("drift angle [deg]")
        ax.set_ylabel(f"significant {mode} [{unit(mode, per_metre=False)}]")
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"Significant amplitudes 2 sqrt(m0), Hs {results[0][1].sea_state.significant_wave_height} m, "
                 f"Tp {results[0][1].sea_state.peak_period} s")
    fig.tight_layout()
    files.append(os.path.join(folder, "significant_vs_drift.png"))
    fig.savefig(files[-1], dpi=110)
    plt.close(fig)
    return files


# Sea states tried after the node's own for the polars (Hs [m], Tp [s], JONSWAP): the first in
# which drift changes the operable sectors at the node's speed is shown. For the S-175 at 5 m/s
# (NORDFORSK criteria, asm): Hs 3 m Tp 10 s operable everywhere at drift 0 and 10 deg; Hs 4 m
# Tp 8 s operable 250-110 and 130-230 deg at drift 0, 130-100 deg at drift 10.
SEA_STATE_CANDIDATES = [(4.0, 8.0), (4.0, 10.0), (5.0, 8.0), (5.0, 10.0)]


def operability_polars(drifts_deg, sea):
    """~compute_operability in sea state `sea` (the node's parameter layout) per drift angle."""
    rospy.wait_for_service(NODE + "/compute_operability", timeout=60.0)
    call = rospy.ServiceProxy(NODE + "/compute_operability", ComputeOperability)
    out = []
    for drift in drifts_deg:
        request = ComputeOperabilityRequest()
        request.sea_state = SeaState(significant_wave_height=sea["significant_wave_height"],
                                     peak_period=sea["peak_period"], mean_direction=sea["mean_direction"],
                                     spectrum=sea.get("spectrum", "jonswap"), jonswap_gamma=sea.get("jonswap_gamma", 3.3),
                                     spreading_exponent=sea.get("spreading_exponent", 0.0))
        request.drift_angle = math.radians(drift)
        request.method = ""
        response = call(request)
        if not response.success:
            raise RuntimeError("compute_operability: " + response.message)
        out.append((drift, response.polar))
    return out


def sectors(polar, speed):
    """The operable heading sectors [(from, to) deg] at the grid speed nearest `speed`, and that speed."""
    nh, ns = len(polar.headings), len(polar.speeds)
    s = min(range(ns), key=lambda i: abs(polar.speeds[i] - speed))
    found, start = [], None
    for h in range(nh + 1):
        ok = h < nh and polar.operable[h * ns + s]
        if ok and start is None:
            start = h
        if not ok and start is not None:
            found.append((math.degrees(polar.headings[start]), math.degrees(polar.headings[h - 1])))
            start = None
    return found, polar.speeds[s]


def sector_text(found):
    return ", ".join(f"{a:.0f}-{b:.0f}" for a, b in found) or "none"


def polars_where_drift_matters(drifts_deg, speed):
    """The polars of the first sea state (the node's, then SEA_STATE_CANDIDATES) in which the
    drift angles give different operable sectors at `speed`, and a sentence saying why it was chosen."""
    node_sea = rospy.get_param(NODE + "/sea_state")
    tried = []
    for hs, tp in [(node_sea["significant_wave_height"], node_sea["peak_period"])] + SEA_STATE_CANDIDATES:
        sea = dict(node_sea, significant_wave_height=hs, peak_period=tp)
        polars = operability_polars(drifts_deg, sea)
        found = [sectors(polar, speed) for _, polar in polars]
        if any(f[0] != found[0][0] for f in found[1:]):
            why = (f"sea state for the polars: JONSWAP Hs {hs:g} m, Tp {tp:g} s, the first tried in which the drift "
                   f"angle changes the operable sectors at U = {found[0][1]:.2f} m/s")
            if tried:
                why += "; " + "; ".join(tried)
            return polars, why
        tried.append(f"Hs {hs:g} m Tp {tp:g} s: operable {sector_text(found[0][0])} deg at every drift angle")
    raise RuntimeError("no candidate sea state in which the drift angle changes the operable sectors: " +
                       "; ".join(tried))


def write_polar(polar, drift, mu, speed, folder):
    """CSV in the layout of drift_seakeeping_cli operability, the PNG, and the sectors at `speed`."""
    names = list(polar.criterion_names)
    nh, ns, nc = len(polar.headings), len(polar.speeds), len(names)
    csv_path = os.path.join(folder, f"operability_drift{drift:g}.csv")
    with open(csv_path, "w") as f:
        f.write("heading_deg,speed," + ",".join(n + "_ratio" for n in names) + ",worst_ratio,worst_criterion,operable\n")
        for h in range(nh):
            for s in range(ns):
                cell = h * ns + s
                ratios = polar.ratios[cell * nc:(cell + 1) * nc]
                f.write(f"{math.degrees(polar.headings[h]):.6g},{polar.speeds[s]:.6g},"
                        + ",".join(f"{r:.6g}" for r in ratios)
                        + f",{polar.worst_ratio[cell]:.6g},{names[polar.worst_criterion[cell]]},{int(polar.operable[cell])}\n")
    png = os.path.join(folder, f"operability_drift{drift:g}.png")
    sea = polar.sea_state
    plot_operability.plot(csv_path, png, math.degrees(mu), speed,
                          f"S-175, JONSWAP Hs {sea.significant_wave_height:g} m Tp {sea.peak_period:g} s, "
                          f"drift {drift:g} deg, {polar.method}")
    found, grid_speed = sectors(polar, speed)
    print(f"drift {drift:4.1f} deg: operable wave headings mu [deg] at U = {grid_speed:.2f} m/s: {sector_text(found)}")
    return png


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=os.path.join("out", "demo"), help="folder for the plots and the CSV")
    parser.add_argument("--wave-heading-deg", type=float, default=150.0,
                        help="relative wave heading mu [deg]: 180 head seas, 90 waves towards port")
    parser.add_argument("--method", default="asm",
                        help="a registered method (drift_seakeeping_cli methods lists them; the node refuses others)")
    parser.add_argument("--max-drift-deg", type=float, default=10.0)
    parser.add_argument("--polar-drift-deg", type=float, default=10.0, help="drift angle of the second polar")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    mu = math.radians(args.wave_heading_deg)
    drift_degrees = [float(d) for d in range(0, int(args.max_drift_deg) + 1)]
    try:
        with RosSession([f"method:={args.method}", "output:=log"]) as session:
            speed = rospy.get_param(NODE + "/speed")
            mean_direction = rospy.get_param(NODE + "/sea_state/mean_direction")
            print_service_table(mu, speed)
            results = sweep(drift_degrees, mu, mean_direction)
            polars, polar_sea_state = polars_where_drift_matters([0.0, args.polar_drift_deg], speed)
            log_dir = session.log_dir
            odometry, odometry_result = odometry_prediction(log_dir)
    except (RuntimeError, rospy.ROSException, rospy.ServiceException, KeyError) as e:
        print(f"demo: {e}", file=sys.stderr)
        return 1
    print_sweep(results)
    try:
        check_odometry_prediction(odometry, odometry_result, mean_direction)
    except RuntimeError as e:
        print(f"demo: {e}", file=sys.stderr)
        return 1
    csv_path = os.path.join(args.out, "sweep.csv")
    write_csv(results, csv_path)
    files = plot(results, args.out)
    print("\nOperability polar (NORDFORSK 1987 criteria, docs/reference/OPERABILITY.md):")
    print(polar_sea_state)
    files += [write_polar(polar, drift, mu, speed, args.out) for drift, polar in polars]
    print(f"\nwrote {csv_path} and {len(files)} plots in {args.out}/ (ROS logs in {log_dir})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
