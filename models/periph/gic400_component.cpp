// gic400 as a config component: every interrupt wire in, nIRQ and nFIQ out to the core.
#include "models/common/model_registry.h"
#include "models/periph/gic400.h"
#include "stereovp/model/gic400.h"

namespace stereovp {

namespace {

class GicComponent : public Component {
public:
    GicComponent(const nlohmann::json& cfg, BuildContext& ctx) : gic_(cfg.at("name").get<std::string>().c_str()) {
        // Every PPI and SPI wire goes into the GIC; devices drive the ones the config gives them.
        for (unsigned id = 16; id < Gic400::num_interrupts; ++id)
            ctx.interrupt(id).connect([this, id](bool level) { gic_.set_input(id, level); });
        gic_.irq_out.connect([&ctx](bool level) { ctx.cpu_irq.set(level); });
        gic_.fiq_out.connect([&ctx](bool level) { ctx.cpu_fiq.set(level); });
    }
    tlm::tlm_target_socket<32>* target(const std::string& region) override {
        if (region == "distributor") return &gic_.distributor_socket;
        if (region == "cpu_interface") return &gic_.cpu_interface_socket;
        return nullptr;
    }

private:
    Gic400 gic_;
};

}  // namespace

STEREOVP_REGISTER_MODEL(gic400, GicComponent);

}  // namespace stereovp
