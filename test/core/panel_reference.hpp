// The zero-speed 3D panel references of the S-175 and the Wigley I (test/data/
// s175_3d_panel_reference.csv, wigley_i_3d_panel_reference.csv, HAMS; test/data/README.md) and the
// gap measures the tests compare the package's results with.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <map>
#include <memory>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/seakeeping_results.hpp"
#include "test_data.hpp"
#include "test_models.hpp"

namespace drift_seakeeping_test {

/// The reference's rows by heading, in its order of omega.
struct PanelReference {
  explicit PanelReference(const std::string& file = "s175_3d_panel_reference.csv") : table(readCsv(dataPath(file))) {}
  CsvTable table;
  std::vector<size_t> rows(double heading_deg, double omega_min) const {
    std::vector<size_t> out;
    for (size_t r = 0; r < table.rows.size(); ++r)
      if (table.number(r, "heading_deg") == heading_deg && table.number(r, "omega") >= omega_min - 1e-9) out.push_back(r);
    return out;
  }
  std::vector<double> omegas(const std::vector<size_t>& rows) const {
    std::vector<double> out;
    for (size_t r : rows) out.push_back(table.number(r, "omega"));
    return out;
  }
};

inline const PanelReference& s175PanelReference() {
  static const PanelReference r;
  return r;
}
inline const PanelReference& wigleyOnePanelReference() {
  static const PanelReference r("wigley_i_3d_panel_reference.csv");
  return r;
}

/// The S-175 with the reference's roll damping rule (5 % of critical) and one option set by
/// `choice` (e.g. the wave damping or the section flow), one model per value, built on first use.
template <typename Choice>
drift_seakeeping::core::SeakeepingModel& s175ReferenceModel(Choice choice,
                                                           Choice drift_seakeeping::core::SeakeepingOptions::*option) {
  using drift_seakeeping::core::SeakeepingModel;
  static std::map<Choice, std::unique_ptr<SeakeepingModel>> models;
  auto& model = models[choice];
  if (!model) {
    drift_seakeeping::core::SeakeepingOptions options = s175Options();
    options.roll_damping.model = drift_seakeeping::core::RollDampingModel::kFractionOfCritical;
    options.roll_damping.fraction_of_critical = 0.05;
    options.*option = choice;
    model = std::make_unique<SeakeepingModel>(s175Description(), options);
  }
  return *model;
}

/// The Wigley I (config/wigley_i.yaml) with the reference's roll damping rule (5 % of critical),
/// a section flow and a surge mode.
inline std::unique_ptr<drift_seakeeping::core::SeakeepingModel> wigleyOneReferenceModel(
    drift_seakeeping::core::SectionFlow flow,
    drift_seakeeping::core::SurgeMode surge = drift_seakeeping::core::SurgeMode::kNone) {
  const std::string file = std::string(DS_CONFIG_DIR) + "/wigley_i.yaml";
  drift_seakeeping::core::SeakeepingOptions options = drift_seakeeping::core::loadModelOptions(file);
  options.roll_damping.model = drift_seakeeping::core::RollDampingModel::kFractionOfCritical;
  options.roll_damping.fraction_of_critical = 0.05;
  options.section_flow = flow;
  options.surge = surge;
  return std::make_unique<drift_seakeeping::core::SeakeepingModel>(drift_seakeeping::core::loadHullDescription(file),
                                                                   options);
}

/// The ship at rest (U = 0, no drift) in waves of heading mu [deg].
inline drift_seakeeping::core::ShipCondition atRest(double heading_deg) {
  drift_seakeeping::core::ShipCondition c;
  c.wave_heading = heading_deg * drift_seakeeping::core::kPi / 180.0;
  return c;
}

/// The amplitude of motion `mode` of `m`: 0..4 sway..yaw (MotionMode), 5 surge (zero without the
/// surge mode).
inline double motionAmplitude(const drift_seakeeping::core::FrequencyMotions& m, int mode) {
  return mode == 5 ? std::abs(m.surge) : std::abs(m.amplitude(mode));
}

/// Largest |package| - |3D| of a motion RAO over the rows in % of the 3D peak of that mode and
/// heading (3D with surge, 6 DOF, as docs/validation/VALIDATION.md), signed; `motions` at the
/// rows' frequencies, `mode` 0..4 (sway..yaw) or 5 (surge), `column` the reference's amplitude column.
inline double raoGap(const PanelReference& ref, const drift_seakeeping::core::MotionSet& motions,
                     const std::vector<size_t>& rows, int mode, const char* column) {
  double peak = 0.0, gap = 0.0;
  for (size_t r : rows) peak = std::max(peak, ref.table.number(r, column));
  for (size_t i = 0; i < rows.size(); ++i) {
    const double d = motionAmplitude(motions.frequencies[i], mode) - ref.table.number(rows[i], column);
    if (std::abs(d) > std::abs(gap)) gap = d;
  }
  return 100.0 * gap / peak;
}

/// Largest |package - 3D| of one coefficient over the rows: pointwise in % of the 3D value and in
/// % of the 3D peak of that coefficient.
struct CoefficientGap {
  double pointwise = 0.0, of_peak = 0.0;  // [%]
};
inline CoefficientGap coefficientGap(const PanelReference& ref, const drift_seakeeping::core::CoefficientSet& c,
                                     const std::vector<size_t>& rows, const std::string& name, int i, int j,
                                     bool damping) {
  double peak = 0.0, pointwise = 0.0, absolute = 0.0;
  for (size_t r : rows) peak = std::max(peak, std::abs(ref.table.number(r, name)));
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto& m = damping ? c.frequencies[k].damping : c.frequencies[k].added_mass;
    const double hams = ref.table.number(rows[k], name), d = m(i, j) - hams;
    pointwise = std::max(pointwise, std::abs(d / hams));
    absolute = std::max(absolute, std::abs(d));
  }
  return {100.0 * pointwise, 100.0 * absolute / peak};
}

