#!/usr/bin/env bash
# Runs OpenFAST's HydroDyn driver (PotMod 1) on an unmodified WAMIT export of drift_seakeeping_cli
# and compares what HydroDyn computes with the export's own values (docs/reference/INTEROP.md, "Checking an
# export with OpenFAST HydroDyn"). Not part of the test command: it needs OpenFAST's HydroDyn driver,
# which the package neither ships nor builds.
#
#   scripts/check_hydrodyn.sh HYDRODYN_DRIVER [HULL.yaml] [WORK_DIR]
#
# HULL.yaml defaults to config/s175.yaml, WORK_DIR to a new temporary directory (kept). The export
# is `export --format wamit --method strip --speed 0 --headings 90,120,150,180` on the default
# frequency grid. The driver runs (PRP = the WAMIT origin = G, see PtfmRefzt below):
#   rest      at rest in still water: the mean force (buoyancy rho g V, PtfmVol0 from the CLI)
#   offset    displaced by (0, 0, 0.1 m, 0.2 deg, 0.1 deg, 0): F - F_rest = -C u  (.hst)
#   accel     accelerated by (0, 0.01, 0.01 m/s^2, 1e-4, 1e-4, 1e-4 rad/s^2) at zero velocity:
#             F - F_rest = -A(inf) a  (the .1 PER = 0 rows; the radiation memory is zero at rest)
#   wave      fixed in a regular wave of 1 m amplitude, heading 150 deg, at a frequency of the
#             grid (T = 10.18 s for the S-175): the fitted amplitude of F = |X| (the .3 file)
#   forced2, forced3 (and ...fine)   1 m sway / heave oscillation at the same frequency: the parts
#             of F in phase with the acceleration and the velocity = A(omega) and B(omega) (.1)
# Prints each comparison and exits 1 if one differs by more than its tolerance, a fraction of the
# column's largest value: 1e-3 for the first three (the files carry 10 digits, HydroDyn reads
# them as they are), 2e-2 for B (HydroDyn's convolution) and 5e-2 for A(omega) (HydroDyn rebuilds it
# from A(inf) and B: the export's Kramers-Kronig residual). Figures: docs/reference/INTEROP.md.
set -euo pipefail
export PATH=/usr/bin:/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DRIVER="${1:?usage: scripts/check_hydrodyn.sh HYDRODYN_DRIVER [HULL.yaml] [WORK_DIR]}"
HULL="$(realpath "${2:-$ROOT/config/s175.yaml}")"
WORK="$(realpath -m "${3:-$(mktemp -d /tmp/check_hydrodyn.XXXXXX)}")"
CLI="${DRIFT_SEAKEEPING_CLI:-${DRIFT_SEAKEEPING_BUILD_DIR:-$ROOT/build}/devel/lib/drift_seakeeping/drift_seakeeping_cli}"
[ -x "$DRIVER" ] || { echo "check_hydrodyn: $DRIVER is not an executable HydroDyn driver" >&2; exit 2; }
[ -x "$CLI" ] || { echo "check_hydrodyn: $CLI not built (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$WORK"
cd "$WORK"

"$CLI" export --hull "$HULL" --format wamit --method strip --speed 0 --headings 90,120,150,180 --name body \
  --out "$WORK" > /dev/null
BASE="$WORK/body_U0.00_drift0.0"
"$CLI" hydrostatics --hull "$HULL" > hydrostatics.csv
value() { awk -F, -v k="$1" '$1 == k {print $2}' hydrostatics.csv; }
VOLUME="$(value volume)"
RHO="$(awk '/^rho_kg_per_m3:/ {print $2}' "$BASE.info")"
GRAVITY="$(awk '/^gravity_m_per_s2:/ {print $2}' "$BASE.info")"
# The export's body origin is G, XBODY = (0, 0, KG - T). HydroDyn applies the .hst about its
# reference point and adds the buoyancy rho g V0 with its own moment arm PtfmRefzt: with
# PtfmRefzt = KG - T it adds rho g V0 (KG - T) to C44 and C55 (measured: the S-175's C44 5 % up,
# its sway force moved by 0.05 m). So PtfmRefzt = 0 and the PRP at 0: HydroDyn's loads are then
# about G, like every file of the export.
ZG=0
# a frequency of the grid for the regular wave: the 11th period of .3 (n = 12 of the default
# grid: 0.617 rad/s, 10.2 s for the S-175), and its period
PERIOD="$(awk '{print $1}' "$BASE.3" | uniq | sed -n "${CHECK_HYDRODYN_PERIOD_ROW:-11}p")"

seastate() {  # $1 file, $2 WaveMod, $3 WaveTMax, $4 WaveDT
  cat > "$1" <<EOF
------- SeaState Input File ----------------------------------------------------
drift_seakeeping check_hydrodyn.sh
False            Echo           - Echo the input file data (flag)
---------------------- ENVIRONMENTAL CONDITIONS --------------------------------
"default"        WtrDens        - Water density (kg/m^3)
"default"        WtrDpth        - Water depth (meters)
"default"        MSL2SWL        - Offset between still-water level and mean sea level (meters) [positive upward]
---------------------- SPATIAL DISCRETIZATION ---------------------------------------------------
  200            X_HalfWidth    - Half-width of the domain in the X direction (m)
  200            Y_HalfWidth    - Half-width of the domain in the Y direction (m)
"default"        Z_Depth        - Depth of the domain the Z direction (m)
   3             NX             - Number of nodes in half of the X-direction domain (-)
   3             NY             - Number of nodes in half of the Y-direction domain (-)
   3             NZ             - Number of nodes in the Z direction (-)
---------------------- WAVES ---------------------------------------------------
   $2            WaveMod        - Incident wave kinematics model {0: none=still water, 1: regular (periodic)}
   0             WaveStMod      - Model for stretching incident wave kinematics (switch)
   0             WvCrntMod      - Combine wave and current kinematics (switch)
   $3            WaveTMax       - Analysis time for incident wave calculations (sec)
   $4            WaveDT         - Time step for incident wave calculations (sec)
   2             WaveHs         - Significant wave height (regular waves: the height, 2 x amplitude) (meters)
   $PERIOD       WaveTp         - Peak-spectral period (regular waves: the period) (sec)
"DEFAULT"        WavePkShp      - Peak-shape parameter of incident wave spectrum (-)
   0             WvLowCOff      - Low cut-off frequency (rad/s)
 500             WvHiCOff       - High cut-off frequency (rad/s)
 150             WaveDir        - Incident wave propagation heading direction (degrees)
   0             WaveDirMod     - Directional spreading function {0: none}
   1             WaveDirSpread  - Wave direction spreading coefficient (-)
   1             WaveNDir       - Number of wave directions (-)
   0             WaveDirRange   - Range of wave directions (degrees)
 123456789       WaveSeed(1)    - First random seed (-)
 1011121314      WaveSeed(2)    - Second random seed (-)
False            WaveNDAmp      - Flag for normally distributed amplitudes (flag)
""               WvKinFile      - Root name of externally generated wave data file(s) (quoted string)
---------------------- 2ND-ORDER WAVES -----------------------------------------
False            WvDiffQTF      - Full difference-frequency 2nd-order wave kinematics (flag)
False            WvSumQTF       - Full summation-frequency 2nd-order wave kinematics (flag)
   0             WvLowCOffD     - Low frequency cutoff, difference-frequency (rad/s)
   3.5           WvHiCOffD      - High frequency cutoff, difference-frequency (rad/s)
   0.1           WvLowCOffS     - Low frequency cutoff, sum-frequency (rad/s)
   3.5           WvHiCOffS      - High frequency cutoff, sum-frequency (rad/s)
---------------------- CONSTRAINED WAVES ---------------------------------------
   0             ConstWaveMod   - Constrained wave model: 0=none (switch)
   1             CrestHmax      - Crest height (m)
  60             CrestTime      - Time at which the crest appears (s)
   0             CrestXi        - X-position of the crest (m)
   0             CrestYi        - Y-position of the crest (m)
---------------------- CURRENT -------------------------------------------------
   0             CurrMod        - Current profile model {0: none=no current} (switch)
   0             CurrSSV0       - Sub-surface current velocity at still water level (m/s)
"DEFAULT"        CurrSSDir      - Sub-surface current heading direction (degrees)
  20             CurrNSRef      - Near-surface current reference depth (meters)
   0             CurrNSV0       - Near-surface current velocity at still water level (m/s)
   0             CurrNSDir      - Near-surface current heading direction (degrees)
   0             CurrDIV        - Depth-independent current velocity (m/s)
   0             CurrDIDir      - Depth-independent current heading direction (degrees)
---------------------- MacCamy-Fuchs Diffraction Model -------------------------
   0             MCFD           - MacCamy-Fuchs member radius (ignored if radius <= 0) (m)
---------------------- OUTPUT --------------------------------------------------
False            SeaStSum       - Output a summary file [flag]
   1             OutSwtch       - Output requested channels to: [1=SeaState.out, 2=GlueCode.out, 3=both files]
"E16.8e2"        OutFmt         - Output format for numerical results (quoted string)
"A11"            OutSFmt        - Output format for header strings (quoted string)
   0             NWaveElev      - Number of points where the incident wave elevations can be computed (-)
   0             WaveElevxi     - List of xi-coordinates for points where the incident wave elevations can be output (meters)
   0             WaveElevyi     - List of yi-coordinates for points where the incident wave elevations can be output (meters)
   0             NWaveKin       - Number of points where the wave kinematics can be output (-)
   0             WaveKinxi      - List of xi-coordinates for points where the wave kinematics can be output (meters)
   0             WaveKinyi      - List of yi-coordinates for points where the wave kinematics can be output (meters)
   0             WaveKinzi      - List of zi-coordinates for points where the wave kinematics can be output (meters)
---------------------- OUTPUT CHANNELS -----------------------------------------
END of output channels and end of file. (the word "END" must appear in the first 3 columns of this line)
EOF
}

hydrodyn() {  # $1 file, $2 ExctnMod, $3 RdtnMod (RDTN_DT: the kernel's time step, default DEFAULT = DT)
  cat > "$1" <<EOF
------- HydroDyn Input File ----------------------------------------------------
drift_seakeeping check_hydrodyn.sh: the export $BASE, PotMod 1, no Morison members
False            Echo           - Echo the input file data (flag)
---------------------- FLOATING PLATFORM ---------------------------------------
   1             PotMod         - Potential-flow model {1: frequency-to-time-domain transforms based on WAMIT output} (switch)
   $2            ExctnMod       - Wave-excitation model {0: none, 1: DFT} (switch)
   0             ExctnDisp      - Method of computing Wave Excitation {0: use undisplaced position} (switch)
  10             ExctnCutOff    - Cutoff (corner) frequency of the low-pass time-filtered displaced position (Hz)
   0             PtfmYMod       - Model for large platform yaw offset {0: static} (switch)
   0             PtfmRefY       - Constant platform reference yaw offset (deg)
   0.01          PtfmYCutOff    - Cutoff frequency for the low-pass filtering of PRP yaw motion (Hz)
  36             NExctnHdg      - Number of platform yaw/heading angles for the wave excitation (-)
   $3            RdtnMod        - Radiation memory-effect model {0: none, 1: convolution} (switch)
 120             RdtnTMax       - Analysis time for wave radiation kernel calculations (sec)
"${RDTN_DT:-DEFAULT}" RdtnDT     - Time step for wave radiation kernel calculations (sec)
   1             NBody          - Number of WAMIT bodies to be used (-)
   1             NBodyMod       - Body coupling model {1: include coupling terms} (switch)
"$BASE"          PotFile        - Root name of potential-flow model data (quoted string)
   1             WAMITULEN      - Characteristic body length scale used to redimensionalize WAMIT output (meters)
   0             PtfmRefxt      - The xt offset of the body reference point(s) from (0,0,0) (meters)
   0             PtfmRefyt      - The yt offset of the body reference point(s) from (0,0,0) (meters)
   $ZG           PtfmRefzt      - The zt offset of the body reference point(s) from (0,0,0) (meters)
   0             PtfmRefztRot   - The rotation about zt of the body reference frame(s) from xt/yt (degrees)
   $VOLUME       PtfmVol0       - Displaced volume of water when the body is in its undisplaced position (m^3)
   0             PtfmCOBxt      - The xt offset of the center of buoyancy (COB) from (0,0) (meters)
   0             PtfmCOByt      - The yt offset of the center of buoyancy (COB) from (0,0) (meters)
   0             NAddDOF        - Number of additional generalized DOF of each WAMIT body (-)
---------------------- 2ND-ORDER FLOATING PLATFORM FORCES ----------------------
   0             MnDrift        - Mean-drift 2nd-order forces computed (switch)
   0             NewmanApp      - Mean- and slow-drift 2nd-order forces computed with Newman's approximation (switch)
   0             DiffQTF        - Full difference-frequency 2nd-order forces computed with full QTF (switch)
   0             SumQTF         - Full summation -frequency 2nd-order forces computed with full QTF (switch)
---------------------- PLATFORM ADDITIONAL STIFFNESS AND DAMPING  --------------
   0             AddF0          - Additional preload (N, N-m)
   0
   0
   0
   0
   0
   0   0   0   0   0   0        AddCLin        - Additional linear stiffness
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0        AddBLin        - Additional linear damping
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0        AddBQuad       - Additional quadratic damping
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
   0   0   0   0   0   0
---------------------- STRIP THEORY OPTIONS --------------------------------------
   0             WaveDisp       - Method of computing Wave Kinematics {0: use undisplaced position} (switch)
   0             AMMod          - Method of computing distributed added-mass force (switch)
   0             HstMod         - Method of computing hydrostatic loads (switch)
---------------------- AXIAL COEFFICIENTS --------------------------------------
   1             NAxCoef        - Number of axial coefficients (-)
AxCoefID  AxCd     AxCa     AxCp    AxFDMod   AxVnCOff  AxFDLoFSc
   (-)    (-)      (-)      (-)      (-)       (-)        (-)
    1     0.00     0.00     1.00      0        0.00       1.00
---------------------- MEMBER JOINTS -------------------------------------------
   0             NJoints        - Number of joints (-)   [must be exactly 0 or at least 2]
JointID   Jointxi     Jointyi     Jointzi  JointAxID   JointOvrlp
   (-)     (m)         (m)         (m)        (-)       (switch)
---------------- CYLINDRICAL MEMBER CROSS-SECTION PROPERTIES -------------------
   0             NPropSetsCyl   - Number of cylindrical member property sets (-)
PropSetID    PropD         PropThck
   (-)        (m)            (m)
---------------- RECTANGULAR MEMBER CROSS-SECTION PROPERTIES -------------------
   0             NPropSetsRec   - Number of rectangular member property sets (-)
PropSetID    PropA      PropB    PropThck
   (-)        (m)        (m)       (m)
-------- SIMPLE CYLINDRICAL-MEMBER HYDRODYNAMIC COEFFICIENTS (model 1) ---------
SimplCd SimplCdMG SimplCa SimplCaMG SimplCp SimplCpMG SimplAxCd SimplAxCdMG SimplAxCa SimplAxCaMG SimplAxCp SimplAxCpMG SimplCb SimplCbMG
  (-)     (-)       (-)     (-)       (-)     (-)       (-)       (-)         (-)       (-)         (-)       (-)         (-)     (-)
 0.00    0.00      0.00    0.00      1.00    1.00      0.00      0.00        0.00      0.00        1.00      1.00        1.00    1.00
-------- SIMPLE RECTANGULAR-MEMBER HYDRODYNAMIC COEFFICIENTS (model 1) ---------
SimplCdA SimplCdAMG SimplCdB SimplCdBMG SimplCaA SimplCaAMG SimplCaB SimplCaBMG SimplCp SimplCpMG SimplAxCd SimplAxCdMG SimplAxCa SimplAxCaMG SimplAxCp SimplAxCpMG SimplCb SimplCbMG
  (-)      (-)        (-)      (-)        (-)      (-)        (-)      (-)        (-)     (-)       (-)       (-)         (-)       (-)         (-)       (-)         (-)     (-)
 0.00     0.00       0.00     0.00       0.00     0.00       0.00     0.00       1.00    1.00      0.00      0.00        0.00      0.00        1.00      1.00        1.00    1.00
------ DEPTH-BASED CYLINDRICAL-MEMBER HYDRODYNAMIC COEFFICIENTS (model 2) -------
   0             NCoefDpthCyl   - Number of depth-dependent cylindrical member coefficients (-)
Dpth DpthCd DpthCdMG DpthCa DpthCaMG DpthCp DpthCpMG DpthAxCd DpthAxCdMG DpthAxCa DpthAxCaMG DpthAxCp DpthAxCpMG DpthCb DpthCbMG
(m)  (-)    (-)      (-)    (-)      (-)    (-)      (-)      (-)        (-)      (-)        (-)      (-)        (-)    (-)
------ DEPTH-BASED RECTANGULAR-MEMBER HYDRODYNAMIC COEFFICIENTS (model 2) -------
   0             NCoefDpthRec   - Number of depth-dependent rectangular member coefficients (-)
Dpth DpthCdA DpthCdAMG DpthCdB DpthCdBMG DpthCaA DpthCaAMG DpthCaB DpthCaBMG DpthCp DpthCpMG DpthAxCd DpthAxCdMG DpthAxCa DpthAxCaMG DpthAxCp DpthAxCpMG DpthCb DpthCbMG
(m)  (-)     (-)       (-)     (-)       (-)     (-)       (-)     (-)       (-)    (-)      (-)      (-)        (-)      (-)        (-)      (-)        (-)    (-)
------ MEMBER-BASED CYLINDRICAL-MEMBER HYDRODYNAMIC COEFFICIENTS (model 3) ------
   0             NCoefMembersCyl - Number of member-based cylindrical member coefficients (-)
MemberID MemberCd1 MemberCd2 ...
(-)      (-)       (-)
------ MEMBER-BASED RECTANGULAR-MEMBER HYDRODYNAMIC COEFFICIENTS (model 3) ------
   0             NCoefMembersRec - Number of member-based rectangular member coefficients (-)
MemberID MemberCdA1 MemberCdA2 ...
(-)      (-)        (-)
-------------------- MEMBERS -------------------------------------------------
   0             NMembers       - Number of members (-)
MemberID  MJointID1  MJointID2  MPropSetID1  MPropSetID2  MSecGeom  MSpinOrient  MDivSize  MCoefMod  MHstLMod  PropPot
  (-)        (-)        (-)         (-)          (-)      (switch)    (deg)        (m)     (switch)  (switch)   (flag)
---------------------- FILLED MEMBERS ------------------------------------------
   0             NFillGroups    - Number of filled member groups (-)
FillNumM FillMList FillFSLoc     FillDens
(-)      (-)       (m)           (kg/m^3)
---------------------- MARINE GROWTH -------------------------------------------
   0             NMGDepths      - Number of marine-growth depths specified (-)
MGDpth     MGThck       MGDens
(m)        (m)         (kg/m^3)
---------------------- MEMBER OUTPUT LIST --------------------------------------
   0             NMOutputs      - Number of member outputs (-) [must be < 10]
MemberID   NOutLoc    NodeLocs
  (-)        (-)        (-)
---------------------- JOINT OUTPUT LIST ---------------------------------------
   0             NJOutputs      - Number of joint outputs [Must be < 10]
   0             JOutLst        - List of JointIDs which are to be output (-)[unused if NJOutputs=0]
---------------------- OUTPUT --------------------------------------------------
False            HDSum          - Output a summary file [flag]
False            OutAll         - Output all user-specified member and joint loads [flag]
   1             OutSwtch       - Output requested channels to: [1=Hydrodyn.out, 2=GlueCode.out, 3=both files]
"ES20.12E3"      OutFmt         - Output format for numerical results (quoted string)
"A20"            OutSFmt        - Output format for header strings (quoted string)
---------------------- OUTPUT CHANNELS -----------------------------------------
HydroFxi
HydroFyi
HydroFzi
HydroMxi
HydroMyi
HydroMzi
END of output channels and end of file. (the word "END" must appear in the first 3 columns of this line)
EOF
}

driver() {  # $1 case, $2 NSteps, $3 TimeInterval, $4 PRPInputsMod, $5 u, $6 udot, $7 uddot
  cat > "$1.dvr" <<EOF
------- HydroDyn Driver Input File --------------------------------------------
drift_seakeeping check_hydrodyn.sh, case $1
False            Echo           - Echo the input file data (flag)
---------------------- ENVIRONMENTAL CONDITIONS -------------------------------
   $GRAVITY      Gravity        - Gravity (m/s^2)
   $RHO          WtrDens        - Water density (kg/m^3)
   1000          WtrDpth        - Water depth (m)
   0             MSL2SWL        - Offset between still-water level and mean sea level (m) [positive upward]
---------------------- HYDRODYN -----------------------------------------------
"$1.dat"         HDInputFile    - Primary HydroDyn input file name (quoted string)
"$1.seastate.dat" SeaStateInputFile - Primary SeaState input file name (quoted string)
"$1"             OutRootName    - The name which prefixes all HydroDyn generated files (quoted string)
False            Linearize      - Flag to enable linearization
   $2            NSteps         - Number of time steps in the simulation (-)
   $3            TimeInterval   - Time step for the simulation (sec)
---------------------- PRP INPUTS (Platform Reference Point) ------------------
   $4            PRPInputsMod   - Model for the PRP inputs {0: all zero, 1: steady-state inputs below} (switch)
   0             NAddDOF        - Number of additional generalized DOF of each WAMIT body (-)
   $ZG           PtfmRefzt      - Vertical distance from the ground level to the platform reference point (m)
"${PRP_FILE:-unused}" PRPInputsFile  - Filename for the PRP HydroDyn input InputsMod = 2 (quoted string)
---------------------- PRP STEADY STATE INPUTS  -------------------------------
   $5            uPRPInSteady       - PRP Steady-state displacements and rotations (m, rad)
   $6            uDotPRPInSteady    - PRP Steady-state translational and rotational velocities (m/s, rad/s)
   $7            uDotDotPRPInSteady - PRP Steady-state translational and rotational accelerations (m/s^2, rad/s^2)
EOF
}

run_case() {  # $1 case, $2 WaveMod, $3 ExctnMod, $4 RdtnMod, $5 NSteps, $6 TimeInterval, $7 WaveTMax, rest: PRP
  seastate "$1.seastate.dat" "$2" "$7" "$6"
  hydrodyn "$1.dat" "$3" "$4"
  driver "$1" "$5" "$6" "${@:8}"
  if ! "$DRIVER" "$1.dvr" > "$1.log" 2>&1; then
    echo "check_hydrodyn: the HydroDyn driver failed on case $1 ($WORK/$1.log):" >&2
    tail -5 "$1.log" >&2
    exit 1
  fi
}

ZERO="0 0 0 0 0 0"
run_case rest 0 0 0 11 0.05 100 1 "$ZERO" "$ZERO" "$ZERO"
run_case offset 0 0 0 11 0.05 100 1 "0 0 0.1 0.00349065850 0.00174532925 0" "$ZERO" "$ZERO"
run_case accel 0 0 1 11 0.05 100 1 "$ZERO" "$ZERO" "0 0.01 0.01 1e-4 1e-4 1e-4"
STEP="$(awk -v t="$PERIOD" 'BEGIN {printf "%.12g", t / 240}')"
# SeaState takes CEILING(WaveTMax / WaveDT) steps and rounds the regular wave's frequency to a
# multiple of 2 pi / WaveTMax: 4 T less half a step gives 960 steps of T/240 (with 4 T exactly the
# S-175's excitation came out up to 5 % off, a step count rounded up by all appearances).
TMAX="$(awk -v t="$PERIOD" 'BEGIN {printf "%.12g", 4 * t - t / 480}')"
run_case wave 1 1 0 240 "$STEP" "$TMAX" 0 "$ZERO" "$ZERO" "$ZERO"

# forced oscillation at the wave's frequency, 1 m in sway and in heave (PRPInputsMod 2: time,
# displacements, velocities, accelerations), 300 s so that the radiation kernel's memory of the
# start (RdtnTMax 120 s) has passed before the last three periods, which are fitted. HydroDyn's
# convolution is first order in its time step (measured on the S-175's sway damping: 3.4 % high at
# 0.05 s, 0.85 % at 0.0125 s), so each case runs at 0.05 s and 0.025 s and the comparison uses
# the linear extrapolation to 0, 2 F(0.025) - F(0.05).
for mode in 2 3; do
  /usr/bin/python3 - "$PERIOD" "$mode" > "forced$mode.prp" <<'EOF'
import math, sys
period, mode = float(sys.argv[1]), int(sys.argv[2])
w = 2.0 * math.pi / period
for n in range(6402):
    t = 0.05 * n
    row = [0.0] * 18
    row[mode - 1], row[6 + mode - 1], row[12 + mode - 1] = math.sin(w * t), w * math.cos(w * t), -w * w * math.sin(w * t)
    print(f"{t:.4f} " + " ".join(f"{v:.12e}" for v in row))
EOF
  PRP_FILE="forced$mode.prp" RDTN_DT=0.05 run_case "forced$mode" 0 0 1 6000 0.05 300 2 "$ZERO" "$ZERO" "$ZERO"
  PRP_FILE="forced$mode.prp" RDTN_DT=0.025 run_case "forced${mode}fine" 0 0 1 12000 0.025 300 2 "$ZERO" "$ZERO" "$ZERO"
done

/usr/bin/python3 - "$WORK" "$BASE" "$RHO" "$GRAVITY" "$PERIOD" <<'EOF'
import math
import sys

work, base, rho, g, period = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
channels = ["HydroFxi", "HydroFyi", "HydroFzi", "HydroMxi", "HydroMyi", "HydroMzi"]


def output(case):
    """Time series of the six HydroDyn force channels of a case."""
    lines = open(f"{work}/{case}.HD.out").read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.split() and line.split()[0] == "Time")
    names = lines[start].split()
    rows = [[float(v) for v in line.split()] for line in lines[start + 2:] if line.strip()]
    return [[row[names.index(c)] for c in channels] for row in rows]


