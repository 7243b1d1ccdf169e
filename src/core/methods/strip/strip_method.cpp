// Ordinary strip theory (STF), the drift angle ignored (docs/theory/DRIFT_METHODS.md, "strip").
#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/section_cache.hpp"

namespace drift_seakeeping::core {
namespace {

class Strip : public DriftMethod {
 public:
  StripMethod id() const override { return StripMethod::kStrip; }
  const char* name() const override { return "strip"; }
  const char* summary() const override { return "ordinary strip theory (STF): cuts perpendicular to x, the drift angle ignored"; }
  // frame: the ship's x axis, speed U along it, heading mu
  MethodFrame frame(const ShipCondition& c) const override {
    MethodFrame f;
    f.speed = c.speed;
    f.heading = c.wave_heading;
    return f;
  }
  // cuts perpendicular to x whatever the drift, and no drift in omega_e (ignored by design)
  double cutAngle(double) const override { return 0.0; }
  double encounterDriftAngle(double) const override { return 0.0; }
  // section solver: radiation and diffraction of the strips perpendicular to x, one database
  SectionSolverChoice sectionSolver(const SeakeepingOptions&, double) const override {
    return {solveRadiationNode, radiationNodeSolverTag()};
  }
  bool cutsFollowDriftAngle() const override { return false; }
  // the strip axes are the ship axes
  Matrix6d toShipAxes(double, const SeakeepingOptions&) const override { return Matrix6d::Identity(); }
  // the unit of the exact-solve cost (request_limits.hpp)
  double exactSolveWeight() const override { return 1.0; }
  // no drift limit: the method ignores the drift
  bool limitsDriftAngle() const override { return false; }
  std::string validityReason(const ShipCondition&, double, double) const override { return ""; }
};

}  // namespace

const DriftMethod& stripMethod() {
  static const Strip method;
  return method;
}

}  // namespace drift_seakeeping::core
