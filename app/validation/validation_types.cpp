// SPDX-License-Identifier: MIT
#include "app/validation/validation_types.hpp"

namespace hemosph::app {

std::vector<ValidationType> validation_types() {
  std::vector<ValidationType> all = flow_validation_types();
  for (auto more : {stretch_validation_types(), drug_walk_validation_types()})
    all.insert(all.end(), more.begin(), more.end());
  return all;
}

std::vector<std::string> validation_type_names() {
  std::vector<std::string> names;
  for (const auto& t : validation_types()) names.emplace_back(t.name);
  return names;
}

std::vector<std::string> validation_type_names(std::string_view experiment) {
  std::vector<std::string> names;
  for (const auto& t : validation_types())
    if (t.experiment == experiment) names.emplace_back(t.name);
  return names;
}

}  // namespace hemosph::app
