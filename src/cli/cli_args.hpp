// Argument parsing shared by the drift_seakeeping_cli subcommands.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;

/// Bad command-line input; the message names the option.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `--name value` options and `--flag` switches of one subcommand.
class Arguments {
 public:
  /// Parses argv[first..argc); `flags` are the options that take no value, `known` all options.
  Arguments(int argc, char** argv, int first, const std::set<std::string>& known,
            const std::set<std::string>& flags);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string text(const std::string& name) const;
  std::string text(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  double number(const std::string& name) const;
  int integer(const std::string& name, int fallback) const;
  /// A list "a,b,c" or a range "start:stop:step" (inclusive of stop within half a step).
  std::vector<double> numberList(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;
};

/// Angles: the CLI takes and prints degrees, the core works in radians (conventions.hpp).
inline double toRadians(double degrees) { return degrees * core::kPi / 180.0; }
inline double toDegrees(double radians) { return radians * 180.0 / core::kPi; }

/// The help line of --method: the registered methods (drift_method.hpp), asm the default.
std::string methodOptionHelp();
/// The --method of a command ("asm" when absent); an unknown name is a UsageError naming --method.
core::StripMethod methodArgument(const Arguments& args);

/// Parses a finite number, naming `what` in the error.
double parseNumber(const std::string& text, const std::string& what);
/// Parses "a,b,c" or "start:stop:step". A range whose step exceeds its span (stop > start) is
/// refused: it would hold only start, which is what start:step:stop (the MATLAB order) gives.
std::vector<double> parseNumberList(const std::string& text, const std::string& what);
/// `message` with a pointer to --resolved-only when it refuses an encounter frequency the
/// sections cannot resolve (SeakeepingModel::checkRequest); otherwise unchanged.
std::string withResolvedOnlyHint(const std::string& message);

/// The hull file of --hull (docs/reference/HULL_FORMAT.md). Its consistency warnings come from the model
/// (SeakeepingModel::warnings) or hullConsistencyWarnings: printWarnings them.
HullDescription loadHullArgument(const Arguments& args);

/// Prints each warning on stderr as "warning: <text>".
void printWarnings(const std::vector<std::string>& warnings);

/// The switch of every command that builds a model (its name without "--"), and its help line.
extern const char* const kAcceptImplausibleHull;
extern const char* const kAcceptImplausibleHullHelp;
/// A model's hull before use: a grossly implausible one (core::implausibleHullFindings: mass
/// against rho V, LCG against LCB, the sign and size of GM) is refused with the finding, which
/// names the field, unless --accept-implausible-hull is given (then each finding is a warning);
/// the model's consistency warnings are printed (printWarnings). Throws std::invalid_argument.
void checkModelHull(const Arguments& args, const core::SeakeepingModel& model);

/// The model options of a command (docs/reference/MODEL_OPTIONS.md): the `model:` block of the --hull file,
/// then the flags mapped onto the same tree (--strips, --panels, --frequency-step, --no-rotation,
/// --lateral-speed-squared, --diffraction, --wave-damping, --threads; only those the command knows) and validated
/// once by parseModelOptions. Errors name the flag and the field. Throws UsageError.
core::SeakeepingOptions modelOptionsArgument(const Arguments& args);

/// The `#` header lines of a result: its method, the options it was computed with
/// (describeModelOptions) and their hash (the model_options field of the messages).
void printResultHeader(core::StripMethod method, const core::SeakeepingModel& model);

}  // namespace cli
}  // namespace drift_seakeeping
