// Constant simulator coefficients (simulator_constants.hpp): the frequencies they are taken at,
// their values against the model's frequency-domain ones there, and the sign and axis
// conventions of the three consumers (VRX usv_gazebo_plugins, gz-sim Hydrodynamics, uuv_simulator).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include "drift_seakeeping/simulator_constants.hpp"
#include "drift_seakeeping/yaml_config.hpp"

using namespace drift_seakeeping::core;

namespace {

SeakeepingModel& model() {
  static SeakeepingModel m = [] {
    SeakeepingOptions o = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
    o.strip_count = 20;
    o.frequency_step = 0.0;  // exact solves: the natural-frequency residual is not lattice error
    return SeakeepingModel(loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"), o);
  }();
  return m;
}

const SimulatorConstants& atRest() {
  static const SimulatorConstants c = computeSimulatorConstants(model(), StripMethod::kStrip, 0.0, 0.0);
  return c;
}

const ShipCondition kBeam{0.0, 0.0, 0.5 * kPi};

// <tag>value</tag> pairs of an XML snippet.
std::map<std::string, double> tags(const std::string& xml) {
  std::map<std::string, double> out;
  const std::regex pattern("<([A-Za-z_]+)>([-+0-9.eE]+)</\\1>");
  for (std::sregex_iterator it(xml.begin(), xml.end(), pattern), end; it != end; ++it)
    out[(*it)[1]] = std::stod((*it)[2]);
  return out;
}

}  // namespace

// Heave, roll and pitch are taken at their natural frequencies: omega^2 (M + A(omega)) = C there
// (1e-8, the fixed point's tolerance), and the residual changes sign across omega_n (a root, not
// a stalled iteration). A and B are the model's own values at that frequency.
TEST(SimulatorConstants, ResonantModesAtTheirNaturalFrequency) {
  const SimulatorConstants& c = atRest();
  const Hydrostatics& h = model().hydrostatics();
  for (int j : {kHeave, kRoll, kPitch}) {
    ASSERT_TRUE(c.at_resonance[j]) << j;
    auto residual = [&](double omega) {
      const HydrodynamicsAtFrequency f = model().coefficients(StripMethod::kStrip, kBeam, {omega}).frequencies[0];
      return omega * omega * (h.mass_matrix(j, j) + f.added_mass(j, j)) - h.restoring(j, j);
    };
    const double w = c.frequency[j];
    EXPECT_LT(std::abs(residual(w)), 1e-8 * h.restoring(j, j)) << j;
    EXPECT_LT(residual(0.99 * w), 0.0) << j;
    EXPECT_GT(residual(1.01 * w), 0.0) << j;
    const HydrodynamicsAtFrequency f = model().coefficients(StripMethod::kStrip, kBeam, {w}).frequencies[0];
    EXPECT_NEAR(c.added_mass(j, j), f.added_mass(j, j), 1e-9 * std::abs(f.added_mass(j, j)));
    const double viscous = j == kRoll ? c.roll_viscous_damping : 0.0;
    EXPECT_NEAR(c.damping(j, j), f.damping(j, j) + viscous, 1e-9 * (f.damping(j, j) + viscous));
  }
  // roll: the viscous part (Ikeda or fraction of critical) is there and is what the motions use
  EXPECT_GT(c.roll_viscous_damping, 0.0);
  EXPECT_NEAR(c.roll_viscous_damping,
              model().motions(StripMethod::kStrip, kBeam, {c.frequency[kRoll]}).frequencies[0].roll_viscous_damping,
              1e-9 * c.roll_viscous_damping);
  // S-175 roll period with GM_T = 0.996 m and k_xx = 8.33 m: T = 2 pi k' / sqrt(g GM) with the added
  // inertia, between the dry 16.8 s and 25 s
  const double period = 2.0 * kPi / c.frequency[kRoll];
  EXPECT_GT(period, 2.0 * kPi * 8.331 / std::sqrt(9.81 * 0.996));
  EXPECT_LT(period, 25.0);
}

// Sway and yaw have no restoring: taken at the lowest reliable frequency, surge left at zero.
TEST(SimulatorConstants, SwayAndYawAtTheLowFrequencyEnd) {
  const SimulatorConstants& c = atRest();
  for (int j : {kSway, kYaw}) {
    EXPECT_FALSE(c.at_resonance[j]);
    EXPECT_DOUBLE_EQ(c.frequency[j], model().encounterLimit(0.0));
    const HydrodynamicsAtFrequency f =
        model().coefficients(StripMethod::kStrip, kBeam, {c.frequency[j]}).frequencies[0];
    EXPECT_NEAR(c.added_mass(j, j), f.added_mass(j, j), 1e-9 * f.added_mass(j, j));
    EXPECT_GT(c.added_mass(j, j), 0.0);
    // the wave damping nearly vanishes there: below 1 % of omega A (not a manoeuvring damping)
    EXPECT_LT(c.damping(j, j), 0.01 * c.frequency[j] * c.added_mass(j, j));
  }
  EXPECT_EQ(c.added_mass(kSurge, kSurge), 0.0);
  EXPECT_EQ(c.damping(kSurge, kSurge), 0.0);
}

// Consumers' conventions: VRX classic positive magnitudes, gz-sim the negative SNAME derivatives,
// uuv_simulator its NED body axes with D_L = -B.
TEST(SimulatorConstants, SignConventionsOfEachSimulator) {
  const SimulatorConstants& c = atRest();
  std::ostringstream vrx, gz, uuv;
  writeVrxPlugin(vrx, c);
  writeGzHydrodynamics(gz, c);
  writeUuvHydroModel(uuv, c);
  const auto v = tags(vrx.str()), g = tags(gz.str()), u = tags(uuv.str());
  const char* mass_tags[6] = {"xDotU", "yDotV", "zDotW", "kDotP", "mDotQ", "nDotR"};
  const char* damping_tags[6] = {"xU", "yV", "zW", "kP", "mQ", "nR"};
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(v.at(mass_tags[j]), c.added_mass(j, j), 1e-8 * std::abs(c.added_mass(j, j)) + 1e-12);
    EXPECT_NEAR(v.at(damping_tags[j]), c.damping(j, j), 1e-8 * std::abs(c.damping(j, j)) + 1e-12);
    EXPECT_NEAR(g.at(mass_tags[j]), -c.added_mass(j, j), 1e-8 * std::abs(c.added_mass(j, j)) + 1e-12);
    EXPECT_NEAR(g.at(damping_tags[j]), -c.damping(j, j), 1e-8 * std::abs(c.damping(j, j)) + 1e-12);
  }
  EXPECT_GT(v.at("zDotW"), 0.0);
  EXPECT_LT(g.at("zW"), 0.0);
  // uuv surface-vessel buoyancy: its restoring rho g (A_w h) GM_T equals our C44 when h = V / A_w
  const double rho_g = c.density * 9.81;
  EXPECT_NEAR(rho_g * u.at("water_level_plane_area") * u.at("submerged_height") * u.at("metacentric_width"),
              c.restoring(kRoll, kRoll), 1e-6 * c.restoring(kRoll, kRoll));
  // pitch: GM_L (about the centre of flotation, as uuv's sin(pitch) moment about the metacentre)
  EXPECT_NEAR(u.at("metacentric_length"), c.gm_longitudinal, 1e-8 * c.gm_longitudinal);
  EXPECT_NEAR(u.at("volume"), c.volume, 1e-8 * c.volume);
  // the matrices: D_L = -B on the diagonal (T_jj^2 = 1)
  const std::string text = uuv.str();
  const std::string damping = text.substr(text.find("<linear_damping>"));
  std::istringstream numbers(damping.substr(damping.find('>') + 1));
  Matrix6d read;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) numbers >> read(i, j);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(read(j, j), -c.damping(j, j), 1e-8 * std::abs(c.damping(j, j)) + 1e-12);
}

