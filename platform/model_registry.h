#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "platform/component.h"

namespace stereovp {

/// @brief Factories by model type name: the config's `type:` picks one.
class ModelRegistry {
public:
    using Factory = std::function<std::unique_ptr<Component>(const nlohmann::json& cfg, BuildContext& ctx)>;

    void add(const std::string& type, Factory factory) { factories_[type] = std::move(factory); }
    const Factory* find(const std::string& type) const {
        auto it = factories_.find(type);
        return it == factories_.end() ? nullptr : &it->second;
    }

private:
    std::map<std::string, Factory> factories_;
};

/// Registers every model type stereovp ships (platform/builtin_models.cpp).
void register_builtin_models(ModelRegistry& registry);
/// The PL's streaming HLS blocks (platform/accel_models.cpp); called by register_builtin_models.
void register_accel_models(ModelRegistry& registry);

}  // namespace stereovp
