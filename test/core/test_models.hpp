// The embedded S-175 (config/s175.yaml) as the core tests use it: its description and one model
// with the default options per test binary, built on first use.
#pragma once

#include <memory>
#include <string>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping_test {

inline const drift_seakeeping::core::HullDescription& s175Description() {
  static const drift_seakeeping::core::HullDescription d =
      drift_seakeeping::core::loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

inline drift_seakeeping::core::SeakeepingModel& s175() {
  static std::unique_ptr<drift_seakeeping::core::SeakeepingModel> model =
      std::make_unique<drift_seakeeping::core::SeakeepingModel>(s175Description());
  return *model;
}

}  // namespace drift_seakeeping_test
