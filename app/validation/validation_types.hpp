// SPDX-License-Identifier: MIT
// Every validation type a case may name (validation.type): which experiment runs it and what it
// compares. Each experiment registers its own types beside the code that measures them (the flow
// monitors in monitor.cpp, rbc_stretch in the stretch experiment, the drug walks in drug_walk.cpp);
// the schema's list of allowed types and the check that a type fits its case both read this table.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace hemosph::app {

struct ValidationType {
  std::string_view name;        // the value of validation.type
  std::string_view experiment;  // the experiment kind that runs it (app/experiment.hpp)
  std::string_view what;        // what the type compares, for the docs
};

// All types: the flow types first, then each other experiment's, in registration order.
std::vector<ValidationType> validation_types();
std::vector<std::string> validation_type_names();
// The types an experiment kind runs ("flow", "stretch", "drug_walk").
std::vector<std::string> validation_type_names(std::string_view experiment);

// The tables each experiment registers (defined beside their measurements).
std::vector<ValidationType> flow_validation_types();       // app/validation/monitor.cpp
std::vector<ValidationType> stretch_validation_types();    // app/cells/stretch_experiment.cpp
std::vector<ValidationType> drug_walk_validation_types();  // app/porous/drug_walk.cpp

}  // namespace hemosph::app
