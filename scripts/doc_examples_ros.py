#!/usr/bin/python3
"""The node's example outputs of docs/reference/ROS_INTERFACE.md, for scripts/generate_doc_examples.py.

Starts a roscore of its own on a free port, then for each session below the launch file it names,
runs the session's commands against it and stops the launch again; at the end the roscore. Each
command is executed by the library call its command-line tool makes, in this process, so it prints
what the tool prints:

  rosservice call NAME ARGS         rosservice.call_service (ARGS read as YAML, as rosservice
                                    does), then str(response)
  rostopic pub -1 TOPIC TYPE ARGS   a latched publisher, the message filled by
                                    genpy.message.fill_message_args with rostopic's `now` and
                                    `auto` keys (and `future`, now + 100 s, which rostopic does
                                    not have); prints nothing
  rostopic pub -r RATE TOPIC TYPE ARGS
                                    the same at RATE per second (`now` anew each time) in the
                                    background, until the other parts of the command are done
  rostopic echo -n 1 TOPIC          genpy.message.strify_message of the first message on TOPIC
                                    (since the session started) that reflects the inputs published
                                    before (a latched topic holds the last prediction, which may
                                    still be the one before them) or shows the state a quotation
                                    needs; then `---`, as rostopic prints
  rosparam set NAME VALUE           rospy.set_param (VALUE read as YAML)
  dynparam set NODE NAME VALUE      dynamic_reconfigure.client.Client.update_configuration (the
                                    node's ~set_parameters service), VALUE read as YAML; used for
                                    refused values only: the answer must hold the value kept

A command joined by `&&` runs its parts in order. A step may keep only some top-level fields of
the output (the others are left out and the block says so). Prints one JSON object: block name ->
"$ command" lines, each followed by its output; and, for QUOTE_STEPS, name -> the response's
message, the node's reason for refusing an input or a printed /diagnostics message (the docs quote
them in their prose); and the node's FATAL line when it starts on a bad parameter (STARTUP_FATAL)
and its ERROR line when the master goes away (MASTER_LOST, after the last session's steps: the
roscore is stopped while the node runs).

Run with the package's devel space sourced (generate_doc_examples.py does so):
  scripts/doc_examples_ros.py --log-dir DIR
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import threading
import time

import dynamic_reconfigure.client
import genpy
import rosgraph
import roslib.message
import roslib.packages
import rospy
import rosservice
import std_msgs.msg
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from latency_benchmark import free_port, stop_process  # noqa: E402

NODE = "/drift_seakeeping_node"
TIMEOUT = 60.0  # s, for the node to come up and for a prediction


def near(a, b):
    return abs(a - b) < 1e-9


def motions_at(drift_angle, heading, significant_wave_height):
    """A prediction for these inputs, with its significant amplitudes."""
    return lambda m: (m.has_significant and near(m.drift_angle, drift_angle) and near(m.heading, heading)
                      and near(m.sea_state.significant_wave_height, significant_wave_height))


def odometry_prediction(m):
    return m.has_significant and m.velocity_source == "odometry" and m.speed > 6.0


def yaml_list(values):
    return "[" + ", ".join(repr(v) for v in values) + "]"


MOTIONS = "rosservice call /drift_seakeeping_node/compute_motions "
OPERABILITY = ("rosservice call /drift_seakeeping_node/compute_operability "
               "\"{sea_state: {significant_wave_height: 3.0, peak_period: 10.0, spectrum: jonswap}, "
               "drift_angle: 0.0, headings: %s, speeds: %s}\"")

ODOMETRY = ('rostopic pub -1 /odometry/filtered nav_msgs/Odometry "{header: {stamp: now, frame_id: odom}, '
            'child_frame_id: %s, pose: {pose: {orientation: %s}}, twist: {twist: {linear: {x: 6.0, y: %s}}}}"')
UNIT_YAW = "{z: 0.3428978, w: 0.9393727}"

with open(os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "config", "s175.yaml")) as f:
    S175_MASS = yaml.safe_load(f)["mass"]
FUTURE = 100.0  # s: `future` in a published message is the stamp this far after now


def status(name, start):
    """Accepts a DiagnosticArray whose status `<node>: name` has a message starting with `start`
    (the echo prints the first such message of the session: the inbox holds them all)."""
    return lambda m: any(s.name.endswith(": " + name) and s.message.startswith(start) for s in m.status)


# Commands whose output only backs a message quoted in the prose of the docs (checked by
# generate_doc_examples.py, QUOTED), run after the steps of their session: (name, command, source),
# source "message" for the message of the (last) service response, "rejected" for the reason of
# the node's next "input rejected: " log line (a WARN throttled to one a second, so these steps
# are spaced by more than that), "reconfigure" for the reason of its next "dynamic_reconfigure
# refused" WARN, or, for an echo, the acceptance test of the message printed
QUOTE_STEPS = {"ros-session": [
    ("ros-quote-too-many-frequencies",
     MOTIONS + '"{speed: 5.0, drift_angle: 0.0, wave_heading: 3.14159, wave_frequencies: %s}"'
     % yaml_list([round(0.1 + 0.001 * i, 3) for i in range(1001)]), "message"),
    ("ros-quote-unknown-method",
     MOTIONS + '"{speed: 5.0, drift_angle: 0.0, wave_heading: 3.14159, wave_frequencies: [0.5], method: asn}"',
     "message"),
    ("ros-quote-grid-too-large",
     OPERABILITY % (yaml_list([round(i * 3.141592653589793 / 180.0, 6) for i in range(360)]), "[]"), "message"),
    ("ros-quote-speed-nan", OPERABILITY % ("[]", "[.nan]"), "message"),
    ("ros-quote-speed-too-high", OPERABILITY % ("[]", "[5.0, 1.0e+6]"), "message"),
    ("ros-quote-operability-hs-too-high",
     OPERABILITY.replace("significant_wave_height: 3.0", "significant_wave_height: 31.0") % ("[]", "[]"), "message"),
    ("ros-quote-operability-drift-too-large",
     OPERABILITY.replace("drift_angle: 0.0", "drift_angle: 1.0") % ("[]", "[]"), "message"),
    ("ros-quote-operability-unknown-method",
     OPERABILITY.replace("drift_angle: 0.0", "drift_angle: 0.0, method: asn") % ("[]", "[]"), "message"),
    ("ros-quote-reload-bad-hull",
     "rosparam set /drift_seakeeping_node/hull/draft -1.0 && rosservice call /drift_seakeeping_node/reload"
     " && rosparam set /drift_seakeeping_node/hull/draft 9.5", "message"),
    ("ros-quote-reload-unknown-point",
     'rosparam set /drift_seakeeping_node/criteria "[{quantity: rms_vertical_acceleration, point: mast, '
     'limit: 0.15, unit: g}]" && rosservice call /drift_seakeeping_node/reload'
     " && rosparam set /drift_seakeeping_node/criteria nordforsk_1987", "message"),
    ("ros-quote-reload-implausible-lcg",
     "rosparam set /drift_seakeeping_node/mass/lcg 60.0 && rosservice call /drift_seakeeping_node/reload"
     " && rosparam set /drift_seakeeping_node/mass/lcg %r" % S175_MASS["lcg"], "message"),
    ("ros-quote-diagnostics-hull-warnings",  # 5 % heavier, LCG 3 m aft: consistency warnings, not implausible
     "rosparam set /drift_seakeeping_node/mass/displacement %r && rosparam set /drift_seakeeping_node/mass/lcg %r"
     " && rosservice call /drift_seakeeping_node/reload && rostopic echo -n 1 /diagnostics"
     % (1.05 * S175_MASS["displacement"], S175_MASS["lcg"] - 3.0), status("model", "model valid with 2 ")),
    ("ros-quote-reload-point-without-z",  # the last reload: the points stay broken
     'rosparam set /drift_seakeeping_node/points "[{name: bridge, x: 26.25, y: 0.0, z: 27.4}, '
     '{name: bow, x: 175.0, y: 0.0}]" && rosservice call /drift_seakeeping_node/reload', "message"),
    ("ros-quote-heading-nan", 'rostopic pub -1 /heading std_msgs/Float64 "data: .nan"', "rejected"),
    ("ros-quote-topic-speed-too-high", 'rostopic pub -1 /speed std_msgs/Float64 "data: 1.0e+6"', "rejected"),
    ("ros-quote-reconfigure-nan", "dynparam set /drift_seakeeping_node heading_threshold .nan", "reconfigure"),
    ("ros-quote-reconfigure-spectrum", "dynparam set /drift_seakeeping_node sea_state_spectrum bretschneider",
     "reconfigure"),
    ("ros-quote-diagnostics", "rostopic echo -n 1 /diagnostics", status("predictions", "last prediction published")),
    ("ros-quote-diagnostics-polar-pending", "rostopic echo -n 1 /diagnostics",
     status("operability", "operability polar being computed")),
    ("ros-quote-diagnostics-within-budget", "rostopic echo -n 1 /diagnostics",  # not while a prediction runs long
     status("computations", "computations within budget")),
], "ros-navigation": [
    ("ros-quote-odometry-nan", ODOMETRY % ("base_link", UNIT_YAW, ".nan"), "rejected"),
    ("ros-quote-odometry-zero-quaternion", ODOMETRY % ("base_link", "{}", "0.8"), "rejected"),
    ("ros-quote-odometry-unknown-frame", ODOMETRY % ("ins", UNIT_YAW, "0.8"), "rejected"),
    ("ros-quote-odometry-future",
     ODOMETRY.replace("stamp: now", "stamp: future") % ("base_link", UNIT_YAW, "0.8"), "rejected"),
    ("ros-quote-diagnostics-fresh-odometry",
     ODOMETRY.replace("pub -1", "pub -r 10") % ("base_link", UNIT_YAW, "0.8") + " && rostopic echo -n 1 /diagnostics",
     status("navigation", "navigation inputs fresh")),
    ("ros-quote-diagnostics-stale-odometry", "rostopic echo -n 1 /diagnostics", status("navigation", "stale input")),
]}

# The first /diagnostics message of a session, before its steps (ros-navigation: no odometry yet)
FIRST_DIAGNOSTICS = {"ros-navigation": "ros-quote-diagnostics-before-odometry"}

# The node started on its own, with config/node.yaml and config/s175.yaml as the default launch
# loads them and one bad parameter: it must exit with status 1 after one FATAL line.
STARTUP_FATAL = ("ros-quote-startup-fatal", "wave_frequencies", {"min": 0.2, "max": 1.6, "step": -0.1})
MASTER_LOST = "ros-quote-master-lost"

TOPIC_FIELDS = ["method", "speed", "drift_angle", "heading", "wave_heading", "has_significant", "velocity_source",
                "low_speed"]

# (block name, launch arguments, steps); a step is (command, fields kept or None for all, echo's
# acceptance test or None)
SESSIONS = [
    ("ros-session", ["drift_seakeeping", "drift_seakeeping.launch"], [
        ('rosservice call /drift_seakeeping_node/compute_motions '
         '"{speed: 5.0, drift_angle: 0.1, wave_heading: 3.14159, wave_frequencies: [0.5, 0.6], method: asm}"',
         None, None),
        ('rosservice call /drift_seakeeping_node/compute_motions '
         '"{speed: 5.0, drift_angle: 0.1, wave_heading: 3.14159, wave_frequencies: [0.5, -0.6]}"',
         ["success", "message"], None),
        ('rostopic pub -1 /drift_angle std_msgs/Float64 "data: 0.1"', None, None),
        ('rostopic pub -1 /heading std_msgs/Float64 "data: 0.5"', None, None),
        ('rostopic pub -1 /sea_state drift_seakeeping/SeaState "{header: auto, significant_wave_height: 4.0, '
         'peak_period: 11.0, mean_direction: 3.14159, spectrum: jonswap, jonswap_gamma: 3.3, spreading_exponent: 0.0}"',
         None, None),
        ("rostopic echo -n 1 /motion_amplitudes", TOPIC_FIELDS, motions_at(0.1, 0.5, 4.0)),
        ("rosparam set /drift_seakeeping_node/method strip && rosservice call /drift_seakeeping_node/reload",
         None, None),
    ]),
    ("ros-navigation", ["drift_seakeeping", "navigation_example.launch", "odometry_topic:=/odometry/filtered",
                        "world_frame:=odom"], [
        ('rostopic pub -1 /odometry/filtered nav_msgs/Odometry "{header: {stamp: now, frame_id: odom}, '
         'child_frame_id: base_link, pose: {pose: {orientation: {z: 0.3428978, w: 0.9393727}}}, '
         'twist: {twist: {linear: {x: 6.0, y: 0.8}}}}"', None, None),
        ("rostopic echo -n 1 /motion_amplitudes", TOPIC_FIELDS, odometry_prediction),
    ]),
]


def keep_fields(text, fields):
    """The lines of a printed message that belong to the given top-level fields."""
    if fields is None:
        return text
    out, keep = [], False
    for line in text.splitlines():
        if not line.startswith(" "):
            keep = line.split(":", 1)[0] in fields
        if keep:
            out.append(line)
    return "\n".join(out)


def next_rejection(log, offset, marker="input rejected: ", timeout=TIMEOUT):
    """What follows `marker` in the first line with it that the node writes into `log` after `offset`."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with open(log, errors="replace") as f:
            f.seek(offset)
            for line in f.read().splitlines():
                if marker in line:
                    return re.sub(r"\x1b\[[0-9;]*m", "", line[line.index(marker) + len(marker):])  # colours
        time.sleep(0.05)
    raise RuntimeError(f"no '{marker}' line in {log} within {timeout} s")


