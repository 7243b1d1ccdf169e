// S-175 against VERES 4.02 (commercial STF strip theory, test/data/s175_veres_*.csv, from the
// ShipX model distributed with MSS; same sections, mass and KG as config/s175.yaml).
//  * Head-sea heave and pitch RAOs at 0 and 20 kn over lambda/Lpp 0.5-3 (issue tolerances: 5 %
//    and 15 % of VERES's peak value over that range). Both codes are STF strip theory on the same
//    offsets; the differences left are the section solver (VERES: Frank close-fit on the given
//    points, no irregular-frequency removal; here: BEM with lid on resampled panels) and the
//    interpolation along the length.
//  * Zero-speed A33, B33, A55, B55 within 10 % (A pointwise, B relative to its peak because it
//    vanishes at both ends of the range), moved to VERES's reference point (Lpp/2 on the
//    waterline), for 0.2 <= omega <= 1.1 rad/s: below that VERES's added mass turns down (its
//    value at 0.105 rad/s is smaller than at 0.21, against the logarithmic growth of 2D theory),
//    above it the midship sections reach their first irregular frequency (K = 0.15 1/m,
//    omega = 1.21 rad/s), which VERES does not remove.
//  * VERES's roll (and the sway and yaw it couples into) includes two passive anti-roll tanks, so
//    roll is compared only away from resonance, where tanks and viscous damping matter little:
//    beam-sea sway and heave, and roll for omega >= 0.6 rad/s, within 5 % of the peak.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "drift_seakeeping/reference_point.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_data.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::dataPath;
using drift_seakeeping_test::readCsv;

namespace {

constexpr double kKnot = 0.514444;  // m/s
constexpr double kLength = 175.0;

// The VERES tables run to omega = pi rad/s (20 kn head seas: omega_e = 13.5 rad/s, an encounter
// wave of 0.2 panels), far beyond the default resolution limit of 3.5 panels per wave length
// (request_limits.hpp). The comparisons use only the long waves (lambda/L >= 0.5,
// omega <= 1.6), so the limit is relaxed here to compute the tables' frequencies as before.
SeakeepingOptions veresTableOptions() {
  SeakeepingOptions options = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  options.limits.min_panels_per_wave_length = 0.1;
  return options;
}

SeakeepingModel& s175() {
  static std::unique_ptr<SeakeepingModel> model = std::make_unique<SeakeepingModel>(
      loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"), veresTableOptions());
  return *model;
}

struct VeresRao {
  std::vector<double> omega;
  std::map<std::string, std::vector<double>> amplitude;  // mode -> |RAO|
};

// VERES heading 0 = head seas; our mu = pi - heading.
VeresRao veresRaos(double speed_kn, double veres_heading_deg) {
  static const auto table = readCsv(dataPath("s175_veres_motion_rao.csv"));
  VeresRao out;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    if (std::abs(table.number(i, "speed_kn") - speed_kn) > 1e-6) continue;
    if (std::abs(table.number(i, "heading_veres_deg") - veres_heading_deg) > 1e-6) continue;
    out.omega.push_back(table.number(i, "omega_rad_s"));
    for (const char* mode : {"sway", "heave", "roll", "pitch", "yaw"})
      out.amplitude[mode].push_back(table.number(i, std::string(mode) + "_amp"));
  }
  return out;
}

// Largest |ours - VERES| relative to VERES's peak over the frequencies selected by `use`.
double worstRelativeToPeak(const VeresRao& veres, const MotionSet& ours, int mode_index, const std::string& mode,
                           const std::vector<bool>& use) {
  double peak = 0.0, worst = 0.0;
  for (size_t i = 0; i < veres.omega.size(); ++i)
    if (use[i]) peak = std::max(peak, veres.amplitude.at(mode)[i]);
  for (size_t i = 0; i < veres.omega.size(); ++i) {
    if (!use[i]) continue;
    const double difference = std::abs(std::abs(ours.frequencies[i].amplitude(mode_index)) - veres.amplitude.at(mode)[i]);
    worst = std::max(worst, difference / peak);
  }
  return worst;
}

std::vector<bool> wavelengthRange(const std::vector<double>& omegas, double low, double high) {
  std::vector<bool> use;
  for (double omega : omegas) {
    const double ratio = 2.0 * kPi * 9.81 / (omega * omega) / kLength;
    use.push_back(ratio >= low && ratio <= high);
  }
  return use;
}

void compareHeadSeas(double speed_kn, double tolerance) {
  const VeresRao veres = veresRaos(speed_kn, 0.0);
  ShipCondition condition;
  condition.speed = speed_kn * kKnot;
  condition.wave_heading = kPi;
  const MotionSet ours = s175().motions(StripMethod::kStrip, condition, veres.omega);
  const std::vector<bool> use = wavelengthRange(veres.omega, 0.5, 3.0);
  const double heave = worstRelativeToPeak(veres, ours, kMotionHeave, "heave", use);
  const double pitch = worstRelativeToPeak(veres, ours, kMotionPitch, "pitch", use);
  std::printf("head seas %.0f kn: max |heave - VERES| = %.1f %%, pitch %.1f %% of VERES's peak (lambda/L 0.5-3)\n",
              speed_kn, 100 * heave, 100 * pitch);
  EXPECT_LT(heave, tolerance);
  EXPECT_LT(pitch, tolerance);
}

}  // namespace

