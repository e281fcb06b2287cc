#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "models/common/component.h"

namespace stereovp {

/// The registry key of the factory that builds `implementation: rtl` entries of any type.
inline constexpr const char* kRtlModelType = "rtl";

/// @brief Factories by model type name: the config's `type:` picks one.
///
/// Every model file registers its catalog type(s) itself with
/// STEREOVP_REGISTER_MODEL, so adding a block type touches no central list.
class ModelRegistry {
public:
    using Factory = std::function<std::unique_ptr<Component>(const nlohmann::json& cfg, BuildContext& ctx)>;

    /// The registry the model files fill while the program starts.
    static ModelRegistry& global();

    void add(const std::string& type, Factory factory);
    const Factory* find(const std::string& type) const;
    std::vector<std::string> types() const;

private:
    std::map<std::string, Factory> factories_;
};

/// @brief Adds a factory to ModelRegistry::global() from a static initialiser.
struct ModelRegistration {
    ModelRegistration(const char* type, ModelRegistry::Factory factory) {
        ModelRegistry::global().add(type, std::move(factory));
    }
};

/// Factory of a Component class constructible from (resolved config entry, BuildContext).
template <typename C>
ModelRegistry::Factory component_factory() {
    return [](const nlohmann::json& cfg, BuildContext& ctx) -> std::unique_ptr<Component> {
        return std::make_unique<C>(cfg, ctx);
    };
}

}  // namespace stereovp

/// Registers Component class COMPONENT for catalog type TYPE (an identifier:
/// the gen/blocks/<TYPE>.yaml name). Use once per type, in the model's .cpp.
/// Libraries holding registrations are linked whole (cmake/stereovp.cmake), so
/// the linker cannot drop them.
#define STEREOVP_REGISTER_MODEL(TYPE, COMPONENT) \
    static const ::stereovp::ModelRegistration stereovp_model_registration_##TYPE(#TYPE, ::stereovp::component_factory<COMPONENT>())
