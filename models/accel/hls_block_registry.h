// The PL's streaming HLS block types: each model file registers its block
// class once, which makes it both a config component (HlsComponent) and a
// block that benches can build from a config entry alone.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/accel/stream_block.h"
#include "models/bus/interconnect.h"
#include "models/common/model_registry.h"

namespace stereovp {

/// Builds the block of a config entry of any registered hls type (a resolved
/// entry, or a partial one whose missing keys take the catalog defaults);
/// throws std::invalid_argument for a type without a block model.
std::unique_ptr<StreamBlock> make_hls_block(const nlohmann::json& component);
/// The hls types with a block model.
std::vector<std::string> hls_block_types();
/// The spec (registers, timing parameters, ports, resources) of a config entry
/// of a registered hls type, without building its block (the RTL models use it).
HlsBlockSpec hls_block_spec_of(const nlohmann::json& component);

/// Wires a block's interrupt output to the GIC input its entry's `irq` names (if any).
void connect_block_irq(InterruptLine& irq, const nlohmann::json& cfg, BuildContext& ctx);

using HlsBlockFactory = std::function<std::unique_ptr<StreamBlock>(const nlohmann::json& component)>;
using HlsSpecFactory = std::function<HlsBlockSpec(const nlohmann::json& component)>;

/// @brief A streaming block as a config component: its register window is the
/// catalog region "regs", its ports bind to the config's streams by name and
/// its optional interrupt to the GIC.
class HlsComponent : public Component {
public:
    HlsComponent(std::unique_ptr<StreamBlock> block, const nlohmann::json& cfg, BuildContext& ctx);
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &block_->target_socket; }
    void report(nlohmann::json& out) const override { out = block_->report(); }
    std::vector<std::string> activity() const override { return block_->activity(); }

private:
    std::unique_ptr<StreamBlock> block_;
};

/// @brief Registers a block class (constructible from (instance name, Block::Model::Params))
/// for catalog type `type` in both registries.
struct HlsBlockRegistration {
    HlsBlockRegistration(const char* type, HlsBlockFactory factory, HlsSpecFactory spec);
};

template <typename Block>
HlsBlockFactory hls_block_factory() {
    return [](const nlohmann::json& c) -> std::unique_ptr<StreamBlock> {
        return std::make_unique<Block>(c.at("name").get<std::string>(), Block::Model::from_config(c));
    };
}

template <typename Block>
HlsSpecFactory hls_spec_factory() {
    return [](const nlohmann::json& c) { return hls_block_spec<typename Block::Model>(Block::Model::from_config(c)); };
}

}  // namespace stereovp

/// Registers StreamBlock subclass BLOCK as the model of catalog type TYPE.
#define STEREOVP_REGISTER_HLS_BLOCK(TYPE, BLOCK) \
    static const ::stereovp::HlsBlockRegistration stereovp_hls_registration_##TYPE(#TYPE, ::stereovp::hls_block_factory<BLOCK>(), \
                                                                                      ::stereovp::hls_spec_factory<BLOCK>())
