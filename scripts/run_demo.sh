#!/usr/bin/env bash
# README command 1: installs what is missing (apt-get), builds the package, and runs the main job
# on the embedded default hull (config/s175.yaml): a ROS master and drift_seakeeping_node are
# started, ~compute_motions is called and printed, a sweep of drift angles is published and the
# predicted amplitudes printed, and PNG plots of the RAOs against drift angle and the operability
# polars with and without drift are written to out/demo (or the folder given as the first argument).
# Before the ROS part, the CLI simulates 20 minutes of motions in a short-crested sea and estimates
# the sea state from them. Every process started is stopped by pid.
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH   # Debian's python3 (pyenv's lacks catkin_pkg, rospy)
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/out/demo}"
"$ROOT/scripts/install_dependencies.sh"
"$ROOT/scripts/build.sh"
BUILD="${DRIFT_SEAKEEPING_BUILD_DIR:-$ROOT/build}"
set +u  # setup.bash reads unset variables
# shellcheck disable=SC1091
source "$BUILD/devel/setup.bash"
set -u
echo "== S-175 hydrostatics (drift_seakeeping_cli hydrostatics --hull config/s175.yaml)"
"$BUILD/devel/lib/drift_seakeeping/drift_seakeeping_cli" hydrostatics --hull "$ROOT/config/s175.yaml" |
  grep -E '^(displacement_mass|lcb|kb|gm_transverse|gm_longitudinal|waterplane_area),'
echo "== the ship as a wave buoy (simulate-motions, estimate-sea; docs/theory/SEA_STATE_ESTIMATION.md)"
mkdir -p "$OUT"
printf 'hs: 3.0\ntp: 10.0\nheading_deg: 150\nspreading: 4\n' > "$OUT/sea.yaml"
echo "true sea: Hs 3 m, Tp 10 s, waves towards mu = 150 deg, cos-2s s = 4 (spread 36 deg); 8 m/s, drift 5 deg"
"$BUILD/devel/lib/drift_seakeeping/drift_seakeeping_cli" simulate-motions --hull "$ROOT/config/s175.yaml" \
  --speed 8 --drift-deg 5 --sea "$OUT/sea.yaml" --duration 1200 --rate 2 --seed 1 --noise-snr 20 \
  --output "$OUT/motions.csv"
"$BUILD/devel/lib/drift_seakeeping/drift_seakeeping_cli" estimate-sea --hull "$ROOT/config/s175.yaml" \
  --speed 8 --drift-deg 5 --motions "$OUT/motions.csv" --spectrum "$OUT/sea_spectrum.csv"
echo "== ROS demo (scripts/demo.py)"
/usr/bin/python3 "$ROOT/scripts/demo.py" --out "$OUT"
