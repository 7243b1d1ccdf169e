#!/usr/bin/python3
"""Latency benchmark of drift_seakeeping_node (docs/reference/ROS_INTERFACE.md, "Latency").

Starts its own roscore on a free port and the node (launch/drift_seakeeping.launch, S-175, asm),
then measures the time from publishing an input to receiving the prediction on motion_amplitudes:

  cold  new drift angles (every one needs a new ASM strip set and new section solves)
  warm  heading changes only at a fixed drift angle (3.3 deg; cached sections, re-assembly only),
        cycling through 10 headings, and then to a new heading every time

The node's topic model interpolates ASM drift changes on its drift lattice by default; for the
cold case the script runs it with ~model/discretisation/asm_drift_lattice/enabled: false (exact
cuts). With --drift-lattice it keeps the lattice (docs/reference/MODEL_OPTIONS.md; docs/theory/DRIFT_METHODS.md,
"The drift-angle lattice") and, after --fill-wait
seconds for its background fill it measures drift changes within |beta| <= 10 deg instead of the
cold case: a first pass over the range (the lattice nodes meet this speed and heading for the
first time) and the warm changes after it.

With --sea-state-estimation (needs python3-sensor-msgs) it measures the warm and new-heading cases twice in one node: first
before any IMU sample (the estimate configured but idle), then while the node estimates the sea state on line from an IMU stream with
back-to-back updates (~sea_state_estimation with period 0.5 s, so an update is nearly always
running on the estimation thread, and heading and speed limits wide enough that the heading
changes do not stop it), the heading changes --spacing s apart (default 0.25 s here: back to back
they would leave the estimate, which yields to predictions, no time to run). The IMU record at the point "bridge" comes from `drift_seakeeping_cli
simulate-motions --imu` (S-175 at the node's 5 m/s, Hs 3 m, Tp 10 s, mu 150 deg, s = 4); its first
20 minutes are published with past stamps, then it streams at 10 Hz in real time. The report gives
the estimates published during the measurement and their CPU time.

For each it reports the median and the 99th percentile of the first publication (the RAOs; after
a slow solve the node publishes them before the sea-state integration) and of the complete one
(with the significant amplitudes), plus the ComputeMotions / ComputeCoefficients service time for
40 frequencies. Every process it starts is stopped by pid.

Run after `source <build>/devel/setup.bash` with `export PATH=/usr/bin:/bin:$PATH`:
  scripts/latency_benchmark.py [--changes 200] [--drift-lattice [--fill-wait 30] [--spacing 1]] [--json out/latency.json]
  scripts/latency_benchmark.py --sea-state-estimation [--changes 200] [--spacing 0.25]
"""
import argparse
import json
import math
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

import rosgraph
import rospy
from std_msgs.msg import Float64

from drift_seakeeping.msg import DirectionalSpectrum, MotionAmplitudes
from drift_seakeeping.srv import ComputeCoefficients, ComputeCoefficientsRequest, ComputeMotions, ComputeMotionsRequest

