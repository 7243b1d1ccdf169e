// The results of a seakeeping model's requests (seakeeping_model.hpp): coefficients and motions
// per wave frequency, and the sets of one request. Axes, signs and units: conventions.hpp; every
// 6x6 matrix and 6-vector is about G in ship body axes, surge rows and columns zero unless the
// model has the surge mode (formulation.surge: slender_body).
#pragma once

#include <string>
#include <vector>

#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/types.hpp"

namespace drift_seakeeping::core {

/// Coefficients at one wave frequency.
struct HydrodynamicsAtFrequency {
  double omega = 0.0;                ///< wave frequency [rad/s]
  double encounter_frequency = 0.0;  ///< omega_e [rad/s] of the method (signed)
  bool near_zero_encounter = false;  ///< |omega_e| below the reliable limit (see encounterLimit)
  /// The method is outside its documented validity here (SeakeepingModel::validityReason).
  bool outside_validity = false;
  std::string validity_reason;  ///< empty, or the reason code (kValidity*, drift_method.hpp)
  Matrix6d added_mass = Matrix6d::Zero();
  Matrix6d damping = Matrix6d::Zero();          ///< potential (wave) damping only
  /// Per metre of wave amplitude, phase relative to the crest above G. For omega_e < 0 it is
  /// expressed with the time factor exp(+i |omega_e| t) (conjugated), like the motions; A and B are
  /// the same in both conventions.
  Vector6cd exciting_force = Vector6cd::Zero();
};

struct CoefficientSet {
  StripMethod method = StripMethod::kAlternativeStrip;
  ShipCondition condition;
  /// modelOptionsHash of the model's options (model_options.hpp): which options the numbers were
  /// computed with (16 hexadecimal digits).
  std::string model_options;
  Matrix6d mass = Matrix6d::Zero();       ///< rigid-body mass matrix about G
  Matrix6d restoring = Matrix6d::Zero();  ///< hydrostatic restoring about G
  std::vector<HydrodynamicsAtFrequency> frequencies;
};

/// Motions at one wave frequency.
struct FrequencyMotions {
  double omega = 0.0;
  double encounter_frequency = 0.0;
  bool near_zero_encounter = false;
  /// ikeda roll damping: the roll-amplitude iteration did not converge, the damping of its last
  /// estimate was used (viscous_roll_damping.hpp; less reliable roll, like near_zero_encounter).
  bool roll_damping_not_converged = false;
  bool outside_validity = false;  ///< as in HydrodynamicsAtFrequency
  std::string validity_reason;
  /// Complex amplitudes per metre of wave amplitude (sway, heave [m/m], roll, pitch, yaw [rad/m]),
  /// phase relative to the incident wave elevation above G. For omega_e < 0 they are expressed
  /// with the time factor exp(+i |omega_e| t), so a positive phase always means the motion leads.
  Vector5cd amplitude = Vector5cd::Zero();
  /// Surge [m/m], same phase convention, with formulation.surge: slender_body (6 DOF; with the
  /// perturbation solution the total zeroth + tau first); 0 for the 5-DOF strip theory.
  std::complex<double> surge = 0.0;
  double roll_viscous_damping = 0.0;  ///< B44 viscous part used [N m s/rad]
  /// drift_correction with the perturbation solution only: zeroth-order motion and first-order
  /// part (total = zeroth + tau first); zero for the coupled solution
  Vector5cd zeroth_order = Vector5cd::Zero();
  Vector5cd first_order = Vector5cd::Zero();
  double tau = 0.0;  ///< lateral speed parameter v omega_e / g
};

struct MotionSet {
  StripMethod method = StripMethod::kAlternativeStrip;
  ShipCondition condition;
  std::string model_options;  ///< as CoefficientSet::model_options
  bool surge_mode = false;    ///< the model has the surge mode: FrequencyMotions::surge is computed
  std::vector<FrequencyMotions> frequencies;
};

}  // namespace drift_seakeeping::core
