// The embedded S-175 (config/s175.yaml) as the core tests use it: its description, its model
// options (the file's model block: Ikeda roll damping, otherwise the defaults) and one model with
// them per test binary, built on first use.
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

/// The file's model options (model_options.hpp): start from these, not from SeakeepingOptions(),
/// to keep the S-175's roll-damping model.
inline drift_seakeeping::core::SeakeepingOptions s175Options() {
  return drift_seakeeping::core::loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
}

inline drift_seakeeping::core::SeakeepingModel& s175() {
  static std::unique_ptr<drift_seakeeping::core::SeakeepingModel> model =
      std::make_unique<drift_seakeeping::core::SeakeepingModel>(s175Description(), s175Options());
  return *model;
}

}  // namespace drift_seakeeping_test