def rotational(i):
    return 1 if i >= 3 else 0


def matrix(path, period_value=None):
    """6x6 dimensional matrix from .hst (period None) or the .1 rows of one period (ULEN = 1)."""
    m = [[0.0] * 6 for _ in range(6)]
    for line in open(path):
        v = line.split()
        if period_value is None:
            i, j, c = int(v[0]) - 1, int(v[1]) - 1, float(v[2])
            m[i][j] = c * rho * g
        elif float(v[0]) == period_value:
            m[int(v[1]) - 1][int(v[2]) - 1] = float(v[3]) * rho
    return m


failures = 0


def compare(what, got, expected, scale, tolerance=1e-3):
    global failures
    error = max(abs(a - b) for a, b in zip(got, expected)) / scale
    status = "ok" if error <= tolerance else "DIFFERS"
    failures += status != "ok"
    print(f"{what:34s} max |HydroDyn - export| / scale = {error:.2e}  {status}")
    for c, a, b in zip(channels, got, expected):
        print(f"    {c}: HydroDyn {a:16.9e}  export {b:16.9e}")


rest = output("rest")[-1]
offset = output("offset")[-1]
accel = output("accel")[-1]
u = [0, 0, 0.1, 0.00349065850, 0.00174532925, 0]
a = [0, 0.01, 0.01, 1e-4, 1e-4, 1e-4]
c = matrix(base + ".hst")
expected = [-sum(c[i][j] * u[j] for j in range(6)) for i in range(6)]
compare("hydrostatics: F(u) - F(0) = -C u", [o - r for o, r in zip(offset, rest)], expected,
        max(abs(e) for e in expected))
