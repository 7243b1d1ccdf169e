// Seakeeping criteria (seakeeping_criteria.hpp) and the operability polar (operability.hpp).
//  * slamming and deck-wetness probabilities against hand calculations for one spectrum;
//  * the NORDFORSK default set for the S-175 (Lpp interpolation, local draft, freeboard);
//  * the polar at zero drift is mirror symmetric in heading (symmetric hull, centre-line points);
//  * at zero speed the roll criterion limits the cells where the roll RAO peaks (beam seas with
//    the spectral peak at the roll resonance), and roll is negligible in head seas;
//  * the hook before each model call (the node's yield to its predictions) runs once per cell in a
//    long-crested sea, also for the band's variants, and leaves the polar bit-identical;
//  * bad input names the field.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_helpers.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::errorOf;

namespace {

const std::string kS175 = std::string(DS_CONFIG_DIR) + "/s175.yaml";

SeakeepingModel& s175() {
  static std::unique_ptr<SeakeepingModel> model = std::make_unique<SeakeepingModel>(loadHullDescription(kS175), loadModelOptions(kS175));
  return *model;
}

SeakeepingSetup s175Setup() { return parseSeakeepingSetup(loadYamlFile(kS175), s175().description()); }

}  // namespace

TEST(SeakeepingCriteria, SlammingAndWetnessMatchHandCalculationForOneSpectrum) {
  // A response that equals the wave elevation (RAO 1, a fixed point in the sea): in the
  // Pierson-Moskowitz sea Hs = 4 m, Tp = 10 s its moments are, by hand,
  //   m0 = Hs^2/16 = 1 m^2,  m2 = m0 w_p^2 sqrt(1.25 pi) = 0.394784 x 1.981663 = 0.782330 m^2/s^2.
  // Ochi, local draft 2 m, v_th = 1 m/s: P = exp(-4/2 - 1/(2 x 0.782330)) = exp(-2.639122) = 0.071425.
  // Wetness, freeboard 3 m: P = exp(-9/2) = 0.011109.
  EXPECT_NEAR(slammingProbability(1.0, 0.782330, 2.0, 1.0), 0.071425, 1e-6);
  EXPECT_NEAR(deckWetnessProbability(1.0, 3.0), 0.011109, 1e-6);
  // The same through the spectral quadrature of the sea state (what pointSeaResponse sums):
  SeaSpectrum sea;
  sea.significant_wave_height = 4.0;
  sea.peak_period = 10.0;
  sea.mean_direction = kPi;
  sea.spectrum = SpectrumType::kPiersonMoskowitz;
  const SpectralQuadrature q = spectralQuadrature(sea, 400);
  double m0 = 0.0, m2 = 0.0;
  for (size_t i = 0; i < q.frequencies.size(); ++i) {
    m0 += q.weights(0, static_cast<long>(i));
    m2 += q.weights(0, static_cast<long>(i)) * q.frequencies[i] * q.frequencies[i];
  }
  // Tolerances: the quadrature leaves 0.1 % of m0 and 2.5 % of m2 (the omega^-5 tail above
  // 7.07 w_p, docs/theory/SPECTRA.md 2) out; d ln P = F^2/(2 m0) dm0/m0 (+ v^2/(2 m2) dm2/m2): 0.2 % and
  // 0.5 % + 1.6 %.
  EXPECT_NEAR(deckWetnessProbability(m0, 3.0), 0.011109, 0.006 * 0.011109);
  EXPECT_NEAR(slammingProbability(m0, m2, 2.0, 1.0), 0.071425, 0.025 * 0.071425);
  EXPECT_EQ(slammingProbability(0.0, 0.0, 2.0, 1.0), 0.0);
}