TEST(S175Veres, HeadSeaHeaveAndPitchAtZeroSpeed) { compareHeadSeas(0.0, 0.05); }

TEST(S175Veres, HeadSeaHeaveAndPitchAtTwentyKnots) { compareHeadSeas(20.0, 0.15); }

TEST(S175Veres, ZeroSpeedHeaveAndPitchCoefficients) {
  const auto table = readCsv(dataPath("s175_veres_added_mass_damping.csv"));
  std::map<double, std::map<std::string, double>> veres;  // omega -> name -> value
  for (size_t i = 0; i < table.rows.size(); ++i) {
    if (table.number(i, "speed_kn") != 0.0) continue;
    const int a = static_cast<int>(table.number(i, "i")), b = static_cast<int>(table.number(i, "j"));
    if (a != b || (a != 3 && a != 5)) continue;
    const double omega = table.number(i, "omega_rad_s");
    if (omega < 0.2 || omega > 1.1) continue;
    veres[omega]["A" + std::to_string(a)] = table.number(i, "A_ij");
    veres[omega]["B" + std::to_string(a)] = table.number(i, "B_ij");
  }
  std::vector<double> omegas;
  for (const auto& entry : veres) omegas.push_back(entry.first);
  ASSERT_GT(omegas.size(), 20u);
  ShipCondition condition;  // zero speed: the heading does not enter the radiation coefficients
  const CoefficientSet ours = s175().coefficients(StripMethod::kStrip, condition, omegas);
  // VERES's origin: Lpp/2 on the waterline; ours: G (LCG 84.95 m from AP, 0.05 m above the WL).
  // Diagonal heave and pitch terms are the same in VERES's axes (x aft, z up).
  const Eigen::Vector3d g_minus_p(84.95 - 87.5, 0.0, 0.05);
  double peak_b3 = 0.0, peak_b5 = 0.0;
  for (const auto& entry : veres) {
    peak_b3 = std::max(peak_b3, entry.second.at("B3"));
    peak_b5 = std::max(peak_b5, entry.second.at("B5"));
  }
  double worst[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < omegas.size(); ++i) {
    const Matrix6d a = coefficientsAboutPoint(ours.frequencies[i].added_mass, g_minus_p);
    const Matrix6d b = coefficientsAboutPoint(ours.frequencies[i].damping, g_minus_p);
    const auto& v = veres[omegas[i]];
    worst[0] = std::max(worst[0], std::abs(a(kHeave, kHeave) - v.at("A3")) / v.at("A3"));
    worst[1] = std::max(worst[1], std::abs(b(kHeave, kHeave) - v.at("B3")) / peak_b3);
    worst[2] = std::max(worst[2], std::abs(a(kPitch, kPitch) - v.at("A5")) / v.at("A5"));
    worst[3] = std::max(worst[3], std::abs(b(kPitch, kPitch) - v.at("B5")) / peak_b5);
  }
  std::printf("zero speed vs VERES (0.2-1.1 rad/s): A33 %.1f %%, B33 %.1f %%, A55 %.1f %%, B55 %.1f %%\n",
              100 * worst[0], 100 * worst[1], 100 * worst[2], 100 * worst[3]);
  for (double w : worst) EXPECT_LT(w, 0.10);
}

TEST(S175Veres, BeamSeaSwayHeaveAndRollAwayFromResonance) {
  const VeresRao veres = veresRaos(0.0, 90.0);
  ShipCondition condition;
  condition.wave_heading = 0.5 * kPi;  // VERES 90 deg: beam seas
  const MotionSet ours = s175().motions(StripMethod::kStrip, condition, veres.omega);
  std::vector<bool> all, off_resonance;
  for (double omega : veres.omega) {
    all.push_back(omega >= 0.2 && omega <= 1.6);
    off_resonance.push_back(omega >= 0.6 && omega <= 1.6);
  }
  const double sway = worstRelativeToPeak(veres, ours, kMotionSway, "sway", all);
  const double heave = worstRelativeToPeak(veres, ours, kMotionHeave, "heave", all);
  const double roll = worstRelativeToPeak(veres, ours, kMotionRoll, "roll", off_resonance);
  std::printf("beam seas 0 kn: sway %.1f %%, heave %.1f %%, roll (omega >= 0.6) %.1f %% of VERES's peak\n",
              100 * sway, 100 * heave, 100 * roll);
  EXPECT_LT(sway, 0.05);
  EXPECT_LT(heave, 0.05);
  EXPECT_LT(roll, 0.05);
}
