// The message-free side of the ROS node: the one SeakeepingModel of the node and its results in
// plain types.
//
// The bridge keeps the node's message code and the model apart: conversions.cpp and
// seakeeping_node.cpp see messages and these plain types, model_bridge.cpp and parameters.cpp see
// the core (whose result types are named so as not to collide with the generated messages), and
// each side is tested on its own.
//
// Conventions (conventions.hpp): REP 103 body axes (x forward, y port, z up) about the centre of
// gravity G, SI units, angles in rad, time factor exp(+i omega_e t).
#pragma once

#include <complex>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/strip_sections.hpp"

namespace drift_seakeeping {

namespace core {
class SeakeepingModel;  // seakeeping_model.hpp
}

namespace ros_interface {
using namespace drift_seakeeping::core;

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6c = Eigen::Matrix<std::complex<double>, 6, 1>;
using Vector5c = Eigen::Matrix<std::complex<double>, 5, 1>;
using Vector5 = Eigen::Matrix<double, 5, 1>;

/// A computation request in body-relative terms, as the services and the worker pose it.
struct ModelRequest {
  std::string method = "asm";            ///< "strip", "asm" or "drift_correction"
  double speed = 0.0;                    ///< U [m/s] through the water along the track, >= 0
  double drift_angle = 0.0;              ///< beta [rad] = atan2(v, u), > 0 moving towards port
  double wave_heading = kPi;             ///< mu [rad] from body +x to the wave travel direction, CCW
  std::vector<double> wave_frequencies;  ///< omega [rad/s], each > 0
};

/// An irregular sea state in world terms (the node's ~sea_state and sea_state topic).
struct SeaStateSpec {
  double significant_wave_height = 3.0;  ///< Hs [m] > 0
  double peak_period = 10.0;             ///< Tp [s] > 0
  double mean_direction = kPi;           ///< [rad] ENU yaw of the direction the waves travel TOWARDS
  std::string spectrum = "jonswap";      ///< "jonswap" or "pierson_moskowitz"
  double jonswap_gamma = 3.3;            ///< JONSWAP peak enhancement [-], 1..7
  double spreading_exponent = 0.0;       ///< s of cos^(2s) spreading [-]; 0 = long-crested
};

/// Model construction settings (~strip_count, ~threads).
struct ModelSettings {
  int strip_count = kDefaultStripCount;  ///< strips along the track
  int threads = 2;                       ///< worker threads for section solves
  /// Directory of the section lattice cache files (docs/CACHE_FORMAT.md); empty: no cache. The
  /// node caches the strip and drift-correction lattices, not the per-drift-angle ASM ones.
  std::string section_cache_directory;
};

/// RAOs at G per wave frequency (SeakeepingModel::motions).
struct MotionResult {
  std::string method;
  std::vector<double> wave_frequencies;       ///< omega [rad/s]
  std::vector<double> encounter_frequencies;  ///< omega_e [rad/s], signed
  std::vector<bool> near_zero_encounter;      ///< |omega_e| below SeakeepingModel::encounterLimit
  std::vector<bool> outside_validity;         ///< method outside its validity (SeakeepingModel::validityReason)
  /// Complex amplitudes per metre of wave amplitude: sway, heave [m/m], roll, pitch, yaw [rad/m];
  /// phase relative to the wave crest above G, positive = leads.
  std::vector<Vector5c> raos;
};

/// Coefficients at one wave frequency (core FrequencyCoefficients).
struct CoefficientsAtFrequency {
  double wave_frequency = 0.0;       ///< omega [rad/s]
  double encounter_frequency = 0.0;  ///< omega_e [rad/s], signed
  bool near_zero_encounter = false;
  Matrix6 added_mass = Matrix6::Zero();  ///< A_jk [kg | kg m | kg m^2], surge row/column zero
  Matrix6 damping = Matrix6::Zero();     ///< B_jk, potential (wave radiation) damping only
  Vector6c exciting_force = Vector6c::Zero();  ///< F_j per metre of wave amplitude [N/m | N m/m]
  bool outside_validity = false;  ///< method outside its validity (SeakeepingModel::validityReason)
  std::string validity_reason;    ///< its reason code, or empty
};

/// Coefficients of a request (core CoefficientSet).
struct CoefficientResult {
  std::string method;
  Matrix6 mass = Matrix6::Zero();       ///< rigid-body mass matrix about G [kg | kg m^2]
  Matrix6 restoring = Matrix6::Zero();  ///< hydrostatic restoring about G [N/m | N | N m/rad]
  std::vector<CoefficientsAtFrequency> frequencies;
};

/// Checks a method name; throws std::invalid_argument "method: unknown method ...".
void validateMethod(const std::string& method);
/// Check a speed U [m/s] or a drift angle beta [rad] as every request is checked
/// (SeakeepingModel::validateRequest); throw std::invalid_argument "speed must be ..." or
/// "drift_angle must be ...".
void validateSpeed(double speed);
void validateDriftAngle(double drift_angle);

/// Owns one SeakeepingModel. Thread-safe (the model serialises calls); keeping one model keeps
/// its section caches, so heading, speed and sea-state changes only re-assemble. replace() swaps
/// in a new model (~reload); calls already running finish on the model they started with.
class ModelBridge {
 public:
  ModelBridge(const HullDescription& description, const ModelSettings& settings);
  ~ModelBridge();
  ModelBridge(const ModelBridge&) = delete;
  ModelBridge& operator=(const ModelBridge&) = delete;

