// The checks of a hull description against the hull it builds and its hydrostatics: whether it
// floats, its consistency warnings and implausible findings, and the complete description that
// needs them (the displacement rho V when it is not given). The description itself, its parsing
// and the checks of its parts alone are hull_description.hpp's; the hull and the hydrostatics are
// built from it (hull.hpp, hydrostatics.hpp), and these checks come after both.
#pragma once

#include <string>
#include <vector>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/hydrostatics.hpp"

namespace drift_seakeeping::core {

/// Parses a configuration tree with the keys `hull`, `mass` and (optional) `water`; see
/// docs/reference/HULL_FORMAT.md for the schema. The keys of the later stages (`points`, `criteria`,
/// `operability`: operability.hpp; `model`: model_options.hpp) are left to their parsers; other
/// keys are errors. The deprecated `mass.roll_damping` (the former layout) is still
/// read: its `bilge_keels` become `hull.bilge_keels` (giving both is an error naming both), and
/// its model fields are read by modelOptionsOfHullFile; deprecatedHullFileKeys says so. Throws
/// ConfigError.
HullDescription parseHullDescription(const ConfigNode& root);

/// Validates the three parts, builds the hull and its hydrostatics once to refuse a hull that
/// cannot float (validateFloating) and to fill the displacement with rho V when
/// `mass.displacement_given` is false. The code-side equivalent of parseHullDescription. Throws
/// ConfigError.
HullDescription completeHullDescription(HullGeometry hull, MassProperties mass, Water water);

/// Non-fatal findings of a description against its hull and hydrostatics, one sentence each
/// naming the field: dry end sections, a given mass more than 1 % from rho V, an LCG more than
/// 1 % of Lpp from the LCB, a negative GM_T, bilge-keel points away from the hull surface.
/// SeakeepingModel computes them once on construction (SeakeepingModel::warnings); the CLI
/// prints them to stderr and the node logs them.
std::vector<std::string> hullConsistencyWarnings(const HullDescription& description, const Hull& hull,
                                                 const Hydrostatics& hydrostatics);

/// Findings that make a description grossly implausible, one sentence each starting with the
/// field: a given mass more than 20 % from rho V (`mass.displacement`); an LCG so far from the
/// LCB that the static trim (LCG - LCB) / GM_L would lift or sink an end by more than half the
/// draft (`mass.lcg`); GM_T below 0 (the hull capsizes) or above the waterline breadth
/// (`mass.kg`). Each is also a consistency warning (beyond 1 %, or a GM_T <= 0) except the last.
/// The node refuses such a hull at load unless ~accept_implausible_hull is set
/// (docs/reference/ROS_INTERFACE.md).
std::vector<std::string> implausibleHullFindings(const HullDescription& description, const Hydrostatics& hydrostatics);

/// Refuses a hull that cannot float upright (path "hull" / "mass.kg"): zero displaced volume
/// (e.g. every half-breadth 0), zero waterplane area (no roll or heave restoring) or GM_T = 0
/// (|GM_T| < 1e-3 B: neutral in roll, no natural roll frequency). A negative GM_T is only a
/// warning (statically unstable, consistency warnings). Throws ConfigError.
void validateFloating(const Hydrostatics& hydrostatics);

}  // namespace drift_seakeeping::core
