// Responses at points of the ship: displacement, velocity and acceleration in body axes and the
// relative vertical motion to the incident wave, as RAOs and as statistics in a sea state
// (docs/reference/OPERABILITY.md sections 1 and 2).
//
// Point input frame (the hull-input frame of docs/reference/HULL_FORMAT.md, but y signed): x [m] from the
// AP, forward positive; y [m] to PORT positive (0 on the centre plane; the hull's half-breadths
// are unsigned, a point's y is not); z [m] above the base line. In body axes (REP 103) relative
// to G: r = (x - LCG, y, z - KG).
//
// Kinematics (conventions.hpp): the displacement of a point r is s = xi + eta x r (small angles),
// xi = (0, xi2, xi3) (surge is not solved by strip theory, so the x displacement has only the
// rotational part eta5 r_z - eta6 r_y), eta = (xi4, xi5, xi6). With the time factor
// exp(+i |omega_e| t) of the motion RAOs: velocity i |omega_e| s, acceleration -omega_e^2 s.
// Accelerations are kinematic (translational, body axes). The specific force a ship-fixed
// accelerometer senses adds the gravity component of the tilted body axes (small angles, gravity
// (0, 0, -g) in earth axes seen as (g eta5, -g eta4, -g) in body axes): f_x = a_x - g eta5,
// f_y = a_y + g eta4 (reported separately as specific_force_x/y; f_z = a_z + g, dynamic part a_z).
//
// Relative vertical motion: zeta_I(x, y) - s_z, where zeta_I is the UNDISTURBED incident wave at
// the point's (x, y) (phase -k (r_x cos mu + r_y sin mu) relative to the crest above G). It leaves
// out the diffracted and radiated waves and the steady bow wave / swell-up. Near the bow these
// usually raise the relative motion (by an amount this package does not estimate), so the
// slamming and deck-wetness probabilities are likely on the low side there.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"