class Inbox:
    """The messages of one topic, in order of arrival."""

    def __init__(self, topic, message_class):
        self.messages = []
        self.condition = threading.Condition()
        self.subscriber = rospy.Subscriber(topic, message_class, self._receive, queue_size=100)

    def _receive(self, message):
        with self.condition:
            self.messages.append(message)
            self.condition.notify_all()

    def wait_for(self, accept, timeout=TIMEOUT):
        deadline = time.monotonic() + timeout
        with self.condition:
            while True:
                for message in self.messages:
                    if accept(message):
                        return message
                if not self.condition.wait(timeout=max(0.0, deadline - time.monotonic())):
                    raise RuntimeError("no message accepted within the timeout; last: "
                                       f"{self.messages[-1] if self.messages else None}")


def topic_type(topic):
    for name, kind in rosgraph.Master("/doc_examples").getTopicTypes():
        if name == topic:
            return kind
    raise RuntimeError(f"no topic {topic}")


class Session:
    def __init__(self):
        self.publishers = []
        self.inboxes = {}
        self.reconfigure_clients = {}

    def publisher(self, topic, message_class):
        """A latched publisher of `topic` that the node subscribes to."""
        publisher = rospy.Publisher(topic, message_class, latch=True, queue_size=1)
        deadline = time.monotonic() + TIMEOUT
        while publisher.get_num_connections() == 0:  # the node's subscriber
            if time.monotonic() > deadline:
                raise RuntimeError(f"nobody subscribes to {topic}")
            time.sleep(0.05)
        self.publishers.append(publisher)
        return publisher

    @staticmethod
    def message(message_class, args):
        """A message filled from rostopic pub's YAML arguments, with its keys now, auto, future."""
        message = message_class()
        now = rospy.get_rostime()
        genpy.message.fill_message_args(message, [yaml.safe_load(a) for a in args],
                                        keys={"now": now, "auto": std_msgs.msg.Header(stamp=now),
                                              "future": now + rospy.Duration(FUTURE)})
        return message

    def run(self, command, fields, accept):
        outputs = []
        stop = threading.Event()
        background = []
        try:
            for part in command.split(" && "):
                self.run_part(part, fields, accept, outputs, stop, background)
        finally:
            stop.set()
            for thread in background:
                thread.join()
        return "".join(output + "\n" for output in outputs)

    def run_part(self, part, fields, accept, outputs, stop, background):
        words = shlex.split(part)
        if words[:3] == ["rostopic", "pub", "-r"]:
            message_class = roslib.message.get_message_class(words[5])
            publisher = self.publisher(words[4], message_class)
            period = 1.0 / float(words[3])

            def publish():
                while not stop.is_set():
                    publisher.publish(self.message(message_class, words[6:]))
                    stop.wait(period)
            background.append(threading.Thread(target=publish, daemon=True))
            background[-1].start()
        elif words[:2] == ["rosservice", "call"]:
            _, response = rosservice.call_service(words[2], [yaml.safe_load(a) for a in words[3:]])
            outputs.append(keep_fields(str(response), fields))
        elif words[:3] == ["rostopic", "pub", "-1"]:
            message_class = roslib.message.get_message_class(words[4])
            self.publisher(words[3], message_class).publish(self.message(message_class, words[5:]))
        elif words[:4] == ["rostopic", "echo", "-n", "1"]:
            inbox = self.inboxes[words[4]]
            message = inbox.wait_for(accept or (lambda m: True))
            outputs.append(keep_fields(genpy.message.strify_message(message), fields) + "\n---")
        elif words[:2] == ["rosparam", "set"]:
            rospy.set_param(words[2], yaml.safe_load(words[3]))
        elif words[:2] == ["dynparam", "set"]:
            if words[2] not in self.reconfigure_clients:
                self.reconfigure_clients[words[2]] = dynamic_reconfigure.client.Client(words[2], timeout=TIMEOUT)
            value = yaml.safe_load(words[4])
            answer = self.reconfigure_clients[words[2]].update_configuration({words[3]: value})
            if answer[words[3]] == value or answer[words[3]] != answer[words[3]]:  # taken, or NaN
                raise RuntimeError(f"{part}: the node answered {answer[words[3]]!r}, not the value it keeps")
        else:
            raise RuntimeError(f"unsupported command: {part}")

    def subscribe(self, commands):
        for part in [part for command in commands for part in command.split(" && ")]:
            words = shlex.split(part)
            if words[:4] == ["rostopic", "echo", "-n", "1"] and words[4] not in self.inboxes:
                kind = topic_type(words[4])
                self.inboxes[words[4]] = Inbox(words[4], roslib.message.get_message_class(kind))

    def close(self):
        for publisher in self.publishers:
            publisher.unregister()
        for inbox in self.inboxes.values():
            inbox.subscriber.unregister()
        for client in self.reconfigure_clients.values():
            client.close()


