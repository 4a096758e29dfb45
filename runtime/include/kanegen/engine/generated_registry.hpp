#pragma once
// Registry of generated code (generator/). Each generated model registers, at static
// initialisation of its registry.cpp, a factory that turns a MultibodyModel of the structure it was
// generated for into an Evaluator (evaluator.hpp). Code that links generated sources finds them by
// the model file's content hash (or name); make_evaluator(model, Engine::Generated) does.
#include <functional>
#include <map>
#include <memory>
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

class GeneratedRegistry {
 public:
  static GeneratedRegistry& instance() {
    static GeneratedRegistry registry;
    return registry;
  }
  void add(GeneratedEntry e) {
    const std::string key = e.content_hash;
    entries_[key] = std::move(e);
  }
  const GeneratedEntry* find_by_hash(const std::string& content_hash) const {
    auto it = entries_.find(content_hash);
    return it == entries_.end() ? nullptr : &it->second;
  }
  const GeneratedEntry* find_by_name(const std::string& model_name) const {
    for (const auto& kv : entries_)
      if (kv.second.model_name == model_name) return &kv.second;
    return nullptr;
  }
  std::vector<std::string> model_names() const {
    std::vector<std::string> names;
    for (const auto& kv : entries_) names.push_back(kv.second.model_name);
    return names;
  }

 private:
  std::map<std::string, GeneratedEntry> entries_;
};

}  // namespace kanegen
