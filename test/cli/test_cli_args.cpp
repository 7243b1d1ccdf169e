// The CLI's list syntax, the hint on unresolved encounter frequencies and the refusal of a grossly
// implausible hull (cli_args.hpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_args.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

using namespace drift_seakeeping;

namespace {

std::string usageErrorOf(const std::string& text) {
  try {
    cli::parseNumberList(text, "--heading-deg");
  } catch (const cli::UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(NumberList, RangesAreStartStopStep) {
  EXPECT_EQ(cli::parseNumberList("0:30:10", "--x"), (std::vector<double>{0, 10, 20, 30}));
  EXPECT_EQ(cli::parseNumberList("0.5:1.5:1", "--x"), (std::vector<double>{0.5, 1.5}));  // step = span
  EXPECT_EQ(cli::parseNumberList("5:5:1", "--x"), (std::vector<double>{5}));              // one value, explicitly
  EXPECT_EQ(cli::parseNumberList("0,10,350", "--x"), (std::vector<double>{0, 10, 350}));
}

TEST(NumberList, StartStepStopIsRefusedWithTheForm) {
  // the MATLAB habit start:step:stop would otherwise be read as the single heading 0
  const std::string message = usageErrorOf("0:10:350");
  EXPECT_NE(message.find("--heading-deg"), std::string::npos) << message;
  EXPECT_NE(message.find("start:stop:step"), std::string::npos) << message;
  EXPECT_NE(message.find("0:350:10"), std::string::npos) << message;  // the reading it probably meant
  EXPECT_NE(usageErrorOf("0.2:0.3:1.6").find("start:stop:step"), std::string::npos);
  EXPECT_NE(usageErrorOf("1:0:0.1").find("start:stop:step"), std::string::npos);  // stop < start
  EXPECT_NE(usageErrorOf("0:1:0").find("step > 0"), std::string::npos);
}

TEST(ResolvedOnlyHint, NamesTheFlagOnTheModelsOwnMessage) {
  core::SeakeepingModel model(core::loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"));
  const core::ShipCondition head{8.0, 0.0, core::kPi};
  const std::vector<double> omegas{0.5, 0.8 * model.maxEncounterFrequency()};  // omega_e above the limit at 8 m/s
  std::string message;
  try {
    model.checkRequest(core::StripMethod::kStrip, head, omegas);
  } catch (const std::invalid_argument& e) {
    message = cli::withResolvedOnlyHint(e.what());
  }
  ASSERT_FALSE(message.empty()) << "the request should be refused";
  EXPECT_NE(message.find("--resolved-only"), std::string::npos) << message;
  // other messages are left alone
  EXPECT_EQ(cli::withResolvedOnlyHint("speed: must be >= 0"), "speed: must be >= 0");
}

// A model-building command refuses a grossly implausible hull with the finding, which names the
// field, and the switch that overrides it; with --accept-implausible-hull it goes on. Reference:
// the S-175's own mass properties have no finding (the command goes on without the switch); half
// its displacement is 50 % from rho V, beyond the 20 % of implausibleHullFindings.
TEST(CliHull, ImplausibleHullIsRefusedUnlessAccepted) {
  core::HullDescription description = core::loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const std::set<std::string> known = {cli::kAcceptImplausibleHull};
  char program[] = "drift_seakeeping_cli", command[] = "motions", accept[] = "--accept-implausible-hull";
  char* plain_argv[] = {program, command};
  char* accept_argv[] = {program, command, accept};
  const cli::Arguments plain(2, plain_argv, 2, known, known), accepting(3, accept_argv, 2, known, known);
  EXPECT_NO_THROW(cli::checkModelHull(plain, core::SeakeepingModel(description)));

  description.mass.displacement_mass *= 0.5;
  description.mass.displacement_given = true;
  const core::SeakeepingModel light(description);
  std::string message;
  try {
    cli::checkModelHull(plain, light);
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "half the displacement should be refused";
  EXPECT_EQ(message.rfind("mass.displacement:", 0), 0u) << message;
  EXPECT_NE(message.find("--accept-implausible-hull"), std::string::npos) << message;
  EXPECT_NO_THROW(cli::checkModelHull(accepting, light));
}

}  // namespace
