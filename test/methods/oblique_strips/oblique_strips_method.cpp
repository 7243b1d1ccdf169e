// A fourth drift method that exists only in the tests: the proof that a method is one folder and
// one registry line (docs/reference/ARCHITECTURE.md, "Adding a method"). It is linked into the
// test programs drift_seakeeping_cli_added_method and drift_seakeeping_node_added_method, never
// into the package's own. "oblique_strips" cuts the hull perpendicular to the track like the ASM
// but solves each cut as an ordinary section: no lever modes, no zero-speed residue, no cross
// flow, no speed-squared roll terms. At beta = 0 it is the strip method exactly; at beta != 0 it
// is mirror-symmetric in (beta, mu) -> (-beta, -mu). It has one model option of its own,
// formulation.methods.oblique_strips.rotate_to_ship_axes (default true). Its physics is the
// plainest ASM, not a method to predict with; the tests only use what those properties make
// checkable.
#include <cmath>

#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/section_cache.hpp"

namespace drift_seakeeping::core {
namespace {

class ObliqueStrips : public DriftMethod {
 public:
  StripMethod id() const override { return static_cast<StripMethod>(kFirstAddedMethodId); }
  const char* name() const override { return "oblique_strips"; }
  const char* summary() const override { return "test only: cuts perpendicular to the track solved as ordinary sections"; }
  // frame: the track, speed U along it, heading mu - beta relative to the track
  MethodFrame frame(const ShipCondition& c) const override {
    MethodFrame f;
    f.speed = c.speed;
    f.heading = c.wave_heading - c.drift_angle;
    return f;
  }
  double cutAngle(double drift_angle) const override { return drift_angle; }
  double encounterDriftAngle(double drift_angle) const override { return drift_angle; }
  // the ordinary radiation and diffraction solve at every cut angle
  SectionSolverChoice sectionSolver(const SeakeepingOptions&, double) const override {
    return {solveRadiationNode, radiationNodeSolverTag()};
  }
  bool cutsFollowDriftAngle() const override { return true; }
  // track axes -> ship axes, unless its own option formulation.methods.oblique_strips.
  // rotate_to_ship_axes is false (the equations then solved in track axes)
  Matrix6d toShipAxes(double drift_angle, const SeakeepingOptions& options) const override {
    if (methodOption(options.method_options, name(), "rotate_to_ship_axes") == "false") return Matrix6d::Identity();
    return trackToShipAxes(drift_angle);
  }
  // the method's own model option, declared here and nowhere else
  std::vector<MethodOptionSpec> modelOptions() const override {
    return {methodFlagOption("rotate_to_ship_axes", true, "rotate the track-axis coefficients to ship axes")};
  }
  double exactSolveWeight() const override { return 1.0; }
  bool limitsDriftAngle() const override { return true; }
  std::string validityReason(const ShipCondition&, double, double) const override { return ""; }
};

const ObliqueStrips kObliqueStrips{};

}  // namespace

// the one registry line
const DriftMethodRegistration kObliqueStripsRegistration(kObliqueStrips);

}  // namespace drift_seakeeping::core
