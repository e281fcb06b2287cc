// The model types a config can name. One entry per catalog type with a model.
#include "models/bus/interconnect.h"
#include "models/bus/router.h"
#include "models/dma/axi_dma.h"
#include "models/mem/memory.h"
#include "models/periph/cadence_uart.h"
#include "models/periph/gic400.h"
#include "models/periph/plain_registers.h"
#include "models/periph/zynqmp_apu.h"
#include "platform/config.h"
#include "platform/model_registry.h"
#include "stereovp/regs/zynqmp_iou_scntrs.h"

namespace stereovp {

namespace {


// The memory side of the interconnect: DDR has a bandwidth, on-chip RAM only a latency.
TargetParams memory_timing(const nlohmann::json& cfg) {
    TargetParams t;
    t.latency = config_time(cfg.at("latency"));
    if (cfg.contains("transfer_rate"))
        t.bytes_per_second = cfg.at("transfer_rate").get<double>() * cfg.at("data_width").get<double>() / 8 *
                             cfg.at("efficiency").get<double>();
    if (cfg.value("arbitration", "round_robin") == "priority") t.arbitration = Arbitration::priority;
    return t;
}

class MemoryComponent : public Component {
public:
    MemoryComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : memory_(cfg.at("name").get<std::string>().c_str(), cfg.at("size").get<uint64_t>(),
                  config_time(cfg.at("latency"))) {
        const std::string name = cfg.at("name");
        ctx.interconnect->add_target(name + ".mem", name, memory_timing(cfg));
    }
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &memory_.target_socket; }

private:
    Memory memory_;
};

class UartComponent : public Component {
public:
    UartComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : uart_(cfg.at("name").get<std::string>().c_str(), ctx.uart_console) {
        InterruptLine& line = ctx.interrupt(cfg.at("irq").get<unsigned>());
        uart_.irq.connect([&line](bool level) { line.set(level); });
    }
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &uart_.target_socket; }
    void report(nlohmann::json& out) const override { out["tx_bytes"] = uart_.bytes_transmitted(); }

private:
    CadenceUart uart_;
};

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

class ApuComponent : public Component {
public:
    ApuComponent(const nlohmann::json& cfg, BuildContext&) : apu_(cfg.at("name").get<std::string>().c_str()) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &apu_.target_socket; }

private:
    ZynqmpApu apu_;
};

// A block whose registers are only stored (see its catalog entry).
class PlainRegistersComponent : public Component {
public:
    template <std::size_t N>
    PlainRegistersComponent(const nlohmann::json& cfg, const RegisterSpec (&specs)[N], ReservedOffsets reserved)
        : regs_(cfg.at("name").get<std::string>().c_str(), specs, reserved) {}
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &regs_.target_socket; }

private:
    PlainRegisters regs_;
};

class DmaComponent : public Component {
public:
    DmaComponent(const nlohmann::json& cfg, BuildContext& ctx)
        : dma_(cfg.at("name").get<std::string>().c_str(), params(cfg), master(cfg, ctx, "mm2s"), master(cfg, ctx, "s2mm")) {
        const std::string name = cfg.at("name");
        dma_.initiator_socket.bind(ctx.router.add_master(name));
        dma_.connect_mm2s(ctx.stream(name + ".m_axis_mm2s"));
        dma_.connect_s2mm(ctx.stream(name + ".s_axis_s2mm"));
        dma_.set_trace(ctx.interconnect->trace());
        connect_irq(dma_.mm2s_irq, ctx.interrupt(cfg.at("irq_mm2s").get<unsigned>()));
        connect_irq(dma_.s2mm_irq, ctx.interrupt(cfg.at("irq_s2mm").get<unsigned>()));
    }
    tlm::tlm_target_socket<32>* target(const std::string&) override { return &dma_.target_socket; }
    void report(nlohmann::json& out) const override { out = dma_.report(); }

private:
    static AxiDmaParams params(const nlohmann::json& cfg) {
        return {cfg.at("data_width").get<unsigned>(), cfg.at("max_burst").get<unsigned>(),
                cfg.at("length_width").get<unsigned>()};
    }
    // Each channel is its own AXI master (M_AXI_MM2S, M_AXI_S2MM) on the DMA's port.
    static BusMaster& master(const nlohmann::json& cfg, BuildContext& ctx, const std::string& channel) {
        const MasterParams m{cfg.at("data_width").get<unsigned>(), cfg.at("clock").get<uint64_t>(),
                             cfg.at("outstanding").get<unsigned>()};
        return ctx.interconnect->add_master(cfg.at("name").get<std::string>() + "." + channel,
                                            cfg.at("port").get<std::string>(), m);
    }
    static void connect_irq(InterruptLine& from, InterruptLine& to) {
        from.connect([&to](bool level) { to.set(level); });
    }
    AxiDma dma_;
};

}  // namespace

void register_builtin_models(ModelRegistry& registry) {
    auto memory = [](const nlohmann::json& cfg, BuildContext& ctx) { return std::make_unique<MemoryComponent>(cfg, ctx); };
    registry.add("ddr4", memory);
    registry.add("sram", memory);
    registry.add("cadence_uart", [](const nlohmann::json& cfg, BuildContext& ctx) {
        return std::make_unique<UartComponent>(cfg, ctx);
    });
    registry.add("gic400", [](const nlohmann::json& cfg, BuildContext& ctx) {
        return std::make_unique<GicComponent>(cfg, ctx);
    });
    registry.add("zynqmp_apu", [](const nlohmann::json& cfg, BuildContext& ctx) {
        return std::make_unique<ApuComponent>(cfg, ctx);
    });
    registry.add("zynqmp_iou_scntrs", [](const nlohmann::json& cfg, BuildContext&) {
        return std::make_unique<PlainRegistersComponent>(cfg, regs::zynqmp_iou_scntrs::registers,
                                                         regs::zynqmp_iou_scntrs::reserved);
    });
    registry.add("axi_dma", [](const nlohmann::json& cfg, BuildContext& ctx) {
        return std::make_unique<DmaComponent>(cfg, ctx);
    });
    register_accel_models(registry);
}

}  // namespace stereovp
