// The Alternative Strip Method: strips cut perpendicular to the track (docs/theory/DRIFT_METHODS.md,
// "asm").
#include <cmath>

#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/methods/asm/oblique_cuts.hpp"
#include "drift_seakeeping/section_cache.hpp"

namespace drift_seakeeping::core {
namespace {

class AlternativeStrip : public DriftMethod {
 public:
  StripMethod id() const override { return StripMethod::kAlternativeStrip; }
  const char* name() const override { return "asm"; }
  const char* summary() const override { return "Alternative Strip Method: cuts perpendicular to the track, at the drift angle"; }
  // frame: the track, speed U along it, heading mu* = mu - beta relative to the track
  MethodFrame frame(const ShipCondition& c) const override {
    MethodFrame f;
    f.speed = c.speed;
    f.heading = c.wave_heading - c.drift_angle;  // mu* relative to the track
    return f;
  }
  // cuts perpendicular to the track, at the drift angle; the exact omega_e with drift
  double cutAngle(double drift_angle) const override { return drift_angle; }
  double encounterDriftAngle(double drift_angle) const override { return drift_angle; }
  // one database per drift angle: the oblique cuts with their two lever modes (oblique_cuts.hpp),
  // the ordinary radiation and diffraction solve at beta = 0
  SectionSolverChoice sectionSolver(const SeakeepingOptions&, double cut_angle) const override {
    if (cut_angle == 0.0) return {solveRadiationNode, radiationNodeSolverTag()};
    return {solveObliqueCutNode, obliqueCutNodeSolverTag()};
  }
  bool cutsFollowDriftAngle() const override { return true; }
  const CutModeTerms& cutModeTerms() const override { return obliqueCutModeTerms(); }
  // track axes -> ship axes, unless the "no rotation" variant solves in track axes
  Matrix6d toShipAxes(double drift_angle, const SeakeepingOptions& options) const override {
    return options.asm_rotate_to_ship_axes ? trackToShipAxes(drift_angle) : Matrix6d(Matrix6d::Identity());
  }
  // The lateral-speed parts of the rotated pitch speed term, sin^2(b) (U/omega_e)^2 {A33', B33'}
  // = (v/omega_e)^2 {A33', B33'} in the ship's roll (T E55 T^T has sin^2(b) at (roll, roll)),
  // removed from the ship-axis A44 and B44 unless the options keep them (DRIFT_METHODS.md).
  // `track` holds the track-axis coefficients (A33', B33' carry no speed terms).
  void addShipAxisTerms(const SeakeepingOptions& options, const ShipCondition& c, double omega_e,
                        const ShipCoefficients& track, Matrix6d& added, Matrix6d& damping) const override {
    if (!options.asm_rotate_to_ship_axes) return;
    const double factor = std::pow(c.speed * std::sin(c.drift_angle) / omega_e, 2);  // (v/omega_e)^2 [m^2]
    if (!options.asm_lateral_speed_squared_added_mass) added(kRoll, kRoll) -= factor * track.added_mass(kHeave, kHeave);
    if (!options.asm_lateral_speed_squared_damping) damping(kRoll, kRoll) -= factor * track.damping(kHeave, kHeave);
  }
  // the consistent variant: the oblique cuts' zero-speed residue removed (DRIFT_METHODS.md)
  bool removesZeroSpeedResidue(const SeakeepingOptions& options) const override {
    return options.asm_variant == AsmVariant::kConsistent;
  }
  // ... with the free-surface cross flow of the lateral stream, which the cuts' 2D problem (the
  // stream U normal to the cut plane) does not contain (DRIFT_METHODS.md); it is the drift
  // correction's cross-flow solution, so drift_terms.free_surface_cross_flow: false removes it too
  bool addsFreeSurfaceCrossFlow(const SeakeepingOptions& options) const override {
    return options.asm_variant == AsmVariant::kConsistent && options.asm_free_surface_cross_flow &&
           options.drift_terms.free_surface_cross_flow;
  }
  // drift lattice (drift_lattice.hpp): each side of beta = 0 is smooth in beta, no first-order
  // terms; the model interpolates the exact results of the lattice's cut sets (DRIFT_METHODS.md,
  // "The drift-angle lattice")
  bool interpolatesOnDriftLattice() const override { return true; }
  // the oblique cut with its lever modes and the ordinary strip of the zero-speed residue
  // (measured on the S-175, docs/validation/RELIABILITY.md)
  double exactSolveWeight() const override { return 2.5; }
  // validity: the documented range of the drift angle (slenderness along the track degrades)
  bool limitsDriftAngle() const override { return true; }
  std::string validityReason(const ShipCondition& c, double, double) const override {
    return std::abs(c.drift_angle) > kAsmDriftAngleLimit ? kValidityDriftAngle : "";
  }
};

}  // namespace

const DriftMethod& alternativeStripMethod() {
  static const AlternativeStrip method;
  return method;
}

}  // namespace drift_seakeeping::core
