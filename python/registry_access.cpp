// The module's access to GeneratedRegistry. Compiled with default visibility (unlike the pybind11
// code): GeneratedRegistry::instance() is an inline function whose static must be the one the
// runtime's make_evaluator() reads and the model libraries of kanegen.build() register in.
#include <string>
#include <vector>

#include "kanegen/engine/generated_registry.hpp"

namespace kanegen::python {

bool registered_hash(const std::string& content_hash) {
  return GeneratedRegistry::instance().find_by_hash(content_hash) != nullptr;
}

std::vector<std::string> registered_names() { return GeneratedRegistry::instance().model_names(); }

}  // namespace kanegen::python
