// Adnan & Yasukawa's first-order lateral-drift correction (docs/theory/DRIFT_METHODS.md,
// "drift_correction").
#include <cmath>

#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "drift_seakeeping/section_cache.hpp"

namespace drift_seakeeping::core {
namespace {

class DriftCorrection : public DriftMethod {
 public:
  StripMethod id() const override { return StripMethod::kDriftCorrection; }
  const char* name() const override { return "drift_correction"; }
  const char* summary() const override { return "first-order lateral-drift correction (Adnan & Yasukawa): ordinary strips plus O(tau) terms"; }
  // frame: the ship's x axis, speed u = U cos(beta) along it, lateral speed v = U sin(beta)
  MethodFrame frame(const ShipCondition& c) const override { return lateralStreamFrame(c); }
  // ordinary strips, at the exact omega_e with drift
  double cutAngle(double) const override { return 0.0; }
  double encounterDriftAngle(double drift_angle) const override { return drift_angle; }
  // the strips' radiation, diffraction and cross-flow solutions (drift_correction.hpp) with the
  // model's O(tau) switches (options.drift_terms), one database
  SectionSolverChoice sectionSolver(const SeakeepingOptions& options, double) const override {
    const DriftCorrectionTerms terms = options.drift_terms;
    return {[terms](const SectionSolver& s, double w, const Water& water) { return solveFirstOrderNode(s, w, water, terms); },
            firstOrderNodeSolverTag(terms)};
  }
  bool cutsFollowDriftAngle() const override { return false; }
  Matrix6d toShipAxes(double, const SeakeepingOptions&) const override { return Matrix6d::Identity(); }
  // extra terms: tau = v omega_e / g times the O(tau) coefficients, and the second set of
  // equations (FORMULATION.md §4.3)
  bool hasFirstOrderTerms() const override { return true; }
  // the cross-flow quadrature of the free surface (measured on the S-175, RELIABILITY.md)
  double exactSolveWeight() const override { return 10.0; }
  // validity: the body-condition and stream-pressure terms are O(v/(omega_e B)); beyond
  // kDriftCorrectionLateralRatioLimit the O(tau) correction is no longer small
  bool limitsDriftAngle() const override { return true; }
  std::string validityReason(const ShipCondition& c, double omega_e, double max_waterline_breadth) const override {
    const double v = std::abs(c.speed * std::sin(c.drift_angle));  // lateral speed [m/s]
    // v/(|omega_e| B) > limit, written without dividing by omega_e (which may be 0)
    if (v > kDriftCorrectionLateralRatioLimit * std::abs(omega_e) * max_waterline_breadth) return kValidityLowEncounter;
    return "";
  }
};

}  // namespace

MethodFrame lateralStreamFrame(const ShipCondition& c) {
  MethodFrame f;
  f.heading = c.wave_heading;
  f.speed = c.speed * std::cos(c.drift_angle);          // u
  f.lateral_speed = c.speed * std::sin(c.drift_angle);  // v
  return f;
}

const DriftMethod& driftCorrectionMethod() {
  static const DriftCorrection method;
  return method;
}

}  // namespace drift_seakeeping::core