namespace drift_seakeeping::core {

/// A named point of the ship in the point input frame (file comment).
struct ResponsePoint {
  std::string name;
  double x = 0.0;        ///< [m] from the AP, forward positive
  double y = 0.0;        ///< [m] to port positive (signed)
  double z = 0.0;        ///< [m] above the base line
  bool assumed = false;  ///< the position is an assumption, not ship data
};

/// Parses the `points` list of a hull file or the parameter server: [{name, x, y, z, assumed?}].
/// Names must be unique and non-empty, coordinates finite. Throws ConfigError naming the field
/// (e.g. "points[2].z: missing").
std::vector<ResponsePoint> parseResponsePoints(const ConfigNode& list, const std::string& path);

/// The index of the point `name`; throws ConfigError "<path>: unknown point 'x' (known: ...)".
size_t findPoint(const std::vector<ResponsePoint>& points, const std::string& name, const std::string& path);

/// Offset r [m] of a point from G in body axes: (x - LCG, y, z - KG).
Eigen::Vector3d offsetFromCentreOfGravity(const ResponsePoint& point, const MassProperties& mass);

/// Local draft [m] at station x [m from the AP]: the design draft minus the keel height (the
/// lowest offset point) there, linear between the given sections; 0 outside the hull's x range.
double localDraft(const HullGeometry& hull, double x);

/// Complex RAOs at one point and one wave frequency, per metre of wave amplitude.
struct PointRao {
  Vector3cd displacement;                 ///< [m/m] body x, y, z
  Vector3cd velocity;                     ///< [m/s per m]
  Vector3cd acceleration;                 ///< [m/s^2 per m]
  std::complex<double> relative_motion;   ///< incident wave elevation minus s_z [m/m]
  std::complex<double> relative_velocity; ///< its time derivative [m/s per m]
  std::complex<double> specific_force_x;  ///< a_x - g eta5 [m/s^2 per m] (accelerometer, dynamic part)
  std::complex<double> specific_force_y;  ///< a_y + g eta4 [m/s^2 per m]
};

/// Point RAO from the motions at G of one frequency (m.amplitude, m.encounter_frequency, m.omega),
/// the point's offset r from G [m], the wave heading mu [rad] of the motions and g [m/s^2].
PointRao pointRao(const FrequencyMotions& m, const Eigen::Vector3d& r, double wave_heading, double gravity);

/// The responses of one point, in this order, in the statistics below.
enum PointResponse : int {
  kDisplacementX, kDisplacementY, kDisplacementZ,
  kVelocityX, kVelocityY, kVelocityZ,
  kAccelerationX, kAccelerationY, kAccelerationZ,
  kRelativeMotion, kRelativeVelocity,
  kSpecificForceX, kSpecificForceY,
  kPointResponseCount
};
/// "displacement_x", ..., "relative_velocity" (CSV and message labels).
std::string pointResponseName(int response);
/// Unit of a point response ("m", "m/s", "m/s^2").
std::string pointResponseUnit(int response);

/// Short-term statistics of one linear response (narrow-band Gaussian, Rayleigh peaks).
struct ResponseStatisticsOne {
  double m0 = 0.0;                ///< [unit^2]
  double m2 = 0.0;                ///< second moment in encounter frequency [unit^2 rad^2/s^2]
  double rms = 0.0;               ///< sqrt(m0) [unit]
  double significant = 0.0;       ///< significant single amplitude 2 sqrt(m0) [unit]
  double zero_crossing_period = 0.0;  ///< mean zero up-crossing period 2 pi sqrt(m0/m2) [s] (NaN if m2 = 0)
  double most_probable_maximum = 0.0; ///< sqrt(2 m0 ln N), N = duration / T_z cycles [unit] (0 if N <= 1)
};

/// Statistics from the two moments and a duration [s] (Price & Bishop 1974; Ochi 1973 for the
/// most probable largest of N Rayleigh maxima, sqrt(2 m0 ln N), asymptotic for large N).
ResponseStatisticsOne statisticsFromMoments(double m0, double m2, double duration);

struct PointSeaOptions {
  int frequency_count = 41;       ///< quadrature frequencies over the spectrum
  int direction_count = 9;        ///< quadrature directions (short-crested seas only)
  double maximum_frequency = -1;  ///< short-wave cut-off [rad/s], < 0: shortWaveCutoff(model)
  double duration = 10800.0;      ///< [s] for the most probable maximum (3 h)
  /// Whether the drift lattice memoises the node results of this integration (NodeMemo,
  /// drift_lattice.hpp; the operability polar's cells do not).
  NodeMemo lattice_memo = NodeMemo::kRecallAndRemember;
  /// Optional: called before each model call (one per quadrature direction); the result does not
  /// depend on it (OperabilityRequest::before_model_call).
  std::function<void()> before_model_call;
};

/// Responses of the points and of the modes at G in a sea state.
struct PointSeaResponse {
  /// points[p][r]: statistics of PointResponse r at point p.
  std::vector<std::vector<ResponseStatisticsOne>> points;
  /// Motions at G: sway, heave [m], roll, pitch, yaw [rad] (MotionMode order).
  std::vector<ResponseStatisticsOne> modes;
};

/// Statistics of every point response and G mode in `sea` (its mean_direction is the relative
/// heading mu; the condition's wave_heading is ignored), by the quadrature of wave_spectrum.hpp
/// over absolute frequency and direction (docs/theory/SPECTRA.md section 3). Throws std::invalid_argument
/// (bad sea or condition) like irregularSeaResponse.
/// `formulation` (optional) as in SeakeepingModel::motions.
PointSeaResponse pointSeaResponse(SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                                  const SeaSpectrum& sea, const std::vector<ResponsePoint>& points,
                                  const PointSeaOptions& options = {}, const CancellationToken* cancel = nullptr,
                                  const FormulationChoice* formulation = nullptr);

}  // namespace drift_seakeeping::core
