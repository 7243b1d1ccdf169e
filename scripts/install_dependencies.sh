#!/usr/bin/env bash
# Installs every Debian bookworm package that building, testing and running drift_seakeeping
# needs. Safe to run repeatedly; needs root (or sudo). Used by scripts/run_demo.sh and
# scripts/run_tests.sh, which are the two README commands.
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

PACKAGES=(
  build-essential cmake
  ros-core-dev                       # roscpp, catkin, rosmaster, roslaunch, message generation
  rosbash                            # rosrun (the documented `rosrun drift_seakeeping ...` commands)
  libtf2-ros-dev libtf2-geometry-msgs-dev
  libnav-msgs-dev python3-nav-msgs  # nav_msgs/Odometry input (node, scripts/demo.py)
  libsensor-msgs-dev                 # sensor_msgs/Imu input of the on-line sea-state estimate
  tf2-tools                          # static_transform_publisher (navigation rostest, example launch)
  libdiagnostic-updater-dev libvisualization-msgs-dev
  python3-rostest librostest-dev python3-rosservice python3-rostopic python3-roslaunch
  libstd-srvs-dev                    # ~reload (std_srvs/Trigger)
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure   # cfg/Seakeeping.cfg
  # Python message classes of the README commands (rostopic echo /diagnostics, /strip_markers,
  # /motion_amplitudes; rosservice call ~reload) and of the rospy scripts and tests
  python3-std-msgs python3-geometry-msgs python3-visualization-msgs python3-diagnostic-msgs
  python3-std-srvs python3-rosmsg python3-rosparam python3-rosnode python3-rospy python3-rosgraph
  libeigen3-dev libyaml-cpp-dev libassimp-dev   # mesh hulls (STL, OBJ, PLY)
  googletest libgtest-dev
  clang-14 libclang-rt-14-dev        # libFuzzer, ASan, UBSan: scripts/run_fuzz.sh (docs/validation/RELIABILITY.md)
  python3-matplotlib python3-numpy   # plots written by scripts/plot_*.py
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
echo "[install] apt-get update"
$SUDO apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  echo "[install] apt-get install ${missing[*]}"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[install] all ${#PACKAGES[@]} packages already installed"
fi
