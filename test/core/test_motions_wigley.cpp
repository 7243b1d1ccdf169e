// Wigley hulls against Journee's (1992) towing-tank measurements (test/data/
// wigley_journee1992_reference.csv: Delft report 0909, as transcribed; head waves, Fn 0-0.4).
// Measured data carry the physics strip theory leaves out (3D and end effects, viscous damping,
// non-linearity) plus a few per cent of experimental scatter; the tolerances are the accuracy
// strip theory is known to reach on slender hulls (Journee's own strip-theory comparisons in the
// same report show deviations of the same size):
//   heave and pitch RAOs               15 % of the measured peak of each series,
//   heave added mass and damping       15 % pointwise (forced heave, Fn 0.3),
//   heave force and pitch moment       12 % pointwise (restrained model, Fn 0.3),
//   Wigley I near heave resonance      10 % (Fn 0.3, lambda/L 1.25: 2.52 measured).
// Pitch damping at speed is the known exception: STF's term (U/omega_e)^2 B33^0 makes B55 grow
// with speed (to 2.5 times the measurement at Fn 0.4) while the measurements hardly change. The
// test checks that diagnosis rather than hiding it: the speed-independent part int x^2 b33 dx
// stays within 40 % of the measurement (it carries strip theory's overestimate of the end
// sections' damping, the same +13 % as B33 at this frequency, weighted by x^2), and the speed
// term explains more than half of the total overprediction.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_data.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::dataPath;
using drift_seakeeping_test::readCsv;

namespace {

constexpr double kLength = 3.0, kGravity = 9.81, kDensity = 1000.0;

SeakeepingModel& wigley(const std::string& name) {
  static std::map<std::string, std::unique_ptr<SeakeepingModel>> models;
  auto& model = models[name];
  if (!model) model = std::make_unique<SeakeepingModel>(loadHullDescription(std::string(DS_CONFIG_DIR) + "/" + name),
                                              loadModelOptions(std::string(DS_CONFIG_DIR) + "/" + name));
  return *model;
}

struct Measurement {
  double x, value;
};

std::vector<Measurement> measured(const std::string& hull, double froude, int table, const std::string& quantity) {
  static const auto csv = readCsv(dataPath("wigley_journee1992_reference.csv"));
  std::vector<Measurement> out;
  for (size_t i = 0; i < csv.rows.size(); ++i)
    if (csv.text(i, "hull") == hull && std::abs(csv.number(i, "Fn") - froude) < 1e-9 &&
        static_cast<int>(csv.number(i, "table")) == table && csv.text(i, "quantity") == quantity)
      out.push_back({csv.number(i, "x_value"), csv.number(i, "value")});
  return out;
}

double headSeaOmega(double wavelength_ratio) { return std::sqrt(kGravity * 2.0 * kPi / (wavelength_ratio * kLength)); }

ShipCondition headSeas(double froude) {
  ShipCondition c;
  c.speed = froude * std::sqrt(kGravity * kLength);
  c.wave_heading = kPi;
  return c;
}

// worst |ours - measured| relative to the largest measured value of the series
double worstOfSeries(const std::vector<Measurement>& data, const std::function<double(double)>& ours) {
  double peak = 0.0, worst = 0.0;
  for (const auto& m : data) peak = std::max(peak, m.value);
  for (const auto& m : data) worst = std::max(worst, std::abs(ours(m.x) - m.value) / peak);
  return worst;
}

}  // namespace

TEST(WigleyJournee, HeaveAndPitchInHeadWaves) {
  SeakeepingModel& model = wigley("wigley_iii.yaml");
  for (double froude : {0.0, 0.2, 0.3}) {
    const int table = froude == 0.0 ? 10 : 8;
    auto motion = [&](double ratio, int mode) {
      return model.motions(StripMethod::kStrip, headSeas(froude), {headSeaOmega(ratio)}).frequencies[0].amplitude(mode);
    };
    const auto heave = measured("III", froude, table, "heave");
    ASSERT_FALSE(heave.empty());
    const double heave_error = worstOfSeries(heave, [&](double r) { return std::abs(motion(r, kMotionHeave)); });
    EXPECT_LT(heave_error, 0.15) << "Fn " << froude;
    std::printf("Wigley III Fn %.1f: heave within %.1f %% of the measured peak", froude, 100 * heave_error);
    const auto pitch = measured("III", froude, table, "pitch''");  // theta / (2 pi zeta / L)
    if (!pitch.empty()) {
      const double pitch_error = worstOfSeries(
          pitch, [&](double r) { return std::abs(motion(r, kMotionPitch)) / (2.0 * kPi / kLength); });
      EXPECT_LT(pitch_error, 0.15) << "Fn " << froude;
      std::printf(", pitch %.1f %%", 100 * pitch_error);
    }
    std::printf("\n");
  }
}

