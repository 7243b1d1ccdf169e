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

For each it reports the median and the 99th percentile of the first publication (the RAOs; after
a slow solve the node publishes them before the sea-state integration) and of the complete one
(with the significant amplitudes), plus the ComputeMotions / ComputeCoefficients service time for
40 frequencies. Every process it starts is stopped by pid.

Run after `source <build>/devel/setup.bash` with `export PATH=/usr/bin:/bin:$PATH`:
  scripts/latency_benchmark.py [--changes 200] [--drift-lattice [--fill-wait 30] [--spacing 1]] [--json out/latency.json]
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

from drift_seakeeping.msg import MotionAmplitudes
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


def drift_changes(drift, inbox, angles, spacing=0.0):
    """Latencies of drift changes, each published `spacing` [s] after the previous one (0: straight
    after the previous result, which hides background work such as the operability polar)."""
    firsts, completes = [], []
    for beta in angles:
        sent = time.monotonic()
        first, complete = measure_change(drift, inbox, beta, lambda m, b=beta: m.drift_angle == b)
        firsts.append(first)
        completes.append(complete)
        time.sleep(max(0.0, sent + spacing - time.monotonic()))
    return firsts, completes


def run(changes, service_repeats, lattice=False, fill_wait=30.0, spacing=0.0):
    inbox = PredictionInbox()
    if inbox.wait_for(lambda m: m.has_significant, 0, 30.0) is None:
        raise RuntimeError("no start-up prediction")
    drift = rospy.Publisher("drift_angle", Float64, queue_size=10, tcp_nodelay=True)
    heading = rospy.Publisher("heading", Float64, queue_size=10, tcp_nodelay=True)
    wait_for_subscriber(drift)
    wait_for_subscriber(heading)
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
    drift_angle = math.radians(3.3)  # heading changes at a drift angle inside the lattice's range
    measure_change(drift, inbox, drift_angle, lambda m: m.drift_angle == drift_angle)
    for psi in warm_headings(10):  # warm-up: solve the sections these headings need once
        measure_change(heading, inbox, psi, lambda m, h=psi: m.heading == h)
    warm_first, warm_complete = [], []
    for psi in warm_headings(changes):
        first, complete = measure_change(heading, inbox, psi, lambda m, h=psi: m.heading == h)
        warm_first.append(first)
        warm_complete.append(complete)
    new_first, new_complete = [], []
    for psi in new_headings(changes):
        first, complete = measure_change(heading, inbox, psi, lambda m, h=psi: m.heading == h)
        new_first.append(first)
        new_complete.append(complete)
    results.update({
        "warm_first_publication": summary(warm_first),
        "warm_complete": summary(warm_complete),
        "new_heading_first_publication": summary(new_first),
        "new_heading_complete": summary(new_complete),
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
                       ("warm_first_publication", "warm: heading change, first publication"),
                       ("warm_complete", "warm: heading change, with significant"),
                       ("new_heading_first_publication", "new heading each time, first publication"),
                       ("new_heading_complete", "new heading each time, with significant")):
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
                             "(1 = a realistic 1 Hz input; 0: back to back only)")
    args = parser.parse_args()
    log_dir = tempfile.mkdtemp(prefix="drift_seakeeping_")
    launch_args = ["output:=log"]
    launch_args.append("node_config:=" + node_config_with_lattice(log_dir, args.drift_lattice))
    try:
        with RosSession(launch_args, log_dir) as session:
            results = run(args.changes, args.service_repeats, args.drift_lattice, args.fill_wait, args.spacing)
            print(f"(ROS logs in {session.log_dir})")
    except (RuntimeError, rospy.ROSException) as e:
        print(f"latency_benchmark: {e}", file=sys.stderr)
        return 1
    print_report(results)
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