a_inf = matrix(base + ".1", 0.0)
expected = [-sum(a_inf[i][j] * a[j] for j in range(6)) for i in range(6)]
compare("infinite frequency: -A(inf) a", [x - r for x, r in zip(accel, rest)], expected, max(abs(e) for e in expected))
def fit(times, values, omega):
    """Least-squares a sin(omega t) + b cos(omega t) + c: (a, b)."""
    import numpy
    m = numpy.array([[math.sin(omega * t), math.cos(omega * t), 1.0] for t in times])
    a, b, _ = numpy.linalg.lstsq(m, numpy.array(values), rcond=None)[0]
    return a, b


def times_of(case):
    lines = open(f"{work}/{case}.HD.out").read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.split() and line.split()[0] == "Time")
    return [float(line.split()[0]) for line in lines[start + 2:] if line.strip()]


omega = 2.0 * math.pi / period
# regular wave: amplitude of each channel (sinusoid fitted over the period) against |X| of .3
wave, wave_times = output("wave"), times_of("wave")
amplitude = [math.hypot(*fit(wave_times[-240:], [r[k] for r in wave[-240:]], omega)) for k in range(6)]
x = [0.0] * 6
for line in open(base + ".3"):
    v = line.split()
    if abs(float(v[0]) - period) < 1e-9 * period and abs(float(v[1]) - 150.0) < 1e-9:
        i = int(v[2]) - 1
        x[i] = float(v[3]) * rho * g  # ULEN = 1: L^m = 1
