// drift_seakeeping_cli: command-line front end of the drift_seakeeping core library.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;

std::map<std::string, CommandInfo>& commandRegistry() {
  static std::map<std::string, CommandInfo> registry;
  return registry;
}

}  // namespace cli
}  // namespace drift_seakeeping

namespace {

void printUsage(std::ostream& out) {
  out << "usage: drift_seakeeping_cli <command> [options]   (<command> --help for its options)\ncommands:\n";
  for (const auto& entry : drift_seakeeping::cli::commandRegistry())
    out << "  " << entry.first << std::string(entry.first.size() < 14 ? 14 - entry.first.size() : 1, ' ')
        << entry.second.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace drift_seakeeping::cli;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
    printUsage(std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const auto it = commandRegistry().find(command);
  if (it == commandRegistry().end()) {
    std::cerr << "drift_seakeeping_cli: unknown command '" << command << "'\n";
    printUsage(std::cerr);
    return 2;
  }
  try {
    return it->second.run(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "drift_seakeeping_cli " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "drift_seakeeping_cli " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}