TEST(SeakeepingCriteria, NordforskDefaultsForTheS175) {
  const SeakeepingSetup setup = s175Setup();
  ASSERT_EQ(setup.points.size(), 4u);
  ASSERT_EQ(setup.criteria.size(), 6u);
  const double g = 9.81;
  // Faltinsen (1990) Table 8.1: 0.275 g at L = 100 m ... 0.05 g at 330 m, linear: 175 m -> 0.20163 g.
  EXPECT_NEAR(setup.criteria[0].limit, (0.275 - 75.0 / 230.0 * 0.225) * g, 1e-12);
  EXPECT_EQ(setup.criteria[0].point, "bow");
  EXPECT_NEAR(setup.criteria[1].limit, 0.15 * g, 1e-12);
  EXPECT_NEAR(setup.criteria[2].limit, 0.12 * g, 1e-12);
  EXPECT_NEAR(setup.criteria[3].limit, 6.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(setup.criteria[4].limit, 0.03 - 75.0 / 200.0 * 0.02, 1e-12);  // 0.0225
  EXPECT_NEAR(setup.criteria[5].limit, 0.05, 1e-12);
  EXPECT_NEAR(setup.criteria[4].threshold_velocity, 0.093 * std::sqrt(g * 175.0), 1e-12);  // Ochi: 3.853 m/s
  // Forefoot at x = 157.5 m: keel between the sections x = 153.125 (z = 0) and 157.5 (z = 0).
  EXPECT_NEAR(setup.criteria[4].local_draft, 9.5, 0.05);
  EXPECT_NEAR(setup.criteria[5].freeboard, 15.4 - 9.5, 1e-12);
  EXPECT_NEAR(setup.service_speed, 11.39, 1e-12);
}

TEST(SeakeepingCriteria, ParsedListWithUnits) {
  const ConfigNode list = parseYamlString(
      "- {quantity: rms_vertical_acceleration, point: bridge, limit: 0.2, unit: g, name: bridge_az}\n"
      "- {quantity: rms_pitch, limit: 0.02, unit: rad}\n"
      "- {quantity: slamming_probability, point: forefoot, limit: 0.01, threshold_velocity: 4.0}\n"
      "- {quantity: rms_lateral_acceleration, point: bridge, limit: 0.12, unit: g, include_gravity: true}\n");
  const std::vector<Criterion> c = parseCriteria(&list, "criteria", s175Setup().points, s175().description());
  ASSERT_EQ(c.size(), 4u);
  EXPECT_TRUE(c[3].include_gravity);
  EXPECT_EQ(c[0].name, "bridge_az");
  EXPECT_NEAR(c[0].limit, 0.2 * 9.81, 1e-12);
  EXPECT_EQ(c[1].name, "rms_pitch");
  EXPECT_NEAR(c[1].limit, 0.02, 1e-15);
  EXPECT_EQ(c[2].name, "slamming_probability@forefoot");
  EXPECT_EQ(c[2].threshold_velocity, 4.0);
}

TEST(SeakeepingCriteria, BadCriteriaNameTheField) {
  const std::vector<ResponsePoint> points = s175Setup().points;
  auto parse = [&](const std::string& yaml) {
    const ConfigNode node = parseYamlString(yaml);
    parseCriteria(&node, "criteria", points, s175().description());
  };
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {quantity: rms_lateral_acceleration, point: mast, limit: 1}"); })
                .find("criteria[0].point: unknown point 'mast'"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {quantity: rms_lateral_acceleration, limit: 1}"); })
                .find("criteria[0].point: missing"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {quantity: rms_roll, limit: 0}"); }).find("criteria[0].limit: must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {quantity: rms_roll, limit: -3}"); }).find("criteria[0].limit"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {quantity: rms_roll, limit: 5, unit: g}"); }).find("criteria[0].unit"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {quantity: heave, limit: 5}"); }).find("criteria[0].quantity: unknown"),
            std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("[]"); }).find("criteria: the list is empty"), std::string::npos);
  EXPECT_NE(errorOf<ConfigError>([&] { parse("- {quantity: rms_roll, limit: 5, include_gravity: true}"); })
                .find("criteria[0].include_gravity: only for rms_lateral_acceleration"),
            std::string::npos);
  // The default set on a hull without points names the first missing point.
  EXPECT_NE(errorOf<ConfigError>([&] { parseCriteria(nullptr, "criteria", {}, s175().description()); })
                .find("need point 'bow'"),
            std::string::npos);
}

