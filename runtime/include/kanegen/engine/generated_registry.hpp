#pragma once
// Registry of generated code (generator/). Each generated model registers, at static
// initialisation of its registry.cpp, a factory that turns a MultibodyModel of the structure it was
// generated for into an Evaluator (evaluator.hpp). Code that links generated sources finds them by
// the model file's content hash (or name); make_evaluator(model, Engine::Generated) does.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "kanegen/engine/multibody.hpp"

namespace kanegen {

class Evaluator;

struct GeneratedEntry {
  std::string model_name;
  std::string content_hash;  // SHA-256 of the model file the code was generated from
  // Throws std::invalid_argument if the model's structure is not the generated one; the model must
  // outlive the evaluator. Set-up allocates; the evaluator does not.
  std::function<std::unique_ptr<Evaluator>(const MultibodyModel&)> make;
};

// Defined out of line (generated_registry.cpp): one registry per process however many shared
// libraries include this header (the Python module, the model libraries of kanegen.build()), and
// thread-safe, since a library may register while another thread makes an evaluator.
class GeneratedRegistry {
 public:
  static GeneratedRegistry& instance();
  void add(GeneratedEntry e);
  // Entries are never removed: the pointers stay valid for the life of the process.
  const GeneratedEntry* find_by_hash(const std::string& content_hash) const;
  const GeneratedEntry* find_by_name(const std::string& model_name) const;
  std::vector<std::string> model_names() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, GeneratedEntry> entries_;
};

}  // namespace kanegen
