// The registry of the drift methods (see drift_method.hpp): one line per method.
#include "drift_seakeeping/drift_method.hpp"

#include <stdexcept>
#include <string>

namespace drift_seakeeping::core {

void DriftMethod::addShipAxisTerms(const SeakeepingOptions&, const ShipCondition&, double, const ShipCoefficients&,
                                   Matrix6d&, Matrix6d&) const {}

const std::vector<const DriftMethod*>& driftMethods() {
  static const std::vector<const DriftMethod*> methods = {
      &stripMethod(),            // StripMethod::kStrip
      &alternativeStripMethod(),  // StripMethod::kAlternativeStrip
      &driftCorrectionMethod(),  // StripMethod::kDriftCorrection
  };
  return methods;
}

const DriftMethod& driftMethod(StripMethod method) {
  for (const DriftMethod* m : driftMethods())
    if (m->id() == method) return *m;
  throw std::invalid_argument("method: no implementation registered for method " +
                              std::to_string(static_cast<int>(method)));
}

const DriftMethod* driftLatticeMethod() {
  for (const DriftMethod* m : driftMethods())
    if (m->interpolatesOnDriftLattice()) return m;
  return nullptr;
}

std::string methodName(StripMethod method) {
  for (const DriftMethod* m : driftMethods())
    if (m->id() == method) return m->name();
  return "unknown";
}

StripMethod parseMethod(const std::string& name) {
  std::string known;  // "strip, asm or drift_correction"
  const std::vector<const DriftMethod*>& methods = driftMethods();
  for (size_t i = 0; i < methods.size(); ++i) {
    if (name == methods[i]->name()) return methods[i]->id();
    known += std::string(i == 0 ? "" : i + 1 == methods.size() ? " or " : ", ") + methods[i]->name();
  }
  throw std::invalid_argument("method: unknown method '" + name + "' (use " + known + ")");
}

}  // namespace drift_seakeeping::core
