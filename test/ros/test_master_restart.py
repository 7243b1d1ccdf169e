#!/usr/bin/python3
"""A real ROS master restart under a running drift_seakeeping_node.

Starts its own roscore on a free port, loads the node's parameters, runs the node binary, then
stops the master and starts a new one on the same port. The node must notice, restore its private
parameters and re-register: its service answers, a drift_angle message published to the new master
gives a prediction, and SIGINT still ends it with status 0. Every wait is bounded and waits for an
event (the master online, a service registered, a line printed, a process exit).

Usage (ctest runs it through devel/env.sh): test_master_restart.py NODE_BINARY CONFIG_DIR
"""
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import rosgraph

NODE = "/restart_node"


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def wait_until(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.05)  # poll interval of a bounded wait, not a timing assumption
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


class MasterRestart(unittest.TestCase):
    def setUp(self):
        self.port = free_port()
        self.env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % self.port)
        self.env.pop("ROS_NAMESPACE", None)
        self.log = tempfile.NamedTemporaryFile(prefix="restart_node_", suffix=".log", delete=False)
        self.master = None
        self.node = None

    def tearDown(self):
        for p in (self.node, self.master):
            if p is not None and p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()

    def start_master(self):
        self.master = subprocess.Popen(["roscore", "-p", str(self.port)], env=self.env, stdout=subprocess.DEVNULL,
                                       stderr=subprocess.DEVNULL, start_new_session=True)
        master = rosgraph.Master("/test_master_restart", master_uri=self.env["ROS_MASTER_URI"])
        wait_until(master.is_online, 30.0, "the master")
        return master

    def stop_master(self):
        os.killpg(self.master.pid, signal.SIGINT)
        self.master.wait(timeout=30.0)

    def run_tool(self, args, timeout=60.0):
        return subprocess.run(args, env=self.env, capture_output=True, text=True, timeout=timeout)

    def served(self, master, service):
        try:
            master.lookupService(service)
            return True
        except rosgraph.MasterError:
            return False

    def test_node_restores_parameters_and_reregisters(self):
        node_binary, config_dir = sys.argv[1], sys.argv[2]
        master = self.start_master()
        for f in ("node.yaml", "s175.yaml"):
            self.assertEqual(self.run_tool(["rosparam", "load", os.path.join(config_dir, f), NODE]).returncode, 0)
        master.setParam(NODE + "/master_check_period", 0.2)
        self.node = subprocess.Popen([node_binary, "__name:=" + NODE[1:]], env=self.env, stdout=self.log,
                                     stderr=subprocess.STDOUT, start_new_session=True)
        wait_until(lambda: self.served(master, NODE + "/compute_motions"), 60.0, "the node's services")

        self.stop_master()
        self.master = None
        master = self.start_master()
        # (a new master starts with an empty parameter server: what follows was written by the node)
        wait_until(lambda: self.served(master, NODE + "/compute_motions"), 30.0, "re-registration")
        self.assertIsNone(self.node.poll(), "the node must keep running")
        self.assertEqual(master.getParam(NODE + "/method"), "asm")  # parameters restored
        self.assertEqual(master.getParam(NODE + "/hull/name"), "S-175")

        call = self.run_tool(["rosservice", "call", NODE + "/compute_motions",
                              "{speed: 5.0, drift_angle: 0.1, wave_heading: 3.14159, wave_frequencies: [0.5, 0.6]}"])
        self.assertIn("success: True", call.stdout, call.stdout + call.stderr)
        reload = self.run_tool(["rosservice", "call", NODE + "/reload"])
        self.assertIn("success: True", reload.stdout, reload.stdout + reload.stderr)

        # a topic input through the new master reaches the node, and its prediction reaches a new
        # subscriber
        echo = subprocess.Popen(["rostopic", "echo", "/motion_amplitudes/drift_angle"], env=self.env,
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, start_new_session=True)
        try:
            pub = self.run_tool(["rostopic", "pub", "-1", "/drift_angle", "std_msgs/Float64", "data: 0.1"])
            self.assertEqual(pub.returncode, 0, pub.stderr)
            deadline = time.monotonic() + 30.0
            seen = False
            while not seen and time.monotonic() < deadline:
                line = echo.stdout.readline()
                seen = line.strip() == "0.1"
            self.assertTrue(seen, "no prediction for drift_angle 0.1 after the restart")
        finally:
            os.killpg(echo.pid, signal.SIGINT)
            echo.wait()

        os.killpg(self.node.pid, signal.SIGINT)
        self.assertEqual(self.node.wait(timeout=10.0), 0)
        with open(self.log.name) as f:
            log = f.read()
        self.assertIn("lost the ROS master", log)
        self.assertIn("re-registered", log)
        self.node = None
        self.stop_master()
        self.master = None


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