def startup_fatal(log_dir):
    """The FATAL line of the node started on STARTUP_FATAL's parameters (it must exit with status 1)."""
    _, name, value = STARTUP_FATAL
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parameters = {}
    for config in ("node.yaml", "s175.yaml"):
        with open(os.path.join(root, "config", config)) as f:
            parameters.update(yaml.safe_load(f))
    parameters[name] = value
    rospy.set_param(NODE, parameters)
    binary = roslib.packages.find_node("drift_seakeeping", "drift_seakeeping_node")[0]
    log = os.path.join(log_dir, "startup-fatal.log")
    with open(log, "w") as out:
        node = subprocess.Popen([binary, "__name:=" + NODE[1:]], stdout=out, stderr=subprocess.STDOUT)
        try:
            code = node.wait(timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            stop_process(node, "drift_seakeeping_node")
            raise RuntimeError(f"the node did not exit on the bad parameter ~{name} (see {log})")
    rospy.delete_param(NODE)
    with open(log, errors="replace") as f:
        lines = [re.sub(r"\x1b\[[0-9;]*m", "", line) for line in f.read().splitlines() if "FATAL" in line]
    if code != 1 or len(lines) != 1:
        raise RuntimeError(f"the node on the bad parameter ~{name} exited with {code}, FATAL lines {lines} (see {log})")
    return lines[0][lines[0].index("]: ") + 3:] if "]: " in lines[0] else lines[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log-dir", required=True, help="roscore, roslaunch and node logs (ROS_HOME)")
    args = parser.parse_args()
    os.environ["ROS_HOME"] = args.log_dir
    port = free_port()
    os.environ["ROS_MASTER_URI"] = f"http://localhost:{port}"
    core = launch = None
    blocks = {}
    try:
        core_log = open(os.path.join(args.log_dir, "roscore.log"), "w")
        core = subprocess.Popen(["roscore", "-p", str(port)], stdout=core_log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + TIMEOUT
        while not rosgraph.Master("/doc_examples").is_online():
            if core.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"roscore did not come up (see {args.log_dir}/roscore.log)")
            time.sleep(0.1)
        rospy.init_node("rosservice", anonymous=True)  # as rosservice.call_service initialises it
        blocks[STARTUP_FATAL[0]] = startup_fatal(args.log_dir)
        for name, launch_args, steps in SESSIONS:
            if rospy.has_param(NODE):
                rospy.delete_param(NODE)  # each session starts from its launch file's parameters
            log = os.path.join(args.log_dir, name + ".log")
            launch = subprocess.Popen(["roslaunch"] + launch_args, stdout=open(log, "w"), stderr=subprocess.STDOUT)
            try:
                rospy.wait_for_service(NODE + "/compute_motions", timeout=TIMEOUT)
            except rospy.ROSException:
                raise RuntimeError(f"the node did not come up (see {log})")
            session = Session()
            quote_steps = QUOTE_STEPS.get(name, [])
            session.subscribe([step[0] for step in steps] + [step[1] for step in quote_steps] +
                              (["rostopic echo -n 1 /diagnostics"] if name in FIRST_DIAGNOSTICS else []))
            if name in FIRST_DIAGNOSTICS:
                blocks[FIRST_DIAGNOSTICS[name]] = genpy.message.strify_message(
                    session.inboxes["/diagnostics"].wait_for(lambda m: True))
            text = ""
            for command, fields, accept in steps:
                text += "$ " + command + "\n" + session.run(command, fields, accept)
            last_rejection = 0.0
            for quote, command, source in quote_steps:
                if source == "message":
                    blocks[quote] = yaml.safe_load(session.run(command, ["message"], None))["message"]
                elif source == "reconfigure":
                    offset = os.path.getsize(log)
                    session.run(command, None, None)
                    blocks[quote] = next_rejection(log, offset, "dynamic_reconfigure refused, the node keeps its "
                                                               "settings: ")
                elif callable(source):
                    blocks[quote] = session.run(command, None, source)
                else:
                    time.sleep(max(0.0, last_rejection + 1.2 - time.monotonic()))  # past the WARN's throttle
                    offset = os.path.getsize(log)
                    session.run(command, None, None)
                    blocks[quote] = next_rejection(log, offset)
                    last_rejection = time.monotonic()
            session.close()
            blocks[name] = text
            if name == SESSIONS[-1][0]:  # the master goes away under the running node
                offset = os.path.getsize(log)
                stop_process(core, "roscore")
                core = None
                marker = "lost the ROS master at "
                blocks[MASTER_LOST] = marker + next_rejection(log, offset, marker)
            stop_process(launch, "roslaunch")
            launch = None
    finally:
        if rospy.core.is_initialized():
            rospy.signal_shutdown("done")
        stop_process(launch, "roslaunch")
        stop_process(core, "roscore")
    json.dump(blocks, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
