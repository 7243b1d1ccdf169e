// Argument parsing for drift_seakeeping_cli.
#include "cli_args.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/mesh_import.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;

Arguments::Arguments(int argc, char** argv, int first, const std::set<std::string>& known,
                     const std::set<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    std::string name = arg.substr(2);
    std::string value;
    const size_t eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (!known.count(name)) throw UsageError("unknown option --" + name);
    if (flags.count(name)) {
      values_[name] = "1";
      continue;
    }
    if (eq == std::string::npos) {
      if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
      value = argv[++i];
    }
    values_[name] = value;
  }
}

std::string Arguments::text(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing required option --" + name);
  return it->second;
}

std::string Arguments::text(const std::string& name, const std::string& fallback) const {
  return has(name) ? text(name) : fallback;
}

double Arguments::number(const std::string& name) const { return parseNumber(text(name), "--" + name); }

double Arguments::number(const std::string& name, double fallback) const {
  return has(name) ? number(name) : fallback;
}

int Arguments::integer(const std::string& name, int fallback) const {
  if (!has(name)) return fallback;
  const double value = number(name);
  if (value != std::floor(value) || std::abs(value) > 1e9) throw UsageError("--" + name + " must be an integer");
  return static_cast<int>(value);
}

std::vector<double> Arguments::numberList(const std::string& name) const {
  return parseNumberList(text(name), "--" + name);
}

double parseNumber(const std::string& text, const std::string& what) {
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    throw UsageError(what + ": '" + text + "' is not a number");
  }
  while (used < text.size() && std::isspace(static_cast<unsigned char>(text[used]))) ++used;
  if (used != text.size()) throw UsageError(what + ": '" + text + "' is not a number");
  if (!std::isfinite(value)) throw UsageError(what + ": '" + text + "' is not a finite number");
  return value;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream stream(text);
    std::string part;
    while (std::getline(stream, part, ':')) parts.push_back(part);
    if (parts.size() != 3) throw UsageError(what + ": a range must be start:stop:step, got '" + text + "'");
    const double start = parseNumber(parts[0], what), stop = parseNumber(parts[1], what),
                 step = parseNumber(parts[2], what);
    if (step <= 0.0 || stop < start)
      throw UsageError(what + ": range needs step > 0 and stop >= start (start:stop:step), got '" + text + "'");
    // start:step:stop (the MATLAB order) would otherwise give the single value start
    if (step > stop - start && stop > start)
      throw UsageError(what + ": range '" + text + "' has a step larger than its span, so it holds only " + parts[0] +
                       "; the form is start:stop:step (" + parts[0] + ":" + parts[2] + ":" + parts[1] +
                       " if you meant start:step:stop)");
    const double intervals = std::floor((stop - start) / step + 0.5 + 1e-9);  // may be inf
    if (!(intervals < 100000.0)) throw UsageError(what + ": range has more than 100000 values");
    const long count = static_cast<long>(intervals) + 1;
    for (long i = 0; i < count; ++i) out.push_back(start + i * step);
    return out;
  }
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) out.push_back(parseNumber(part, what));
  if (out.empty()) throw UsageError(what + " is empty");
  return out;
}

std::string methodOptionHelp() {
  return "  --method M              " + methodNamesText() + " (default asm)\n";
}

