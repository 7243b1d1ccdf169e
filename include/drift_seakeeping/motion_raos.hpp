// The RAOs the sea-state stages use (simulation, forward model, estimator): the motions of the
// ship at G in the channels of a motion record, as a function of the wave heading and absolute
// wave frequency at one speed and drift angle. The model's RAOs come through
// SeakeepingModel::motions; the tests pass closed-form transfer functions instead.
//
// Phase convention (conventions.hpp, FrequencyMotions::amplitude): an RAO is the complex
// amplitude of the motion relative to the wave elevation at G with the time factor
// exp(+i |omega_e| t). For omega_e < 0 the elevation at G, Re{a exp(i omega_e t)}, is
// Re{conj(a) exp(i |omega_e| t)}: a wave component of complex amplitude a then moves the ship by
// Re{H conj(a) exp(i |omega_e| t)}, and in every case the cross-spectrum of two motions is
// H_j conj(H_k) S.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping::core {

/// The channels of a motion record, in the order of its CSV columns (time,heave,roll,pitch,sway,yaw).
enum MotionChannel : int { kChannelHeave = 0, kChannelRoll, kChannelPitch, kChannelSway, kChannelYaw };
constexpr int kMotionChannelCount = 5;
/// Column names, in channel order.
const std::array<std::string, kMotionChannelCount>& motionChannelNames();
/// The index of a channel in the model's 5-DOF motion vectors (types.hpp MotionMode).
int motionModeOf(MotionChannel channel);
/// +1 for the symmetric motions (heave, pitch), -1 for the antisymmetric ones (roll, sway, yaw):
/// the sign of the RAO of a channel under the mirror mu -> -mu at zero drift.
double mirrorSign(MotionChannel channel);

/// RAOs of `channels` (rows, in that order) at the absolute wave frequencies `omegas` (columns, any
/// order, repeats allowed) for the relative wave heading `heading` [rad], at the speed and drift
/// angle the function was made for.
using RaoFunction = std::function<Eigen::MatrixXcd(double heading, const std::vector<double>& omegas)>;

/// The model's RAOs by `method` at speed U [m/s] and drift angle beta [rad]. Frequencies above
/// shortWaveCutoff(model) (irregular_sea.hpp) or met at an encounter frequency the sections do not
/// resolve count as producing no motion (RAO 0), as in irregularSeaResponse; the others go to
/// motions() sorted, without repeats, in batches of at most limits.max_frequencies.
RaoFunction modelRaoFunction(SeakeepingModel& model, StripMethod method, double speed, double drift_angle,
                             const std::vector<MotionChannel>& channels);

}  // namespace drift_seakeeping::core