TEST(WigleyJournee, WigleyOneNearHeaveResonance) {
  const auto data = measured("I", 0.3, 8, "heave");
  ASSERT_EQ(data.size(), 1u);
  const double ours = std::abs(wigley("wigley_i.yaml")
                                   .motions(StripMethod::kStrip, headSeas(0.3), {headSeaOmega(data[0].x)})
                                   .frequencies[0]
                                   .amplitude(kMotionHeave));
  std::printf("Wigley I Fn 0.3 lambda/L 1.25: heave %.3f (measured %.2f)\n", ours, data[0].value);
  EXPECT_NEAR(ours, data[0].value, 0.10 * data[0].value);
}

TEST(WigleyJournee, ForcedHeaveCoefficientsAtSpeed) {
  SeakeepingModel& model = wigley("wigley_iii.yaml");
  const double volume = model.hydrostatics().volume;
  ShipCondition c = headSeas(0.3);
  c.wave_heading = 0.5 * kPi;  // omega_e = omega: the radiation coefficients at omega_e
  for (const char* quantity : {"A33''", "B33''"}) {
    for (const auto& m : measured("III", 0.3, 2, quantity)) {
      const double omega_e = m.x * std::sqrt(kGravity / kLength);
      const auto f = model.coefficients(StripMethod::kStrip, c, {omega_e}).frequencies[0];
      const double ours = quantity[0] == 'A' ? f.added_mass(kHeave, kHeave) / (kDensity * volume)
                                             : f.damping(kHeave, kHeave) / (kDensity * volume) * std::sqrt(kLength / kGravity);
      EXPECT_NEAR(ours, m.value, 0.15 * m.value) << quantity << " at omega' " << m.x;
    }
  }
}

TEST(WigleyJournee, WaveLoadsOnTheRestrainedModel) {
  SeakeepingModel& model = wigley("wigley_iii.yaml");
  const double c33 = model.hydrostatics().restoring(kHeave, kHeave);
  const double c55 = model.hydrostatics().restoring(kPitch, kPitch);
  for (const char* quantity : {"X3''", "X5''"}) {
    for (const auto& m : measured("III", 0.3, 6, quantity)) {
      const double omega = headSeaOmega(m.x), k = omega * omega / kGravity;
      const auto f = model.coefficients(StripMethod::kStrip, headSeas(0.3), {omega}).frequencies[0];
      const double ours = quantity[1] == '3' ? std::abs(f.exciting_force(kHeave)) / c33
                                             : std::abs(f.exciting_force(kPitch)) / (k * c55);
      EXPECT_NEAR(ours, m.value, 0.12 * m.value) << quantity << " at lambda/L " << m.x;
    }
  }
}

TEST(WigleyJournee, PitchDampingAtSpeedAndTheStfSpeedTerm) {
  SeakeepingModel& model = wigley("wigley_iii.yaml");
  const double volume = model.hydrostatics().volume;
  for (double froude : {0.2, 0.3, 0.4}) {
    const auto data = measured("III", froude, 3, "B55''");
    ASSERT_EQ(data.size(), 1u);
    ShipCondition c = headSeas(froude);
    c.wave_heading = 0.5 * kPi;
    const double omega_e = data[0].x * std::sqrt(kGravity / kLength);
    const auto f = model.coefficients(StripMethod::kStrip, c, {omega_e}).frequencies[0];
    const double scale = kDensity * volume * kLength * kLength / std::sqrt(kLength / kGravity);
    const double total = f.damping(kPitch, kPitch) / scale;
    const double speed_term = std::pow(c.speed / omega_e, 2) * f.damping(kHeave, kHeave) / scale;
    std::printf("Wigley III Fn %.1f: B55'' %.3f (STF speed term %.3f), measured %.3f\n", froude, total, speed_term,
                data[0].value);
    EXPECT_NEAR(total - speed_term, data[0].value, 0.40 * data[0].value) << "Fn " << froude;
    EXPECT_GT(speed_term, 0.5 * (total - data[0].value)) << "Fn " << froude;
  }
}