// VRX main on gz loads vrx::SimpleHydrodynamics (vrx_gz/src/SimpleHydrodynamics.cc, read for this):
// <link_name>, Ma = diag(xDotU..nDotR) with force -Ma nudot and D = diag(xU + xUU|u|, ...) with
// force -D nu, so positive magnitudes as the classic plugin; a missing tag takes its default
// (xDotU = yDotV = 5, zDotW = kDotP = mDotQ = 0.1, nDotR = 1, every linear drag 20), so all
// eighteen must be present.
TEST(SimulatorConstants, VrxOnGzUsesSimpleHydrodynamicsWithPositiveMagnitudes) {
  const SimulatorConstants& c = atRest();
  std::ostringstream out;
  writeVrxGzPlugin(out, c);
  const std::string text = out.str();
  EXPECT_NE(text.find("filename=\"libSimpleHydrodynamics.so\" name=\"vrx::SimpleHydrodynamics\""), std::string::npos);
  EXPECT_NE(text.find("<link_name>base_link</link_name>"), std::string::npos);
  EXPECT_EQ(text.find("bodyName"), std::string::npos);
  const auto v = tags(text);
  const char* mass_tags[6] = {"xDotU", "yDotV", "zDotW", "kDotP", "mDotQ", "nDotR"};
  const char* damping_tags[6] = {"xU", "yV", "zW", "kP", "mQ", "nR"};
  const char* quadratic_tags[6] = {"xUU", "yVV", "zWW", "kPP", "mQQ", "nRR"};
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(v.at(mass_tags[j]), c.added_mass(j, j), 1e-8 * std::abs(c.added_mass(j, j)) + 1e-12);
    EXPECT_NEAR(v.at(damping_tags[j]), c.damping(j, j), 1e-8 * std::abs(c.damping(j, j)) + 1e-12);
    EXPECT_EQ(v.at(quadratic_tags[j]), 0.0);
  }
  // a positive damping in the plugin's -D nu removes energy: heave and roll damp
  EXPECT_GT(v.at("zW"), 0.0);
  EXPECT_GT(v.at("kP"), 0.0);
}

