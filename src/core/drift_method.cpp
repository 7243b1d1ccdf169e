// The registry of the drift methods (see drift_method.hpp): one line per method.
#include "drift_seakeeping/drift_method.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace drift_seakeeping::core {

void DriftMethod::addShipAxisTerms(const SeakeepingOptions&, const ShipCondition&, double, const ShipCoefficients&,
                                   Matrix6d&, Matrix6d&) const {}

namespace {

// The registry: the built-in methods, one line each, then the added ones.
std::vector<const DriftMethod*>& registry() {
  static std::vector<const DriftMethod*> methods = {
      &stripMethod(),             // StripMethod::kStrip
      &alternativeStripMethod(),  // StripMethod::kAlternativeStrip
      &driftCorrectionMethod(),   // StripMethod::kDriftCorrection
  };
  return methods;
}

}  // namespace

const std::vector<const DriftMethod*>& driftMethods() { return registry(); }

void registerDriftMethod(const DriftMethod& method) {
  if (static_cast<int>(method.id()) < kFirstAddedMethodId)
    throw std::invalid_argument(std::string("method: an added method's id must be kFirstAddedMethodId or above (") +
                                method.name() + ")");
  for (const DriftMethod* m : registry())
    if (m->id() == method.id() || std::string(m->name()) == method.name())
      throw std::invalid_argument(std::string("method: '") + method.name() + "' or its id is registered already");
  registerMethodOptions(method.name(), method.modelOptions());
  registry().push_back(&method);
}

Matrix6d trackToShipAxes(double drift_angle) {
  const double c = std::cos(drift_angle), s = std::sin(drift_angle);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  Matrix6d t = Matrix6d::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}

std::string methodNamesText() {
  std::string text;
  const std::vector<const DriftMethod*>& methods = driftMethods();
  for (size_t i = 0; i < methods.size(); ++i)
    text += std::string(i == 0 ? "" : i + 1 == methods.size() ? " or " : ", ") + methods[i]->name();
  return text;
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
  for (const DriftMethod* m : driftMethods())
    if (name == m->name()) return m->id();
  throw std::invalid_argument("method: unknown method '" + name + "' (use " + methodNamesText() + ")");
}

}  // namespace drift_seakeeping::core
