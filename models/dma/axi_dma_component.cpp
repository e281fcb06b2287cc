// axi_dma as a config component: two AXI masters on its interconnect port,
// its two stream ends, its two interrupts.
#include "models/bus/interconnect.h"
#include "models/bus/router.h"
#include "models/common/model_registry.h"
#include "models/dma/axi_dma.h"

namespace stereovp {

namespace {

class DmaComponent : public Component {
public:
    DmaComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : DmaComponent(cfg.at("name").get<std::string>(), model::axi_dma::from_config(cfg), ctx) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &dma_.target_socket; }
    void report(nlohmann::json& out) const override { out = dma_.report(); }
    std::vector<std::string> activity() const override { return dma_.activity(); }

private:
    DmaComponent(const std::string& name, const model::axi_dma::Params& p, BuildContext& ctx)
        : dma_(name.c_str(), p, master(name, p, ctx, "mm2s"), master(name, p, ctx, "s2mm")) {
        dma_.initiator_socket.bind(ctx.router.add_master(name));
        dma_.connect_mm2s(ctx.stream(name + ".m_axis_mm2s"));
        dma_.connect_s2mm(ctx.stream(name + ".s_axis_s2mm"));
        dma_.set_trace(ctx.interconnect->trace());
        connect_irq(dma_.mm2s_irq, ctx.interrupt(p.irq_mm2s));
        connect_irq(dma_.s2mm_irq, ctx.interrupt(p.irq_s2mm));
    }
    // Each channel is its own AXI master (M_AXI_MM2S, M_AXI_S2MM) on the DMA's port.
    static BusMaster& master(const std::string& name, const model::axi_dma::Params& p, BuildContext& ctx,
                             const std::string& channel) {
        const MasterParams m{unsigned(p.data_width), p.clock, unsigned(p.outstanding)};
        return ctx.interconnect->add_master(name + "." + channel, p.port, m);
    }
    static void connect_irq(InterruptLine& from, InterruptLine& to) {
        from.connect([&to](bool level) { to.set(level); });
    }
    AxiDma dma_;
};

}  // namespace

STEREOVP_REGISTER_MODEL(axi_dma, DmaComponent);

}  // namespace stereovp
