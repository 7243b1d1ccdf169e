// The request limits that depend on the method (drift_method.hpp): the drift angle a method
// accepts and the cost of its exact section solves. The limits themselves are RequestLimits
// (request_limits.hpp, docs/validation/RELIABILITY.md).
#pragma once

#include <cstddef>
#include <string>

#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/ship_condition.hpp"

namespace drift_seakeeping::core {

/// drift angle beta [rad] of a method (|beta| < pi/2 always, driftAngleInRange; <= max_drift_angle
/// for asm and drift_correction).
void checkDriftAngle(StripMethod method, double drift_angle, const RequestLimits& limits,
                     const std::string& field = "drift_angle");
/// Refuses, naming `field`, a request whose exactSolveCost is above limits.max_exact_solve_cost;
/// `exact_below` [rad/s] is the |omega_e| under which the sections are solved exactly.
void checkExactSolveCost(StripMethod method, std::size_t exact_frequencies, double exact_below, int strips, int panels,
                         int databases, const RequestLimits& limits, const std::string& field = "wave_frequencies");

}  // namespace drift_seakeeping::core
