// The drift correction's 3D integration (see drift_correction_synthesis.hpp).
#include "drift_seakeeping/methods/drift_correction/drift_correction_synthesis.hpp"

#include <cmath>

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;

}  // namespace

ShipCoefficients firstOrderCoefficients(const SectionDatabase& database, const std::vector<SectionFrequencyData>& sections,
                                        const StripSynthesisInput& input, const DriftCorrectionTerms& terms,
                                        const Water& water, FirstOrderPart part) {
  const double omega_e = input.encounter_frequency;
  const bool cross_flow_only = part == FirstOrderPart::kFreeSurfaceCrossFlow;
  std::vector<Matrix3cd> first;
  for (const auto& s : sections)
    first.push_back(firstOrderAtSignedFrequency(cross_flow_only ? s.cross_flow_coefficients : s.first_order_coefficients,
                                                omega_e));
  ShipCoefficients out = radiationCoefficients(integrateRadiation(database, first, omega_e, input.speed), omega_e);
  // First-order diffraction (no O(tau) Froude-Krylov part: the incident pressure is exact with
  // the exact omega_e). The reciprocal part carries STF's speed lever like the zeroth-order
  // diffraction force; the stream pressure -rho v dphi_D/dy is a pressure of its own (lever x).
  const bool stream_pressure = terms.diffraction_stream_pressure && !cross_flow_only;
  if (!terms.first_order_diffraction && !stream_pressure) return out;
  const double k = deepWaterWavenumber(input.omega, water.gravity);
  const cd theta(0.0, -input.speed / omega_e);
  const auto& strips = database.strips().strips;
  for (size_t i = 0; i < strips.size(); ++i) {
    const SectionSolver* solver = database.solver(i);
    if (!solver || sections[i].diffraction_functionals.size() == 0) continue;
    const FirstOrderDiffraction f =
        firstOrderDiffraction(*solver, sections[i], k, input.wave_heading, input.omega, omega_e, water);
    const double x = strips[i].position;
    const Vector3cd reciprocal = terms.first_order_diffraction ? f.reciprocal : Vector3cd::Zero();
    Vector3cd stream = Vector3cd::Zero();  // direct, or its lateral-Tuck form (DriftCorrectionTerms)
    if (stream_pressure && !terms.lateral_tuck_form) stream = f.stream_pressure;
    if (stream_pressure && terms.lateral_tuck_form) {
      stream = f.stream_pressure_tuck;
      if (terms.lateral_tuck_line_terms) stream += f.stream_pressure_tuck_line;
    }
    out.exciting_force += strips[i].spacing * std::exp(cd(0.0, -k * x * std::cos(input.wave_heading))) *
                          (forceLevers(x, theta) * reciprocal + forceLevers(x, 0.0) * stream);
  }
  return out;
}

}  // namespace drift_seakeeping::core
