// Newman's energy relation (energy_relation.hpp).
#include "drift_seakeeping/energy_relation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace drift_seakeeping::core {

const char* waveDampingName(WaveDamping damping) {
  return damping == WaveDamping::kEnergyRelation ? "energy_relation" : "strip";
}

int energyRelationHeadingCount(double wave_number, double length) {
  const double orders = std::max(0.0, wave_number * length);
  const int n = static_cast<int>(std::ceil(orders)) + 24;
  return std::max(24, (n + 3) / 4 * 4);
}

Matrix6d energyRelationDamping(const std::vector<Vector6cd>& forces, double omega, const Water& water) {
  if (forces.size() < 4) throw std::invalid_argument("energyRelationDamping: needs at least 4 headings");
  const double k = deepWaterWavenumber(omega, water.gravity);
  const double factor = k * omega / (4.0 * kPi * water.density * water.gravity * water.gravity);
  const double weight = 2.0 * kPi / static_cast<double>(forces.size());  // periodic trapezoidal rule
  Matrix6cd sum = Matrix6cd::Zero();
  for (const Vector6cd& x : forces) sum += x * x.adjoint();  // X_i conj(X_j)
  Matrix6d out = factor * weight * sum.real();
  return 0.5 * (out + out.transpose());
}

Matrix6d withEnergyRelationRotations(const Matrix6d& damping, const Matrix6d& energy) {
  Matrix6d out = damping;
  for (int i = kSway; i <= kYaw; ++i)
    for (int j = kSway; j <= kYaw; ++j)
      if (i >= kRoll || j >= kRoll) out(i, j) = energy(i, j);
  return out;
}

}  // namespace drift_seakeeping::core
