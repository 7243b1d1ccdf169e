// The zero-speed 3D panel reference of the S-175 (test/data/s175_3d_panel_reference.csv, HAMS;
// test/data/README.md) and the gap measures the tests compare the package's results with.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "drift_seakeeping/seakeeping_results.hpp"
#include "test_data.hpp"

namespace drift_seakeeping_test {

/// The reference's rows by heading, in its order of omega.
struct PanelReference {
  CsvTable table = readCsv(dataPath("s175_3d_panel_reference.csv"));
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

/// Largest |package| - |3D| of a motion RAO over the rows in % of the 3D peak of that mode and
/// heading (3D with surge, 6 DOF, as docs/validation/VALIDATION.md), signed; `motions` at the
/// rows' frequencies, `mode` 0..4 (sway..yaw), `column` the reference's amplitude column.
inline double raoGap(const PanelReference& ref, const drift_seakeeping::core::MotionSet& motions,
                     const std::vector<size_t>& rows, int mode, const char* column) {
  double peak = 0.0, gap = 0.0;
  for (size_t r : rows) peak = std::max(peak, ref.table.number(r, column));
  for (size_t i = 0; i < rows.size(); ++i) {
    const double d = std::abs(motions.frequencies[i].amplitude(mode)) - ref.table.number(rows[i], column);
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

}  // namespace drift_seakeeping_test