namespace {

OperabilityRequest smallRequest(double tp) {
  OperabilityRequest request;
  request.method = StripMethod::kAlternativeStrip;
  request.sea.significant_wave_height = 4.0;
  request.sea.peak_period = tp;
  request.sea.mean_direction = 0.0;
  for (int h = 0; h < 12; ++h) request.grid.headings.push_back(h * 30.0 * kPi / 180.0);
  request.grid.speeds = {0.0, 6.0};
  return request;
}

}  // namespace

TEST(Operability, PolarAtZeroDriftIsMirrorSymmetricInHeading) {
  const SeakeepingSetup setup = s175Setup();
  const OperabilityPolar polar = operabilityPolar(s175(), setup.points, setup.criteria, smallRequest(10.0));
  const size_t n = polar.headings.size();
  for (size_t h = 1; h < n; ++h)
    for (size_t s = 0; s < polar.speeds.size(); ++s)
      for (size_t c = 0; c < polar.criterion_names.size(); ++c) {
        const double a = polar.ratio(h, s, c), b = polar.ratio(n - h, s, c);
        // Same strips, mirrored wave: the RAO magnitudes agree to the section solver's rounding
        // (the lattice and the strips are symmetric); 1e-6 relative plus 1e-12 for ratios that vanish.
        EXPECT_NEAR(a, b, 1e-6 * std::max(a, b) + 1e-12)
            << polar.criterion_names[c] << " mu " << polar.headings[h] * 180.0 / kPi << " U " << polar.speeds[s];
      }
  // With a drift angle the symmetry is broken (the track is not along the centre line).
  OperabilityRequest drifting = smallRequest(10.0);
  drifting.drift_angle = 10.0 * kPi / 180.0;
  drifting.grid.speeds = {6.0};
  const OperabilityPolar d = operabilityPolar(s175(), setup.points, setup.criteria, drifting);
  const size_t roll = 3;
  EXPECT_GT(std::abs(d.ratio(2, 0, roll) - d.ratio(10, 0, roll)), 1e-3 * d.ratio(2, 0, roll));
}

TEST(Operability, RollLimitsTheCellsWhereTheRollRaoPeaks) {
  const SeakeepingSetup setup = s175Setup();
  OperabilityRequest request = smallRequest(10.0);
  request.grid.speeds = {0.0};
  // Peak of the roll RAO over frequency for each grid heading at zero speed, and the roll period.
  std::vector<double> omegas;
  for (double w = 0.25; w <= 0.45; w += 0.005) omegas.push_back(w);
  std::vector<double> peak(request.grid.headings.size());
  double roll_frequency = 0.0, largest_peak = 0.0;
  for (size_t h = 0; h < peak.size(); ++h) {
    ShipCondition c;
    c.wave_heading = request.grid.headings[h];
    const MotionSet rao = s175().motions(StripMethod::kAlternativeStrip, c, omegas);
    for (const FrequencyMotions& m : rao.frequencies) {
      const double roll = std::abs(m.amplitude(kMotionRoll));
      if (roll > peak[h]) peak[h] = roll;
      if (roll > largest_peak) largest_peak = roll, roll_frequency = m.omega;
    }
  }
  // A sea with its peak at the roll resonance, 6 m: the S-175 rolls beyond 6 deg RMS there.
  request.sea.peak_period = 2.0 * kPi / roll_frequency;
  request.sea.significant_wave_height = 6.0;
  const OperabilityPolar polar = operabilityPolar(s175(), setup.points, setup.criteria, request);
  const size_t roll = 3;
  ASSERT_EQ(polar.criterion_names[roll], "roll");
  size_t largest = 0;
  for (size_t h = 0; h < polar.headings.size(); ++h) {
    if (polar.ratio(h, 0, roll) > polar.ratio(largest, 0, roll)) largest = h;
    const bool roll_limited = polar.worst_criterion[polar.cell(h, 0)] == static_cast<int>(roll) &&
                              !polar.operable[polar.cell(h, 0)];
    // Headings whose roll RAO peak is within 2 % of the largest (60-120 deg either side here: the
    // Ikeda-damped peak is flat in heading) are roll-limited, and only headings with a peak of at
    // least 75 % of the largest can be.
    if (peak[h] >= 0.98 * largest_peak) EXPECT_TRUE(roll_limited) << polar.headings[h] * 180.0 / kPi;
    if (roll_limited) EXPECT_GE(peak[h], 0.75 * largest_peak) << polar.headings[h] * 180.0 / kPi;
  }
  EXPECT_GE(peak[largest], 0.98 * largest_peak);
  // Head and following seas excite no roll on the symmetric hull (rounding only).
  EXPECT_LT(polar.ratio(6, 0, roll), 1e-6 * polar.ratio(3, 0, roll));
  EXPECT_LT(polar.ratio(0, 0, roll), 1e-6 * polar.ratio(3, 0, roll));
  // Sectors: beam seas (90 deg) are not operable.
  for (const HeadingSector& s : operableSectors(polar, 0))
    EXPECT_FALSE(s.first <= kPi / 2.0 + 1e-9 && kPi / 2.0 <= s.last + 1e-9);
}

