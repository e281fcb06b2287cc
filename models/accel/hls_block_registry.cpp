#include "models/accel/hls_block_registry.h"

#include <map>
#include <stdexcept>

namespace stereovp {

namespace {

std::map<std::string, HlsBlockFactory>& blocks() {
    static std::map<std::string, HlsBlockFactory> factories;
    return factories;
}

std::map<std::string, HlsSpecFactory>& specs() {
    static std::map<std::string, HlsSpecFactory> factories;
    return factories;
}

}  // namespace

std::unique_ptr<StreamBlock> make_hls_block(const nlohmann::json& component) {
    const std::string type = component.at("type");
    auto it = blocks().find(type);
    if (it == blocks().end()) throw std::invalid_argument("no hls block model for type '" + type + "'");
    return it->second(component);
}

HlsBlockSpec hls_block_spec_of(const nlohmann::json& component) {
    const std::string type = component.at("type");
    auto it = specs().find(type);
    if (it == specs().end()) throw std::invalid_argument("no hls block model for type '" + type + "'");
    return it->second(component);
}

std::vector<std::string> hls_block_types() {
    std::vector<std::string> names;
    for (const auto& [name, factory] : blocks()) names.push_back(name);
    return names;
}

HlsComponent::HlsComponent(std::unique_ptr<StreamBlock> block, const nlohmann::json& cfg, BuildContext& ctx)
    : block_(std::move(block)) {
    const std::string name = cfg.at("name");
    for (const std::string& port : block_->port_names()) block_->connect(port, ctx.stream(name + "." + port));
    block_->set_trace(ctx.interconnect->trace());
    block_->set_warning_sink(ctx.warn);
    block_->set_timing_only(ctx.timing_only);
    connect_block_irq(block_->irq, cfg, ctx);
}

void connect_block_irq(InterruptLine& irq, const nlohmann::json& cfg, BuildContext& ctx) {
    const auto id = cfg.find("irq");
    if (id == cfg.end() || !id->is_number_unsigned()) return;
    InterruptLine& line = ctx.interrupt(id->get<unsigned>());
    irq.connect([&line](bool level) { line.set(level); });
}

HlsBlockRegistration::HlsBlockRegistration(const char* type, HlsBlockFactory factory, HlsSpecFactory spec) {
    blocks()[type] = factory;
    specs()[type] = std::move(spec);
    ModelRegistry::global().add(type, [factory](const nlohmann::json& cfg, BuildContext& ctx) -> std::unique_ptr<Component> {
        return std::make_unique<HlsComponent>(factory(cfg), cfg, ctx);
    });
}

}  // namespace stereovp