compare(f"excitation |X| at T = {period:.4f} s, 150 deg", amplitude, x, max(x))
# forced oscillation x_j = sin(omega t): F - F_rest + C x = A(omega) omega^2 sin - B(omega) omega cos
# from HydroDyn's A(inf) and radiation kernel (the cosine transform of the .1 damping). B should
# come back to the kernel's discretisation, A to within the export's Kramers-Kronig residual
# (.info): HydroDyn rebuilds A(omega) from A(inf) and B alone.
a_w, b_w = [[0.0] * 6 for _ in range(6)], [[0.0] * 6 for _ in range(6)]
for line in open(base + ".1"):
    v = line.split()
    if len(v) == 5 and abs(float(v[0]) - period) < 1e-9 * period:
        i, j = int(v[1]) - 1, int(v[2]) - 1
        a_w[i][j], b_w[i][j] = float(v[3]) * rho, float(v[4]) * rho * omega
def radiation(case, j):
    """A(:, j) and B(:, j) that HydroDyn's radiation force shows in a forced-oscillation case."""
    forced, forced_times = output(case), times_of(case)
    keep = [n for n, t in enumerate(forced_times) if t >= forced_times[-1] - 3 * period]
    got_a, got_b = [], []
    for i in range(6):
        values = [forced[n][i] - rest[i] + c[i][j] * math.sin(omega * forced_times[n]) for n in keep]
        s, co = fit([forced_times[n] for n in keep], values, omega)
        got_a.append(s / omega ** 2)
        got_b.append(-co / omega)
    return got_a, got_b


for mode in (2, 3):
    j = mode - 1
    coarse_a, coarse_b = radiation(f"forced{mode}", j)
    fine_a, fine_b = radiation(f"forced{mode}fine", j)
    got_a = [2 * f - c_ for f, c_ in zip(fine_a, coarse_a)]
    got_b = [2 * f - c_ for f, c_ in zip(fine_b, coarse_b)]
    # B: HydroDyn's kernel is the cosine transform of the .1 damping, so it comes back up to the
    # kernel's discretisation (2e-2; measured on the S-175: 1e-4 for B22, 1 % for B62 after the
    # extrapolation); A: HydroDyn rebuilds A(omega) from A(inf) and B alone, so
    # it agrees to within the export's Kramers-Kronig residual (.info, 5 %)
    compare(f"damping B(:,{mode}) at {omega:.4f} rad/s", got_b, [b_w[i][j] for i in range(6)],
            max(abs(b_w[i][j]) for i in range(6)), 2e-2)
    compare(f"added mass A(:,{mode}) at {omega:.4f} rad/s", got_a, [a_w[i][j] for i in range(6)],
            max(abs(a_w[i][j]) for i in range(6)), 5e-2)
print(f"files in {work}")
sys.exit(1 if failures else 0)
EOF
