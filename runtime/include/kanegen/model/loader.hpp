#pragma once
// Reading model files (YAML, format in models/README.md) into kanegen::Model.
//
// Every problem with the input is reported as a ModelError naming the file, line and column, the
// key path (e.g. "bodies[1].segments[0].E"), what is wrong and what was expected. The bodies are
// renumbered into the paper's order (Model::renumbered says whether that changed anything).
#include <string>

#include "kanegen/model/errors.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen {

// Reads and validates the model file at `path`. Throws ModelError.
Model load_model(const std::string& path);

// Same, from text already in memory; `file_name` is used in messages, for Model::file and for the
// default model name (its stem). Model::content_hash is the SHA-256 of `yaml_text`.
Model load_model_from_string(const std::string& yaml_text, const std::string& file_name);

// A copy of `m` with scenario `scenario_name` applied: its profiles replace the model's profiles
// of the same name and its geometric_stiffening (if set) overrides Options. Throws ModelError if
// the model has no such scenario.
Model with_scenario(const Model& m, const std::string& scenario_name);

// The scenario of that name; throws ModelError (listing the model's scenarios) if there is none.
const Scenario& find_scenario(const Model& m, const std::string& scenario_name);

}  // namespace kanegen
