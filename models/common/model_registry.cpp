#include "models/common/model_registry.h"

#include <stdexcept>

namespace stereovp {

ModelRegistry& ModelRegistry::global() {
    // A function-local static: built on first use, whatever the order of the
    // registering files' static initialisers.
    static ModelRegistry registry;
    return registry;
}

void ModelRegistry::add(const std::string& type, Factory factory) {
    if (!factories_.emplace(type, std::move(factory)).second)
        throw std::logic_error("model type '" + type + "' registered twice");
}

const ModelRegistry::Factory* ModelRegistry::find(const std::string& type) const {
    auto it = factories_.find(type);
    return it == factories_.end() ? nullptr : &it->second;
}

std::vector<std::string> ModelRegistry::types() const {
    std::vector<std::string> names;
    for (const auto& [name, factory] : factories_) names.push_back(name);
    return names;
}

}  // namespace stereovp
