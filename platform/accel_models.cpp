// Registry entries of the PL's streaming HLS blocks (models/accel).
#include "models/accel/census_blocks.h"
#include "models/bus/interconnect.h"
#include "platform/model_registry.h"

namespace stereovp {

namespace {

/// @brief A streaming HLS block as a config component: its register window is
/// the catalog region "regs", its stream ports bind to the config's streams by
/// name, its interrupt (optional in the catalog) to the GIC.
class AccelComponent : public Component {
public:
    AccelComponent(const nlohmann::json& cfg, BuildContext& ctx) : block_(make_census_block(cfg)) {
        const std::string name = cfg.at("name");
        for (const std::string& port : block_->port_names()) block_->connect(port, ctx.stream(name + "." + port));
        block_->set_trace(ctx.interconnect->trace());
        const auto irq = cfg.find("irq");
        if (irq != cfg.end() && irq->is_number_unsigned()) {
            InterruptLine& line = ctx.interrupt(irq->get<unsigned>());
            block_->irq.connect([&line](bool level) { line.set(level); });
        }
    }
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &block_->target_socket; }
    void report(nlohmann::json& out) const override { out = block_->report(); }

private:
    std::unique_ptr<StreamBlock> block_;
};

}  // namespace

void register_accel_models(ModelRegistry& registry) {
    for (const char* type : {"mean_filter", "census_transform", "hamming_correlation", "lr_check", "median_filter"})
        registry.add(type, [](const nlohmann::json& cfg, BuildContext& ctx) {
            return std::make_unique<AccelComponent>(cfg, ctx);
        });
}

}  // namespace stereovp