TEST(Operability, DriftTableOfOneValueEqualsTheHeldDrift) {
  const SeakeepingSetup setup = s175Setup();
  OperabilityRequest held = smallRequest(10.0);
  held.grid.speeds = {6.0};
  held.drift_angle = 4.0 * kPi / 180.0;
  OperabilityRequest table = held;
  table.drift_angle = 0.0;
  table.drift_per_heading.assign(table.grid.headings.size(), 4.0 * kPi / 180.0);
  table.drift_per_heading[3] = 8.0 * kPi / 180.0;  // one heading drifts more
  const OperabilityPolar a = operabilityPolar(s175(), setup.points, setup.criteria, held);
  const OperabilityPolar b = operabilityPolar(s175(), setup.points, setup.criteria, table);
  for (size_t h = 0; h < a.headings.size(); ++h)
    for (size_t c = 0; c < a.criterion_names.size(); ++c) {
      if (h == 3) continue;
      EXPECT_EQ(a.ratio(h, 0, c), b.ratio(h, 0, c)) << h << " " << c;  // same inputs, same arithmetic
    }
  const size_t roll = 3;
  EXPECT_GT(std::abs(a.ratio(3, 0, roll) - b.ratio(3, 0, roll)), 1e-3 * a.ratio(3, 0, roll));
}

TEST(Operability, HookBeforeEachModelCallLeavesThePolarUnchanged) {
  const SeakeepingSetup setup = s175Setup();
  OperabilityRequest plain = smallRequest(10.0);
  plain.drift_angle = 3.0 * kPi / 180.0;
  plain.mark_uncertain = true;
  OperabilityRequest hooked = plain;
  size_t calls = 0;
  hooked.before_model_call = [&calls] { ++calls; };
  const OperabilityPolar a = operabilityPolar(s175(), setup.points, setup.criteria, plain);
  const OperabilityPolar b = operabilityPolar(s175(), setup.points, setup.criteria, hooked);
  const size_t cells = a.headings.size() * a.speeds.size();
  // the request's polar and at least one variant of the band, each cell's one model call (a
  // long-crested sea: one direction) once per polar
  EXPECT_GE(calls, 2 * cells);
  EXPECT_EQ(calls % cells, 0u);
  EXPECT_EQ(a.ratios, b.ratios);  // bit-identical: the hook only decides when a cell runs
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.operable, b.operable);
  EXPECT_EQ(a.uncertain, b.uncertain);
}