  /// RAOs; throws std::invalid_argument naming the bad request field (method, speed, drift_angle,
  /// wave_heading, wave_frequencies[i]: parseMethod and SeakeepingModel::validateRequest).
  /// A cancelled `cancel` ends the call with ComputationCancelled (cancellation.hpp).
  MotionResult motions(const ModelRequest& request, const CancellationToken* cancel = nullptr);
  /// The request's frequencies whose encounter waves the sections resolve
  /// (SeakeepingModel::resolvedFrequencies): a topic prediction keeps those.
  std::vector<double> resolvedFrequencies(const ModelRequest& request) const;
  /// Added mass, damping, restoring and exciting force; throws like motions().
  CoefficientResult coefficients(const ModelRequest& request, const CancellationToken* cancel = nullptr);
  /// Significant single amplitudes 2 sqrt(m0) of sway, heave [m], roll, pitch, yaw [rad] in `sea`
  /// (irregularSeaResponse). The sea's mean direction relative to the ship is request.wave_heading
  /// (mu); sea.mean_direction (ENU) is not used and request.wave_frequencies are ignored: the sea
  /// state is integrated over `frequency_count` frequencies covering its own spectrum, and over
  /// `direction_count` directions when spreading_exponent > 0.
  Vector5 significantAmplitudes(const ModelRequest& request, const SeaStateSpec& sea, int frequency_count,
                                int direction_count);
  /// The strips of a method at a drift angle (ASM cuts for "asm", ordinary strips otherwise).
  StripSet strips(const std::string& method, double drift_angle);
  /// Height of G above the still waterline [m] (KG - draft).
  double centreOfGravityHeight() const;
  Hydrostatics hydrostatics() const;
  /// Builds a model of `description` and, when that succeeds, uses it from the next call on; throws
  /// std::exception (and keeps the current model) when the hull cannot be meshed.
  void replace(const HullDescription& description, const ModelSettings& settings);
  /// The core model itself, for the operability stage (operability_publisher.cpp); thread-safe
  /// like every call above (the model serialises its computations). The pointer keeps the model
  /// alive across a concurrent replace().
  std::shared_ptr<SeakeepingModel> coreModel();

 private:
  struct Impl;
  std::shared_ptr<Impl> current() const;

  mutable std::mutex mutex_;  // impl_ (the pointer, not the model)
  std::shared_ptr<Impl> impl_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