// REP 103 -> NED body axes: velocities transform as nu_ned = T nu with T = diag(1,-1,-1,1,-1,-1),
// so M_ned = T M T keeps the kinetic energy nu^T M nu; couplings sway-roll and roll-yaw change
// sign, heave-pitch and sway-yaw keep it.
TEST(SimulatorConstants, NedTransformKeepsTheKineticEnergy) {
  Matrix6d m = Matrix6d::Identity();
  m(1, 3) = m(3, 1) = 5.0;  // sway-roll
  m(2, 4) = m(4, 2) = 7.0;  // heave-pitch
  m(1, 5) = m(5, 1) = 3.0;  // sway-yaw
  m(3, 5) = m(5, 3) = 2.0;  // roll-yaw
  const Matrix6d ned = toNedBodyAxes(m);
  EXPECT_EQ(ned(1, 3), -5.0);
  EXPECT_EQ(ned(2, 4), 7.0);
  EXPECT_EQ(ned(1, 5), 3.0);
  EXPECT_EQ(ned(3, 5), -2.0);
  Eigen::Matrix<double, 6, 1> nu, t;
  nu << 1.0, -2.0, 0.5, 0.3, -0.7, 1.1;
  t << 1, -1, -1, 1, -1, -1;
  const Eigen::Matrix<double, 6, 1> nu_ned = t.asDiagonal() * nu;
  EXPECT_NEAR(nu.dot(m * nu), nu_ned.dot(ned * nu_ned), 1e-12);
}

// At speed and drift (asm) the constants come from the track's beam heading, where omega_e = omega.
TEST(SimulatorConstants, ForwardSpeedAndDrift) {
  const SimulatorConstants c = computeSimulatorConstants(model(), StripMethod::kAlternativeStrip, 6.0, 5.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(c.frequency[kSway], model().encounterLimit(6.0));
  EXPECT_GT(c.added_mass(kHeave, kHeave), 0.0);
  EXPECT_GT(c.damping(kRoll, kRoll), c.roll_viscous_damping);
  EXPECT_THROW(computeSimulatorConstants(model(), StripMethod::kStrip, -1.0, 0.0), std::invalid_argument);
}