NODE = "/drift_seakeeping_node"


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def stop_process(process, name):
    """SIGINT (ROS's clean shutdown), then SIGTERM, then SIGKILL, each to this pid only."""
    if process is None or process.poll() is not None:
        return
    for sig, wait in ((signal.SIGINT, 15.0), (signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        process.send_signal(sig)
        try:
            process.wait(timeout=wait)
            return
        except subprocess.TimeoutExpired:
            print(f"{name} (pid {process.pid}) still running after {sig.name}", file=sys.stderr)


class RosSession:
    """roscore on a free port plus drift_seakeeping_node via roslaunch; stops both by pid."""

    def __init__(self, launch_args=(), log_dir=None):
        self.launch_args = list(launch_args)
        self.log_dir = log_dir or tempfile.mkdtemp(prefix="drift_seakeeping_")
        self.core = self.launch = None

    def __enter__(self):
        try:
            self._start()
        except BaseException:
            self.close()
            raise
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def _start(self):
        port = free_port()
        os.environ["ROS_MASTER_URI"] = f"http://localhost:{port}"
        core_log = open(os.path.join(self.log_dir, "roscore.log"), "w")
        self.core = subprocess.Popen(["roscore", "-p", str(port)], stdout=core_log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 30.0
        while not rosgraph.Master("/latency_benchmark").is_online():
            if self.core.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"roscore did not come up (see {core_log.name})")
            time.sleep(0.1)
        node_log = open(os.path.join(self.log_dir, "node.log"), "w")
        self.launch = subprocess.Popen(["roslaunch", "drift_seakeeping", "drift_seakeeping.launch"] + self.launch_args,
                                       stdout=node_log, stderr=subprocess.STDOUT)
        rospy.init_node("drift_seakeeping_client", anonymous=True, disable_signals=True)
        try:
            rospy.wait_for_service(NODE + "/compute_motions", timeout=60.0)
        except rospy.ROSException:
            raise RuntimeError(f"the node did not come up (see {node_log.name})")

    def close(self):
        if rospy.core.is_initialized():
            rospy.signal_shutdown("done")
        stop_process(self.launch, "roslaunch")
        stop_process(self.core, "roscore")


class PredictionInbox:
    """Receipt times [s, time.monotonic] of motion_amplitudes messages."""

    def __init__(self, topic="motion_amplitudes"):
        self.entries = []  # (receipt time, message)
        self.condition = threading.Condition()
        self.subscriber = rospy.Subscriber(topic, MotionAmplitudes, self._receive, queue_size=1000,
                                           tcp_nodelay=True)

    def _receive(self, msg):
        now = time.monotonic()
        with self.condition:
            self.entries.append((now, msg))
            self.condition.notify_all()

    def wait_for(self, accept, start_index, timeout):
        """(receipt time, message) of the first entry from start_index that `accept`s, or None."""
        deadline = time.monotonic() + timeout
        index = start_index
        with self.condition:
            while True:
                for t, msg in self.entries[index:]:
                    if accept(msg):
                        return t, msg
                index = len(self.entries)
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    return None
                self.condition.wait(remaining)

    def mark(self):
        with self.condition:
            return len(self.entries)


def percentile(values, q):
    ordered = sorted(values)
    k = (len(ordered) - 1) * q / 100.0
    lo, hi = math.floor(k), math.ceil(k)
    return ordered[lo] + (ordered[hi] - ordered[lo]) * (k - lo)


def summary(values_s):
    ms = [1000.0 * v for v in values_s]
    return {"count": len(ms), "median_ms": percentile(ms, 50), "p99_ms": percentile(ms, 99), "max_ms": max(ms),
            "samples_ms": [round(m, 3) for m in ms]}


def measure_change(publisher, inbox, value, matches, timeout=10.0):
    """Publishes value, returns (first, complete) latencies [s] of the prediction that matches."""
    mark = inbox.mark()
    sent = time.monotonic()
    publisher.publish(Float64(value))
    first = inbox.wait_for(matches, mark, timeout)
    complete = inbox.wait_for(lambda m: matches(m) and m.has_significant, mark, timeout)
    if first is None or complete is None:
        raise RuntimeError(f"no prediction for {value} within {timeout} s")
    return first[0] - sent, complete[0] - sent


def wait_for_subscriber(publisher, timeout=10.0):
    deadline = time.monotonic() + timeout
    while publisher.get_num_connections() == 0:
        if time.monotonic() > deadline:
            raise RuntimeError(f"nobody subscribes to {publisher.resolved_name}")
        time.sleep(0.05)


def cold_drift_angles(count):
    """count distinct drift angles [rad], -25 deg ... 25 deg for 200, 0.25 deg apart (> the 0.2 deg
    threshold), never 0 (the start-up value)."""
    step = math.radians(0.25)
    half = count // 2
    return [step * k for k in range(-half, count - half + 1) if k != 0][:count]


def lattice_drift_angles(count, first=0):
    """count drift angles [rad] spread over |beta| <= 10 deg (golden-ratio sequence), each more
    than the 0.2 deg threshold from the previous one."""
    out, k, previous = [], first, None
    while len(out) < count:
        beta = math.radians(10.0 * (2.0 * ((k * 0.6180339887498949) % 1.0) - 1.0))
        k += 1
        if previous is None or abs(beta - previous) > math.radians(0.3):
            out.append(beta)
            previous = beta
    return out


def node_config_with_lattice(log_dir, enabled):
    """A copy of config/node.yaml with a ~model block that switches the drift lattice on or off,
    for the launch's node_config."""
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "node.yaml")
    path = os.path.join(log_dir, "node_lattice.yaml")
    with open(source) as f, open(path, "w") as out:
        out.write(f.read() + "\nmodel: {discretisation: {asm_drift_lattice: {enabled: %s}}}\n" % ("true" if enabled else "false"))
    return path


def new_headings(count):
    """count heading changes [rad], each to a heading not used before (1.3 deg apart; with the
    drift lattice, whose node results are memoised per heading, a new heading is its slow case)."""
    return [math.radians(-170.0 + 1.3 * (k + 1) + 0.05) for k in range(count)]  # within (-pi, pi), as published


def warm_headings(count):
    """count heading changes [rad] cycling through 10 headings 2 deg apart (> 1 deg threshold)."""
    cycle = [math.radians(2.0 * k) for k in range(10)]
    return [cycle[(i + 1) % 10] for i in range(count)]


def service_times(repeats):
    """Cold (first call at a new drift angle) and warm times [s] of both services, 40 frequencies."""
    omegas = [0.2 + 0.03 * i for i in range(40)]
    motions = rospy.ServiceProxy(NODE + "/compute_motions", ComputeMotions, persistent=True)
    coefficients = rospy.ServiceProxy(NODE + "/compute_coefficients", ComputeCoefficients, persistent=True)
    out = {}
    for name, proxy, request_type, drift in (("compute_motions", motions, ComputeMotionsRequest, 0.2113),
                                             ("compute_coefficients", coefficients, ComputeCoefficientsRequest, 0.2251)):
        times = []
        for _ in range(repeats + 1):
            request = request_type(speed=5.0, drift_angle=drift, wave_heading=2.8, wave_frequencies=omegas, method="")
            start = time.monotonic()
            response = proxy(request)
            times.append(time.monotonic() - start)
            if not response.success:
                raise RuntimeError(f"{name} failed: {response.message}")
        out[name] = {"frequencies": len(omegas), "cold_ms": 1000.0 * times[0], "warm": summary(times[1:])}
    motions.close()
    coefficients.close()
    return out


def prediction_inputs():
    """The prediction inbox (after the start-up prediction) and the drift_angle and heading
    publishers (once the node subscribes)."""
    inbox = PredictionInbox()
    if inbox.wait_for(lambda m: m.has_significant, 0, 30.0) is None:
        raise RuntimeError("no start-up prediction")
    drift = rospy.Publisher("drift_angle", Float64, queue_size=10, tcp_nodelay=True)
    heading = rospy.Publisher("heading", Float64, queue_size=10, tcp_nodelay=True)
    wait_for_subscriber(drift)
    wait_for_subscriber(heading)
    return inbox, drift, heading


def input_changes(publisher, inbox, values, field, spacing=0.0):
    """(first, complete) latencies of publishing each of `values`, matched on the prediction's
    `field`, each published `spacing` [s] after the previous one (0: straight after the previous
    result, which hides background work such as the operability polar)."""
    firsts, completes = [], []
    for value in values:
        sent = time.monotonic()
        first, complete = measure_change(publisher, inbox, value, lambda m, v=value: getattr(m, field) == v)
        firsts.append(first)
        completes.append(complete)
        time.sleep(max(0.0, sent + spacing - time.monotonic()))
    return firsts, completes


def drift_changes(drift, inbox, angles, spacing=0.0):
    """Latencies of drift changes (input_changes)."""
    return input_changes(drift, inbox, angles, "drift_angle", spacing)


def node_config_with_estimation(log_dir):
    """A copy of config/node.yaml with the on-line sea-state estimate running back to back from an
    IMU at the point "bridge" (exact cuts, as the cold case)."""
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "node.yaml")
    path = os.path.join(log_dir, "node_estimation.yaml")
    with open(source) as f, open(path, "w") as out:
        out.write(f.read() + "\nmodel: {discretisation: {asm_drift_lattice: {enabled: false}}}\n"
                  "sea_state_estimation: {enabled: true, imu_point: bridge, period: 0.5,"
                  " max_heading_change: 6.3, max_speed_change: 100.0}\n")
    return path