/// A bound on the gaps of one coefficient [%].
struct CoefficientBound {
  const char* name;  ///< the reference's column, e.g. "A33"
  int i, j;          ///< its indices (DOF order of conventions.hpp)
  bool damping;
  double pointwise, of_peak;
};

/// The head-sea coefficients of `model` (strip method, U = 0) against the S-175 reference over
/// omega 0.3-1.4 rad/s, each gap printed and expected within its bound.
inline void expectHeadSeaCoefficientGaps(drift_seakeeping::core::SeakeepingModel& model,
                                         const std::vector<CoefficientBound>& bounds) {
  const PanelReference& ref = s175PanelReference();
  const std::vector<size_t> rows = ref.rows(180.0, 0.3);
  const drift_seakeeping::core::CoefficientSet c =
      model.coefficients(drift_seakeeping::core::StripMethod::kStrip, atRest(180.0), ref.omegas(rows));
  for (const CoefficientBound& b : bounds) {
    const CoefficientGap gap = coefficientGap(ref, c, rows, b.name, b.i, b.j, b.damping);
    std::printf("%s: largest gap %.1f %% pointwise, %.1f %% of the 3D peak\n", b.name, gap.pointwise, gap.of_peak);
    EXPECT_LE(gap.pointwise, b.pointwise) << b.name;
    EXPECT_LE(gap.of_peak, b.of_peak) << b.name;
  }
}

/// The RAO gaps of `model` (strip method, U = 0, the reference's frequencies from 0.2 rad/s)
/// against `ref` (default the S-175's), bounds [%] per heading [deg] and mode sway..yaw, and
/// surge if a sixth is given (0: not checked, e.g. a mode that vanishes by symmetry), printed and
/// expected within their bounds.
inline void expectRaoGaps(drift_seakeeping::core::SeakeepingModel& model,
                          const std::map<double, std::vector<double>>& bounds,
                          const PanelReference& ref = s175PanelReference()) {
  const char* columns[] = {"sway_amp", "heave_amp", "roll_amp", "pitch_amp", "yaw_amp", "surge_amp"};
  for (const auto& [heading, bound] : bounds) {
    const std::vector<size_t> rows = ref.rows(heading, 0.2);
    const drift_seakeeping::core::MotionSet m =
        model.motions(drift_seakeeping::core::StripMethod::kStrip, atRest(heading), ref.omegas(rows));
    std::printf("mu %3.0f:", heading);
    for (int mode = 0; mode < static_cast<int>(std::min<size_t>(bound.size(), 6)); ++mode) {
      if (bound[mode] == 0.0) continue;
      const double gap = raoGap(ref, m, rows, mode, columns[mode]);
      std::printf("  %s %+.1f", columns[mode], gap);
      EXPECT_LE(std::abs(gap), bound[mode]) << columns[mode] << " at mu " << heading;
    }
    std::printf("\n");
  }
}

}  // namespace drift_seakeeping_test