StripMethod methodArgument(const Arguments& args) {
  try {
    return parseMethod(args.text("method", "asm"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
}

HullDescription loadHullArgument(const Arguments& args) {
  HullDescription description = loadHullFile(args.text("hull"));  // offsets or a mesh (mesh_import.hpp)
  printWarnings(deprecatedHullFileKeys(loadYamlFile(args.text("hull"))));  // moved keys, still read
  return description;
}

std::string withResolvedOnlyHint(const std::string& message) {
  if (message.find("the sections resolve") == std::string::npos) return message;
  return message + "; or pass --resolved-only to leave such frequencies out of each case (named on stderr)";
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) std::cerr << "warning: " << warning << "\n";
}

const char* const kAcceptImplausibleHull = "accept-implausible-hull";
const char* const kAcceptImplausibleHullHelp =
    "  --accept-implausible-hull  use a hull whose mass, LCG or GM is grossly implausible (refused\n"
    "                          without it, naming the field; docs/reference/HULL_FORMAT.md)\n";

void checkModelHull(const Arguments& args, const core::SeakeepingModel& model) {
  const bool accept = args.has(kAcceptImplausibleHull);
  std::vector<std::string> accepted;
  for (const std::string& finding : implausibleHullFindings(model.description(), model.hydrostatics())) {
    if (!accept) throw std::invalid_argument(finding + " (pass --accept-implausible-hull to use this hull anyway)");
    accepted.push_back(finding + " (accepted: --accept-implausible-hull)");
  }
  printWarnings(model.warnings());
  printWarnings(accepted);
}

namespace {

// The flag of each model option the CLI sets (for error messages).
const std::pair<const char*, const char*> kOptionFlags[] = {
    {"model.discretisation.strips", "--strips"},           {"model.discretisation.panels", "--panels"},
    {"model.discretisation.frequency_step", "--frequency-step"}, {"model.resources.threads", "--threads"},
    {"model.formulation.diffraction", "--diffraction"}, {"model.formulation.roll_damping.model", "--roll-damping"},
    {"model.formulation.wave_damping", "--wave-damping"},
    {"model.formulation.section_flow", "--section-flow"},
    {"model.formulation.surge", "--surge"},
    {"model.formulation.asm_variant", "--asm-variant"},
    {"model.formulation.drift_correction_solution", "--drift-correction-solution"}};

}  // namespace

SeakeepingOptions modelOptionsArgument(const Arguments& args) {
  ConfigNode file_tree;
  try {
    file_tree = loadYamlFile(args.text("hull"));
  } catch (const std::exception&) {
    file_tree = ConfigNode();  // loadHullArgument reports an unreadable file
  }
  SeakeepingOptions options;
  try {
    options = modelOptionsOfHullFile(file_tree);
  } catch (const ConfigError& e) {
    throw UsageError(args.text("hull") + ": " + e.what());
  }
  // the flags, mapped onto the same tree
  ConfigNode formulation = ConfigNode::map(), discretisation = ConfigNode::map(), resources = ConfigNode::map();
  if (args.has("strips")) discretisation.set("strips", ConfigNode::integer(args.integer("strips", 0)));
  if (args.has("panels")) discretisation.set("panels", ConfigNode::integer(args.integer("panels", 0)));
  if (args.has("frequency-step")) {
    const double step = args.number("frequency-step");
    discretisation.set("frequency_step", step < 0.0 ? ConfigNode::string("auto") : ConfigNode::number(step));
  }
  if (args.has("no-rotation")) formulation.set("asm_rotate_to_ship_axes", ConfigNode::boolean(false));
  if (args.has("lateral-speed-squared")) {
    formulation.set("asm_lateral_speed_squared_added_mass", ConfigNode::boolean(true));
    formulation.set("asm_lateral_speed_squared_damping", ConfigNode::boolean(true));
  }
  if (args.has("asm-variant")) formulation.set("asm_variant", ConfigNode::string(args.text("asm-variant")));
  if (args.has("drift-correction-solution"))
    formulation.set("drift_correction_solution", ConfigNode::string(args.text("drift-correction-solution")));
  if (args.has("diffraction")) formulation.set("diffraction", ConfigNode::string(args.text("diffraction")));
  if (args.has("wave-damping")) formulation.set("wave_damping", ConfigNode::string(args.text("wave-damping")));
  if (args.has("section-flow")) formulation.set("section_flow", ConfigNode::string(args.text("section-flow")));
  if (args.has("surge")) formulation.set("surge", ConfigNode::string(args.text("surge")));
  if (args.has("roll-damping")) {
    ConfigNode roll_damping = ConfigNode::map();
    roll_damping.set("model", ConfigNode::string(args.text("roll-damping")));
    formulation.set("roll_damping", roll_damping);
  }
  if (args.has("threads")) resources.set("threads", ConfigNode::integer(args.integer("threads", 0)));
  ConfigNode tree = ConfigNode::map();
  tree.set("formulation", formulation);
  tree.set("discretisation", discretisation);
  tree.set("resources", resources);
  try {
    return parseModelOptions(tree, "model", options);
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    for (const auto& [field, flag] : kOptionFlags)
      if (message.rfind(field, 0) == 0) throw UsageError(std::string(flag) + " (" + message + ")");
    throw UsageError(message + " (the flags or the model block of " + args.text("hull") + ")");
  }
}

void printResultHeader(StripMethod method, const SeakeepingModel& model) {
  std::printf("# method: %s\n# model_options: %s\n# model_options_hash: %s\n", methodName(method).c_str(),
              describeModelOptions(model.options()).c_str(), model.optionsHash().c_str());
}

}  // namespace cli
}  // namespace drift_seakeeping