def find_cli():
    """drift_seakeeping_cli of the sourced workspace (lib/drift_seakeeping under CMAKE_PREFIX_PATH)."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        path = os.path.join(prefix, "lib", "drift_seakeeping", "drift_seakeeping_cli")
        if prefix and os.access(path, os.X_OK):
            return path
    raise RuntimeError("drift_seakeeping_cli not found under CMAKE_PREFIX_PATH (source the workspace's setup.bash)")


def simulated_imu(log_dir, rate=10.0, duration=1800.0):
    """Rows (ax, ay, az, wx, wy, wz) of the IMU at "bridge" from drift_seakeeping_cli simulate-motions."""
    here = os.path.dirname(os.path.abspath(__file__))
    sea = os.path.join(log_dir, "sea.yaml")
    with open(sea, "w") as f:
        f.write("hs: 3.0\ntp: 10.0\nheading_deg: 150.0\nspreading: 4.0\n")
    out = os.path.join(log_dir, "imu.csv")
    subprocess.run([find_cli(), "simulate-motions", "--hull",
                    os.path.join(here, "..", "config", "s175.yaml"), "--speed", "5", "--sea", sea, "--duration",
                    str(duration), "--rate", str(rate), "--imu", "bridge", "--noise-snr", "20", "--output", out],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        next(f)
        return [[float(v) for v in line.split(",")[1:]] for line in f if line.strip()]


class ImuStreamer(threading.Thread):
    """Publishes the record on imu: `history` seconds of it at once with past stamps (in bursts
    within the node's queue), then the rest in real time at `rate`, looping."""

    def __init__(self, rows, rate=10.0, history=1200.0):
        super().__init__(daemon=True)
        from sensor_msgs.msg import Imu  # python3-sensor-msgs: needed by --sea-state-estimation only
        self.message_type = Imu
        self.rows, self.rate, self.history = rows, rate, history
        self.publisher = rospy.Publisher("imu", Imu, queue_size=10000, tcp_nodelay=True)
        self.stop = threading.Event()

    def _message(self, row, stamp):
        msg = self.message_type()
        msg.header.stamp = rospy.Time.from_sec(stamp)
        msg.header.frame_id = "imu_link"
        msg.orientation_covariance[0] = -1.0
        msg.linear_acceleration.x, msg.linear_acceleration.y = row[0], row[1]
        msg.linear_acceleration.z = row[2] + 9.81  # REP 145: +g at rest
        msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z = row[3], row[4], row[5]
        return msg

    def run(self):
        wait_for_subscriber(self.publisher)
        start = rospy.Time.now().to_sec() - self.history
        past = int(self.history * self.rate)
        for n in range(past):
            self.publisher.publish(self._message(self.rows[n], start + n / self.rate))
            if n % 200 == 199:
                time.sleep(0.03)
        n = past
        while not self.stop.is_set():
            stamp = start + n / self.rate
            delay = stamp - rospy.Time.now().to_sec()
            if delay > 0:
                time.sleep(delay)
            self.publisher.publish(self._message(self.rows[n % len(self.rows)], stamp))
            n += 1


class EstimateInbox:
    """Estimates published on sea_state_estimate (receipt time, message)."""

    def __init__(self):
        self.entries = []
        self.subscriber = rospy.Subscriber("sea_state_estimate", DirectionalSpectrum,
                                           lambda m: self.entries.append((time.monotonic(), m)), queue_size=100)


HEADING_CASES = (("warm_first_publication", "warm: heading change, first publication"),
                 ("warm_complete", "warm: heading change, with significant"),
                 ("new_heading_first_publication", "new heading each time, first publication"),
                 ("new_heading_complete", "new heading each time, with significant"))


def heading_changes(changes, inbox, drift, heading, first_pass, spacing):
    """The warm and new-heading latencies [s] (first publication and complete) at drift 3.3 deg
    (set in the first pass; the second pass starts from it)."""
    drift_angle = math.radians(3.3)
    if first_pass:
        measure_change(drift, inbox, drift_angle, lambda m: m.drift_angle == drift_angle)
    for psi in warm_headings(10):
        measure_change(heading, inbox, psi, lambda m, h=psi: m.heading == h)
    out = {}
    for name, headings in (("warm", warm_headings(changes)), ("new_heading", new_headings(changes))):
        firsts, completes = input_changes(heading, inbox, headings, "heading", spacing)
        out[name + "_first_publication"] = summary(firsts)
        out[name + "_complete"] = summary(completes)
    return out


def run_with_estimation(changes, log_dir, spacing):
    """heading_changes in one node, first before any IMU sample (the estimate is configured but
    idle), then while the IMU streams and the estimate runs back to back."""
    results = {}
    rows = simulated_imu(log_dir)
    with RosSession(["output:=log", "node_config:=" + node_config_with_estimation(log_dir)], log_dir):
        inbox, drift, heading = prediction_inputs()
        results["without_estimation"] = heading_changes(changes, inbox, drift, heading, True, spacing)
        streamer = ImuStreamer(rows)
        estimates = EstimateInbox()
        streamer.start()
        deadline = time.monotonic() + 180.0
        while not any(not m.no_estimate for _, m in estimates.entries):  # the estimate runs
            if time.monotonic() > deadline:
                raise RuntimeError("no sea-state estimate within 180 s")
            time.sleep(0.2)
        begin = time.monotonic()
        results["with_estimation"] = heading_changes(changes, inbox, drift, heading, False, spacing)
        end = time.monotonic()
        streamer.stop.set()
        during = [m for t, m in estimates.entries if begin <= t <= end]
        cpu = sorted(m.cpu_time for m in during)
        results["estimates_during"] = {"count": len(during), "seconds": end - begin,
                                       "valid": sum(1 for m in during if not m.no_estimate),
                                       "median_cpu_s": cpu[len(cpu) // 2] if cpu else float("nan"),
                                       "cpu_s_total": sum(cpu)}
    return results


def print_estimation_report(results):
    print("drift_seakeeping_node latency with and without the on-line sea-state estimate (S-175, asm, exact cuts)")
    print(f"{'input change':44s} {'estimate':>9s} {'n':>4s} {'median ms':>10s} {'p99 ms':>9s} {'max ms':>9s}")
    for key, label in HEADING_CASES:
        for case in ("without_estimation", "with_estimation"):
            s = results[case][key]
            print(f"{label:44s} {case.split('_')[0]:>9s} {s['count']:4d} {s['median_ms']:10.1f} "
                  f"{s['p99_ms']:9.1f} {s['max_ms']:9.1f}")
    e = results["estimates_during"]
    print(f"estimates published during the measurement: {e['count']} in {e['seconds']:.0f} s ({e['valid']} valid), "
          f"median CPU {e['median_cpu_s']:.2f} s, total {e['cpu_s_total']:.0f} s "
          f"({100.0 * e['cpu_s_total'] / max(e['seconds'], 1e-9):.0f} % of one core)")


def run(changes, service_repeats, lattice=False, fill_wait=30.0, spacing=0.0):
    inbox, drift, heading = prediction_inputs()
    results = {}
    if lattice:
        time.sleep(fill_wait)  # the background fill of the lattice's cut sets
        first_pass = drift_changes(drift, inbox, lattice_drift_angles(40))
        warm = drift_changes(drift, inbox, lattice_drift_angles(changes, first=40))
        results.update({"lattice_first_pass_first_publication": summary(first_pass[0]),
                        "lattice_first_pass_complete": summary(first_pass[1]),
                        "lattice_warm_first_publication": summary(warm[0]),
                        "lattice_warm_complete": summary(warm[1])})
        if spacing > 0.0:  # the same warm changes at a realistic input rate
            spaced = drift_changes(drift, inbox, lattice_drift_angles(changes, first=40 + changes), spacing)
            results.update({"lattice_spaced_first_publication": summary(spaced[0]),
                            "lattice_spaced_complete": summary(spaced[1])})
    else:
        cold_first, cold_complete = drift_changes(drift, inbox, cold_drift_angles(changes))
        results.update({"cold_first_publication": summary(cold_first), "cold_complete": summary(cold_complete)})
    results.update(heading_changes(changes, inbox, drift, heading, True, 0.0))  # inside the lattice's range
    results.update({
        "services": service_times(service_repeats),
    })
    return results


def print_report(results):
    print("drift_seakeeping_node latency (S-175, asm, 41 RAO frequencies, 60 spectral frequencies)")
    print(f"{'input change':44s} {'n':>4s} {'median ms':>10s} {'p99 ms':>9s} {'max ms':>9s}")
    for key, label in (("cold_first_publication", "cold: new drift angle, first publication"),
                       ("cold_complete", "cold: new drift angle, with significant"),
                       ("lattice_first_pass_first_publication", "lattice: drift change, first pass, first"),
                       ("lattice_first_pass_complete", "lattice: drift change, first pass, complete"),
                       ("lattice_warm_first_publication", "lattice: drift change, warm, first publ."),
                       ("lattice_warm_complete", "lattice: drift change, warm, complete"),
                       ("lattice_spaced_first_publication", "lattice: drift change every --spacing s, first"),
                       ("lattice_spaced_complete", "lattice: drift change every --spacing s, complete"),
                       *HEADING_CASES):
        if key not in results:
            continue
        s = results[key]
        print(f"{label:44s} {s['count']:4d} {s['median_ms']:10.1f} {s['p99_ms']:9.1f} {s['max_ms']:9.1f}")
    for name, s in results["services"].items():
        w = s["warm"]
        print(f"service {name} ({s['frequencies']} frequencies): cold {s['cold_ms']:.1f} ms, "
              f"warm median {w['median_ms']:.1f} ms, p99 {w['p99_ms']:.1f} ms")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--changes", type=int, default=200, help="input changes per case (>= 200 for the report)")
    parser.add_argument("--service-repeats", type=int, default=20, help="warm service calls per service")
    parser.add_argument("--json", help="also write the results to this JSON file")
    parser.add_argument("--drift-lattice", action="store_true", help="keep the node's drift lattice (without: ~model/discretisation/asm_drift_lattice/enabled: false)")
    parser.add_argument("--fill-wait", type=float, default=30.0, help="seconds for the lattice's background fill")
    parser.add_argument("--spacing", type=float, default=0.0,
                        help="with --drift-lattice: also publish the warm drift changes this many seconds apart "
                             "(1 = a realistic 1 Hz input; 0: back to back only); with --sea-state-estimation: "
                             "the heading changes' spacing (default 0.25)")
    parser.add_argument("--sea-state-estimation", action="store_true",
                        help="heading changes without and with the on-line sea-state estimate running back to back")
    args = parser.parse_args()
    log_dir = tempfile.mkdtemp(prefix="drift_seakeeping_")
    try:
        if args.sea_state_estimation:
            results = run_with_estimation(args.changes, log_dir, args.spacing if args.spacing > 0.0 else 0.25)
        else:
            launch_args = ["output:=log", "node_config:=" + node_config_with_lattice(log_dir, args.drift_lattice)]
            with RosSession(launch_args, log_dir):
                results = run(args.changes, args.service_repeats, args.drift_lattice, args.fill_wait, args.spacing)
    except (RuntimeError, rospy.ROSException, subprocess.CalledProcessError) as e:
        print(f"latency_benchmark: {e}", file=sys.stderr)
        return 1
    print(f"(ROS logs in {log_dir})")
    (print_estimation_report if args.sea_state_estimation else print_report)(results)
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
