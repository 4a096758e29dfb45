#include "kanegen/engine/generated_registry.hpp"

namespace kanegen {

GeneratedRegistry& GeneratedRegistry::instance() {
  static GeneratedRegistry registry;
  return registry;
}

void GeneratedRegistry::add(GeneratedEntry e) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::string key = e.content_hash;
  entries_[key] = std::move(e);
}

const GeneratedEntry* GeneratedRegistry::find_by_hash(const std::string& content_hash) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(content_hash);
  return it == entries_.end() ? nullptr : &it->second;
}

const GeneratedEntry* GeneratedRegistry::find_by_name(const std::string& model_name) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& kv : entries_)
    if (kv.second.model_name == model_name) return &kv.second;
  return nullptr;
}

std::vector<std::string> GeneratedRegistry::model_names() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const auto& kv : entries_) names.push_back(kv.second.model_name);
  return names;
}

}  // namespace kanegen