TEST(Operability, SectorsWrapThroughZero) {
  OperabilityPolar polar;
  for (int h = 0; h < 36; ++h) polar.headings.push_back(h * 10.0 * kPi / 180.0);
  polar.speeds = {0.0};
  polar.criterion_names = {"x"};
  polar.operable.assign(36, false);
  for (int h : {34, 35, 0, 1, 2, 17, 18}) polar.operable[h] = true;
  const std::vector<HeadingSector> sectors = operableSectors(polar, 0);
  ASSERT_EQ(sectors.size(), 2u);
  EXPECT_NEAR(sectors[0].first, 340.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(sectors[0].last, 20.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(sectors[1].first, 170.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(sectors[1].last, 180.0 * kPi / 180.0, 1e-12);
  EXPECT_EQ(nearestHeadingIndex(polar.headings, -0.05), 0u);
  EXPECT_EQ(nearestHeadingIndex(polar.headings, 2.0 * kPi - 0.1), 35u);
}

TEST(Operability, BadGridNamesTheField) {
  const SeakeepingSetup setup = s175Setup();
  auto run = [&](const OperabilityRequest& r) { operabilityPolar(s175(), setup.points, setup.criteria, r); };
  OperabilityRequest r = smallRequest(10.0);
  r.grid.headings.clear();
  EXPECT_NE(errorOf([&] { run(r); }).find("grid.headings: empty"), std::string::npos);
  r = smallRequest(10.0);
  r.grid.speeds.clear();
  EXPECT_NE(errorOf([&] { run(r); }).find("grid.speeds: empty"), std::string::npos);
  r = smallRequest(10.0);
  r.grid.speeds = {std::nan("")};
  EXPECT_NE(errorOf([&] { run(r); }).find("grid.speeds"), std::string::npos);
  r = smallRequest(10.0);
  r.grid.headings[2] = std::nan("");
  EXPECT_NE(errorOf([&] { run(r); }).find("grid.headings"), std::string::npos);
  r = smallRequest(10.0);
  r.drift_per_heading = {0.1};
  EXPECT_NE(errorOf([&] { run(r); }).find("drift_per_heading"), std::string::npos);
  r = smallRequest(10.0);
  r.sea.significant_wave_height = std::nan("");
  EXPECT_NE(errorOf([&] { run(r); }).find("significant_wave_height"), std::string::npos);
  EXPECT_NE(errorOf([&] { defaultOperabilityGrid(0.0); }).find("grid.speeds"), std::string::npos);
  r = smallRequest(10.0);
  r.grid.headings[1] = 1e17;  // would wrap to an arbitrary angle
  EXPECT_NE(errorOf([&] { run(r); }).find("grid.headings[1]"), std::string::npos);
  const OperabilityGrid grid = defaultOperabilityGrid(11.39);
  EXPECT_EQ(grid.headings.size(), 36u);
  ASSERT_EQ(grid.speeds.size(), 6u);
  EXPECT_DOUBLE_EQ(grid.speeds.back(), 11.39);
  EXPECT_NE(errorOf<ConfigError>([&] {
              parseSeakeepingSetup(parseYamlString("operability: {service_speed: -1}"), s175().description());
            }).find("operability.service_speed"),
            std::string::npos);
}

TEST(Operability, ImpossibleSpeedsAndOversizedGridsAreRefusedWithTheLimit) {
  // speeds far above the Froude limit (S-175: 41.4 m/s) used to return every ratio 0 and every
  // cell operable: no spectral component was resolved, so none produced motion
  const SeakeepingSetup setup = s175Setup();
  auto run = [&](const OperabilityRequest& r) { operabilityPolar(s175(), setup.points, setup.criteria, r); };
  for (double speed : {41.5, 1e6, 1e300}) {
    OperabilityRequest r = smallRequest(10.0);
    r.grid.speeds = {5.0, speed};
    const std::string error = errorOf([&] { run(r); });
    EXPECT_EQ(error.rfind("grid.speeds[1] must be at most 41.4", 0), 0u) << error;
  }
  // the grid cap: the default 36 x 6 cells are accepted, one heading more is refused before any work
  OperabilityRequest r = smallRequest(10.0);
  r.grid = defaultOperabilityGrid(10.0);
  EXPECT_NO_THROW(checkOperabilityRequest(s175(), r));
  r.grid.headings.push_back(0.5);
  const std::string error = errorOf([&] { run(r); });
  EXPECT_EQ(error, "grid: 37 headings x 6 speeds = 222 cells, at most 216 are allowed") << error;
  // drift angles beyond the method's limit are refused by name too (asm: 30 deg)
  r = smallRequest(10.0);
  r.method = StripMethod::kAlternativeStrip;
  r.drift_angle = 0.6;
  EXPECT_NE(errorOf([&] { checkOperabilityRequest(s175(), r); }).find("drift_angle must satisfy"), std::string::npos);
}
