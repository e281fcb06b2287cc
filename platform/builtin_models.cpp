// The model types a config can name. One entry per catalog type with a model.
#include "models/mem/memory.h"
#include "models/periph/cadence_uart.h"
#include "platform/model_registry.h"

namespace stereovp {

namespace {

sc_core::sc_time ps(const nlohmann::json& v) { return sc_core::sc_time::from_value(v.get<uint64_t>()); }

class MemoryComponent : public Component {
public:
    MemoryComponent(const nlohmann::json& cfg)
        : memory_(cfg.at("name").get<std::string>().c_str(), cfg.at("size").get<uint64_t>(), ps(cfg.at("latency"))) {}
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

}  // namespace

void register_builtin_models(ModelRegistry& registry) {
    auto memory = [](const nlohmann::json& cfg, BuildContext&) { return std::make_unique<MemoryComponent>(cfg); };
    registry.add("ddr4", memory);
    registry.add("sram", memory);
    registry.add("cadence_uart", [](const nlohmann::json& cfg, BuildContext& ctx) {
        return std::make_unique<UartComponent>(cfg, ctx);
    });
}

}  // namespace stereovp
