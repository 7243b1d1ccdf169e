// `methods`: the registered drift methods (drift_method.hpp), one CSV row each.
#include <cstring>
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "drift_seakeeping/drift_method.hpp"

namespace drift_seakeeping::cli {
namespace {

using namespace drift_seakeeping::core;

int runMethods(int argc, char** argv) {
  if (argc > 2 && (!std::strcmp(argv[2], "--help") || !std::strcmp(argv[2], "-h"))) {
    std::cout << "usage: drift_seakeeping_cli methods\n"
                 "prints the registered methods (the values of --method, ~method and the services' method):\n"
                 "method,cuts_follow_drift_angle,drift_in_encounter_frequency,drift_lattice,summary\n";
    return 0;
  }
  if (argc > 2) throw UsageError(std::string("unexpected argument '") + argv[2] + "'");
  std::cout << "method,cuts_follow_drift_angle,drift_in_encounter_frequency,drift_lattice,summary\n";
  const double probe = 0.1;  // [rad]: does the method keep the drift angle in omega_e?
  for (const DriftMethod* m : driftMethods())
    std::cout << m->name() << "," << (m->cutsFollowDriftAngle() ? "yes" : "no") << ","
              << (m->encounterDriftAngle(probe) != 0.0 ? "yes" : "no") << ","
              << (m->interpolatesOnDriftLattice() ? "yes" : "no") << ",\"" << m->summary() << "\"\n";
  return 0;
}

const CommandRegistration kMethods("methods", "the registered drift methods (names for --method)", runMethods);

}  // namespace
}  // namespace drift_seakeeping::cli
