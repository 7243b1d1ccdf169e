// The request limits that depend on the method (see method_limits.hpp).
#include "drift_seakeeping/method_limits.hpp"

#include <cmath>
#include <stdexcept>

#include "drift_seakeeping/drift_method.hpp"

namespace drift_seakeeping::core {

void checkDriftAngle(StripMethod method, double drift_angle, const RequestLimits& limits, const std::string& field) {
  if (!driftAngleInRange(drift_angle))
    throw std::invalid_argument(field + " must be a finite angle with |beta| < pi/2 rad, got " +
                                limitText(drift_angle));
  if (driftMethod(method).limitsDriftAngle() && std::abs(drift_angle) > limits.max_drift_angle)
    throw std::invalid_argument(field + " must satisfy |beta| <= " + limitText(limits.max_drift_angle) + " rad (" +
                                limitText(limits.max_drift_angle * 180.0 / kPi) + " deg) for method " +
                                methodName(method) + ", got " + limitText(drift_angle) + " rad");
}

void checkExactSolveCost(StripMethod method, std::size_t exact_frequencies, double exact_below, int strips, int panels,
                         int databases, const RequestLimits& limits, const std::string& field) {
  const double weight = driftMethod(method).exactSolveWeight();
  const double cost = exactSolveCost(weight, exact_frequencies, strips, panels, databases);
  if (cost <= limits.max_exact_solve_cost) return;
  const double per_frequency = exactSolveCost(weight, 1, strips, panels, databases);
  const auto allowed = static_cast<std::size_t>(std::floor(limits.max_exact_solve_cost / per_frequency));
  throw std::invalid_argument(field + ": " + std::to_string(exact_frequencies) +
                              " frequencies meet the ship at |omega_e| below " + limitText(exact_below) +
                              " rad/s, where every strip is solved exactly; " + methodName(method) + " on " +
                              std::to_string(strips) + " strips of " + std::to_string(panels) + " panels allows " +
                              std::to_string(allowed) + " per request (estimated cost " + limitText(cost) +
                              ", at most " + limitText(limits.max_exact_solve_cost) +
                              " strip solves); split the request or take fewer frequencies near omega_e = 0");
}

}  // namespace drift_seakeeping::core
