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
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping::core {

/// The channels of a motion record, in the order of its CSV columns: the motions at G
/// (time,heave,roll,pitch,sway,yaw [s, m, rad]) or what an inertial measurement unit at a point
/// of the ship senses (time,ax,ay,az,wx,wy,wz): the dynamic specific force in body axes [m/s^2]
/// (point_motions.hpp: f_x = a_x - g eta5, f_y = a_y + g eta4, f_z = a_z; the static -g of f_z
/// left out) and the angular rate [rad/s] about the body axes (small angles: the rates of roll,
/// pitch and yaw).
enum MotionChannel : int {
  kChannelHeave = 0, kChannelRoll, kChannelPitch, kChannelSway, kChannelYaw,
  kChannelSpecificForceX, kChannelSpecificForceY, kChannelSpecificForceZ,
  kChannelAngularRateX, kChannelAngularRateY, kChannelAngularRateZ
};
constexpr int kMotionChannelCount = 11;
/// Column names, in channel order ("heave", ..., "yaw", "ax", "ay", "az", "wx", "wy", "wz").
const std::array<std::string, kMotionChannelCount>& motionChannelNames();
/// The five motions at G and the six IMU channels, each in column order.
const std::vector<MotionChannel>& motionChannelsAtG();
const std::vector<MotionChannel>& imuChannels();
bool isImuChannel(MotionChannel channel);
/// The index of a motion channel in the model's 5-DOF motion vectors (types.hpp MotionMode); for
/// an IMU channel, of the motion it measures (az heave, ay sway, wx roll, ...; ax: pitch).
int motionModeOf(MotionChannel channel);
/// +1 for the symmetric responses (heave, pitch, ax, az, wy), -1 for the antisymmetric ones
/// (roll, sway, yaw, ay, wx, wz): the sign of the RAO of a channel under the mirror mu -> -mu at
/// zero drift (for an IMU on the centre plane).
double mirrorSign(MotionChannel channel);

/// RAOs of `channels` (rows, in that order) at the absolute wave frequencies `omegas` (columns, any
/// order, repeats allowed) for the relative wave heading `heading` [rad], at the speed and drift
/// angle the function was made for.
using RaoFunction = std::function<Eigen::MatrixXcd(double heading, const std::vector<double>& omegas)>;

/// The model's RAOs by `method` at speed U [m/s] and drift angle beta [rad]. Frequencies above
/// shortWaveCutoff(model) (irregular_sea.hpp) or met at an encounter frequency the sections do not
/// resolve count as producing no motion (RAO 0), as in irregularSeaResponse; the others go to
/// motions() sorted, without repeats, in batches of at most limits.max_frequencies. IMU channels,
/// heave and sway are those of a sensor at `sensor` [m] from G in body axes
/// (offsetFromCentreOfGravity; channelRao).
RaoFunction modelRaoFunction(SeakeepingModel& model, StripMethod method, double speed, double drift_angle,
                             const std::vector<MotionChannel>& channels,
                             const Eigen::Vector3d& sensor = Eigen::Vector3d::Zero());

/// The RAO of one channel at one frequency from the motions at G there (FrequencyMotions), for a
/// sensor at `sensor` [m] from G, the wave heading mu [rad] and g [m/s^2]: the rotations
/// themselves; heave and sway as the vertical and transverse displacement of the sensor's point
/// (xi + eta x r, pointRao; the motions at G for a sensor at G); the specific force (pointRao) or
/// the angular rate i |omega_e| eta (time factor exp(+i |omega_e| t)).
std::complex<double> channelRao(MotionChannel channel, const FrequencyMotions& motions, const Eigen::Vector3d& sensor,
                                double wave_heading, double gravity);

}  // namespace drift_seakeeping::core
